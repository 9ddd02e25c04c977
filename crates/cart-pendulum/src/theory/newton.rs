//! The report's Newton derivation (its eqs. 1–9), read backwards: from a state, the forces.
//!
//! The report gets the rod tension from the cart, `T = (m₁ ẍ − f) csc θ` (eq. 2), which is
//! singular whenever the rod hangs straight. Projecting the bob's equation (3) onto the rod
//! instead gives `T = m₂ (g cos θ + l θ̇² − ẍ sin θ)`, defined everywhere.
//!
//! With hinge damping the massless rod also carries a shear force: the hinge torque
//! `−b_pivot θ̇` must be balanced across the rod, so the rod pushes the bob with
//! `P = −b_pivot θ̇ / l` along `e_θ = (cos θ, sin θ)` and the cart with `−P` (zero in the
//! report, which has no damping).

use crate::dynamics::CartPendulum;
use crate::state::State;
use glam::DVec2;

/// Every force of the two free-body diagrams at one instant (N; `+x` right, `+y` up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewtonForces {
    /// Rod tension `T` (N): positive pulls the bob towards the pivot and the cart towards the bob.
    pub tension_n: f64,
    /// The rod's shear force on the bob along `e_θ = (cos θ, sin θ)` (N), `−b_pivot θ̇ / l`.
    pub shear_n: f64,
    /// The applied force `f` on the cart (N).
    pub applied_n: f64,
    /// The rod's horizontal force on the cart, `T sin θ − P cos θ` (N).
    pub rod_on_cart_n: f64,
    /// Track damping on the cart, `−b_cart ẋ` (N).
    pub cart_damping_n: f64,
    /// The wall spring on the cart, `−k_spring x` (N).
    pub spring_n: f64,
    /// `m₁ ẍ` (N): what the four cart forces above must add up to.
    pub cart_mass_times_accel_n: f64,
    /// The rod's force on the bob, `T (−sin θ, cos θ) + P (cos θ, sin θ)` (N).
    pub rod_on_bob_n: DVec2,
    /// Gravity on the bob, `(0, −m₂ g)` (N).
    pub bob_weight_n: DVec2,
    /// `m₂ (ẍ_p, ÿ_p)` (N) from the bob's kinematics (eq. 7).
    pub bob_mass_times_accel_n: DVec2,
    /// `q̈ = (ẍ, θ̈)` from the forward dynamics.
    pub qddot: DVec2,
}

impl NewtonForces {
    /// The forces at `state` under the cart force `force_n` (N), with `q̈` from the model.
    pub fn at(model: &CartPendulum, state: &State, force_n: f64) -> Self {
        let p = model.params();
        let qddot = model.acceleration(state, force_n);
        let (sin, cos) = libm::sincos(state.q.y);
        let (xddot, thetaddot) = (qddot.x, qddot.y);
        let thetadot = state.qdot.y;
        let tension_n = p.m2 * (p.g * cos + p.l * thetadot * thetadot - xddot * sin);
        let shear_n = -p.b_pivot * thetadot / p.l;
        // Eq. (7): the bob's acceleration from the cart's and the rod's.
        let bob_accel = DVec2::new(
            xddot - p.l * sin * thetadot * thetadot + p.l * cos * thetaddot,
            p.l * cos * thetadot * thetadot + p.l * sin * thetaddot,
        );
        NewtonForces {
            tension_n,
            shear_n,
            applied_n: force_n,
            rod_on_cart_n: tension_n * sin - shear_n * cos,
            cart_damping_n: -p.b_cart * state.qdot.x,
            spring_n: -p.k_spring * state.q.x,
            cart_mass_times_accel_n: p.m1 * xddot,
            rod_on_bob_n: DVec2::new(
                -tension_n * sin + shear_n * cos,
                tension_n * cos + shear_n * sin,
            ),
            bob_weight_n: DVec2::new(0.0, -p.m2 * p.g),
            bob_mass_times_accel_n: bob_accel * p.m2,
            qddot,
        }
    }

    /// The cart's horizontal balance (report eq. 1 with damping and spring):
    /// `f + (T sin θ − P cos θ) − b_cart ẋ − k x − m₁ ẍ`, zero up to rounding (N).
    pub fn cart_balance_residual_n(&self) -> f64 {
        self.applied_n + self.rod_on_cart_n + self.cart_damping_n + self.spring_n
            - self.cart_mass_times_accel_n
    }

    /// The bob's balance (report eq. 3): rod + weight − `m₂ a_p`, zero up to rounding (N).
    pub fn bob_balance_residual_n(&self) -> DVec2 {
        self.rod_on_bob_n + self.bob_weight_n - self.bob_mass_times_accel_n
    }
}
