//! The linearised model about an equilibrium: `ṡ = A s + B f` with
//! `s = (x, θ − θ_eq, ẋ, θ̇)`, its eigenvalues and its oscillatory modes (SPEC, "Equilibria").

use super::complex::Complex;
use super::roots::quartic_roots;
use crate::dynamics::{CartPendulum, Parameters};
use core::f64::consts::{PI, TAU};
use core::fmt;
use core::str::FromStr;

/// One of the two equilibria of the unforced pendulum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Equilibrium {
    /// Hanging, `θ = 0`: stable.
    Down,
    /// Upright, `θ = π`: unstable.
    Up,
}

/// A name that is neither `down` nor `up`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownEquilibrium;

impl fmt::Display for UnknownEquilibrium {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("about must be \"down\" (θ = 0, hanging) or \"up\" (θ = π, upright)")
    }
}

impl Equilibrium {
    /// Both equilibria, hanging first.
    pub const ALL: [Equilibrium; 2] = [Equilibrium::Down, Equilibrium::Up];

    /// The name the CLI and the JS API use: `down` or `up`.
    pub const fn name(self) -> &'static str {
        match self {
            Equilibrium::Down => "down",
            Equilibrium::Up => "up",
        }
    }

    /// The equilibrium angle `θ_eq` (rad).
    pub const fn theta_rad(self) -> f64 {
        match self {
            Equilibrium::Down => 0.0,
            Equilibrium::Up => PI,
        }
    }

    /// `cos θ_eq`, exactly ±1 (libm's `cos π` is −1 only to rounding).
    const fn cos(self) -> f64 {
        match self {
            Equilibrium::Down => 1.0,
            Equilibrium::Up => -1.0,
        }
    }

    /// `θ − θ_eq` wrapped to `(−π, π]`: the linear model's angle coordinate.
    pub fn offset_rad(self, theta_rad: f64) -> f64 {
        let d = theta_rad - self.theta_rad();
        // Nearest multiple of 2π off (round is linked anyway; libm's remainder costs ~0.3 KB
        // of wasm). This gives [−π, π]; −π and π are the same angle, keep the upper end.
        let d = d - TAU * libm::round(d / TAU);
        if d <= -PI {
            d + TAU
        } else {
            d
        }
    }
}

impl FromStr for Equilibrium {
    type Err = UnknownEquilibrium;
    fn from_str(s: &str) -> Result<Self, UnknownEquilibrium> {
        Equilibrium::ALL
            .into_iter()
            .find(|e| e.name() == s)
            .ok_or(UnknownEquilibrium)
    }
}

impl fmt::Display for Equilibrium {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One oscillatory mode: a conjugate pair `λ = −ζ ω_n ± i ω_d` of eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// Damped angular frequency `ω_d = Im λ` (rad/s): the frequency the motion shows.
    pub omega_rad_s: f64,
    /// Undamped natural angular frequency `ω_n = |λ|` (rad/s).
    pub natural_omega_rad_s: f64,
    /// Damping ratio `ζ = −Re λ / |λ|` (0 undamped, negative when the mode grows).
    pub damping_ratio: f64,
    /// Period of the oscillation `2π / ω_d` (s).
    pub period_s: f64,
}

/// The state-space model of the small motions about one equilibrium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearization {
    /// The equilibrium linearised about.
    pub equilibrium: Equilibrium,
    /// `A` (4×4), rows are `d/dt` of `(x, θ − θ_eq, ẋ, θ̇)`.
    pub a: [[f64; 4]; 4],
    /// `B` (4): the response of `ṡ` to a unit force on the cart (per N).
    pub b: [f64; 4],
    /// The roots of `det(λ² M₀ + λ D + K) = 0`, sorted by real part, then imaginary part.
    pub eigenvalues: [Complex; 4],
    /// `det(λ² M₀ + λ D + K)` as `[λ⁴, λ³, λ², λ, 1]` coefficients.
    pub characteristic: [f64; 5],
}

/// `M₀ = M(θ_eq)`, `D`, `K` about `equilibrium`, as `(m11, m12, m22)`, `(d11, d22)`, `(k11, k22)`.
struct Pencil {
    m: (f64, f64, f64),
    d: (f64, f64),
    k: (f64, f64),
    det_m: f64,
}

impl Pencil {
    fn of(p: &Parameters, equilibrium: Equilibrium) -> Self {
        let c = equilibrium.cos();
        Pencil {
            m: (p.m1 + p.m2, p.m2 * p.l * c, p.m2 * p.l * p.l),
            d: (p.b_cart, p.b_pivot),
            k: (p.k_spring, p.m2 * p.g * p.l * c),
            // det M₀ = m2 l² (m1 + m2 sin² θ_eq), in closed form to avoid cancellation.
            det_m: p.m2 * p.l * p.l * p.m1,
        }
    }

