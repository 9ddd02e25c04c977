//! The continuous-time algebraic Riccati equation `Aᵀ P + P A − P B r⁻¹ Bᵀ P + Q = 0` for one
//! input, solved without allocation.
//!
//! # Method
//!
//! Newton's method on the Riccati equation (Kleinman, 1968): from a stabilising gain `K₀`,
//! each step solves the Lyapunov equation `(A − B Kₖ)ᵀ Pₖ + Pₖ (A − B Kₖ) = −(Q + r KₖᵀKₖ)`
//! and sets `Kₖ₊₁ = r⁻¹ Bᵀ Pₖ`. Every iterate stays stabilising and the iterates converge
//! quadratically to the stabilising solution when one exists. The Lyapunov equations are
//! solved in their 16×16 Kronecker form ([`super::linalg::lyapunov`]): for a 4-state model
//! that is a few thousand flops, smaller code than Bartels–Stewart's Schur form, and the
//! solver runs once per run.
//!
//! Newton needs a stabilising start, and the upright is unstable, so `K₀ = Bᵀ Z⁻¹` comes from
//! Bass's method: with `β` above every eigenvalue's real part, `Z` solves
//! `(A + βI) Z + Z (A + βI)ᵀ = 2 B Bᵀ`, and `A − B K₀` then has every eigenvalue on
//! `Re λ = −β`. `Z` is positive definite exactly when `(A, B)` is controllable.
//!
//! A matrix-sign-function solver on the 8×8 Hamiltonian would need no start, but an 8×8
//! inverse per step and a least-squares solve at the end: more code for the same answer.

use super::linalg::{
    dot, eigenvalues, lyapunov, max_abs, mul_vec, solve_in_place, transpose, Mat4, ZERO,
};

/// Newton steps allowed; from Bass's start the defaults converge in about ten.
const MAX_NEWTON_STEPS: usize = 60;

/// Newton has converged when a step changes `P` by less than this, relative to `P`.
const NEWTON_TOLERANCE: f64 = 1e-13;

/// A controllability matrix (unit columns) whose smallest pivot is this small counts as
/// singular: the force cannot steer every state.
const CONTROLLABILITY_TOLERANCE: f64 = 1e-10;

/// The Riccati residual, relative to the size of its terms, that a solution must reach.
const RESIDUAL_TOLERANCE: f64 = 1e-8;

/// A closed-loop eigenvalue whose real part is within this of zero, relative to the fastest
/// closed-loop eigenvalue, is marginal, not stable. Newton converges to such a limit when a
/// motion that does not decay on its own carries no weight (q_x = 0 on a free cart gives
/// Re λ ≈ −1e-14 |λ|max); the smallest honest weights give ~1e-5 (q_x = 1e-8).
const MARGINAL_RELATIVE_RE: f64 = 1e-8;

/// Why no stabilising solution was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RiccatiFailure {
    /// `(A, B)` is not controllable (for example `g = 0`: the bob's angle and the cart move
    /// together, so no force can set them apart).
    Uncontrollable,
    /// Newton's iteration did not settle on a stabilising solution: some motion that is not
    /// stable on its own carries no weight in `Q` (all of `Q` zero, or `q_x = 0` on a free
    /// cart), or the weights are too extreme for double precision.
    NoStabilisingSolution,
}

/// The stabilising solution `P` of the Riccati equation for `(a, b, q, r)`.
pub(crate) fn solve_care(a: &Mat4, b: &[f64; 4], q: &Mat4, r: f64) -> Result<Mat4, RiccatiFailure> {
    if !controllable(a, b) {
        return Err(RiccatiFailure::Uncontrollable);
    }
    let mut k = bass_gain(a, b).ok_or(RiccatiFailure::Uncontrollable)?;
    let mut p = ZERO;
    for _ in 0..MAX_NEWTON_STEPS {
        let closed = closed_loop(a, b, &k);
        let mut cost = *q;
        for (i, row) in cost.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = -(*v + r * k[i] * k[j]);
            }
        }
        let next = lyapunov(&closed, &cost).ok_or(RiccatiFailure::NoStabilisingSolution)?;
        let change = (0..4)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .fold(0.0_f64, |m, (i, j)| m.max((next[i][j] - p[i][j]).abs()));
        p = next;
        k = mul_vec(&p, b).map(|v| v / r);
        if change <= NEWTON_TOLERANCE * max_abs(&p) {
            return if solves(a, b, q, r, &p) && stabilises(a, b, &k) {
                Ok(p)
            } else {
                Err(RiccatiFailure::NoStabilisingSolution)
            };
        }
    }
    Err(RiccatiFailure::NoStabilisingSolution)
}

