//! The system's state `(q, q̇)` and time-stamped samples of it.

use core::ops::{Add, Mul};
use glam::DVec2;

/// Positions and velocities: `q = [x (m), θ (rad)]`, `q̇ = [ẋ (m/s), θ̇ (rad/s)]`.
///
/// Also serves as the time derivative `(q̇, q̈)` inside the integrators, which is why it
/// adds and scales like a vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Generalised coordinates `[x, θ]`.
    pub q: DVec2,
    /// Generalised velocities `[ẋ, θ̇]`.
    pub qdot: DVec2,
}

impl State {
    /// A state from its four numbers.
    pub const fn new(x_m: f64, theta_rad: f64, xdot_mps: f64, thetadot_radps: f64) -> Self {
        State {
            q: DVec2::new(x_m, theta_rad),
            qdot: DVec2::new(xdot_mps, thetadot_radps),
        }
    }

    /// The four numbers `[x, θ, ẋ, θ̇]`.
    pub const fn to_array(self) -> [f64; 4] {
        [self.q.x, self.q.y, self.qdot.x, self.qdot.y]
    }

    /// Whether every component is finite and within `limit` in magnitude.
    pub fn is_bounded(&self, limit: f64) -> bool {
        self.to_array().iter().all(|v| v.abs() <= limit)
    }
}

impl Add for State {
    type Output = State;
    fn add(self, rhs: State) -> State {
        State {
            q: self.q + rhs.q,
            qdot: self.qdot + rhs.qdot,
        }
    }
}

impl Mul<f64> for State {
    type Output = State;
    fn mul(self, rhs: f64) -> State {
        State {
            q: self.q * rhs,
            qdot: self.qdot * rhs,
        }
    }
}

/// One point of a trajectory: the state at time `t` (s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time in seconds.
    pub t: f64,
    /// State at `t`.
    pub state: State,
}

impl Sample {
    /// The row `[t, x, θ, ẋ, θ̇]`, the layout of the CLI's CSV and the JS `Float64Array`.
    pub const fn to_row(self) -> [f64; 5] {
        let [x, theta, xdot, thetadot] = self.state.to_array();
        [self.t, x, theta, xdot, thetadot]
    }
}
