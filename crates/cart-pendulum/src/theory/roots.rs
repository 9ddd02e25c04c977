//! Roots of the linearisation's characteristic polynomial: real coefficients, degree 4.
//!
//! Exact zero roots (a free cart, no gravity) are split off first, so they come out as exact
//! zeros. An undamped polynomial is even (`λ⁴, λ², 1` only) and is solved as a quadratic in
//! `λ²`, which keeps undamped modes exactly on the imaginary axis. Everything else goes
//! through the Aberth–Ehrlich iteration, which converges from any start for simple roots.

use super::complex::Complex;

/// Aberth iterations before giving up on further refinement (it needs ~10 for degree 4).
const ABERTH_MAX_ITERATIONS: usize = 200;
/// An imaginary part this small relative to the root is rounding: the root is real.
const REAL_ROOT_RELATIVE_IM: f64 = 1e-10;

/// The four roots of `c[0] λ⁴ + c[1] λ³ + c[2] λ² + c[3] λ + c[4]` (`c[0] ≠ 0`), sorted by
/// real part, then imaginary part; conjugate pairs are exact conjugates.
pub(crate) fn quartic_roots(c: [f64; 5]) -> [Complex; 4] {
    let mut roots = [Complex::default(); 4];
    let zeros = c.iter().rev().take(4).take_while(|&&v| v == 0.0).count();
    let degree = 4 - zeros;
    let p = &c[..=degree];
    let found = &mut roots[..degree];
    let even = p.iter().skip(1).step_by(2).all(|&v| v == 0.0);
    match degree {
        0 => {}
        1 => found[0] = Complex::real(-p[1] / p[0]),
        2 if even => found.copy_from_slice(&square_roots(-p[2] / p[0])),
        2 => found.copy_from_slice(&quadratic(p[0], p[1], p[2])),
        4 if even => {
            // λ² = μ of the symmetric pencil K − μ M₀ is real: a negative discriminant
            // is rounding, and must not split undamped modes off the imaginary axis.
            let [mu1, mu2] = quadratic_real_clamped(p[0], p[2], p[4]);
            found[..2].copy_from_slice(&square_roots(mu1));
            found[2..].copy_from_slice(&square_roots(mu2));
        }
        _ => {
            aberth(p, found);
            tidy_real_coefficient_roots(found);
        }
    }
    for z in &mut roots {
        // Adding +0 turns −0 into +0, so an exact zero prints and sorts as one.
        *z = Complex::new(z.re + 0.0, z.im + 0.0);
    }
    // Insertion sort by (re, im): four elements, and no sort machinery linked into the wasm.
    for i in 1..roots.len() {
        let mut j = i;
        while j > 0 && (roots[j].re, roots[j].im) < (roots[j - 1].re, roots[j - 1].im) {
            roots.swap(j, j - 1);
            j -= 1;
        }
    }
    roots
}

/// `±√v`: a real pair for `v ≥ 0`, an imaginary pair for `v < 0`.
fn square_roots(v: f64) -> [Complex; 2] {
    let r = libm::sqrt(v.abs());
    if v >= 0.0 {
        [Complex::real(-r), Complex::real(r)]
    } else {
        [Complex::new(0.0, -r), Complex::new(0.0, r)]
    }
}

/// Roots of `a z² + b z + c` (real coefficients, `a ≠ 0`), without cancellation.
fn quadratic(a: f64, b: f64, c: f64) -> [Complex; 2] {
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        let re = -b / (2.0 * a);
        let im = libm::sqrt(-disc) / (2.0 * a);
        return [Complex::new(re, -im), Complex::new(re, im)];
    }
    let [r1, r2] = quadratic_real_clamped(a, b, c);
    [Complex::real(r1), Complex::real(r2)]
}

/// Real roots of `a z² + b z + c`, a negative discriminant taken as 0.
fn quadratic_real_clamped(a: f64, b: f64, c: f64) -> [f64; 2] {
    let root = libm::sqrt((b * b - 4.0 * a * c).max(0.0));
    // q has the sign of b, so −(b + sign(b) √disc) never cancels; the other root is c/q.
    let q = -0.5 * (b + libm::copysign(root, b));
    if q == 0.0 {
        return [0.0, 0.0];
    }
    [q / a, c / q]
}

/// `p(z)` and `p'(z)` by Horner's rule; `p[0]` is the leading coefficient.
fn eval(p: &[f64], z: Complex) -> (Complex, Complex) {
    let mut value = Complex::real(p[0]);
    let mut slope = Complex::default();
    for &coefficient in &p[1..] {
        slope = slope * z + value;
        value = value * z + Complex::real(coefficient);
    }
    (value, slope)
}

