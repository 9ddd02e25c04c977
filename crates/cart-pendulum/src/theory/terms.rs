//! Each term of equation (25), `τ = M q̈ + C (q̇ ⊙ q̇) + G`, at one sample: which one
//! dominates when.

use crate::dynamics::CartPendulum;
use crate::state::State;
use glam::DVec2;

/// The terms of both rows of equation (25); row 1 (`.x`) in N, row 2 (`.y`) in N·m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquationTerms {
    /// Inertia `M q̈`.
    pub inertia: DVec2,
    /// Centrifugal `C (q̇ ⊙ q̇)`.
    pub centrifugal: DVec2,
    /// Potential `G` (gravity, and the wall spring in row 1).
    pub potential: DVec2,
    /// Generalised force `τ = [f − b_cart ẋ, −b_pivot θ̇]`.
    pub tau: DVec2,
}

impl EquationTerms {
    /// Numbers per sample in [`EquationTerms::to_array`].
    pub const LEN: usize = 8;

    /// The terms at `state` under the cart force `force_n` (N), with `q̈` from the forward
    /// dynamics, so `inertia + centrifugal + potential = tau` up to rounding.
    pub fn at(model: &CartPendulum, state: &State, force_n: f64) -> Self {
        let qddot = model.acceleration(state, force_n);
        let theta = state.q.y;
        EquationTerms {
            inertia: model.mass_matrix(theta) * qddot,
            centrifugal: model.centrifugal_matrix(theta) * (state.qdot * state.qdot),
            potential: model.gravity_vector(state.q),
            tau: DVec2::new(force_n, 0.0) + model.damping_force(state.qdot),
        }
    }

    /// `[M q̈, C q̇², G, τ]` of the cart row, then the same four of the pendulum row.
    pub fn to_array(&self) -> [f64; 8] {
        let rows = [self.inertia, self.centrifugal, self.potential, self.tau];
        core::array::from_fn(|i| if i < 4 { rows[i].x } else { rows[i - 4].y })
    }
}
