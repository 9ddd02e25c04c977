//! Message text with numbers formatted by JS (`Number.prototype.toString`), so the module
//! links none of Rust's float formatting: that alone was ~17 KB of the wasm budget.

use cart_pendulum::{ConfigError, FieldRange};
use core::fmt::{self, Write};

/// Appends `value` as JS prints it: the shortest text that parses back to the same number.
pub(crate) fn push_number(out: &mut String, value: f64) -> fmt::Result {
    let text = js_sys::Number::from(value)
        .to_string_with_radix(10)
        .map(String::from)
        .unwrap_or_default();
    out.push_str(&text);
    Ok(())
}

/// The core's message for `error`.
pub(crate) fn error_message(error: &ConfigError) -> String {
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = error.write_to(&mut out, push_number);
    out
}

/// The range as `0 < m1 ≤ 1000 kg`.
pub(crate) fn range_text(range: &FieldRange) -> String {
    let mut out = String::new();
    let _ = range.write_to(&mut out, push_number);
    out
}

/// "the integrator diverged at t = … s; lower Δt or choose RK4".
pub(crate) fn divergence_message(t_s: f64) -> String {
    let mut out = String::from("the integrator diverged at t = ");
    // Grid times are i·Δt and can print as 3.4560000000000004; a µs is plenty.
    let _ = push_number(&mut out, (t_s * 1e6).round() / 1e6);
    out.push_str(" s; lower Δt or choose RK4");
    out
}

/// "m2 (pendulum mass) must be a number, not a string: allowed is …".
pub(crate) fn not_a_number_message(range: &FieldRange, js_type: &str) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "{} ({}) must be a number, not a {}: allowed is ",
        range.field, range.meaning, js_type
    );
    let _ = range.write_to(&mut out, push_number);
    out
}
