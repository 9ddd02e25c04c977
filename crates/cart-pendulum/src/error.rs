//! Typed configuration errors that name the field and its allowed range.

use crate::control::riccati::RiccatiFailure;
use core::fmt;

/// The allowed values of one numeric input field: `min ≤ v ≤ max` (or `min < v` when
/// `min_exclusive`), always finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldRange {
    /// The field's name as the CLI, the JS config and the URL spell it (`m1`, `dt`, …).
    pub field: &'static str,
    /// What the field is, in words (`cart mass`).
    pub meaning: &'static str,
    /// SI unit shown with the range (`kg`); empty for dimensionless fields.
    pub unit: &'static str,
    /// Lower bound.
    pub min: f64,
    /// Whether the lower bound itself is excluded (masses must be strictly positive).
    pub min_exclusive: bool,
    /// Upper bound, inclusive.
    pub max: f64,
}

impl FieldRange {
    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        let above_min = if self.min_exclusive {
            value > self.min
        } else {
            value >= self.min
        };
        value.is_finite() && above_min && value <= self.max
    }

    /// `Ok(value)` when inside the range, else the error naming this field.
    pub fn check(&self, value: f64) -> Result<f64, ConfigError> {
        if self.contains(value) {
            Ok(value)
        } else {
            Err(ConfigError::OutOfRange {
                range: *self,
                value,
            })
        }
    }
}

impl FieldRange {
    /// Writes the range as `0 < m1 ≤ 1000 kg`, each number through `number`.
    ///
    /// [`fmt::Display`] prints numbers with Rust's shortest round-trip formatting; a caller
    /// that must not link float formatting (the wasm binding, to stay small) passes its own.
    pub fn write_to<W: fmt::Write>(
        &self,
        out: &mut W,
        number: impl Fn(&mut W, f64) -> fmt::Result,
    ) -> fmt::Result {
        let lower = if self.min_exclusive { "<" } else { "≤" };
        number(out, self.min)?;
        write!(out, " {} {} ≤ ", lower, self.field)?;
        number(out, self.max)?;
        if !self.unit.is_empty() {
            write!(out, " {}", self.unit)?;
        }
        Ok(())
    }
}

impl fmt::Display for FieldRange {
    /// Writes the range as `0 < m1 ≤ 1000 kg`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_to(f, |f, v| write!(f, "{v}"))
    }
}

/// Why a configuration was refused. Every message names the field and what it accepts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ConfigError {
    /// A number outside its field's range (non-finite numbers included).
    OutOfRange {
        /// The field's range, which also names the field.
        range: FieldRange,
        /// The refused value.
        value: f64,
    },
    /// An integrator name that is not one of [`crate::Integrator::ALL`].
    UnknownIntegrator,
    /// A waveform name other than `sin` or `cos`.
    UnknownWaveform,
    /// The run would hold more than [`crate::MAX_SAMPLES`] samples.
    TooManySamples {
        /// Samples the run would hold: `duration / dt + 1`.
        samples: f64,
    },
    /// A controller name that is not one of [`crate::Controller::ALL`].
    UnknownController,
    /// A kick target other than `bob` or `cart`.
    UnknownKickTarget,
    /// `control_dt` is positive but shorter than the time step.
    ControlPeriodBelowStep {
        /// The refused hold period (s).
        control_dt_s: f64,
        /// The time step it is shorter than (s).
        dt_s: f64,
    },
    /// The LQR gain cannot be designed for these weights and this set-up.
    ControllerDesign(RiccatiFailure),
    /// The run is shorter than one time step, so it would hold only `t = 0`.
    DurationBelowStep {
        /// The refused duration (s).
        duration_s: f64,
        /// The time step it is shorter than (s).
        dt_s: f64,
    },
}

impl ConfigError {
    /// The name of the field at fault (`m2`, `integrator`, `duration`, …).
    pub fn field(&self) -> &'static str {
        match self {
            ConfigError::OutOfRange { range, .. } => range.field,
            ConfigError::UnknownIntegrator => "integrator",
            ConfigError::UnknownWaveform => "waveform",
            ConfigError::TooManySamples { .. } | ConfigError::DurationBelowStep { .. } => {
                "duration"
            }
            ConfigError::UnknownController | ConfigError::ControllerDesign(_) => "controller",
            ConfigError::UnknownKickTarget => "kick_at",
            ConfigError::ControlPeriodBelowStep { .. } => "control_dt",
        }
    }
}

impl ConfigError {
    /// Writes the message, each number through `number` (see [`FieldRange::write_to`]).
    pub fn write_to<W: fmt::Write>(
        &self,
        out: &mut W,
        number: impl Fn(&mut W, f64) -> fmt::Result,
    ) -> fmt::Result {
        match self {
            ConfigError::OutOfRange { range, value } => {
                write!(out, "{} ({}) = ", range.field, range.meaning)?;
                number(out, *value)?;
                out.write_str(" is out of range: allowed is ")?;
                range.write_to(out, number)
            }
            ConfigError::UnknownIntegrator => out.write_str(
                "integrator must be one of \"seed-euler\", \"semi-implicit-euler\", \"rk4\", \"dopri5\"",
            ),
            ConfigError::UnknownWaveform => out.write_str("waveform must be \"sin\" or \"cos\""),
            ConfigError::TooManySamples { samples } => {
                out.write_str("duration / dt gives ")?;
                number(out, *samples)?;
                write!(
                    out,
                    " samples: allowed is at most {} (shorten duration or raise dt)",
                    crate::MAX_SAMPLES
                )
            }
            ConfigError::UnknownController => {
                out.write_str("controller must be one of \"none\", \"lqr\", \"swing-up\"")
            }
            ConfigError::UnknownKickTarget => out.write_str("kick_at must be \"bob\" or \"cart\""),
            ConfigError::ControlPeriodBelowStep { control_dt_s, dt_s } => {
                out.write_str("control_dt (controller hold period) = ")?;
                number(out, *control_dt_s)?;
                out.write_str(" s is shorter than the time step dt = ")?;
                number(out, *dt_s)?;
                out.write_str(" s: use 0 (continuous) or dt ≤ control_dt ≤ 0.1 s")
            }
            ConfigError::ControllerDesign(RiccatiFailure::Uncontrollable) => out.write_str(
                "no LQR gain exists because the upright linearisation is not \
                 controllable (with g = 0 the cart force cannot turn the rod); \
                 check g, l, m1 and design_m2",
            ),
            ConfigError::ControllerDesign(RiccatiFailure::NoStabilisingSolution) => out.write_str(
                "no LQR gain: the Riccati equation has no stabilising solution for the weights \
                 q_x, q_theta, q_xdot, q_thetadot and r; weight every motion that is not stable \
                 on its own (q_x > 0 unless a wall spring holds the cart, and q_theta > 0)",
            ),
            ConfigError::DurationBelowStep { duration_s, dt_s } => {
                out.write_str("duration = ")?;
                number(out, *duration_s)?;
                out.write_str(" s is shorter than one time step dt = ")?;
                number(out, *dt_s)?;
                out.write_str(" s: raise duration or lower dt")
            }
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_to(f, |f, v| write!(f, "{v}"))
    }
}

impl core::error::Error for ConfigError {}
