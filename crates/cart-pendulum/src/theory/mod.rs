//! The theory lab: what a student asks after the report's simulation.
//!
//! - [`linear`]: the linearisation about the hanging and the upright equilibrium, its
//!   eigenvalues, natural frequencies and periods.
//! - [`response`]: the linearised model run beside the nonlinear one, the largest difference
//!   between them, and the period measured from a run.
//! - [`newton`]: the report's Newton derivation (its eqs. 1–9): rod tension and the cart's
//!   force balance, from the state.
//! - [`terms`]: each term of equation (25) at a sample.
//! - [`convergence`]: every fixed-step integrator's end-of-run error against Dormand–Prince.
//! - [`stroboscope`]: the states at multiples of the forcing period (a Poincaré section).

pub mod complex;
pub mod convergence;
pub mod linear;
pub mod newton;
pub mod response;
pub(crate) mod roots;
pub mod stroboscope;
pub mod terms;
