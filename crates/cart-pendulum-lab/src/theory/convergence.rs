//! `convergence(config)`: the convergence lab, each run timed in the browser.

use crate::input::{config_error, parse_config};
use crate::output::to_js;
use cart_pendulum::convergence::{
    ConvergenceLab, Outcome, CONVERGENCE_DT_S, CONVERGENCE_INTEGRATORS,
};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` (ms): the global of both the page and a worker has it.
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn now_ms() -> f64;
}

#[derive(Serialize)]
struct Row {
    integrator: &'static str,
    dt: f64,
    error_x: Option<f64>,
    error_theta: Option<f64>,
    /// The largest of the four end-state errors (m, rad, m/s, rad/s): what the slope fits.
    error_state: Option<f64>,
    energy_error: Option<f64>,
    diverged_at: Option<f64>,
    ms: f64,
}

#[derive(Serialize)]
struct Slope {
    integrator: &'static str,
    slope: Option<f64>,
    energy_slope: Option<f64>,
}

#[derive(Serialize)]
struct View {
    rows: Vec<Row>,
    slopes: Vec<Slope>,
}

/// The convergence lab for `config` (its own `dt` and `integrator` are replaced; no
/// stored-sample cap): `{ rows: [{ integrator, dt, outcome, error_x, error_theta,
/// error_state, energy_error, diverged_at, ms }], slopes: [{ integrator, slope,
/// energy_slope }] }`. Errors are the end-of-run gaps to Dormand–Prince at rtol 1e-12 (m,
/// rad; `error_state` the largest of x, θ, ẋ, θ̇ in SI units, which the slope is fitted to;
/// energy in J) and `null` unless
/// `outcome` is `"finished"`; a diverged run has `outcome: "diverged"` and `diverged_at`
/// (s). `ms` is the run's wall time. A slope is `null` with fewer than 3 points in the
/// asymptotic range.
#[wasm_bindgen]
pub fn convergence(
    #[wasm_bindgen(unchecked_param_type = "object | undefined")] config: JsValue,
) -> Result<JsValue, JsValue> {
    let config = parse_config(&config)?;
    let lab = ConvergenceLab::new(&config).map_err(config_error)?;
    let mut points = Vec::with_capacity(CONVERGENCE_INTEGRATORS.len() * CONVERGENCE_DT_S.len());
    let mut rows = Vec::with_capacity(points.capacity());
    for integrator in CONVERGENCE_INTEGRATORS {
        for i in 0..CONVERGENCE_DT_S.len() {
            let start = now_ms();
            let point = lab.point(integrator, i);
            let ms = now_ms() - start;
            let (errors, diverged_at) = match point.outcome {
                Outcome::Finished {
                    error_x_m,
                    error_theta_rad,
                    energy_error_j,
                    ..
                } => (Some([error_x_m, error_theta_rad, energy_error_j]), None),
                Outcome::Diverged { at_s } => (None, Some(at_s)),
                // The reference failed, or the run is shorter than this Δt: no point, no time.
                Outcome::NoReference | Outcome::TooShort => (None, None),
            };
            let error = |k: usize| errors.map(|e| e[k]);
            rows.push(Row {
                integrator: integrator.name(),
                dt: point.dt_s,
                error_x: error(0),
                error_theta: error(1),
                error_state: point.state_error(),
                energy_error: error(2),
                diverged_at,
                ms,
            });
            points.push(point);
        }
    }
    let slopes = lab
        .slopes(&points)
        .iter()
        .map(|s| Slope {
            integrator: s.integrator.name(),
            slope: s.state,
            energy_slope: s.energy,
        })
        .collect();
    Ok(to_js(&View { rows, slopes }))
}
