//! The linearised model run beside the nonlinear one: same forcing, same start, same grid.

use super::linear::{Equilibrium, Linearization};
use crate::config::{Config, DIVERGENCE_LIMIT};
use crate::dynamics::CartPendulum;
use crate::error::ConfigError;
use crate::forcing::Forcing;
use crate::state::{Sample, State};

/// The samples of the linear model `ṡ = A s + B f(t)` on the config's grid, stepped with RK4
/// at the config's Δt (its error, O(Δt⁴), is far below the linearisation's), written back as
/// `(x, θ, ẋ, θ̇)` with `θ = θ₀ + (s₂ − s₂(0))` so it starts exactly where the run does.
#[derive(Clone, Debug)]
pub struct LinearResponse {
    linear: Linearization,
    forcing: Forcing,
    dt_s: f64,
    steps: usize,
    next_index: usize,
    s: [f64; 4],
    /// `θ₀ − s₂(0)`: maps the wrapped linear angle back onto the run's own branch.
    theta_offset_rad: f64,
    diverged_at: Option<f64>,
}

impl LinearResponse {
    /// Validates `config`, then runs its linearisation about `equilibrium`.
    pub fn new(config: &Config, equilibrium: Equilibrium) -> Result<Self, ConfigError> {
        config.validate()?;
        let model = CartPendulum::new(config.params)?;
        let q = config.initial.q;
        let angle = equilibrium.offset_rad(q.y);
        Ok(LinearResponse {
            linear: Linearization::of(&model, equilibrium),
            forcing: config.forcing,
            dt_s: config.dt,
            steps: config.steps(),
            next_index: 0,
            s: [q.x, angle, config.initial.qdot.x, config.initial.qdot.y],
            theta_offset_rad: q.y - angle,
            diverged_at: None,
        })
    }

    /// The linearisation being run.
    pub fn linearization(&self) -> &Linearization {
        &self.linear
    }

    /// When the linear state left ±[`DIVERGENCE_LIMIT`] (the upright's exponential growth
    /// does this within seconds); `None` while bounded.
    pub fn diverged_at(&self) -> Option<f64> {
        self.diverged_at
    }

    fn rk4_step(&self, t_s: f64) -> [f64; 4] {
        let (h, s) = (self.dt_s, self.s);
        let f = |t: f64, y: [f64; 4]| self.linear.derivative(y, self.forcing.force_n(t));
        let add = |y: [f64; 4], k: [f64; 4], c: f64| core::array::from_fn(|i| y[i] + c * k[i]);
        let k1 = f(t_s, s);
        let k2 = f(t_s + 0.5 * h, add(s, k1, 0.5 * h));
        let k3 = f(t_s + 0.5 * h, add(s, k2, 0.5 * h));
        let k4 = f(t_s + h, add(s, k3, h));
        core::array::from_fn(|i| s[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }
}

impl Iterator for LinearResponse {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        if self.next_index > self.steps || self.diverged_at.is_some() {
            return None;
        }
        let i = self.next_index;
        let t = i as f64 * self.dt_s;
        if i > 0 {
            let s = self.rk4_step((i - 1) as f64 * self.dt_s);
            if !s.iter().all(|v| v.abs() <= DIVERGENCE_LIMIT) {
                self.diverged_at = Some(t);
                return None;
            }
            self.s = s;
        }
        self.next_index += 1;
        let [x, angle, xdot, thetadot] = self.s;
        Some(Sample {
            t,
            state: State::new(x, angle + self.theta_offset_rad, xdot, thetadot),
        })
    }
}

/// The largest gaps between the nonlinear run and its linearisation over the samples both
/// have.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearDifference {
    /// `max |x − x_lin|` (m).
    pub max_dx_m: f64,
    /// When it occurs (s).
    pub max_dx_at_s: f64,
    /// `max |θ − θ_lin|` (rad).
    pub max_dtheta_rad: f64,
    /// When it occurs (s).
    pub max_dtheta_at_s: f64,
    /// Samples compared (fewer than the run's when either model diverged).
    pub samples: usize,
}

