//! A whole simulation set-up and the trajectory it produces.

use crate::dynamics::{CartPendulum, Parameters};
use crate::error::ConfigError;
use crate::forcing::Forcing;
use crate::integrate::{fixed_step, Dopri5, Dopri5Tolerances, Integrator};
use crate::state::{Sample, State};

/// The most samples one run may hold (memory stays bounded: 40 MB as `f64` rows of 5).
pub const MAX_SAMPLES: usize = 1_000_000;

/// A state component beyond this magnitude (m, rad, m/s or rad/s) counts as divergence.
pub const DIVERGENCE_LIMIT: f64 = 1e6;

/// How many samples pass between two energy checks: the check costs a few
/// transcendental calls, so it runs on a sparse subset to keep stepping cheap.
const ENERGY_CHECK_EVERY: usize = 64;

/// Energy beyond this multiple of what the start and the force can supply counts as
/// divergence. Generous on purpose: an unstable integrator grows energy exponentially, so
/// the factor changes only how soon it is caught, while an accurate run never comes near.
const ENERGY_MARGIN: f64 = 10.0;

/// The allowed range of every numeric input, shared by the core, the CLI, the JS API and
/// the page.
pub mod limits {
    use crate::error::FieldRange;

    const fn range(
        field: &'static str,
        meaning: &'static str,
        unit: &'static str,
        min: f64,
        min_exclusive: bool,
        max: f64,
    ) -> FieldRange {
        FieldRange {
            field,
            meaning,
            unit,
            min,
            min_exclusive,
            max,
        }
    }

    /// Cart mass: 0 < m1 ≤ 1000 kg.
    pub const M1: FieldRange = range("m1", "cart mass", "kg", 0.0, true, 1000.0);
    /// Bob mass: 0 < m2 ≤ 1000 kg.
    pub const M2: FieldRange = range("m2", "pendulum mass", "kg", 0.0, true, 1000.0);
    /// Rod length: 0 < l ≤ 100 m.
    pub const L: FieldRange = range("l", "rod length", "m", 0.0, true, 100.0);
    /// Gravity: 0 ≤ g ≤ 100 m/s².
    pub const G: FieldRange = range("g", "gravity", "m/s²", 0.0, false, 100.0);
    /// Cart damping: 0 ≤ b_cart ≤ 1000 N·s/m.
    pub const B_CART: FieldRange = range("b_cart", "cart damping", "N·s/m", 0.0, false, 1000.0);
    /// Hinge damping: 0 ≤ b_pivot ≤ 1000 N·m·s/rad.
    pub const B_PIVOT: FieldRange =
        range("b_pivot", "pivot damping", "N·m·s/rad", 0.0, false, 1000.0);
    /// Force amplitude: 0 ≤ A ≤ 1000 N.
    pub const AMPLITUDE: FieldRange =
        range("amplitude", "force amplitude", "N", 0.0, false, 1000.0);
    /// Force frequency: 0 ≤ ν ≤ 100 Hz.
    pub const FREQUENCY: FieldRange =
        range("frequency", "force frequency", "Hz", 0.0, false, 100.0);
    /// Force phase: −2π ≤ φ ≤ 2π rad.
    pub const PHASE: FieldRange = range(
        "phase",
        "force phase",
        "rad",
        -core::f64::consts::TAU,
        false,
        core::f64::consts::TAU,
    );
    /// Initial cart position: −100 ≤ x0 ≤ 100 m.
    pub const X0: FieldRange = range("x0", "initial position", "m", -100.0, false, 100.0);
    /// Initial angle: −2π ≤ θ0 ≤ 2π rad.
    pub const THETA0: FieldRange = range(
        "theta0",
        "initial angle",
        "rad",
        -core::f64::consts::TAU,
        false,
        core::f64::consts::TAU,
    );
    /// Initial cart velocity: −100 ≤ ẋ0 ≤ 100 m/s.
    pub const XDOT0: FieldRange = range("xdot0", "initial velocity", "m/s", -100.0, false, 100.0);
    /// Initial angular velocity: −100 ≤ θ̇0 ≤ 100 rad/s.
    pub const THETADOT0: FieldRange = range(
        "thetadot0",
        "initial angular velocity",
        "rad/s",
        -100.0,
        false,
        100.0,
    );
    /// Time step: 1e-5 ≤ Δt ≤ 0.1 s.
    pub const DT: FieldRange = range("dt", "time step", "s", 1e-5, false, 0.1);
    /// Run length: 0 < duration ≤ 600 s.
    pub const DURATION: FieldRange = range("duration", "run length", "s", 0.0, true, 600.0);
}

