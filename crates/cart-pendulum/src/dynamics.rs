//! The configuration-space model `τ = M(q) q̈ + C(q) (q̇ ⊙ q̇) + G(q)` (report eq. 25).

use crate::error::ConfigError;
use crate::state::State;
use glam::{DMat2, DVec2};

/// Physical parameters, SI units. Defaults are the report's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameters {
    /// Cart mass `m1` (kg).
    pub m1: f64,
    /// Bob mass `m2` (kg).
    pub m2: f64,
    /// Rod length `l` (m).
    pub l: f64,
    /// Gravitational acceleration `g` (m/s²), pointing down.
    pub g: f64,
    /// Viscous damping on the cart, `b_cart` (N·s/m); 0 in the report.
    pub b_cart: f64,
    /// Viscous damping at the hinge, `b_pivot` (N·m·s/rad); 0 in the report.
    pub b_pivot: f64,
    /// Stiffness of a linear spring from a wall to the cart, `k_spring` (N/m), pulling the
    /// cart towards `x = 0` with `−k_spring x`; 0 (no spring) in the report.
    pub k_spring: f64,
}

impl Default for Parameters {
    /// The table's defaults ([`crate::FIELDS`]): the report's values.
    fn default() -> Self {
        crate::Config::default().params
    }
}

impl Parameters {
    /// Every parameter 0: not a valid model, the blank the field table's defaults fill in.
    pub(crate) const ZERO: Parameters = Parameters {
        m1: 0.0,
        m2: 0.0,
        l: 0.0,
        g: 0.0,
        b_cart: 0.0,
        b_pivot: 0.0,
        k_spring: 0.0,
    };

    /// Checks every system field of [`crate::FIELDS`]; the first bad one is reported.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let config = crate::Config {
            params: *self,
            ..crate::Config::default()
        };
        crate::fields::validate_group(&config, Some(crate::FieldGroup::System))
    }
}

/// `sin θ` and `cos θ`, computed once per evaluation: M, C, G and det M all need them, and
/// each libm call costs about as much as the rest of a step.
#[derive(Clone, Copy)]
struct Angle {
    sin: f64,
    cos: f64,
}

impl Angle {
    fn of(theta_rad: f64) -> Self {
        let (sin, cos) = libm::sincos(theta_rad);
        Angle { sin, cos }
    }
}

/// A cart-pendulum with validated parameters; the only way to evaluate the dynamics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartPendulum {
    params: Parameters,
}

impl CartPendulum {
    /// Validates `params` (masses and length > 0, g and damping ≥ 0, all finite).
    pub fn new(params: Parameters) -> Result<Self, ConfigError> {
        params.validate()?;
        Ok(CartPendulum { params })
    }

    /// A model from parameters the caller has already validated.
    pub(crate) const fn new_unchecked(params: Parameters) -> Self {
        CartPendulum { params }
    }

    /// The parameters this model was built with.
    pub fn params(&self) -> &Parameters {
        &self.params
    }

    /// Mass matrix `M(q) = [[m1 + m2, m2 l cos θ], [m2 l cos θ, m2 l²]]`.
    pub fn mass_matrix(&self, theta_rad: f64) -> DMat2 {
        self.mass_matrix_at(Angle::of(theta_rad))
    }

    /// Centrifugal matrix `C(q) = [[0, −m2 l sin θ], [0, 0]]`, acting on `q̇ ⊙ q̇`.
    pub fn centrifugal_matrix(&self, theta_rad: f64) -> DMat2 {
        self.centrifugal_matrix_at(Angle::of(theta_rad))
    }

    /// Potential force vector `G(q) = [k_spring x, m2 g l sin θ]`: gravity on the bob, and
    /// the wall spring on the cart (zero in the report, which has no spring).
    pub fn gravity_vector(&self, q: DVec2) -> DVec2 {
        self.gravity_vector_at(q.x, Angle::of(q.y))
    }

    /// `det M = m2 l² (m1 + m2 sin² θ)`, positive for every valid model.
    pub fn mass_matrix_determinant(&self, theta_rad: f64) -> f64 {
        self.mass_matrix_determinant_at(Angle::of(theta_rad))
    }

    fn mass_matrix_at(&self, angle: Angle) -> DMat2 {
        let Parameters { m1, m2, l, .. } = self.params;
        let coupling = m2 * l * angle.cos;
        // glam matrices are built from columns; M is symmetric so rows read the same.
        DMat2::from_cols(
            DVec2::new(m1 + m2, coupling),
            DVec2::new(coupling, m2 * l * l),
        )
    }

    fn centrifugal_matrix_at(&self, angle: Angle) -> DMat2 {
        let Parameters { m2, l, .. } = self.params;
        DMat2::from_cols(DVec2::ZERO, DVec2::new(-m2 * l * angle.sin, 0.0))
    }

