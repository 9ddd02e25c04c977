//! The LQR gain for the upright: `K = r⁻¹ Bᵀ P` from the Riccati equation of the linearisation
//! about `θ = π`, and what it does to the plant actually being run.

use super::linalg::{eigenvalues, Mat4, ZERO};
use super::riccati::{closed_loop, solve_care};
use super::{saturate, ControlSettings, LqrWeights};
use crate::dynamics::{CartPendulum, Parameters};
use crate::error::ConfigError;
use crate::theory::complex::Complex;
use crate::theory::linear::{Equilibrium, Linearization};

/// A designed LQR controller and its closed loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LqrDesign {
    /// The gain: `u = −K · (x, θ − π, ẋ, θ̇)` (N/m, N/rad, N·s/m, N·s/rad).
    pub k: [f64; 4],
    /// The Riccati solution `P` (row-major), for the cost-to-go `sᵀ P s`.
    pub p: [[f64; 4]; 4],
    /// Eigenvalues of `A − B K` for the plant being run (its own `m2`, not `design_m2`),
    /// sorted by real part, then imaginary part. One with a positive real part means the
    /// controller, designed for another mass, cannot hold this pendulum up.
    pub closed_loop_eigenvalues: [Complex; 4],
}

impl LqrDesign {
    /// Designs `K` for `params` with `m2` replaced by the settings' design mass, and
    /// evaluates it on `params` itself. The parameters must be valid.
    pub(crate) fn of(params: &Parameters, settings: &ControlSettings) -> Result<Self, ConfigError> {
        let design_params = settings.design_params(params);
        let design =
            Linearization::of(&CartPendulum::new_unchecked(design_params), Equilibrium::Up);
        let r = settings.weights.r_per_n2;
        let p = solve_care(&design.a, &design.b, &weight_matrix(&settings.weights), r)
            .map_err(ConfigError::ControllerDesign)?;
        let mut k = [0.0; 4];
        for (ki, row) in k.iter_mut().zip(&p) {
            *ki = row.iter().zip(design.b).map(|(p, b)| p * b).sum::<f64>() / r;
        }
        let plant = upright(*params);
        Ok(LqrDesign {
            k,
            p,
            closed_loop_eigenvalues: eigenvalues(&closed_loop(&plant.a, &plant.b, &k)),
        })
    }

    /// The growth rate (1/s) of the fastest-growing closed-loop motion, or `None` when every
    /// closed-loop eigenvalue has a negative real part.
    pub fn unstable_rate(&self) -> Option<f64> {
        let re = self.closed_loop_eigenvalues[3].re;
        (re >= 0.0).then_some(re)
    }

    /// The saturated control force `−K (s − s_up)` (N) for the linear state `s`.
    pub(crate) fn force_n(&self, s: &[f64; 4], force_limit_n: f64) -> f64 {
        let u: f64 = -self.k.iter().zip(s).map(|(k, s)| k * s).sum::<f64>();
        saturate(u, force_limit_n)
    }
}

/// The linearisation about the upright; one out-of-line copy serves the design and the plant.
#[inline(never)]
fn upright(params: Parameters) -> Linearization {
    Linearization::of(&CartPendulum::new_unchecked(params), Equilibrium::Up)
}

/// `Q = diag(q_x, q_θ, q_ẋ, q_θ̇)`.
fn weight_matrix(w: &LqrWeights) -> Mat4 {
    let mut q = ZERO;
    q[0][0] = w.q_x_per_m2;
    q[1][1] = w.q_theta_per_rad2;
    q[2][2] = w.q_xdot_s2_per_m2;
    q[3][3] = w.q_thetadot_s2_per_rad2;
    q
}
