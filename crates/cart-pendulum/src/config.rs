//! A whole simulation set-up and the trajectory it produces.

use crate::control::closed_loop::ControlLoop;
use crate::control::lqr::LqrDesign;
use crate::control::{kick, ControlSettings, Kick};
use crate::dynamics::{CartPendulum, Parameters};
use crate::error::ConfigError;
use crate::forcing::Forcing;
use crate::integrate::{fixed_step, Dopri5, Dopri5Tolerances, Drive, Integrator};
use crate::state::{Sample, State};

/// The most samples one stored run may hold (memory stays bounded: 40 MB as `f64` rows of 5).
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
    /// The feedback controller (none by default).
    pub control: ControlSettings,
    /// An impulse at one instant (none by default).
    pub kick: Kick,
}

impl Default for Config {
    /// Every field at its default in [`crate::FIELDS`]: the report's experiment 2 under RK4.
    fn default() -> Self {
        crate::fields::default_config()
    }
}

impl Config {
    /// Every number 0, sin forcing, RK4: the blank the table's defaults are written on.
    pub(crate) const ZEROED: Config = Config {
        params: Parameters::ZERO,
        forcing: Forcing::ZERO,
        initial: State::new(0.0, 0.0, 0.0, 0.0),
        integrator: Integrator::Rk4,
        dt: 0.0,
        duration: 0.0,
        control: ControlSettings::ZERO,
        kick: Kick::NONE,
    };

    /// Checks every field in [`crate::FIELDS`] order (the first bad one is reported with its
    /// allowed range), that the run is at least one step long, and that it fits in
    /// [`MAX_SAMPLES`] stored samples.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.validate_fields()?;
        self.check_sample_cap()
    }

    fn check_sample_cap(&self) -> Result<(), ConfigError> {
        let samples = libm::round(self.duration / self.dt) + 1.0;
        if samples > MAX_SAMPLES as f64 {
            return Err(ConfigError::TooManySamples { samples });
        }
        Ok(())
    }

    /// [`Config::validate`] without the stored-sample cap: every field, at least one step, a
    /// hold period of 0 or at least Δt, and (with a controller) an LQR gain that exists.
    pub fn validate_fields(&self) -> Result<(), ConfigError> {
        self.control_loop().map(|_| ())
    }

    /// Validates the fields and builds the controller (`None` for `controller = none`).
    fn control_loop(&self) -> Result<Option<ControlLoop>, ConfigError> {
        crate::fields::validate_group(self, None)?;
        if libm::round(self.duration / self.dt) < 1.0 {
            return Err(ConfigError::DurationBelowStep {
                duration_s: self.duration,
                dt_s: self.dt,
            });
        }
        let control_dt_s = self.control.control_dt_s;
        if control_dt_s > 0.0 && control_dt_s < self.dt {
            return Err(ConfigError::ControlPeriodBelowStep {
                control_dt_s,
                dt_s: self.dt,
            });
        }
        ControlLoop::new(&self.params, &self.control, self.dt)
    }

    /// The LQR design for this set-up's weights (whichever controller is selected): the gain
    /// `K` and the plant's closed-loop eigenvalues. Validates the fields first.
    pub fn lqr(&self) -> Result<LqrDesign, ConfigError> {
        crate::fields::validate_group(self, None)?;
        LqrDesign::of(&self.params, &self.control)
    }

    /// Validates for a run whose samples are consumed as they come (the CLI writes some of
    /// them), so without the stored-sample cap. Every run still ends: the ranges of
    /// `duration` and `dt` bound it to 600 s / 10 µs = 6·10⁷ steps.
    pub fn stream(&self) -> Result<Trajectory, ConfigError> {
        let control = self.control_loop()?;
        Ok(Trajectory::new(self, control))
    }

    /// What to try when this set-up's run diverged.
    pub fn divergence_advice(&self) -> DivergenceAdvice {
        let ratio = self.params.m2 / self.params.m1;
        DivergenceAdvice {
            lower_dt: self.dt > crate::limits::DT.min,
            adaptive: self.integrator != Integrator::Dopri5,
            stiff_mass_ratio: (ratio >= STIFF_MASS_RATIO).then_some(ratio),
        }
    }

    /// Number of Δt steps in the run: `round(duration / Δt)`.
    pub fn steps(&self) -> usize {
        libm::round(self.duration / self.dt) as usize
    }

    /// Validates, then returns the run's samples as an iterator (no allocation).
    pub fn trajectory(&self) -> Result<Trajectory, ConfigError> {
        let control = self.control_loop()?;
        self.check_sample_cap()?;
        Ok(Trajectory::new(self, control))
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

/// A bob this many times heavier than the cart makes the equations stiff: the cart is
/// flung by forces that an explicit step cannot follow.
const STIFF_MASS_RATIO: f64 = 1e3;

/// What to try after a divergence, decided from the set-up (the CLI and the page word it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DivergenceAdvice {
    /// Δt is above its minimum, so a smaller step may hold.
    pub lower_dt: bool,
    /// The integrator is a fixed-step one: Dormand–Prince adapts its step to the set-up.
    pub adaptive: bool,
    /// `m2 / m1` when it is so large the set-up is stiff, else `None`.
    pub stiff_mass_ratio: Option<f64>,
}

