//! The convergence lab: each fixed-step integrator's error at the end of the run, against
//! Dormand–Prince at `rtol = 1e-12`, over Δt from 0.1 s to 0.1 ms, and the fitted order.

use crate::config::Config;
use crate::dynamics::CartPendulum;
use crate::error::ConfigError;
use crate::integrate::{Dopri5, Dopri5Tolerances, Integrator};
use crate::state::State;

/// The lab's time steps (s): a 1–2–5 ladder, so every one divides a run of whole tenths of
/// a second and all runs end at the same time.
pub const CONVERGENCE_DT_S: [f64; 10] =
    [1e-1, 5e-2, 2e-2, 1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4];

/// The integrators the lab measures: the fixed-step ones (Dormand–Prince is the reference,
/// and its error does not depend on the sampling step).
pub const CONVERGENCE_INTEGRATORS: [Integrator; 3] = [
    Integrator::SeedEuler,
    Integrator::SemiImplicitEuler,
    Integrator::Rk4,
];

/// The reference's tolerances.
pub const REFERENCE_TOLERANCES: Dopri5Tolerances = Dopri5Tolerances {
    rtol: 1e-12,
    atol: 1e-12,
};

/// The slope fit's floor never goes below this (SI units): rounding alone reaches it.
pub const FIT_FLOOR: f64 = 1e-10;
/// Errors within this factor of the lab's smallest error are at the reference's own
/// accuracy (rtol 1e-12 still leaves ~1e-9 after 20 s of a large swing): the slope fit
/// leaves them out.
pub const FIT_FLOOR_FACTOR: f64 = 10.0;
/// Errors above this fraction of the reference end state's size (its largest component,
/// at least 1; for energy its `|E|`) are outside the asymptotic range: an error of the
/// size of the motion no longer shrinks like Δtᵖ, so the slope fit leaves them out.
pub const FIT_CEILING_FRACTION: f64 = 0.1;

/// The reference is advanced in hops of this length (s), so no single dense-output query
/// exceeds the adaptive integrator's per-sample step budget.
const REFERENCE_HOP_S: f64 = 0.01;

/// What one (integrator, Δt) run gave.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The run reached its end.
    Finished {
        /// `|x − x_ref|` at the end (m).
        error_x_m: f64,
        /// `|θ − θ_ref|` at the end (rad).
        error_theta_rad: f64,
        /// `|ẋ − ẋ_ref|` at the end (m/s).
        error_xdot_mps: f64,
        /// `|θ̇ − θ̇_ref|` at the end (rad/s).
        error_thetadot_rad_s: f64,
        /// `|E − E_ref|` at the end (J): energy of the end state against the reference's.
        energy_error_j: f64,
    },
    /// The run diverged at this time (s): shown as such, not as a point.
    Diverged {
        /// Time of the first bad step (s).
        at_s: f64,
    },
    /// The reference itself failed (its step size collapsed): nothing to compare against.
    NoReference,
    /// The run is shorter than half this Δt: no step to take.
    TooShort,
}

/// One point of the lab.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergencePoint {
    /// The integrator.
    pub integrator: Integrator,
    /// Its step Δt (s).
    pub dt_s: f64,
    /// The run's last sample time `round(duration / Δt) Δt` (s).
    pub end_s: f64,
    /// The errors, or why there are none.
    pub outcome: Outcome,
}

impl ConvergencePoint {
    /// The largest of the four end-state errors in SI units (m, rad, m/s, rad/s), the error
    /// the slope is fitted to; `None` without a finished run. The velocities are in because
    /// an oscillation's phase error can leave `x` and `θ` right at the end by chance, never
    /// together with `ẋ` and `θ̇`.
    pub fn state_error(&self) -> Option<f64> {
        match self.outcome {
            Outcome::Finished {
                error_x_m,
                error_theta_rad,
                error_xdot_mps,
                error_thetadot_rad_s,
                ..
            } => Some(
                error_x_m
                    .max(error_theta_rad)
                    .max(error_xdot_mps)
                    .max(error_thetadot_rad_s),
            ),
            _ => None,
        }
    }