/// `A − B K`.
pub(crate) fn closed_loop(a: &Mat4, b: &[f64; 4], k: &[f64; 4]) -> Mat4 {
    let mut out = *a;
    for (row, bi) in out.iter_mut().zip(b) {
        for (v, kj) in row.iter_mut().zip(k) {
            *v -= bi * kj;
        }
    }
    out
}

/// Kalman's rank test on `[B, AB, A²B, A³B]` with each column scaled to unit length: the
/// smallest elimination pivot, relative to the largest entry, must stay clear of rounding.
fn controllable(a: &Mat4, b: &[f64; 4]) -> bool {
    let mut columns = [*b; 4];
    for i in 1..4 {
        columns[i] = mul_vec(a, &columns[i - 1]);
    }
    // Stored column by column: the transpose has the same rank.
    let mut m = [0.0; 16];
    for (chunk, c) in m.chunks_exact_mut(4).zip(&columns) {
        let norm = libm::sqrt(dot(c, c));
        if norm == 0.0 {
            return false;
        }
        for (v, c) in chunk.iter_mut().zip(c) {
            *v = c / norm;
        }
    }
    solve_in_place(&mut m, 4, &mut [], 0).is_some_and(|pivot| pivot > CONTROLLABILITY_TOLERANCE)
}

/// Bass's stabilising gain `K₀ = Bᵀ Z⁻¹` (see the module docs).
fn bass_gain(a: &Mat4, b: &[f64; 4]) -> Option<[f64; 4]> {
    // The ∞-norm bounds every eigenvalue's modulus, so β exceeds every real part.
    let beta = 1.0
        + a.iter()
            .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max);
    let mut shifted = *a;
    for (i, row) in shifted.iter_mut().enumerate() {
        row[i] += beta;
    }
    let mut gram = ZERO;
    for (i, row) in gram.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = 2.0 * b[i] * b[j];
        }
    }
    // (A + βI) Z + Z (A + βI)ᵀ is fᵀ Z + Z f with f = (A + βI)ᵀ.
    let z = lyapunov(&transpose(&shifted), &gram)?;
    let mut flat = [0.0; 16];
    for (chunk, row) in flat.chunks_exact_mut(4).zip(&z) {
        chunk.copy_from_slice(row);
    }
    let mut k = *b;
    solve_in_place(&mut flat, 4, &mut k, 1)?;
    Some(k)
}

/// Whether every eigenvalue of `A − B K` lies clearly in the left half-plane.
fn stabilises(a: &Mat4, b: &[f64; 4], k: &[f64; 4]) -> bool {
    let lambda = eigenvalues(&closed_loop(a, b, k));
    let fastest = lambda.iter().fold(0.0_f64, |m, z| m.max(z.abs()));
    lambda
        .iter()
        .all(|z| z.re < -MARGINAL_RELATIVE_RE * fastest)
}

/// Whether `p` satisfies the Riccati equation to [`RESIDUAL_TOLERANCE`].
fn solves(a: &Mat4, b: &[f64; 4], q: &Mat4, r: f64, p: &Mat4) -> bool {
    let pb = mul_vec(p, b);
    let mut worst = 0.0_f64;
    let mut size = 0.0_f64;
    for i in 0..4 {
        for j in 0..4 {
            let atp: f64 = (0..4).map(|k| a[k][i] * p[k][j]).sum();
            let pa: f64 = (0..4).map(|k| p[i][k] * a[k][j]).sum();
            let quadratic = pb[i] * pb[j] / r;
            let residual = atp + pa - quadratic + q[i][j];
            worst = worst.max(residual.abs());
            size = size.max(atp.abs() + pa.abs() + quadratic.abs() + q[i][j].abs());
        }
    }
    worst.is_finite() && worst <= RESIDUAL_TOLERANCE * size
}
