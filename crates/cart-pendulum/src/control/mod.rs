//! Feedback control of the cart (SPEC, "Extensions: Controller"): balancing the upright with
//! LQR, swinging it up by energy shaping, and a kick to disturb either.
//!
//! - [`lqr`]: the gain `K` from the Riccati equation of the upright linearisation, and the
//!   closed loop's eigenvalues on the actual plant.
//! - [`riccati`]: the small Newton–Kleinman Riccati solver behind it.
//! - `swing_up`: Åström and Furuta's energy law and the capture region that hands over to LQR.
//! - `closed_loop`: the controller inside the stepping (zero-order hold, saturation, mode).
//! - `kick`: the impulse on the bob or the cart at `kick_time`.
//!
//! The control force `u` adds to the periodic forcing `f(t)`, which becomes a disturbance.
//! With `controller = none` (the default) nothing of this runs and every run is the report's.

use crate::dynamics::Parameters;
use crate::error::ConfigError;
use core::fmt;
use core::str::FromStr;

pub(crate) mod closed_loop;
pub(crate) mod kick;
pub(crate) mod linalg;
pub mod lqr;
pub mod riccati;
pub mod swing_up;

/// `force_n` limited to `±limit_n`. Not `f64::clamp`: its min ≤ max assertion would link
/// Rust's float formatting into the wasm module (~20 KB) for a panic that cannot happen.
pub(crate) fn saturate(force_n: f64, limit_n: f64) -> f64 {
    force_n.max(-limit_n).min(limit_n)
}

/// `θ − π` wrapped to `(−π, π]`, as [`crate::Equilibrium::offset_rad`] gives it, skipping its
/// wrapping arithmetic when none is needed (the law runs at every integrator stage).
pub(crate) fn upright_offset_rad(theta_rad: f64) -> f64 {
    let d = theta_rad - core::f64::consts::PI;
    if d > -core::f64::consts::PI && d <= core::f64::consts::PI {
        d
    } else {
        crate::Equilibrium::Up.offset_rad(theta_rad)
    }
}

/// Which feedback law pushes the cart.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Controller {
    /// No feedback: the report's free pendulum.
    #[default]
    None,
    /// `u = −K (s − s_up)`, saturated: balances near the upright.
    Lqr,
    /// Energy shaping from anywhere, LQR inside the capture region.
    SwingUp,
}

impl Controller {
    /// Every controller, in menu order.
    pub const ALL: [Controller; 3] = [Controller::None, Controller::Lqr, Controller::SwingUp];

    /// The name the CLI, the JS API and the URL use: `none`, `lqr`, `swing-up`.
    pub const fn name(self) -> &'static str {
        match self {
            Controller::None => "none",
            Controller::Lqr => "lqr",
            Controller::SwingUp => "swing-up",
        }
    }

    /// The label the page's menu shows.
    pub const fn label(self) -> &'static str {
        match self {
            Controller::None => "None (free pendulum)",
            Controller::Lqr => "LQR: balance the upright",
            Controller::SwingUp => "Swing up (energy), then LQR",
        }
    }
}

impl FromStr for Controller {
    type Err = ConfigError;
    fn from_str(s: &str) -> Result<Self, ConfigError> {
        Controller::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or(ConfigError::UnknownController)
    }
}

impl fmt::Display for Controller {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The diagonal LQR weights of `J = ∫ (q_x x² + q_θ (θ − π)² + q_ẋ ẋ² + q_θ̇ θ̇² + r u²) dt`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LqrWeights {
    /// Weight on the cart position, `q_x` (1/m²).
    pub q_x_per_m2: f64,
    /// Weight on the angle from upright, `q_θ` (1/rad²).
    pub q_theta_per_rad2: f64,
    /// Weight on the cart velocity, `q_ẋ` (s²/m²).
    pub q_xdot_s2_per_m2: f64,
    /// Weight on the angular velocity, `q_θ̇` (s²/rad²).
    pub q_thetadot_s2_per_rad2: f64,
    /// Weight on the control force, `r` (1/N²), above zero.
    pub r_per_n2: f64,
}

/// The controller part of a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlSettings {
    /// Which law runs.
    pub controller: Controller,
    /// The LQR weights (also the balancing stage of swing-up).
    pub weights: LqrWeights,
    /// The control force saturates at `±force_limit_n` (N).
    pub force_limit_n: f64,
    /// Zero-order-hold period (s); 0 evaluates the law at every integrator evaluation.
    pub control_dt_s: f64,
    /// The pendulum mass the controller is designed for (kg); 0 means the plant's `m2`.
    pub design_m2_kg: f64,
}

impl ControlSettings {
    /// No controller, every other field 0: the blank the field table's defaults fill in.
    pub(crate) const ZERO: ControlSettings = ControlSettings {
        controller: Controller::None,
        weights: LqrWeights {
            q_x_per_m2: 0.0,
            q_theta_per_rad2: 0.0,
            q_xdot_s2_per_m2: 0.0,
            q_thetadot_s2_per_rad2: 0.0,
            r_per_n2: 0.0,
        },
        force_limit_n: 0.0,
        control_dt_s: 0.0,
        design_m2_kg: 0.0,
    };

    /// The parameters the controller is designed for: `params` with `m2 = design_m2` (when set).
    pub fn design_params(&self, params: &Parameters) -> Parameters {
        Parameters {
            m2: if self.design_m2_kg > 0.0 {
                self.design_m2_kg
            } else {
                params.m2
            },
            ..*params
        }
    }
}

/// Where a kick's impulse acts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum KickTarget {
    /// Horizontally on the bob: generalised impulse `J [1, l cos θ]`.
    #[default]
    Bob,
    /// Horizontally on the cart: generalised impulse `J [1, 0]`.
    Cart,
}

impl KickTarget {
    /// Both targets, in menu order.
    pub const ALL: [KickTarget; 2] = [KickTarget::Bob, KickTarget::Cart];

    /// The name the CLI, the JS API and the URL use: `bob` or `cart`.
    pub const fn name(self) -> &'static str {
        match self {
            KickTarget::Bob => "bob",
            KickTarget::Cart => "cart",
        }
    }
}

impl FromStr for KickTarget {
    type Err = ConfigError;
    fn from_str(s: &str) -> Result<Self, ConfigError> {
        KickTarget::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or(ConfigError::UnknownKickTarget)
    }
}

/// A horizontal impulse at one instant, a reproducible disturbance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kick {
    /// When (s); it acts at the grid sample `round(time_s / Δt)`.
    pub time_s: f64,
    /// The impulse (N·s), positive to the right; 0 is no kick.
    pub impulse_n_s: f64,
    /// On the bob or on the cart.
    pub target: KickTarget,
}

impl Kick {
    /// No kick.
    pub(crate) const NONE: Kick = Kick {
        time_s: 0.0,
        impulse_n_s: 0.0,
        target: KickTarget::Bob,
    };
}