/// Everything one run needs. `Default` is the report's experiment 2 under RK4.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// Masses, length, gravity, damping.
    pub params: Parameters,
    /// Force on the cart.
    pub forcing: Forcing,
    /// State at `t = 0`.
    pub initial: State,
    /// Time-stepping method.
    pub integrator: Integrator,
    /// Sampling step Δt (s); the fixed-step methods also step with it.
    pub dt: f64,
    /// Run length (s); samples are `t = 0, Δt, …, n Δt` with `n = round(duration / Δt)`.
    pub duration: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            params: Parameters::default(),
            forcing: Forcing::default(),
            initial: State::default(),
            integrator: Integrator::Rk4,
            dt: 1e-3,
            duration: 20.0,
        }
    }
}

impl Config {
    /// Checks every field; the first bad one is reported with its allowed range.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.params.validate()?;
        self.forcing.validate()?;
        limits::X0.check(self.initial.q.x)?;
        limits::THETA0.check(self.initial.q.y)?;
        limits::XDOT0.check(self.initial.qdot.x)?;
        limits::THETADOT0.check(self.initial.qdot.y)?;
        limits::DT.check(self.dt)?;
        limits::DURATION.check(self.duration)?;
        let samples = libm::round(self.duration / self.dt) + 1.0;
        if samples > MAX_SAMPLES as f64 {
            return Err(ConfigError::TooManySamples { samples });
        }
        Ok(())
    }

    /// Number of Δt steps in the run: `round(duration / Δt)`.
    pub fn steps(&self) -> usize {
        libm::round(self.duration / self.dt) as usize
    }

    /// Validates, then returns the run's samples as an iterator (no allocation).
    pub fn trajectory(&self) -> Result<Trajectory, ConfigError> {
        self.validate()?;
        Ok(Trajectory::new(self))
    }

    /// Validates, then writes rows `[t, x, θ, ẋ, θ̇]` into `out` (5 numbers per sample)
    /// until the run ends, `out` is full, or the integrator diverges. Returns the
    /// trajectory, whose [`Trajectory::diverged_at`] tells whether it stopped early, and the
    /// number of rows written.
    pub fn write_rows(&self, out: &mut [f64]) -> Result<(usize, Trajectory), ConfigError> {
        let mut trajectory = self.trajectory()?;
        let mut rows = 0;
        for (chunk, sample) in out.chunks_exact_mut(5).zip(&mut trajectory) {
            chunk.copy_from_slice(&sample.to_row());
            rows += 1;
        }
        Ok((rows, trajectory))
    }
}

/// The samples of one run, `t = 0, Δt, …`, produced lazily.
///
/// Stops early, at the last finite sample, when the state leaves
/// ±[`DIVERGENCE_LIMIT`] or the adaptive step collapses; [`Trajectory::diverged_at`] then
/// tells the time of the first bad step.
#[derive(Clone, Debug)]
pub struct Trajectory {
    model: CartPendulum,
    forcing: Forcing,
    integrator: Integrator,
    dt: f64,
    steps: usize,
    next_index: usize,
    current: State,
    adaptive: Option<Dopri5>,
    diverged_at: Option<f64>,
    energy_allowance: EnergyAllowance,
}