/// Aberth–Ehrlich simultaneous iteration for the roots of `p` (degree `found.len()`).
fn aberth(p: &[f64], found: &mut [Complex]) {
    let n = found.len();
    // Cauchy's bound on the largest root's magnitude: every root starts inside the circle.
    let radius = 1.0 + (1..=n).map(|k| (p[k] / p[0]).abs()).fold(0.0, f64::max);
    for (k, z) in found.iter_mut().enumerate() {
        // An angle offset off the real axis: a symmetric start can stall on it.
        let angle = core::f64::consts::TAU * k as f64 / n as f64 + 0.4;
        *z = Complex::new(radius * libm::cos(angle), radius * libm::sin(angle));
    }
    for _ in 0..ABERTH_MAX_ITERATIONS {
        let mut converged = true;
        for i in 0..n {
            let (value, slope) = eval(p, found[i]);
            if value == Complex::default() {
                continue;
            }
            let newton = value / slope;
            let mut repulsion = Complex::default();
            for (j, &other) in found.iter().enumerate() {
                if j != i {
                    repulsion = repulsion + (found[i] - other).recip();
                }
            }
            let step = newton / (Complex::real(1.0) - newton * repulsion);
            if !(step.re.is_finite() && step.im.is_finite()) {
                continue;
            }
            found[i] = found[i] - step;
            if step.abs() > 4.0 * f64::EPSILON * found[i].abs() {
                converged = false;
            }
        }
        if converged {
            break;
        }
    }
}

/// A real polynomial's roots are real or conjugate pairs: rounding leaves real roots with a
/// tiny imaginary part and pairs not quite conjugate, which this undoes.
fn tidy_real_coefficient_roots(found: &mut [Complex]) {
    for z in found.iter_mut() {
        if z.im.abs() <= REAL_ROOT_RELATIVE_IM * z.abs() {
            z.im = 0.0;
        }
    }
    for i in 0..found.len() {
        if found[i].im <= 0.0 {
            continue;
        }
        let partner = (0..found.len())
            .filter(|&j| found[j].im < 0.0)
            .min_by(|&a, &b| {
                let da = (found[a].conj() - found[i]).abs();
                let db = (found[b].conj() - found[i]).abs();
                da.total_cmp(&db)
            });
        if let Some(j) = partner {
            let re = 0.5 * (found[i].re + found[j].re);
            let im = 0.5 * (found[i].im - found[j].im);
            found[i] = Complex::new(re, im);
            found[j] = Complex::new(re, -im);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_from_roots(r: [f64; 4]) -> [f64; 5] {
        // (λ − r0)(λ − r1)(λ − r2)(λ − r3), expanded.
        let mut c = [1.0, 0.0, 0.0, 0.0, 0.0];
        for (k, &root) in r.iter().enumerate() {
            for i in (1..=k + 1).rev() {
                c[i] -= root * c[i - 1];
            }
        }
        c
    }

    #[test]
    fn four_distinct_real_roots_come_back_sorted_and_exactly_real() {
        let roots = quartic_roots(poly_from_roots([3.0, -1.0, 0.5, -7.0]));
        let expected = [-7.0, -1.0, 0.5, 3.0];
        for (z, e) in roots.iter().zip(expected) {
            assert_eq!(z.im, 0.0);
            assert!((z.re - e).abs() < 1e-13 * e.abs(), "{z:?} vs {e}");
        }
    }

    #[test]
    fn two_damped_pairs_come_back_as_exact_conjugates() {
        // (λ² + 0.2 λ + 25)(λ² + 2 λ + 401): roots −0.1 ± i√24.99 and −1 ± 20i.
        let (a, b) = ([1.0, 0.2, 25.0], [1.0, 2.0, 401.0]);
        let c = [
            1.0,
            a[1] + b[1],
            a[2] + a[1] * b[1] + b[2],
            a[1] * b[2] + a[2] * b[1],
            a[2] * b[2],
        ];
        let roots = quartic_roots(c);
        assert_eq!(roots[0].conj(), roots[1]);
        assert_eq!(roots[2].conj(), roots[3]);
        assert!((roots[0].re + 1.0).abs() < 1e-12 && (roots[1].im - 20.0).abs() < 1e-12);
        assert!((roots[2].re + 0.1).abs() < 1e-12);
        assert!((roots[3].im - 24.99f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn trailing_zero_coefficients_give_exact_zero_roots() {
        let roots = quartic_roots([2.0, 0.0, 8.0, 0.0, 0.0]);
        assert_eq!(roots[1], Complex::new(0.0, 0.0));
        assert_eq!(roots[2], Complex::new(0.0, 0.0));
        assert_eq!(roots[0], Complex::new(0.0, -2.0));
        assert_eq!(roots[3], Complex::new(0.0, 2.0));
        assert_eq!(
            quartic_roots([1.0, 0.0, 0.0, 0.0, 0.0]),
            [Complex::default(); 4]
        );
    }

    #[test]
    fn an_even_quartic_keeps_its_imaginary_roots_on_the_axis() {
        // (λ² + 4)(λ² + 9)
        let roots = quartic_roots([1.0, 0.0, 13.0, 0.0, 36.0]);
        for z in roots {
            assert_eq!(z.re, 0.0);
        }
        let im: [f64; 4] = roots.map(|z| z.im);
        assert_eq!(im, [-3.0, -2.0, 2.0, 3.0]);
    }
}
