//! The theory lab's JS API: the linearisation, the linear model beside the run, Newton's
//! forces, the terms of equation (25), the stroboscopic section and the convergence lab.
//!
//! Each call takes a config object (read by [`parse_config`], every field optional) and
//! returns what the core computes, unchanged: plain objects through serde for structured
//! values, `Float64Array` rows for per-sample columns. Keys are snake_case, like the
//! config's own (`b_cart`, `theta0`).

mod convergence;

pub use convergence::convergence;

use crate::input::{config_error, field_error, parse_config};
use crate::output::to_js;
use cart_pendulum::{
    CartPendulum, Config, EquationTerms, Equilibrium, LinearDifference, LinearResponse,
    Linearization, NewtonForces, PeriodMeter, Sample, Stroboscope,
};
use js_sys::{Float64Array, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Numbers per sample of [`newton_forces`].
pub const NEWTON_ROW: usize = 10;
/// Numbers per sample of [`equation_terms`].
pub const TERMS_ROW: usize = EquationTerms::LEN;
/// Numbers per row of [`linear_response`]'s and [`stroboscope`]'s rows: `t, x, θ, ẋ, θ̇`.
pub const STATE_ROW: usize = 5;

/// `"down"` or `"up"` from JS, or an `Error` on the `about` field.
fn equilibrium(about: &JsValue) -> Result<Equilibrium, JsValue> {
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

/// The validated config and its model; the config is validated for a stored run.
fn model_of(config: &JsValue) -> Result<(Config, CartPendulum), JsValue> {
    let config = parse_config(config)?;
    config.validate().map_err(config_error)?;
    let model = CartPendulum::new(config.params).map_err(config_error)?;
    Ok((config, model))
}

/// A buffer for `samples × width` numbers, or the `duration` error a failed allocation
/// would otherwise turn into an abort.
fn buffer(samples: usize, width: usize) -> Result<Vec<f64>, JsValue> {
    let mut out = Vec::new();
    out.try_reserve_exact(samples * width).map_err(|_| {
        field_error(
            "duration",
            "not enough memory for this run: shorten duration or raise dt",
        )
    })?;
    Ok(out)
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
    damping_ratios: Vec<f64>,
    unstable: Option<f64>,
}

/// The linearisation of `config`'s system about `about` (`"down"`: θ = 0, `"up"`: θ = π):
/// `{ equilibrium, a: Float64Array(16) row-major, b: Float64Array(4), eigenvalues:
/// [[re, im] ×4] sorted by real part then imaginary part, frequencies (rad/s, Im λ of each
/// oscillatory mode, slowest first), periods (s), damping_ratios (ζ = −Re λ/|λ|), unstable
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
        damping_ratios: modes.iter().map(|m| m.damping_ratio).collect(),
        unstable: lin.unstable_eigenvalue(),
    };
    let out = to_js(&view);
    set(&out, "a", &Float64Array::from(&lin.a_row_major()[..]));
    set(&out, "b", &Float64Array::from(&lin.b[..]));
    Ok(out)
}

#[derive(Serialize)]
struct LinearResponseView {
    diverged_at: Option<f64>,
    period: Option<f64>,
    linear_period: Option<f64>,
    max_dx: f64,
    max_dx_at: f64,
    max_dtheta: f64,
    max_dtheta_at: f64,
    // A count as a float: serialising a u64 would link integer formatting for its error path.
    samples: f64,
}

