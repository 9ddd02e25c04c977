//! The forces of the last run: the total on the cart and the controller's part of it.

use super::{Simulator, ROW};
use cart_pendulum::{Config, Controller};
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

/// Per-sample forces (N) of one run, computed together on first use.
#[derive(Debug)]
pub(crate) struct ForceColumns {
    /// `f(t) + u` at each sample.
    pub(crate) total: Vec<f64>,
    /// `u` at each sample (all zero without a controller).
    pub(crate) control: Vec<f64>,
}

impl ForceColumns {
    /// The forces of `rows`, the samples of `config`'s run. With a controller, `u` is not a
    /// function of `t` alone, so the run is stepped once more (bit-identical, ~1 ms for 20 s)
    /// to read it; `run` itself stays pure stepping.
    pub(crate) fn of(config: &Config, rows: &[f64]) -> Self {
        let times = rows.chunks_exact(ROW).map(|row| row[0]);
        let n = rows.len() / ROW;
        if config.control.controller == Controller::None {
            return ForceColumns {
                total: times.map(|t| config.forcing.force_n(t)).collect(),
                control: vec![0.0; n],
            };
        }
        let mut control = Vec::with_capacity(n);
        // The config ran once already, so it validates; a failure leaves u = 0 rather than trap.
        if let Ok(mut trajectory) = config.trajectory() {
            while control.len() < n && trajectory.next().is_some() {
                control.push(trajectory.control_force_n());
            }
        }
        control.resize(n, 0.0);
        let total = times
            .zip(&control)
            .map(|(t, u)| config.forcing.force_n(t) + u)
            .collect();
        ForceColumns { total, control }
    }
}

#[wasm_bindgen]
impl Simulator {
    /// The controller's force `u` (N) at each sample of the last run: the held value under a
    /// zero-order hold, saturated at `force_limit`; all zeros with `controller: "none"`.
    #[wasm_bindgen(js_name = controlForces)]
    pub fn control_forces(&self) -> Float64Array {
        Float64Array::from(&self.force_columns().control[..])
    }
}

impl Simulator {
    /// Both force columns of the last run, computed on first use.
    pub(crate) fn force_columns(&self) -> &ForceColumns {
        self.forces
            .get_or_init(|| ForceColumns::of(&self.config, &self.rows))
    }
}
