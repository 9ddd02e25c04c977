//! Dynamics of a cart with a free pendulum, as derived in the BMED436 course report and
//! specified in `docs/physics.md`.
//!
//! # Conventions
//!
//! - SI units everywhere: metres, kilograms, seconds, newtons. Angles are in **radians**;
//!   forcing frequency is in **hertz** (`f(t) = A sin(2π ν t + φ)`).
//! - `x` is the cart position, positive to the right. `θ` is the rod angle from the
//!   *downward* vertical; `θ > 0` puts the bob to the right of the pivot
//!   (`x_p = x + l sin θ`, `y_p = y − l cos θ`).
//! - The generalised coordinates are `q = [x, θ]` ([`glam::DVec2`]: `.x` is the cart
//!   position, `.y` is the angle). The generalised force is `τ = [f, 0]` plus viscous
//!   damping `[−b_cart ẋ, −b_pivot θ̇]` (both zero in the report's model).
//! - The equation of motion is the report's equation (25), `τ = M q̈ + C (q̇ ⊙ q̇) + G`; see
//!   [`CartPendulum::mass_matrix`], [`CartPendulum::centrifugal_matrix`] and
//!   [`CartPendulum::gravity_vector`].
//! - Potential energy is zero with the bob hanging straight down (the report's constant
//!   `m1 g l` is dropped: it changes no force).
//! - **Wall spring** (an extension; `k_spring = 0`, no spring, in the report): a linear spring
//!   from a wall to the cart pulls it towards `x = 0` with `−k_spring x`. Being conservative,
//!   it enters the potential side of eq. (25), not τ: `G(q) = [k_spring x, m2 g l sin θ]`, and
//!   `U` gains `½ k_spring x²` ([`CartPendulum::spring_energy`]).
//!
//! - **Controller** (an extension; `controller = none` in the report): a control force `u`
//!   adds to `f(t)`. `lqr` applies `u = −K (s − s_up)`, `s = (x, θ, ẋ, θ̇)`,
//!   `s_up = (0, π, 0, 0)` with `θ − π` wrapped to `(−π, π]`, `K` from the Riccati equation of
//!   the upright linearisation ([`LqrDesign`], [`Config::lqr`]); `swing-up` pumps energy
//!   (Åström–Furuta) and hands over to LQR in the capture region ([`CAPTURE_ANGLE_RAD`]).
//!   `|u| ≤ force_limit`; `control_dt > 0` holds `u` between controller samples. A [`Kick`]
//!   jumps the velocities by an impulse at one sample. [`Trajectory::control_force_n`] gives
//!   `u` at each sample.
//!
//! # The field table
//!
//! Every configuration field is one row of [`FIELDS`]: name, symbol, meaning, SI unit, the
//! unit the page shows, default, allowed range, slider range and group. [`Config::default`],
//! [`Config::validate`], [`limits`], the JS binding's config reader and `fields()`, the CLI's
//! flags and the page's controls are all generated from it.
//!
//! # No `std`
//!
//! The crate is `#![no_std]` and never allocates: math goes through `libm` (also inside
//! glam), so a run gives bit-identical numbers natively and in WebAssembly. Simulations
//! write into a caller's buffer or yield samples from an iterator ([`Trajectory`]).
//!
//! # Example
//!
//! ```
//! use cart_pendulum::{experiment, Integrator};
//!
//! let mut config = experiment(2).unwrap().config;
//! config.integrator = Integrator::Rk4;
//! let last = config.trajectory().unwrap().last().unwrap();
//! assert!((last.t - 20.0).abs() < 1e-12);
//! assert!(last.state.q.x > 0.0); // experiment 2: the cart ends up to the right
//! ```
#![no_std]
#![warn(missing_docs)]

mod analysis;
mod config;
mod control;
mod dynamics;
mod error;
mod fields;
mod forcing;
mod integrate;
mod presets;
mod state;
mod sweep;
mod theory;

pub use analysis::{count_direction_reversals, EnergyLedger, EnergyRow, ReversalCounter};
pub use config::{Config, DivergenceAdvice, Trajectory, DIVERGENCE_LIMIT, MAX_SAMPLES};
pub use control::{
    lqr::LqrDesign,
    riccati::RiccatiFailure,
    swing_up::{CAPTURE_ANGLE_RAD, CAPTURE_RATE_RAD_S, RELEASE_ANGLE_RAD},
    ControlSettings, Controller, Kick, KickTarget, LqrWeights,
};
pub use dynamics::{CartPendulum, Parameters};
pub use error::{ConfigError, FieldRange};
pub use fields::{
    field, limits, Choice, ChoiceField, DisplayUnit, Field, FieldGroup, FieldKind, NumberField,
    Slider, FIELDS,
};
pub use forcing::{Forcing, Waveform};
pub use integrate::{Dopri5Tolerances, Integrator};
pub use presets::{experiment, Experiment, EXPERIMENT_NUMBERS};
pub use state::{Sample, State};
pub use sweep::{
    linear_response, measure_run, natural_frequencies_hz, Axis, Grid, Measure, Measures,
    MeasuresReducer, SweepError, BORDERLINE_MPS, CLOSEST_APPROACH_AFTER_S, MAX_AXES,
    MAX_AXIS_COUNT, STEADY_STATE_FROM,
};
pub use theory::{
    complex::Complex,
    convergence,
    linear::{Equilibrium, Linearization, Mode, UnknownEquilibrium},
    newton::NewtonForces,
    response::{
        AmplitudeRow, LinearDifference, LinearResponse, PeriodMeter, AMPLITUDE_DEMO_THETA0_RAD,
    },
    stroboscope::Stroboscope,
    terms::EquationTerms,
};

pub use glam::{DMat2, DVec2};