    /// The energy error (J), `None` without a finished run.
    pub fn energy_error_j(&self) -> Option<f64> {
        match self.outcome {
            Outcome::Finished { energy_error_j, .. } => Some(energy_error_j),
            _ => None,
        }
    }
}

/// A set-up and its reference end states, one per Δt of [`CONVERGENCE_DT_S`].
#[derive(Clone, Debug)]
pub struct ConvergenceLab {
    config: Config,
    model: CartPendulum,
    reference: [Option<State>; CONVERGENCE_DT_S.len()],
}

impl ConvergenceLab {
    /// Validates every field of `config` (without the stored-sample cap: the lab stores no
    /// run; its own Δt and integrator are replaced by the lab's) and integrates the reference.
    pub fn new(config: &Config) -> Result<Self, ConfigError> {
        config.validate_fields()?;
        let model = CartPendulum::new(config.params)?;
        let mut lab = ConvergenceLab {
            config: *config,
            model,
            reference: [None; CONVERGENCE_DT_S.len()],
        };
        lab.integrate_reference();
        Ok(lab)
    }

    /// The set-up's end time for step `dt_s`.
    fn end_s(&self, dt_s: f64) -> f64 {
        libm::round(self.config.duration / dt_s) * dt_s
    }

    fn integrate_reference(&mut self) {
        let (model, forcing) = (self.model, self.config.forcing);
        let mut dopri = Dopri5::new(
            &model,
            &forcing,
            0.0,
            self.config.initial,
            REFERENCE_HOP_S,
            REFERENCE_TOLERANCES,
        );
        // Dense output is queried in increasing time only, so visit the ends in that order
        // (by selection: ten items, and no sort machinery linked into the wasm).
        let ends = CONVERGENCE_DT_S.map(|dt_s| self.end_s(dt_s));
        let mut done = [false; CONVERGENCE_DT_S.len()];
        let mut hops_done = 0u64;
        while let Some(index) = (0..ends.len())
            .filter(|&i| !done[i])
            .min_by(|&a, &b| ends[a].total_cmp(&ends[b]))
        {
            done[index] = true;
            let end_s = ends[index];
            let mut state = None;
            loop {
                let hop_end_s = (hops_done + 1) as f64 * REFERENCE_HOP_S;
                if hop_end_s >= end_s {
                    state = dopri.state_at(&model, &forcing, end_s);
                    break;
                }
                if dopri.state_at(&model, &forcing, hop_end_s).is_none() {
                    break;
                }
                hops_done += 1;
            }
            match state {
                Some(s) => self.reference[index] = Some(s),
                // A failed reference fails every later end too.
                None => return,
            }
        }
    }

    /// Runs `integrator` at the lab's `dt_index`-th step ([`CONVERGENCE_DT_S`]).
    /// An index past the ladder means its last (smallest) step.
    pub fn point(&self, integrator: Integrator, dt_index: usize) -> ConvergencePoint {
        let dt_index = dt_index.min(CONVERGENCE_DT_S.len() - 1);
        let dt_s = CONVERGENCE_DT_S[dt_index];
        let config = Config {
            integrator,
            dt: dt_s,
            ..self.config
        };
        let end_s = self.end_s(dt_s);
        let Ok(mut trajectory) = config.stream() else {
            // Every other field was validated in `new`: only the step count can be short.
            return ConvergencePoint {
                integrator,
                dt_s,
                end_s,
                outcome: Outcome::TooShort,
            };
        };
        let last = (&mut trajectory).last();
        let outcome = match (trajectory.diverged_at(), last, self.reference[dt_index]) {
            (Some(at_s), _, _) => Outcome::Diverged { at_s },
            (None, Some(last), Some(reference)) => Outcome::Finished {
                error_x_m: (last.state.q.x - reference.q.x).abs(),
                error_theta_rad: (last.state.q.y - reference.q.y).abs(),
                error_xdot_mps: (last.state.qdot.x - reference.qdot.x).abs(),
                error_thetadot_rad_s: (last.state.qdot.y - reference.qdot.y).abs(),
                energy_error_j: (self.model.total_energy(&last.state)
                    - self.model.total_energy(&reference))
                .abs(),
            },
            _ => Outcome::NoReference,
        };
        ConvergencePoint {
            integrator,
            dt_s,
            end_s,
            outcome,
        }
    }

