//! The horizontal force on the cart, `f(t) = A sin(2π ν t + φ)` or its cosine.

use crate::error::ConfigError;
use core::f64::consts::TAU;
use core::fmt;
use core::str::FromStr;

/// Shape of the periodic force.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Waveform {
    /// `A sin(2π ν t + φ)`.
    #[default]
    Sin,
    /// `A cos(2π ν t + φ)`: the sine shifted by +90°.
    Cos,
}

impl Waveform {
    /// The name the CLI, the JS API and the URL use: `sin` or `cos`.
    pub const fn name(self) -> &'static str {
        match self {
            Waveform::Sin => "sin",
            Waveform::Cos => "cos",
        }
    }
}

impl FromStr for Waveform {
    type Err = ConfigError;
    fn from_str(s: &str) -> Result<Self, ConfigError> {
        match s {
            "sin" => Ok(Waveform::Sin),
            "cos" => Ok(Waveform::Cos),
            _ => Err(ConfigError::UnknownWaveform),
        }
    }
}

impl fmt::Display for Waveform {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A periodic force on the cart. `amplitude = 0` is no force at all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forcing {
    /// Amplitude `A` (N).
    pub amplitude: f64,
    /// Frequency `ν` (Hz); `2π ν` is the angular frequency.
    pub frequency: f64,
    /// Phase `φ` (rad).
    pub phase: f64,
    /// Sine or cosine.
    pub waveform: Waveform,
}

impl Default for Forcing {
    /// The table's defaults ([`crate::FIELDS`]): the report's experiment 2, `f = 2 sin(π t)`.
    fn default() -> Self {
        crate::Config::default().forcing
    }
}

impl Forcing {
    /// No force: the report's experiment 1.
    pub const ZERO: Forcing = Forcing {
        amplitude: 0.0,
        frequency: 0.0,
        phase: 0.0,
        waveform: Waveform::Sin,
    };

    /// Checks every forcing field of [`crate::FIELDS`]; the first bad one is reported.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let config = crate::Config {
            forcing: *self,
            ..crate::Config::default()
        };
        crate::fields::validate_group(&config, Some(crate::FieldGroup::Forcing))
    }

    /// The force at time `t_s` (N).
    pub fn force_n(&self, t_s: f64) -> f64 {
        if self.amplitude == 0.0 {
            return 0.0;
        }
        // Evaluated as (2π ν) t so that ν = 0.5 Hz gives the report's `pi*t` to the bit.
        let angle = TAU * self.frequency * t_s + self.phase;
        match self.waveform {
            Waveform::Sin => self.amplitude * libm::sin(angle),
            Waveform::Cos => self.amplitude * libm::cos(angle),
        }
    }
}
