//! The linear prediction a frequency sweep is drawn against: the steady-state response of
//! the system linearised about the hanging equilibrium (x = 0, θ = 0) to `f = A sin(2π ν t)`.
//!
//! With `M₀ = M(θ = 0)`, `K = diag(k_spring, m₂ g l)` and `B = diag(b_cart, b_pivot)`, the
//! complex amplitude is `(K − ω² M₀ + iω B)⁻¹ [A, 0]ᵀ` at `ω = 2π ν`; the natural
//! frequencies are the roots of `det(K − ω² M₀) = 0`.

use crate::dynamics::Parameters;
use core::f64::consts::TAU;

/// A complex number as `(re, im)`; two operations are all the 2×2 solve needs.
#[derive(Clone, Copy)]
struct Complex(f64, f64);

impl Complex {
    fn mul(self, o: Complex) -> Complex {
        Complex(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn sub(self, o: Complex) -> Complex {
        Complex(self.0 - o.0, self.1 - o.1)
    }
    /// `|z|²`: ratios of magnitudes then need one square root, not two.
    fn norm_sqr(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
}

/// The linearised steady-state amplitudes `[|x| (m), |θ| (rad)]` under a force of amplitude
/// `amplitude_n` at `frequency_hz`. Infinite (or NaN) where the undamped system resonates,
/// including ν = 0 for a cart with no spring, which a constant force pushes away for ever.
pub fn linear_response(params: &Parameters, amplitude_n: f64, frequency_hz: f64) -> [f64; 2] {
    let p = params;
    let w = TAU * frequency_hz;
    let w2 = w * w;
    // K − ω² M₀ + iω B, symmetric.
    let z11 = Complex(p.k_spring - w2 * (p.m1 + p.m2), w * p.b_cart);
    let z12 = Complex(-w2 * p.m2 * p.l, 0.0);
    let z22 = Complex(p.m2 * p.g * p.l - w2 * p.m2 * p.l * p.l, w * p.b_pivot);
    let det = z11.mul(z22).sub(z12.mul(z12)).norm_sqr();
    // Cramer's rule on [A, 0]: x = A z22 / det, θ = −A z12 / det.
    [z22, z12].map(|z| amplitude_n * libm::sqrt(z.norm_sqr() / det))
}

/// The undamped natural frequencies (Hz), lower first: the roots ω of
/// `det(K − ω² M₀) = 0` over 2π. Without a spring the lower one is 0 (the free cart).
pub fn natural_frequencies_hz(params: &Parameters) -> [f64; 2] {
    let p = params;
    // det(K − λ M₀) = a λ² + b λ + c with λ = ω².
    let a = p.m1 * p.m2 * p.l * p.l;
    let b = -(p.k_spring * p.m2 * p.l * p.l + p.m2 * p.g * p.l * (p.m1 + p.m2));
    let c = p.k_spring * p.m2 * p.g * p.l;
    let high = (-b + libm::sqrt((b * b - 4.0 * a * c).max(0.0))) / (2.0 * a);
    // The product of the roots is c / a; this avoids the cancellation in −b − √….
    let low = if high > 0.0 { c / (a * high) } else { 0.0 };
    [low, high].map(|lambda| libm::sqrt(lambda) / TAU)
}
