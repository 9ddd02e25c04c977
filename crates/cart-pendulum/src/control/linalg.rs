//! The few dense-matrix operations the controller design needs, on stack arrays.
//!
//! One elimination routine on slices serves every size (the 4×4 Gram solve and the 16×16
//! Kronecker form of the Lyapunov equation), so the wasm module carries a single copy.

use crate::theory::complex::Complex;
use crate::theory::roots::quartic_roots;

/// A 4×4 matrix, row-major: `m[row][column]`.
pub(crate) type Mat4 = [[f64; 4]; 4];

/// The zero matrix.
pub(crate) const ZERO: Mat4 = [[0.0; 4]; 4];

/// Solves `a x = b` in place by Gaussian elimination with partial pivoting: `a` is `n × n`,
/// `b` is `n × m`, both row-major; `b` becomes `x`. Returns the smallest pivot's magnitude
/// relative to the largest entry of `a`, so a caller can refuse a numerically singular
/// system; `None` when a pivot is exactly zero or not finite.
pub(crate) fn solve_in_place(a: &mut [f64], n: usize, b: &mut [f64], m: usize) -> Option<f64> {
    let scale = a.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
    let mut smallest = f64::INFINITY;
    for col in 0..n {
        let pivot_row =
            (col..n).max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))?;
        let pivot = a[pivot_row * n + col];
        if pivot == 0.0 || !pivot.is_finite() {
            return None;
        }
        smallest = smallest.min(pivot.abs());
        if pivot_row != col {
            for k in 0..n {
                a.swap(pivot_row * n + k, col * n + k);
            }
            for k in 0..m {
                b.swap(pivot_row * m + k, col * m + k);
            }
        }
        for row in col + 1..n {
            let factor = a[row * n + col] / pivot;
            if factor == 0.0 {
                continue;
            }
            for k in col..n {
                a[row * n + k] -= factor * a[col * n + k];
            }
            for k in 0..m {
                b[row * m + k] -= factor * b[col * m + k];
            }
        }
    }
    for col in (0..n).rev() {
        let pivot = a[col * n + col];
        for k in 0..m {
            let mut v = b[col * m + k];
            for j in col + 1..n {
                v -= a[col * n + j] * b[j * m + k];
            }
            b[col * m + k] = v / pivot;
        }
    }
    b.iter().all(|v| v.is_finite()).then_some(smallest / scale)
}

/// `a b`.
pub(crate) fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut out = ZERO;
    for (i, row) in out.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// `a v`.
pub(crate) fn mul_vec(a: &Mat4, v: &[f64; 4]) -> [f64; 4] {
    a.map(|row| dot(&row, v))
}

/// `a · b`.
pub(crate) fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// `aᵀ`.
pub(crate) fn transpose(a: &Mat4) -> Mat4 {
    let mut out = ZERO;
    for (i, row) in a.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[j][i] = *v;
        }
    }
    out
}

/// The largest entry's magnitude.
pub(crate) fn max_abs(a: &Mat4) -> f64 {
    a.iter().flatten().fold(0.0, |m, v| m.max(v.abs()))
}

/// Solves the Lyapunov equation `fᵀ X + X f = c` for `X` through its 16×16 Kronecker form,
/// `(I ⊗ fᵀ + fᵀ ⊗ I) vec X = vec c`, and symmetrises the result (the solution is symmetric
/// whenever `c` is). `None` when `f` and `−f` share an eigenvalue, so no unique solution exists.
pub(crate) fn lyapunov(f: &Mat4, c: &Mat4) -> Option<Mat4> {
    let mut lhs = [0.0; 256];
    let mut rhs = [0.0; 16];
    for i in 0..4 {
        for j in 0..4 {
            let row = 4 * i + j;
            rhs[row] = c[i][j];
            for k in 0..4 {
                // (fᵀ X)[i][j] = Σₖ f[k][i] X[k][j] and (X f)[i][j] = Σₖ X[i][k] f[k][j].
                lhs[row * 16 + 4 * k + j] += f[k][i];
                lhs[row * 16 + 4 * i + k] += f[k][j];
            }
        }
    }
    solve_in_place(&mut lhs, 16, &mut rhs, 1)?;
    let mut x = ZERO;
    for i in 0..4 {
        for j in 0..4 {
            x[i][j] = 0.5 * (rhs[4 * i + j] + rhs[4 * j + i]);
        }
    }
    Some(x)
}

/// The eigenvalues of `a`, sorted by real part, then imaginary part: the roots of its
/// characteristic polynomial from the Faddeev–LeVerrier recursion (exact for 4×4 up to
/// rounding, and all a closed-loop check needs).
pub(crate) fn eigenvalues(a: &Mat4) -> [Complex; 4] {
    let trace = |m: &Mat4| (0..4).map(|i| m[i][i]).sum::<f64>();
    let mut coefficients = [1.0, 0.0, 0.0, 0.0, 0.0];
    let mut m = *a;
    for (k, coefficient) in coefficients.iter_mut().enumerate().skip(1) {
        let c = -trace(&m) / k as f64;
        *coefficient = c;
        let mut shifted = m;
        for (i, row) in shifted.iter_mut().enumerate() {
            row[i] += c;
        }
        m = mul(a, &shifted);
    }
    quartic_roots(coefficients)
}