/// The samples of one run, `t = 0, Δt, …`, produced lazily.
///
/// Stops early, at the last good sample, when the run diverges: a state component is not
/// finite or leaves ±[`DIVERGENCE_LIMIT`]; or, checked every 64 samples, the energy exceeds
/// ten times what the start, the whole pendulum drop and the force's work bound `A ∫|ẋ| dt`
/// could supply; or Dormand–Prince needs more than 500 step attempts for one output sample
/// (a stiff set-up would otherwise freeze the page). [`Trajectory::diverged_at`] then tells
/// the time of the first bad step, and [`Config::divergence_advice`] what to try.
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
    /// The bound on `|f + u|` the energy allowance charges work at (N).
    force_bound_n: f64,
    control: Option<ControlLoop>,
    kick: Kick,
    kick_index: Option<usize>,
}

/// An upper bound on the energy a healthy run can have: the start's energy, the whole
/// pendulum drop, the energy kicks added, and the work the force could have done
/// (`|f|max · ∫|ẋ| dt`, estimated on the energy-check samples). Damping only removes energy,
/// so it needs no term.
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

    /// Accounts for `interval_s` of a force up to `force_bound_n` at velocity `state`, then
    /// tells whether the state's energy is still plausible.
    fn admits(
        &mut self,
        model: &CartPendulum,
        force_bound_n: f64,
        state: &State,
        interval_s: f64,
    ) -> bool {
        self.force_work_bound_j += force_bound_n * state.qdot.x.abs() * interval_s;
        model.total_energy(state) <= ENERGY_MARGIN * (self.base_j + self.force_work_bound_j)
    }
}

impl Trajectory {
    fn new(config: &Config, control: Option<ControlLoop>) -> Self {
        // `trajectory()` validated the whole config, parameters included.
        let model = CartPendulum::new_unchecked(config.params);
        let force_bound_n =
            config.forcing.amplitude + control.as_ref().map_or(0.0, ControlLoop::force_limit_n);
        let mut trajectory = Trajectory {
            energy_allowance: EnergyAllowance::new(&model, &config.initial),
            model,
            forcing: config.forcing,
            integrator: config.integrator,
            dt: config.dt,
            steps: config.steps(),
            next_index: 0,
            current: config.initial,
            adaptive: None,
            diverged_at: None,
            force_bound_n,
            control,
            kick: config.kick,
            kick_index: kick::sample_index(&config.kick, config.dt),
        };
        trajectory.at_sample(0);
        if config.integrator == Integrator::Dopri5 && trajectory.adaptive.is_none() {
            trajectory.restart_adaptive(0.0);
        }
        trajectory
    }

    /// When the run stopped early: the time (s) of the first sample that was not finite or
    /// out of bounds. `None` while the run is healthy.
    pub fn diverged_at(&self) -> Option<f64> {
        self.diverged_at
    }

    /// The controller's force (N) acting from the last sample returned (0 without a
    /// controller): the held value, or the law evaluated at that sample's state.
    pub fn control_force_n(&self) -> f64 {
        self.control
            .as_ref()
            .map_or(0.0, |control| control.force_n(&self.current))
    }

    /// What happens at grid sample `index` before it is returned: the kick, then the
    /// controller's decisions. The adaptive integrator restarts when either changes the
    /// right-hand side.
    fn at_sample(&mut self, index: usize) {
        let mut restart = false;
        if self.kick_index == Some(index) {
            self.current = kick::apply(&self.model, &self.kick, &self.current);
            // The energy after the kick bounds what it added (energy is never negative).
            self.energy_allowance.base_j += self.model.total_energy(&self.current);
            restart = true;
        }
        if let Some(control) = &mut self.control {
            restart |= control.at_sample(index, &self.current);
        }
        if restart && self.integrator == Integrator::Dopri5 {
            self.restart_adaptive(index as f64 * self.dt);
        }
    }

    fn restart_adaptive(&mut self, t: f64) {
        let drive = Drive {
            forcing: &self.forcing,
            control: self.control.as_ref(),
        };
        self.adaptive = Some(Dopri5::new(
            &self.model,
            drive,
            t,
            self.current,
            self.dt,
            Dopri5Tolerances::default(),
        ));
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
            let drive = Drive {
                forcing: &self.forcing,
                control: self.control.as_ref(),
            };
            let next = match &mut self.adaptive {
                Some(dopri) => dopri.state_at(&self.model, drive, t),
                None => Some(fixed_step(
                    self.integrator,
                    &self.model,
                    drive,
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
                            self.force_bound_n,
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
            self.at_sample(i);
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
