//! Message text with numbers formatted by JS (`Number.prototype.toString`), so the module
//! links none of Rust's float formatting: that alone was ~17 KB of the wasm budget.

use cart_pendulum::{Config, ConfigError, FieldRange, Integrator};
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

/// "the RK4 integrator diverged at t = 0.009 s; choose Adaptive Dormand–Prince (adaptive
/// step); this set-up is stiff: m₂/m₁ = 1000000, …": the advice of the core's
/// [`Config::divergence_advice`], worded as the CLI's `divergence_message` words it.
pub(crate) fn divergence_message(config: &Config, t_s: f64) -> String {
    let advice = config.divergence_advice();
    let mut out = String::from("the ");
    out.push_str(spoken(config.integrator));
    out.push_str(" integrator diverged at t = ");
    // Grid times are i·Δt and can print as 3.4560000000000004; a µs is plenty.
    let _ = push_number(&mut out, (t_s * 1e6).round() / 1e6);
    out.push_str(" s");
    let mut first = true;
    let mut try_next = |out: &mut String| {
        out.push_str(if first { "; " } else { " or " });
        first = false;
    };
    if advice.lower_dt {
        try_next(&mut out);
        out.push_str("lower Δt (now ");
        let _ = push_number(&mut out, config.dt);
        out.push_str(" s)");
    }
    if advice.adaptive {
        try_next(&mut out);
        out.push_str("choose ");
        out.push_str(Integrator::Dopri5.label());
        out.push_str(" (adaptive step)");
    }
    if let Some(ratio) = advice.stiff_mass_ratio {
        out.push_str("; this set-up is stiff: m₂/m₁ = ");
        // Three significant digits: the ratio's size is the point, not its last bits.
        let _ = push_number(&mut out, round_to_3(ratio));
        out.push_str(", so try a lighter bob or a heavier cart");
    }
    out
}

/// The integrator as a sentence names it ("the report's Euler integrator").
fn spoken(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::SeedEuler => "report’s Euler",
        Integrator::SemiImplicitEuler => "semi-implicit Euler",
        Integrator::Rk4 => "RK4",
        Integrator::Dopri5 => "Dormand–Prince",
    }
}

/// `v` to three significant digits, through libm so the module links no formatting.
fn round_to_3(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let scale = libm::pow(10.0, 2.0 - libm::floor(libm::log10(libm::fabs(v))));
    libm::round(v * scale) / scale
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
