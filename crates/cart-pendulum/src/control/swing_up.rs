//! Energy-shaping swing-up (Åström and Furuta, "Swinging up a pendulum by energy control",
//! Automatica 36, 2000) and the capture region where LQR takes over.
//!
//! The pendulum's own energy in the cart's frame, `E = ½ m2 l² θ̇² + m2 g l (1 − cos θ)`, is
//! `E_up = 2 m2 g l` at rest upright. Without damping the pendulum row of eq. (25) gives
//! `dE/dt = −m2 l cos θ θ̇ ẍ`, so the cart acceleration
//! `ẍ = κ g ((E − E_up) / (m2 g l)) (θ̇ cos θ / ω₀)`, `ω₀ = √(g/l)`, makes
//! `dE/dt = −κ m2 l g ω₀⁻¹ ((E − E_up)/(m2 g l)) (θ̇ cos θ)² ` push `E` towards `E_up` from
//! either side. The force that produces that acceleration comes from the design model's
//! inverse dynamics (so `design_m2` matters here too) and then saturates at `force_limit`.
//! A large `κ` makes the law bang-bang at the limit until the energy is nearly right.

use crate::dynamics::{CartPendulum, Parameters};
use crate::state::State;
use glam::DVec2;

/// The energy gain `κ` (dimensionless). Large, so the force sits at its limit while the
/// energy is far off, and the pumping takes as few swings as the limit allows.
const ENERGY_GAIN: f64 = 20.0;

/// LQR takes over when the angle is within this of upright (rad, about 17°) ...
pub const CAPTURE_ANGLE_RAD: f64 = 0.3;
/// ... and the angular velocity is within this (rad/s).
pub const CAPTURE_RATE_RAD_S: f64 = 3.0;
/// Swing-up takes back over when the angle strays this far from upright (rad, about 40°):
/// LQR lost the pendulum. Twice the capture angle, so the hand-over does not chatter.
pub const RELEASE_ANGLE_RAD: f64 = 0.7;

/// The swing-up law for one design model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SwingUp {
    design: CartPendulum,
}

impl SwingUp {
    /// The law for the design parameters (valid, with `g > 0`: the LQR design refuses `g = 0`).
    pub(crate) const fn new(design: Parameters) -> Self {
        SwingUp {
            design: CartPendulum::new_unchecked(design),
        }
    }

    /// The saturated swing-up force (N) in state `y`.
    pub(crate) fn force_n(&self, y: &State, force_limit_n: f64) -> f64 {
        let Parameters {
            m2, l, g, b_pivot, ..
        } = *self.design.params();
        let (sin, cos) = libm::sincos(y.q.y);
        let thetadot = y.qdot.y;
        let unit_j = m2 * g * l;
        let energy_j = 0.5 * m2 * l * l * thetadot * thetadot + unit_j * (1.0 - cos);
        let omega0 = libm::sqrt(g / l);
        let accel =
            ENERGY_GAIN * g * ((energy_j - 2.0 * unit_j) / unit_j) * thetadot * cos / omega0;
        // θ̈ from the pendulum row of eq. (25) at that ẍ; the cart row then gives the force.
        let thetaddot = -(m2 * l * cos * accel + unit_j * sin + b_pivot * thetadot) / (m2 * l * l);
        let tau = self
            .design
            .inverse_dynamics(y.q, y.qdot, DVec2::new(accel, thetaddot));
        let force = tau.x - self.design.damping_force(y.qdot).x;
        super::saturate(force, force_limit_n)
    }
}

/// Whether `y` is inside the capture region, where LQR takes over.
pub(crate) fn captured(y: &State) -> bool {
    super::upright_offset_rad(y.q.y).abs() <= CAPTURE_ANGLE_RAD
        && y.qdot.y.abs() <= CAPTURE_RATE_RAD_S
}

/// Whether `y` has strayed so far that swing-up takes back over.
pub(crate) fn released(y: &State) -> bool {
    super::upright_offset_rad(y.q.y).abs() > RELEASE_ANGLE_RAD
}