    /// Every point: each integrator of [`CONVERGENCE_INTEGRATORS`] at each Δt, largest first.
    pub fn points(&self) -> impl Iterator<Item = ConvergencePoint> + '_ {
        CONVERGENCE_INTEGRATORS
            .into_iter()
            .flat_map(move |integrator| {
                (0..CONVERGENCE_DT_S.len()).map(move |i| self.point(integrator, i))
            })
    }
}

/// The observed order of one integrator: the fitted slope of `log error` against `log Δt`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slope {
    /// The integrator.
    pub integrator: Integrator,
    /// Slope of the state error ([`ConvergencePoint::state_error`]); `None` with fewer than
    /// 3 points in the fit's range.
    pub state: Option<f64>,
    /// Slope of the energy error, likewise.
    pub energy: Option<f64>,
}

impl ConvergenceLab {
    /// The fitted slope of each integrator of [`CONVERGENCE_INTEGRATORS`] over `points` (from
    /// [`ConvergenceLab::points`]), each fit over the points between the floor and the
    /// ceiling (see [`FIT_FLOOR_FACTOR`] and [`FIT_CEILING_FRACTION`]).
    pub fn slopes(&self, points: &[ConvergencePoint]) -> [Slope; CONVERGENCE_INTEGRATORS.len()] {
        let smallest = |error: fn(&ConvergencePoint) -> Option<f64>| {
            points
                .iter()
                .filter_map(error)
                .filter(|e| *e > 0.0)
                .fold(f64::INFINITY, f64::min)
        };
        let floor = |smallest: f64| (FIT_FLOOR_FACTOR * smallest).max(FIT_FLOOR);
        let state_floor = floor(smallest(ConvergencePoint::state_error));
        let energy_floor = floor(smallest(ConvergencePoint::energy_error_j));
        let (mut state_size, mut energy_size) = (1.0f64, 0.0f64);
        for reference in self.reference.iter().flatten() {
            for v in reference.to_array() {
                state_size = state_size.max(v.abs());
            }
            energy_size = energy_size.max(self.model.total_energy(reference).abs());
        }
        CONVERGENCE_INTEGRATORS.map(|integrator| {
            let mine = || points.iter().filter(move |p| p.integrator == integrator);
            Slope {
                integrator,
                state: fitted_slope(
                    mine().map(|p| (p.dt_s, p.state_error())),
                    state_floor,
                    FIT_CEILING_FRACTION * state_size,
                ),
                energy: fitted_slope(
                    mine().map(|p| (p.dt_s, p.energy_error_j())),
                    energy_floor,
                    FIT_CEILING_FRACTION * energy_size,
                ),
            }
        })
    }
}

/// The least-squares slope of `log error` against `log Δt` over the points whose error lies
/// in `[floor, ceiling]`; `None` with fewer than 3 such points.
pub fn fitted_slope(
    points: impl IntoIterator<Item = (f64, Option<f64>)>,
    floor: f64,
    ceiling: f64,
) -> Option<f64> {
    let (mut n, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (dt_s, error) in points {
        let Some(e) = error.filter(|e| (floor..=ceiling).contains(e)) else {
            continue;
        };
        let (x, y) = (libm::log10(dt_s), libm::log10(e));
        n += 1.0;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    let denominator = n * sxx - sx * sx;
    (n >= 3.0 && denominator > 0.0).then(|| (n * sxy - sx * sy) / denominator)
}