/// The linearised model about `about` run on `config`'s grid with its forcing and initial
/// state, beside the nonlinear run of the same config: `{ rows: Float64Array [t, x, θ, ẋ,
/// θ̇ …], diverged_at (s or null), period, linear_period (s or null: the mean spacing of
/// upward crossings of θ = θ_eq in each run, null before two), max_dx (m), max_dx_at (s),
/// max_dtheta (rad), max_dtheta_at (s), samples }`, the maxima being the largest gaps
/// between the two runs over the samples both have. The page's 5°/20°/60°/90° demonstration
/// is this call with `theta0` set.
#[wasm_bindgen(js_name = linearResponse)]
pub fn linear_response(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"down\" | \"up\"")] about: JsValue,
) -> Result<JsValue, JsValue> {
    let (config, _) = model_of(&config)?;
    let equilibrium = equilibrium(&about)?;
    let mut linear = LinearResponse::new(&config, equilibrium).map_err(config_error)?;
    let mut rows = buffer(config.steps() + 1, STATE_ROW)?;
    let mut difference = LinearDifference::default();
    let (mut period, mut linear_period) = (PeriodMeter::default(), PeriodMeter::default());
    let theta_eq = equilibrium.theta_rad();
    let mut nonlinear = config.trajectory().map_err(config_error)?;
    for l in &mut linear {
        rows.extend_from_slice(&l.to_row());
        linear_period.push(l.t, l.state.q.y - theta_eq);
        if let Some(n) = nonlinear.next() {
            period.push(n.t, n.state.q.y - theta_eq);
            difference.push(&n, &l);
        }
    }
    let out = to_js(&LinearResponseView {
        diverged_at: linear.diverged_at(),
        period: period.period_s(),
        linear_period: linear_period.period_s(),
        max_dx: difference.max_dx_m,
        max_dx_at: difference.max_dx_at_s,
        max_dtheta: difference.max_dtheta_rad,
        max_dtheta_at: difference.max_dtheta_at_s,
        samples: difference.samples as f64,
    });
    set(&out, "rows", &Float64Array::from(&rows[..]));
    Ok(out)
}

/// Runs `config` and writes `width` numbers per sample from `row(model, sample, f)`.
fn per_sample(
    config: &JsValue,
    width: usize,
    mut row: impl FnMut(&CartPendulum, &Sample, f64, &mut Vec<f64>),
) -> Result<Float64Array, JsValue> {
    let (config, model) = model_of(config)?;
    let mut out = buffer(config.steps() + 1, width)?;
    for sample in config.trajectory().map_err(config_error)? {
        row(&model, &sample, config.forcing.force_n(sample.t), &mut out);
    }
    Ok(Float64Array::from(&out[..]))
}

/// Newton's view of `config`'s run, one row per sample (a diverged run stops at its last
/// good sample): `[T, P, f, rod_on_cart, cart_damping, spring, m1ẍ, rod_on_bob_x,
/// rod_on_bob_y, weight_y]` in N. `T` is the rod tension (positive pulls), `P` the rod's
/// shear on the bob along e_θ (from hinge damping), `rod_on_cart = T sin θ − P cos θ`; the
/// cart's balance is `f + rod_on_cart + cart_damping + spring = m1ẍ`.
#[wasm_bindgen(js_name = newtonForces)]
pub fn newton_forces(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Float64Array, JsValue> {
    per_sample(&config, NEWTON_ROW, |model, sample, f, out| {
        let n = NewtonForces::at(model, &sample.state, f);
        out.extend_from_slice(&[
            n.tension_n,
            n.shear_n,
            n.applied_n,
            n.rod_on_cart_n,
            n.cart_damping_n,
            n.spring_n,
            n.cart_mass_times_accel_n,
            n.rod_on_bob_n.x,
            n.rod_on_bob_n.y,
            n.bob_weight_n.y,
        ]);
    })
}

/// The terms of equation (25) over `config`'s run, one row per sample:
/// `[M q̈, C q̇², G, τ]` of the cart row (N), then the same of the pendulum row (N·m).
#[wasm_bindgen(js_name = equationTerms)]
pub fn equation_terms(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Float64Array, JsValue> {
    per_sample(&config, TERMS_ROW, |model, sample, f, out| {
        out.extend_from_slice(&EquationTerms::at(model, &sample.state, f).to_array());
    })
}

/// The stroboscopic section of `config`'s run: rows `[t, x, θ, ẋ, θ̇]` at t = k/ν
/// (k = 0, 1, …), filled in between samples by cubic Hermite interpolation; empty when
/// the forcing frequency ν is 0.
#[wasm_bindgen]
pub fn stroboscope(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Float64Array, JsValue> {
    let (config, _) = model_of(&config)?;
    let mut out = Vec::new();
    if let Some(mut strobe) = Stroboscope::new(&config) {
        for sample in config.trajectory().map_err(config_error)? {
            strobe.push(sample, |p| out.extend_from_slice(&p.to_row()));
        }
    }
    Ok(Float64Array::from(&out[..]))
}
