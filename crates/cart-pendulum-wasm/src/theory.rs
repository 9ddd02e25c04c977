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
    AmplitudeRow, CartPendulum, Config, EquationTerms, Equilibrium, LinearDifference,
    LinearResponse, Linearization, NewtonForces, Sample, Stroboscope, AMPLITUDE_DEMO_THETA0_RAD,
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
    theta_eq: f64,
    eigenvalues: [[f64; 2]; 4],
    frequencies: Vec<f64>,
    periods: Vec<f64>,
    natural_frequencies: Vec<f64>,
    damping_ratios: Vec<f64>,
    unstable: Option<f64>,
    characteristic: [f64; 5],
}

/// The linearisation of `config`'s system about `about` (`"down"`: θ = 0, `"up"`: θ = π):
/// `{ equilibrium, theta_eq, a: Float64Array(16) row-major, b: Float64Array(4),
/// eigenvalues: [[re, im] ×4] sorted by real part then imaginary part, frequencies (rad/s,
/// Im λ of each oscillatory mode, slowest first), periods (s), natural_frequencies (|λ|),
/// damping_ratios, unstable (the largest positive real part, 1/s, or null),
/// characteristic: det(λ² M₀ + λ D + K) as [λ⁴ … 1] }`. State `(x, θ − θ_eq, ẋ, θ̇)`.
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
        theta_eq: equilibrium.theta_rad(),
        eigenvalues: lin.eigenvalues.map(|z| [z.re, z.im]),
        frequencies: modes.iter().map(|m| m.omega_rad_s).collect(),
        periods: modes.iter().map(|m| m.period_s).collect(),
        natural_frequencies: modes.iter().map(|m| m.natural_omega_rad_s).collect(),
        damping_ratios: modes.iter().map(|m| m.damping_ratio).collect(),
        unstable: lin.unstable_eigenvalue(),
        characteristic: lin.characteristic,
    };
    let out = to_js(&view);
    set(&out, "a", &Float64Array::from(&lin.a_row_major()[..]));
    set(&out, "b", &Float64Array::from(&lin.b[..]));
    Ok(out)
}

/// The largest gaps between the run and its linear model, and where they occur.
#[derive(Serialize)]
struct DifferenceView {
    theta0: Option<f64>,
    period: Option<f64>,
    linear_period: Option<f64>,
    diverged_at: Option<f64>,
    max_dx: f64,
    max_dx_at: f64,
    max_dtheta: f64,
    max_dtheta_at: f64,
    samples: usize,
}

impl DifferenceView {
    fn new(d: LinearDifference) -> Self {
        DifferenceView {
            theta0: None,
            period: None,
            linear_period: None,
            diverged_at: None,
            max_dx: d.max_dx_m,
            max_dx_at: d.max_dx_at_s,
            max_dtheta: d.max_dtheta_rad,
            max_dtheta_at: d.max_dtheta_at_s,
            samples: d.samples,
        }
    }
}

/// The linearised model about `about` run on `config`'s grid with its forcing and initial
/// state: `{ rows: Float64Array [t, x, θ, ẋ, θ̇ …], diverged_at (s or null), max_dx (m),
/// max_dx_at (s), max_dtheta (rad), max_dtheta_at (s), samples }`, the maxima being the
/// largest gaps to the nonlinear run of the same config over the samples both have
/// (`theta0`, `period`, `linear_period` are null here; see [`amplitude_demo`]).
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
    let mut nonlinear = config.trajectory().map_err(config_error)?;
    for l in &mut linear {
        rows.extend_from_slice(&l.to_row());
        if let Some(n) = nonlinear.next() {
            difference.push(&n, &l);
        }
    }
    let out = to_js(&DifferenceView {
        diverged_at: linear.diverged_at(),
        ..DifferenceView::new(difference)
    });
    set(&out, "rows", &Float64Array::from(&rows[..]));
    Ok(out)
}

/// The page's amplitude demonstration: `config` released from θ₀ = 5°, 20°, 60°, 90°
/// (everything else as given) beside its linearisation about θ = 0:
/// `[{ theta0 (rad), period (s or null), linear_period (s or null), max_dx, max_dx_at,
/// max_dtheta, max_dtheta_at, samples, diverged_at: null }]`, periods measured from upward
/// crossings of θ = 0.
#[wasm_bindgen(js_name = amplitudeDemo)]
pub fn amplitude_demo(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let (config, _) = model_of(&config)?;
    let mut rows = Vec::with_capacity(AMPLITUDE_DEMO_THETA0_RAD.len());
    for theta0 in AMPLITUDE_DEMO_THETA0_RAD {
        let row = AmplitudeRow::of(&config, theta0).map_err(config_error)?;
        rows.push(DifferenceView {
            theta0: Some(row.theta0_rad),
            period: row.period_s,
            linear_period: row.linear_period_s,
            ..DifferenceView::new(row.difference)
        });
    }
    Ok(to_js(&rows))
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