    /// `M₀⁻¹ v` for `v = (v1, v2)`.
    fn solve(&self, v1: f64, v2: f64) -> (f64, f64) {
        let (m11, m12, m22) = self.m;
        (
            (m22 * v1 - m12 * v2) / self.det_m,
            (m11 * v2 - m12 * v1) / self.det_m,
        )
    }

    /// Coefficients of `det(λ² M₀ + λ D + K)` from λ⁴ down.
    fn characteristic(&self) -> [f64; 5] {
        let ((m11, _, m22), (d1, d2), (k1, k2)) = (self.m, self.d, self.k);
        [
            self.det_m,
            m11 * d2 + m22 * d1,
            m11 * k2 + m22 * k1 + d1 * d2,
            d1 * k2 + d2 * k1,
            k1 * k2,
        ]
    }
}

impl Linearization {
    /// The linearisation of `model` about `equilibrium`, damping and wall spring included.
    pub fn of(model: &CartPendulum, equilibrium: Equilibrium) -> Self {
        let pencil = Pencil::of(model.params(), equilibrium);
        let (d1, d2) = pencil.d;
        let (k1, k2) = pencil.k;
        // Columns of −M₀⁻¹ K and −M₀⁻¹ D: each is M₀⁻¹ applied to one column.
        let neg_minv_k = [pencil.solve(-k1, 0.0), pencil.solve(0.0, -k2)];
        let neg_minv_d = [pencil.solve(-d1, 0.0), pencil.solve(0.0, -d2)];
        let input = pencil.solve(1.0, 0.0);
        let a = [
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [
                neg_minv_k[0].0,
                neg_minv_k[1].0,
                neg_minv_d[0].0,
                neg_minv_d[1].0,
            ],
            [
                neg_minv_k[0].1,
                neg_minv_k[1].1,
                neg_minv_d[0].1,
                neg_minv_d[1].1,
            ],
        ];
        // +0 turns the −0 of a zero stiffness or damping times −1 into a plain 0.
        let a = a.map(|row| row.map(|v| v + 0.0));
        let characteristic = pencil.characteristic();
        Linearization {
            equilibrium,
            a,
            b: [0.0, 0.0, input.0, input.1],
            eigenvalues: quartic_roots(characteristic),
            characteristic,
        }
    }

    /// `A` in row-major order (16 numbers).
    pub fn a_row_major(&self) -> [f64; 16] {
        let mut out = [0.0; 16];
        for (chunk, row) in out.chunks_exact_mut(4).zip(&self.a) {
            chunk.copy_from_slice(row);
        }
        out
    }

    /// `ṡ = A s + B f` for the linear state `s` under the force `force_n` (N).
    pub fn derivative(&self, s: [f64; 4], force_n: f64) -> [f64; 4] {
        let mut out = [0.0; 4];
        for (o, (row, b)) in out.iter_mut().zip(self.a.iter().zip(self.b)) {
            *o = row.iter().zip(s).map(|(a, s)| a * s).sum::<f64>() + b * force_n;
        }
        out
    }

    /// The oscillatory modes (eigenvalue pairs with `Im λ > 0`), slowest first; at most two.
    pub fn modes(&self) -> impl Iterator<Item = Mode> {
        // Sorted by (re, im), so the `im > 0` members are one per pair.
        let mut modes = [None; 2];
        let pairs = self.eigenvalues.iter().filter(|z| z.im > 0.0);
        for (slot, z) in modes.iter_mut().zip(pairs) {
            let natural = z.abs();
            *slot = Some(Mode {
                omega_rad_s: z.im,
                natural_omega_rad_s: natural,
                damping_ratio: -z.re / natural + 0.0,
                period_s: TAU / z.im,
            });
        }
        if let [Some(a), Some(b)] = modes {
            if b.omega_rad_s < a.omega_rad_s {
                modes = [Some(b), Some(a)];
            }
        }
        modes.into_iter().flatten()
    }

    /// The growth rate (1/s) of the fastest-growing motion: the largest positive real part of
    /// an eigenvalue, or `None` when none lies in the right half-plane by more than the
    /// solver's resolution (1e-9 of its magnitude: a barely damped mode must not read as
    /// unstable because of rounding).
    pub fn unstable_eigenvalue(&self) -> Option<f64> {
        // Sorted by real part, so the last is the largest.
        let z = self.eigenvalues[3];
        (z.re > UNSTABLE_RELATIVE_RE * z.abs()).then_some(z.re)
    }
}

/// A real part this small relative to its eigenvalue is rounding, not growth.
const UNSTABLE_RELATIVE_RE: f64 = 1e-9;
