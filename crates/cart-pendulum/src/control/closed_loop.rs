//! The controller inside the stepping: which law is active, the zero-order hold, saturation.
//!
//! Decisions are taken at grid samples only, never inside an integrator step, so a run is
//! reproducible and the page can ask for `u` at each sample afterwards:
//!
//! - With `control_dt = 0` the law is evaluated at every integrator evaluation (a continuous
//!   controller); the swing-up/LQR hand-over is decided at each sample.
//! - With `control_dt > 0` the controller samples the state at grid sample
//!   `round(k · control_dt / Δt)`, `k = 0, 1, …`, and holds its force until the next one.
//!
//! When the force law changes at a sample (a hold update, a hand-over) the adaptive
//! integrator restarts there, as it must across any discontinuity in the right-hand side.

use super::lqr::LqrDesign;
use super::swing_up::{self, SwingUp};
use super::{ControlSettings, Controller};
use crate::dynamics::Parameters;
use crate::error::ConfigError;
use crate::state::State;

/// A running controller.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ControlLoop {
    lqr: LqrDesign,
    /// The energy law, for `swing-up` only.
    swing_up: Option<SwingUp>,
    force_limit_n: f64,
    /// LQR is the active law (always, for `lqr`).
    balancing: bool,
    hold: Option<Hold>,
}

/// The zero-order hold's schedule and value.
#[derive(Clone, Copy, Debug)]
struct Hold {
    /// `control_dt / Δt`, at least 1.
    period_samples: f64,
    /// Updates done so far.
    updates: f64,
    /// The sample index of the next update.
    next_index: usize,
    /// The force being held (N).
    force_n: f64,
}

impl ControlLoop {
    /// The controller of a validated config, or `None` for `controller = none`.
    pub(crate) fn new(
        params: &Parameters,
        settings: &ControlSettings,
        dt_s: f64,
    ) -> Result<Option<Self>, ConfigError> {
        let swing_up = match settings.controller {
            Controller::None => return Ok(None),
            Controller::Lqr => None,
            Controller::SwingUp => Some(SwingUp::new(settings.design_params(params))),
        };
        Ok(Some(ControlLoop {
            lqr: LqrDesign::of(params, settings)?,
            swing_up,
            force_limit_n: settings.force_limit_n,
            balancing: swing_up.is_none(),
            hold: (settings.control_dt_s > 0.0).then(|| Hold {
                period_samples: settings.control_dt_s / dt_s,
                updates: 0.0,
                next_index: 0,
                force_n: 0.0,
            }),
        }))
    }

    /// The control force (N) acting in state `y`: the held value, or the law evaluated now.
    // Kept out of line: inlined into every integrator stage it would multiply the module's size.
    #[inline(never)]
    pub(crate) fn force_n(&self, y: &State) -> f64 {
        match &self.hold {
            Some(hold) => hold.force_n,
            None => self.law_n(y),
        }
    }

    /// Runs the controller's decisions at grid sample `index` in state `y`. Returns whether
    /// the force law changed there.
    pub(crate) fn at_sample(&mut self, index: usize, y: &State) -> bool {
        let was_balancing = self.balancing;
        match self.hold {
            None => {
                self.update_mode(y);
                self.balancing != was_balancing
            }
            Some(hold) if index >= hold.next_index => {
                self.update_mode(y);
                let force_n = self.law_n(y);
                let updates = hold.updates + 1.0;
                self.hold = Some(Hold {
                    updates,
                    next_index: libm::round(updates * hold.period_samples) as usize,
                    force_n,
                    ..hold
                });
                true
            }
            Some(_) => false,
        }
    }

    /// The largest force the controller can apply (N).
    pub(crate) fn force_limit_n(&self) -> f64 {
        self.force_limit_n
    }

    fn update_mode(&mut self, y: &State) {
        if self.swing_up.is_some() {
            if self.balancing && swing_up::released(y) {
                self.balancing = false;
            } else if !self.balancing && swing_up::captured(y) {
                self.balancing = true;
            }
        }
    }

    fn law_n(&self, y: &State) -> f64 {
        match (&self.swing_up, self.balancing) {
            (Some(law), false) => law.force_n(y, self.force_limit_n),
            _ => {
                let s = [y.q.x, super::upright_offset_rad(y.q.y), y.qdot.x, y.qdot.y];
                self.lqr.force_n(&s, self.force_limit_n)
            }
        }
    }
}