impl LinearDifference {
    /// Books one pair of samples taken at the same time.
    pub fn push(&mut self, nonlinear: &Sample, linear: &Sample) {
        let dx = (nonlinear.state.q.x - linear.state.q.x).abs();
        let dtheta = (nonlinear.state.q.y - linear.state.q.y).abs();
        if dx > self.max_dx_m {
            self.max_dx_m = dx;
            self.max_dx_at_s = nonlinear.t;
        }
        if dtheta > self.max_dtheta_rad {
            self.max_dtheta_rad = dtheta;
            self.max_dtheta_at_s = nonlinear.t;
        }
        self.samples += 1;
    }

    /// Runs `config` and its linearisation about `equilibrium` and compares them.
    pub fn of(config: &Config, equilibrium: Equilibrium) -> Result<Self, ConfigError> {
        let linear = LinearResponse::new(config, equilibrium)?;
        let mut difference = LinearDifference::default();
        for (n, l) in config.trajectory()?.zip(linear) {
            difference.push(&n, &l);
        }
        Ok(difference)
    }
}

/// The mean period of a signal from its upward zero crossings (located by linear
/// interpolation between samples: O(Δt²) per crossing, ~1e-7 relative at Δt = 1 ms).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PeriodMeter {
    last: Option<(f64, f64)>,
    first_crossing_s: Option<f64>,
    last_crossing_s: f64,
    crossings: usize,
}

impl PeriodMeter {
    /// Feeds the signal's value `value` at time `t_s` (times in increasing order).
    pub fn push(&mut self, t_s: f64, value: f64) {
        if let Some((t0, v0)) = self.last {
            if v0 < 0.0 && value >= 0.0 {
                let t = t0 + (t_s - t0) * (-v0 / (value - v0));
                self.first_crossing_s.get_or_insert(t);
                self.last_crossing_s = t;
                self.crossings += 1;
            }
        }
        self.last = Some((t_s, value));
    }

    /// The mean spacing of the upward crossings (s); `None` before two of them.
    pub fn period_s(&self) -> Option<f64> {
        let first = self.first_crossing_s?;
        (self.crossings >= 2).then(|| (self.last_crossing_s - first) / (self.crossings - 1) as f64)
    }
}

/// One row of the amplitude demonstration: the pendulum released from `θ₀` about the
/// hanging position, nonlinear and linear, everything else as the config says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AmplitudeRow {
    /// The release angle `θ₀` (rad).
    pub theta0_rad: f64,
    /// The nonlinear run's mean period of `θ` (s); `None` with fewer than two upward
    /// crossings of `θ = 0` in the run.
    pub period_s: Option<f64>,
    /// The linear model's mean period of `θ` measured the same way (s).
    pub linear_period_s: Option<f64>,
    /// Largest gaps between the two runs.
    pub difference: LinearDifference,
}

impl AmplitudeRow {
    /// Runs `config` from `θ₀ = theta0_rad` (its other fields unchanged) and its
    /// linearisation about the hanging position, measuring both periods.
    pub fn of(config: &Config, theta0_rad: f64) -> Result<Self, ConfigError> {
        let mut config = *config;
        config.initial.q.y = theta0_rad;
        let linear = LinearResponse::new(&config, Equilibrium::Down)?;
        let (mut nonlinear_period, mut linear_period) =
            (PeriodMeter::default(), PeriodMeter::default());
        let mut difference = LinearDifference::default();
        for (n, l) in config.trajectory()?.zip(linear) {
            nonlinear_period.push(n.t, n.state.q.y);
            linear_period.push(l.t, l.state.q.y);
            difference.push(&n, &l);
        }
        Ok(AmplitudeRow {
            theta0_rad,
            period_s: nonlinear_period.period_s(),
            linear_period_s: linear_period.period_s(),
            difference,
        })
    }
}

/// The release angles of the page's demonstration: 5°, 20°, 60°, 90° (in radians).
pub const AMPLITUDE_DEMO_THETA0_RAD: [f64; 4] = [
    5.0 * core::f64::consts::PI / 180.0,
    20.0 * core::f64::consts::PI / 180.0,
    60.0 * core::f64::consts::PI / 180.0,
    90.0 * core::f64::consts::PI / 180.0,
];