    fn gravity_vector_at(&self, x_m: f64, angle: Angle) -> DVec2 {
        let Parameters {
            m2, l, g, k_spring, ..
        } = self.params;
        DVec2::new(k_spring * x_m, m2 * g * l * angle.sin)
    }

    fn mass_matrix_determinant_at(&self, angle: Angle) -> f64 {
        let Parameters { m1, m2, l, .. } = self.params;
        m2 * l * l * (m1 + m2 * angle.sin * angle.sin)
    }

    /// Generalised damping force `[−b_cart ẋ, −b_pivot θ̇]`.
    pub fn damping_force(&self, qdot: DVec2) -> DVec2 {
        DVec2::new(-self.params.b_cart * qdot.x, -self.params.b_pivot * qdot.y)
    }

    /// Forward dynamics (report eq. 27): `q̈ = M⁻¹ (τ − C (q̇ ⊙ q̇) − G)` for a total
    /// generalised force `tau` (damping included by the caller, if any).
    pub fn forward_dynamics(&self, q: DVec2, qdot: DVec2, tau: DVec2) -> DVec2 {
        let angle = Angle::of(q.y);
        let m = self.mass_matrix_at(angle);
        let rhs = tau
            - self.centrifugal_matrix_at(angle) * (qdot * qdot)
            - self.gravity_vector_at(q.x, angle);
        // Cramer's rule with the closed-form determinant: forming det from M's entries,
        // (m1 + m2) m2 l² − (m2 l cos θ)², loses digits to cancellation when m2 ≫ m1.
        let det = self.mass_matrix_determinant_at(angle);
        let (m11, m21, m12, m22) = (m.x_axis.x, m.x_axis.y, m.y_axis.x, m.y_axis.y);
        DVec2::new(
            (m22 * rhs.x - m12 * rhs.y) / det,
            (m11 * rhs.y - m21 * rhs.x) / det,
        )
    }

    /// Inverse dynamics: the generalised force `τ = M q̈ + C (q̇ ⊙ q̇) + G` that produces
    /// `qddot` (damping not included).
    pub fn inverse_dynamics(&self, q: DVec2, qdot: DVec2, qddot: DVec2) -> DVec2 {
        let angle = Angle::of(q.y);
        self.mass_matrix_at(angle) * qddot
            + self.centrifugal_matrix_at(angle) * (qdot * qdot)
            + self.gravity_vector_at(q.x, angle)
    }

    /// Accelerations `q̈` under cart force `force_n` (N), damping included.
    pub fn acceleration(&self, state: &State, force_n: f64) -> DVec2 {
        let tau = DVec2::new(force_n, 0.0) + self.damping_force(state.qdot);
        self.forward_dynamics(state.q, state.qdot, tau)
    }

    /// Kinetic energy `K = ½ (m1 + m2) ẋ² + m2 l cos θ ẋ θ̇ + ½ m2 l² θ̇²` (J).
    pub fn kinetic_energy(&self, state: &State) -> f64 {
        0.5 * state.qdot.dot(self.mass_matrix(state.q.y) * state.qdot)
    }

    /// Potential energy `U = m2 g l (1 − cos θ) + ½ k_spring x²` (J), zero with the bob
    /// straight down and the spring relaxed.
    pub fn potential_energy(&self, state: &State) -> f64 {
        let Parameters { m2, l, g, .. } = self.params;
        // 1 − cos θ = 2 sin²(θ/2) keeps full relative precision near θ = 0.
        let half = libm::sin(0.5 * state.q.y);
        m2 * g * l * 2.0 * half * half + self.spring_energy(state)
    }

    /// The wall spring's share of the potential energy, `½ k_spring x²` (J).
    pub fn spring_energy(&self, state: &State) -> f64 {
        0.5 * self.params.k_spring * state.q.x * state.q.x
    }

    /// Total mechanical energy `E = K + U` (J).
    pub fn total_energy(&self, state: &State) -> f64 {
        self.kinetic_energy(state) + self.potential_energy(state)
    }

    /// Horizontal momentum `p = (m1 + m2) ẋ + m2 l cos θ θ̇` (kg·m/s).
    pub fn horizontal_momentum(&self, state: &State) -> f64 {
        (self.mass_matrix(state.q.y) * state.qdot).x
    }

    /// Power delivered by the cart force, `f ẋ` (W).
    pub fn force_power(&self, state: &State, force_n: f64) -> f64 {
        force_n * state.qdot.x
    }

    /// Power lost to damping, `b_cart ẋ² + b_pivot θ̇²` (W), never negative.
    pub fn damping_power(&self, state: &State) -> f64 {
        -self.damping_force(state.qdot).dot(state.qdot)
    }
}
