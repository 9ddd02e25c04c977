//! The theory lab's per-run numbers: the linear model beside the run, Newton's forces, the
//! terms of equation (25) and the stroboscopic section. Each runs the config once (the same
//! samples, bit for bit, as the page's `Simulator` run of it) and reduces its rows.

use crate::input::{config_error, parse_config};
use crate::output::to_js;
use crate::theory::{equilibrium, LinearResponseView, NEWTON_ROW, TERMS_ROW};
use cart_pendulum::{
    CartPendulum, Config, EquationTerms, LinearDifference, LinearResponse, NewtonForces,
    PeriodMeter, Sample, State, Stroboscope,
};
use js_sys::{Float64Array, Reflect};
use wasm_bindgen::prelude::*;

/// Numbers per row: `t, x, θ, ẋ, θ̇`.
const ROW: usize = 5;

/// One run of a config: its rows and the total force on the cart (f + u) at each sample.
struct Run {
    config: Config,
    rows: Vec<f64>,
    forces: Vec<f64>,
}

impl Run {
    /// Reads and runs `config`; an `Error` names a bad field. A diverged run keeps its rows.
    fn of(config: &JsValue) -> Result<Run, JsValue> {
        let config = parse_config(config)?;
        let mut trajectory = config.trajectory().map_err(config_error)?;
        let mut rows = Vec::with_capacity((config.steps() + 1) * ROW);
        let mut forces = Vec::with_capacity(config.steps() + 1);
        while let Some(sample) = trajectory.next() {
            rows.extend_from_slice(&sample.to_row());
            forces.push(config.forcing.force_n(sample.t) + trajectory.control_force_n());
        }
        Ok(Run {
            config,
            rows,
            forces,
        })
    }
}

fn sample(row: &[f64]) -> Sample {
    Sample {
        t: row[0],
        state: State::new(row[1], row[2], row[3], row[4]),
    }
}

/// Newton's view of `config`'s run, one row per sample: `[T, P, f, rod_on_cart,
/// cart_damping, spring, m1ẍ, rod_on_bob_x, rod_on_bob_y, weight_y]` in N. `T` is the rod
/// tension (positive pulls), `P` the rod's shear on the bob along e_θ (from hinge
/// damping), `rod_on_cart = T sin θ − P cos θ`; the cart's balance is
/// `f + rod_on_cart + cart_damping + spring = m1ẍ`.
#[wasm_bindgen(js_name = newtonForces)]
pub fn newton_forces(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Vec<f64>, JsValue> {
    Ok(
        Run::of(&config)?.per_sample(NEWTON_ROW, &mut |model, s, f, out| {
            let n = NewtonForces::at(model, &s.state, f);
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
        }),
    )
}

/// The terms of equation (25) over `config`'s run, one row per sample: `[M q̈, C q̇², G, τ]`
/// of the cart row (N), then the same of the pendulum row (N·m).
#[wasm_bindgen(js_name = equationTerms)]
pub fn equation_terms(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Vec<f64>, JsValue> {
    Ok(
        Run::of(&config)?.per_sample(TERMS_ROW, &mut |model, s, f, out| {
            out.extend_from_slice(&EquationTerms::at(model, &s.state, f).to_array());
        }),
    )
}

/// The stroboscopic section of `config`'s run: rows `[t, x, θ, ẋ, θ̇]` at t = k/ν
/// (k = 0, 1, …), filled in between samples by cubic Hermite interpolation; empty when
/// the forcing frequency ν is 0.
#[wasm_bindgen]
pub fn stroboscope(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<Vec<f64>, JsValue> {
    let run = Run::of(&config)?;
    let mut out = Vec::new();
    if let Some(mut strobe) = Stroboscope::new(&run.config) {
        for row in run.rows.chunks_exact(ROW) {
            strobe.push(sample(row), |p| out.extend_from_slice(&p.to_row()));
        }
    }
    Ok(out)
}

/// The linearised model about `about` (`"down"` | `"up"`) on `config`'s run grid, same
/// forcing and start: `{ rows: Float64Array [t, x, θ, ẋ, θ̇ …], diverged_at (s or null),
/// period, linear_period (s or null: mean spacing of upward crossings of θ = θ_eq in the
/// run and in the linear model, null before two), max_dx (m), max_dx_at (s), max_dtheta
/// (rad), max_dtheta_at (s) }`, the maxima being the largest gaps between the two
/// over the samples both have. The page's 5°/20°/60°/90° demonstration runs this with
/// `theta0` set.
#[wasm_bindgen(js_name = linearRun)]
pub fn linear_run(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "\"down\" | \"up\"")] about: JsValue,
) -> Result<JsValue, JsValue> {
    let run = Run::of(&config)?;
    let equilibrium = equilibrium(&about)?;
    let mut linear = LinearResponse::new(&run.config, equilibrium).map_err(config_error)?;
    let mut rows = Vec::with_capacity(run.rows.len());
    let mut difference = LinearDifference::default();
    let (mut period, mut linear_period) = (PeriodMeter::default(), PeriodMeter::default());
    let theta_eq = equilibrium.theta_rad();
    let mut nonlinear = run.rows.chunks_exact(ROW).map(sample);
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
    });
    // Setting a property on a fresh object cannot fail.
    let _ = Reflect::set(&out, &"rows".into(), &Float64Array::from(&rows[..]));
    Ok(out)
}

/// Appends one sample's numbers: `(model, sample, f, out)`.
type RowWriter<'a> = dyn FnMut(&CartPendulum, &Sample, f64, &mut Vec<f64>) + 'a;

impl Run {
    /// `width` numbers per sample of the run from `row(model, sample, f)`.
    // `dyn`: one loop in the module for every caller, not one copy each.
    fn per_sample(&self, width: usize, row: &mut RowWriter) -> Vec<f64> {
        let Ok(model) = CartPendulum::new(self.config.params) else {
            return Vec::new();
        };
        let mut out = Vec::with_capacity(self.rows.len() / ROW * width);
        for (r, &f) in self.rows.chunks_exact(ROW).zip(&self.forces) {
            row(&model, &sample(r), f, &mut out);
        }
        out
    }
}
