//! The theory lab's JS API: `linearize(config, about)` and `convergence(config)` here; the
//! per-run numbers (linear model beside the run, Newton's forces, the terms of equation
//! (25), the stroboscopic section) are `Simulator` methods in `simulator/theory.rs`.
//!
//! Each call takes a config object (read by [`parse_config`], every field optional) and
//! returns what the core computes, unchanged: plain objects through serde for structured
//! values, `Float64Array` rows for per-sample columns. Keys are snake_case, like the
//! config's own (`b_cart`, `theta0`).

mod convergence;

pub use convergence::convergence;

use crate::input::{config_error, field_error, parse_config};
use crate::output::to_js;
use cart_pendulum::{CartPendulum, Equilibrium, Linearization};
use js_sys::{Float64Array, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Numbers per sample of `Simulator::newtonForces()`.
pub const NEWTON_ROW: usize = 10;
/// Numbers per sample of `Simulator::equationTerms()`.
pub const TERMS_ROW: usize = cart_pendulum::EquationTerms::LEN;

/// `"down"` or `"up"` from JS, or an `Error` on the `about` field.
pub(crate) fn equilibrium(about: &JsValue) -> Result<Equilibrium, JsValue> {
    about
        .as_string()
        .and_then(|name| name.parse().ok())
        .ok_or_else(|| {
            field_error(
                "about",
                "about must be \"down\" (θ = 0, hanging) or \"up\" (θ = π, upright)",
            )
        })
}

/// Sets `key` on a fresh object's property (cannot fail on a plain object).
fn set(object: &JsValue, key: &str, value: &JsValue) {
    let _ = Reflect::set(object, &JsValue::from_str(key), value);
}

#[derive(Serialize)]
struct LinearizationView {
    equilibrium: &'static str,
    eigenvalues: [[f64; 2]; 4],
    frequencies: Vec<f64>,
    periods: Vec<f64>,
    unstable: Option<f64>,
}

/// The linearisation of `config`'s system about `about` (`"down"`: θ = 0, `"up"`: θ = π):
/// `{ equilibrium, a: Float64Array(16) row-major, b: Float64Array(4), eigenvalues:
/// [[re, im] ×4] sorted by real part then imaginary part, frequencies (rad/s, Im λ of each
/// oscillatory mode, slowest first), periods (s), unstable
/// (the largest positive real part, 1/s, or null) }`. State `(x, θ − θ_eq, ẋ, θ̇)`.
#[wasm_bindgen]
pub fn linearize(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"down\" | \"up\"")] about: JsValue,
) -> Result<JsValue, JsValue> {
    let config = parse_config(&config)?;
    let equilibrium = equilibrium(&about)?;
    let model = CartPendulum::new(config.params).map_err(config_error)?;
    let lin = Linearization::of(&model, equilibrium);
    let modes: Vec<_> = lin.modes().collect();
    let view = LinearizationView {
        equilibrium: equilibrium.name(),
        eigenvalues: lin.eigenvalues.map(|z| [z.re, z.im]),
        frequencies: modes.iter().map(|m| m.omega_rad_s).collect(),
        periods: modes.iter().map(|m| m.period_s).collect(),
        unstable: lin.unstable_eigenvalue(),
    };
    let out = to_js(&view);
    set(&out, "a", &Float64Array::from(&lin.a_row_major()[..]));
    set(&out, "b", &Float64Array::from(&lin.b[..]));
    Ok(out)
}

/// What `Simulator::linearResponse()` returns besides its rows.
#[derive(Serialize)]
pub(crate) struct LinearResponseView {
    pub(crate) diverged_at: Option<f64>,
    pub(crate) period: Option<f64>,
    pub(crate) linear_period: Option<f64>,
    pub(crate) max_dx: f64,
    pub(crate) max_dx_at: f64,
    pub(crate) max_dtheta: f64,
    pub(crate) max_dtheta_at: f64,
}
