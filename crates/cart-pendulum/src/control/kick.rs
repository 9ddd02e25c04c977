//! A kick: a horizontal impulse `J` at one instant, which jumps the velocities by
//! `Δq̇ = M(θ)⁻¹ Jᵀ_point J` and leaves the positions alone.
//!
//! On the bob, at `x_p = x + l sin θ`, the generalised impulse is `J [1, l cos θ]`; on the cart
//! it is `J [1, 0]`.

use super::{Kick, KickTarget};
use crate::dynamics::CartPendulum;
use crate::state::State;
use glam::DVec2;

/// The grid sample the kick acts at, or `None` for no kick (zero impulse).
pub(crate) fn sample_index(kick: &Kick, dt_s: f64) -> Option<usize> {
    (kick.impulse_n_s != 0.0).then(|| libm::round(kick.time_s / dt_s) as usize)
}

/// `y` just after the kick.
pub(crate) fn apply(model: &CartPendulum, kick: &Kick, y: &State) -> State {
    let j = kick.impulse_n_s;
    let theta = y.q.y;
    let impulse = match kick.target {
        KickTarget::Bob => DVec2::new(j, j * model.params().l * libm::cos(theta)),
        KickTarget::Cart => DVec2::new(j, 0.0),
    };
    let m = model.mass_matrix(theta);
    // Cramer's rule with the closed-form determinant, as in the forward dynamics.
    let det = model.mass_matrix_determinant(theta);
    let (m11, m12, m22) = (m.x_axis.x, m.y_axis.x, m.y_axis.y);
    let dqdot = DVec2::new(
        (m22 * impulse.x - m12 * impulse.y) / det,
        (m11 * impulse.y - m12 * impulse.x) / det,
    );
    State {
        q: y.q,
        qdot: y.qdot + dqdot,
    }
}