/// An upper bound on the energy a healthy run can have: the start's energy, the whole
/// pendulum drop, and the work the force could have done (`A · ∫|ẋ| dt`, estimated on the
/// energy-check samples). Damping only removes energy, so it needs no term.
#[derive(Clone, Copy, Debug)]
struct EnergyAllowance {
    base_j: f64,
    force_work_bound_j: f64,
}

impl EnergyAllowance {
    fn new(model: &CartPendulum, initial: &State) -> Self {
        let p = model.params();
        EnergyAllowance {
            // The constant floor keeps a system at rest (E = 0) from tripping on rounding.
            base_j: model.total_energy(initial) + 2.0 * p.m2 * p.g * p.l + 1e-9,
            force_work_bound_j: 0.0,
        }
    }

    /// Accounts for `interval_s` of forcing at velocity `state`, then tells whether the
    /// state's energy is still plausible.
    fn admits(
        &mut self,
        model: &CartPendulum,
        amplitude_n: f64,
        state: &State,
        interval_s: f64,
    ) -> bool {
        self.force_work_bound_j += amplitude_n * state.qdot.x.abs() * interval_s;
        model.total_energy(state) <= ENERGY_MARGIN * (self.base_j + self.force_work_bound_j)
    }
}

impl Trajectory {
    fn new(config: &Config) -> Self {
        // `trajectory()` validated the whole config, parameters included.
        let model = CartPendulum::new_unchecked(config.params);
        let adaptive = (config.integrator == Integrator::Dopri5).then(|| {
            Dopri5::new(
                &model,
                &config.forcing,
                0.0,
                config.initial,
                config.dt,
                Dopri5Tolerances::default(),
            )
        });
        Trajectory {
            energy_allowance: EnergyAllowance::new(&model, &config.initial),
            model,
            forcing: config.forcing,
            integrator: config.integrator,
            dt: config.dt,
            steps: config.steps(),
            next_index: 0,
            current: config.initial,
            adaptive,
            diverged_at: None,
        }
    }

    /// The validated model the run uses.
    pub fn model(&self) -> &CartPendulum {
        &self.model
    }

    /// When the run stopped early: the time (s) of the first sample that was not finite or
    /// out of bounds. `None` while the run is healthy.
    pub fn diverged_at(&self) -> Option<f64> {
        self.diverged_at
    }

    /// Total samples of a complete run: `steps + 1`.
    pub fn len_full(&self) -> usize {
        self.steps + 1
    }
}

impl Iterator for Trajectory {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        if self.next_index > self.steps || self.diverged_at.is_some() {
            return None;
        }
        let i = self.next_index;
        // Grid times are i·Δt, not a running sum, so t = 20 is hit without drift.
        let t = i as f64 * self.dt;
        if i > 0 {
            let next = match &mut self.adaptive {
                Some(dopri) => dopri.state_at(&self.model, &self.forcing, t),
                None => Some(fixed_step(
                    self.integrator,
                    &self.model,
                    &self.forcing,
                    (i - 1) as f64 * self.dt,
                    &self.current,
                    self.dt,
                )),
            };
            let healthy = |state: &State, allowance: &mut EnergyAllowance| {
                state.is_bounded(DIVERGENCE_LIMIT)
                    && (i % ENERGY_CHECK_EVERY != 0
                        || allowance.admits(
                            &self.model,
                            self.forcing.amplitude,
                            state,
                            ENERGY_CHECK_EVERY as f64 * self.dt,
                        ))
            };
            match next {
                Some(state) if healthy(&state, &mut self.energy_allowance) => self.current = state,
                _ => {
                    self.diverged_at = Some(t);
                    return None;
                }
            }
        }
        self.next_index += 1;
        Some(Sample {
            t,
            state: self.current,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = (self.steps + 1).saturating_sub(self.next_index);
        (0, Some(left))
    }
}
