//! The linearisation about the hanging and the upright equilibrium: closed forms, an
//! independent Jacobian, the characteristic polynomial of A, and LAPACK's eigenvalues.
// Matrix code reads as the maths does, with row and column indices.
#![allow(clippy::needless_range_loop)]

use cart_pendulum::{CartPendulum, Complex, Equilibrium, Linearization, Parameters, State};
use std::f64::consts::{PI, TAU};

fn model(p: Parameters) -> CartPendulum {
    CartPendulum::new(p).unwrap()
}

fn report() -> Parameters {
    Parameters::default()
}

/// `g (m1 + m2) / (m1 l)`: the squared frequency (down) and growth rate (up) of the free cart.
fn omega_squared(p: &Parameters) -> f64 {
    p.g * (p.m1 + p.m2) / (p.m1 * p.l)
}

#[test]
fn hanging_report_pendulum_has_omega_squared_g_m1_plus_m2_over_m1_l_and_a_1_2441_s_period() {
    let lin = Linearization::of(&model(report()), Equilibrium::Down);
    let omega = omega_squared(&report()).sqrt();
    let modes: Vec<_> = lin.modes().collect();
    assert_eq!(modes.len(), 1, "{modes:?}");
    assert!((modes[0].omega_rad_s - omega).abs() <= 1e-14 * omega);
    assert!((modes[0].omega_rad_s - 5.0503).abs() < 5e-5);
    assert!(
        (modes[0].period_s - 1.2441).abs() < 5e-5,
        "{}",
        modes[0].period_s
    );
    assert_eq!(modes[0].damping_ratio, 0.0);
    assert_eq!(lin.unstable_eigenvalue(), None);
}

#[test]
fn the_free_cart_gives_two_exact_zero_eigenvalues_at_both_equilibria() {
    for equilibrium in Equilibrium::ALL {
        let lin = Linearization::of(&model(report()), equilibrium);
        let zeros = lin
            .eigenvalues
            .iter()
            .filter(|z| **z == Complex::new(0.0, 0.0))
            .count();
        assert_eq!(zeros, 2, "{equilibrium}: {:?}", lin.eigenvalues);
    }
}

#[test]
fn upright_report_pendulum_has_the_real_pair_plus_minus_root_of_omega_squared() {
    let lin = Linearization::of(&model(report()), Equilibrium::Up);
    let rate = omega_squared(&report()).sqrt();
    let e = lin.eigenvalues;
    assert_eq!(e.map(|z| z.im), [0.0; 4]);
    assert!((e[0].re + rate).abs() <= 1e-14 * rate);
    assert!((e[3].re - rate).abs() <= 1e-14 * rate);
    assert_eq!(lin.unstable_eigenvalue(), Some(e[3].re));
    assert_eq!(lin.modes().count(), 0);
}

#[test]
fn eigenvalues_are_sorted_by_real_part_then_imaginary_part() {
    let p = Parameters {
        b_cart: 1.5,
        b_pivot: 0.1,
        k_spring: 50.0,
        ..report()
    };
    for equilibrium in Equilibrium::ALL {
        let e = Linearization::of(&model(p), equilibrium).eigenvalues;
        for pair in e.windows(2) {
            assert!(
                (pair[0].re, pair[0].im) <= (pair[1].re, pair[1].im),
                "{equilibrium}: {e:?}"
            );
        }
    }
}

/// The state derivative `(q̇, q̈)` of the nonlinear model as a function of `s`.
fn vector_field(m: &CartPendulum, eq: Equilibrium, s: [f64; 4], force_n: f64) -> [f64; 4] {
    let state = State::new(s[0], s[1] + eq.theta_rad(), s[2], s[3]);
    let qddot = m.acceleration(&state, force_n);
    [s[2], s[3], qddot.x, qddot.y]
}

#[test]
fn a_and_b_equal_central_differences_of_the_nonlinear_dynamics_with_damping_and_spring() {
    let p = Parameters {
        m1: 1.7,
        m2: 0.6,
        l: 0.8,
        b_cart: 0.7,
        b_pivot: 0.05,
        k_spring: 12.0,
        ..report()
    };
    let m = model(p);
    // Central differences are O(h²) accurate; h = 1e-5 leaves ~1e-10 of truncation and
    // ~1e-11 of rounding against entries of order 1–100.
    let h = 1e-5;
    for eq in Equilibrium::ALL {
        let lin = Linearization::of(&m, eq);
        for j in 0..4 {
            let mut plus = [0.0; 4];
            let mut minus = [0.0; 4];
            plus[j] = h;
            minus[j] = -h;
            let (fp, fm) = (
                vector_field(&m, eq, plus, 0.0),
                vector_field(&m, eq, minus, 0.0),
            );
            for i in 0..4 {
                let numeric = (fp[i] - fm[i]) / (2.0 * h);
                let scale = 1.0 + lin.a[i][j].abs();
                assert!(
                    (numeric - lin.a[i][j]).abs() < 1e-8 * scale,
                    "{eq} A[{i}][{j}] = {} vs {numeric}",
                    lin.a[i][j]
                );
            }
        }
        let (fp, fm) = (
            vector_field(&m, eq, [0.0; 4], h),
            vector_field(&m, eq, [0.0; 4], -h),
        );
        for i in 0..4 {
            let numeric = (fp[i] - fm[i]) / (2.0 * h);
            assert!((numeric - lin.b[i]).abs() < 1e-8, "{eq} B[{i}]");
        }
    }
}

/// `det(λ I − A)` by Gaussian elimination with partial pivoting in complex arithmetic,
/// written here independently of the solver's polynomial.
fn det_lambda_i_minus_a(a: &[[f64; 4]; 4], lambda: Complex) -> Complex {
    let mut m = [[Complex::default(); 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            m[i][j] = Complex::real(-a[i][j]);
        }
        m[i][i] = m[i][i] + lambda;
    }
    let mut det = Complex::real(1.0);
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))
            .unwrap();
        if pivot != col {
            m.swap(pivot, col);
            det = -det;
        }
        let p = m[col][col];
        if p.abs() == 0.0 {
            return Complex::default();
        }
        det = det * p;
        for row in col + 1..4 {
            let factor = m[row][col] / p;
            for k in col..4 {
                m[row][k] = m[row][k] - factor * m[col][k];
            }
        }
    }
    det
}

#[test]
fn every_eigenvalue_is_a_root_of_the_characteristic_polynomial_of_a_over_many_setups() {
    let mut checked = 0;
    for m1 in [0.1, 1.0, 30.0] {
        for m2 in [0.05, 0.3, 8.0] {
            for (b_cart, b_pivot) in [(0.0, 0.0), (0.3, 0.0), (0.0, 0.04), (5.0, 0.5)] {
                for k_spring in [0.0, 20.0, 900.0] {
                    let p = Parameters {
                        m1,
                        m2,
                        b_cart,
                        b_pivot,
                        k_spring,
                        ..report()
                    };
                    for eq in Equilibrium::ALL {
                        let lin = Linearization::of(&model(p), eq);
                        // |det(λI − A)| against the size of its terms, ∏ (|λ| + row sum of |A|).
                        for &z in &lin.eigenvalues {
                            let scale: f64 = lin
                                .a
                                .iter()
                                .map(|row| z.abs() + row.iter().map(|v| v.abs()).sum::<f64>())
                                .product();
                            let residual = det_lambda_i_minus_a(&lin.a, z).abs();
                            assert!(
                                residual <= 1e-10 * scale,
                                "{p:?} {eq}: λ = {z:?}, |det| = {residual:e}, scale {scale:e}"
                            );
                        }
                        checked += 1;
                    }
                }
            }
        }
    }
    assert_eq!(checked, 216);
}

#[test]
fn with_the_wall_spring_and_no_damping_the_modes_are_the_roots_of_det_k_minus_omega2_m0() {
    let p = Parameters {
        k_spring: 20.0,
        ..report()
    };
    let (m11, m12, m22) = (p.m1 + p.m2, p.m2 * p.l, p.m2 * p.l * p.l);
    let (k11, k22) = (p.k_spring, p.m2 * p.g * p.l);
    let (a, b, c) = (m11 * m22 - m12 * m12, -(k11 * m22 + k22 * m11), k11 * k22);
    let root = (b * b - 4.0 * a * c).sqrt();
    let expected = [
        ((-b - root) / (2.0 * a)).sqrt(),
        ((-b + root) / (2.0 * a)).sqrt(),
    ];
    let lin = Linearization::of(&model(p), Equilibrium::Down);
    let modes: Vec<_> = lin.modes().collect();
    assert_eq!(modes.len(), 2);
    for (mode, omega) in modes.iter().zip(expected) {
        assert!((mode.omega_rad_s - omega).abs() <= 1e-12 * omega);
        assert!((mode.period_s - TAU / omega).abs() <= 1e-12 * TAU / omega);
    }
}

#[test]
fn damping_moves_every_hanging_eigenvalue_into_the_left_half_plane_and_modes_carry_its_ratio() {
    let p = Parameters {
        b_cart: 0.4,
        b_pivot: 0.02,
        k_spring: 10.0,
        ..report()
    };
    let lin = Linearization::of(&model(p), Equilibrium::Down);
    assert!(
        lin.eigenvalues.iter().all(|z| z.re < 0.0),
        "{:?}",
        lin.eigenvalues
    );
    for mode in lin.modes() {
        assert!(mode.damping_ratio > 0.0 && mode.damping_ratio < 1.0);
        let z = Complex::new(
            -mode.damping_ratio * mode.natural_omega_rad_s,
            mode.omega_rad_s,
        );
        let residual = lin
            .eigenvalues
            .iter()
            .map(|e| (*e - z).abs())
            .fold(f64::MAX, f64::min);
        assert!(residual < 1e-12 * mode.natural_omega_rad_s);
    }
    // The upright stays unstable: a passive spring and damping cannot hold it.
    let up = Linearization::of(&model(p), Equilibrium::Up);
    assert!(up.unstable_eigenvalue().is_some_and(|r| r > 0.0));
}

/// One row of `tests/reference/linearize_scipy.csv`.
struct Reference {
    case: String,
    equilibrium: Equilibrium,
    params: Parameters,
    a: [f64; 16],
    b: [f64; 4],
    eigenvalues: [Complex; 4],
}

fn references() -> Vec<Reference> {
    let text = include_str!("../../../tests/reference/linearize_scipy.csv");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap();
    assert!(header.starts_with("case,about,m1"));
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            let v: Vec<f64> = cells[2..].iter().map(|c| c.parse().unwrap()).collect();
            Reference {
                case: cells[0].to_owned(),
                equilibrium: cells[1].parse().unwrap(),
                params: Parameters {
                    m1: v[0],
                    m2: v[1],
                    l: v[2],
                    g: v[3],
                    b_cart: v[4],
                    b_pivot: v[5],
                    k_spring: v[6],
                },
                a: v[7..23].try_into().unwrap(),
                b: v[23..27].try_into().unwrap(),
                eigenvalues: std::array::from_fn(|k| Complex::new(v[27 + 2 * k], v[28 + 2 * k])),
            }
        })
        .collect()
}

#[test]
fn a_b_and_the_eigenvalues_match_scipy_for_every_reference_setup() {
    let refs = references();
    assert_eq!(refs.len(), 12);
    for r in refs {
        let lin = Linearization::of(&model(r.params), r.equilibrium);
        let who = format!("{} {}", r.case, r.equilibrium);
        for (mine, theirs) in lin.a_row_major().iter().zip(r.a) {
            assert!(
                (mine - theirs).abs() <= 1e-13 * (1.0 + theirs.abs()),
                "{who}: A"
            );
        }
        for (mine, theirs) in lin.b.iter().zip(r.b) {
            assert!(
                (mine - theirs).abs() <= 1e-13 * (1.0 + theirs.abs()),
                "{who}: B"
            );
        }
        let size = r.eigenvalues.iter().map(|z| z.abs()).fold(1.0, f64::max);
        // LAPACK's order is by its own noisy real parts, so match each to the nearest.
        for theirs in r.eigenvalues {
            let gap = lin
                .eigenvalues
                .iter()
                .map(|mine| (*mine - theirs).abs())
                .fold(f64::MAX, f64::min);
            assert!(
                gap <= 1e-11 * size,
                "{who}: {theirs:?} not in {:?}",
                lin.eigenvalues
            );
        }
    }
}

#[test]
fn equilibrium_names_parse_and_angles_wrap_to_minus_pi_exclusive_pi_inclusive() {
    assert_eq!("down".parse::<Equilibrium>(), Ok(Equilibrium::Down));
    assert_eq!("up".parse::<Equilibrium>(), Ok(Equilibrium::Up));
    assert!("upright".parse::<Equilibrium>().is_err());
    assert_eq!(Equilibrium::Up.theta_rad(), PI);
    assert_eq!(Equilibrium::Down.offset_rad(TAU + 0.25), 0.25);
    assert!((Equilibrium::Up.offset_rad(0.0) - PI).abs() < 1e-15);
    assert!((Equilibrium::Up.offset_rad(PI - 0.1) + 0.1).abs() < 1e-15);
    assert!((Equilibrium::Down.offset_rad(-PI) - PI).abs() < 1e-15);
}

#[test]
fn a_times_a_state_plus_b_times_a_force_is_the_derivative_used_by_the_linear_response() {
    let lin = Linearization::of(&model(report()), Equilibrium::Down);
    let s = [0.1, -0.2, 0.3, 0.4];
    let d = lin.derivative(s, 2.0);
    for i in 0..4 {
        let expected: f64 = (0..4).map(|j| lin.a[i][j] * s[j]).sum::<f64>() + lin.b[i] * 2.0;
        assert!((d[i] - expected).abs() < 1e-15 * (1.0 + expected.abs()));
    }
}

mod any_valid_system {
    use super::*;
    use cart_pendulum::limits;
    use proptest::prelude::*;

    /// A value across the whole allowed range of a field, log-spread so small and large
    /// magnitudes both occur (zero included where allowed).
    fn spread(min_positive: f64, max: f64, zero_allowed: bool) -> impl Strategy<Value = f64> {
        let log = (min_positive.log10()..max.log10()).prop_map(|e| 10f64.powf(e));
        if zero_allowed {
            prop_oneof![Just(0.0), log].boxed()
        } else {
            log.boxed()
        }
    }

    fn params() -> impl Strategy<Value = Parameters> {
        (
            spread(1e-2, limits::M1.max, false),
            spread(1e-2, limits::M2.max, false),
            spread(1e-2, limits::L.max, false),
            spread(1e-1, limits::G.max, true),
            spread(1e-3, limits::B_CART.max, true),
            spread(1e-4, limits::B_PIVOT.max, true),
            spread(1e-2, limits::K_SPRING.max, true),
        )
            .prop_map(|(m1, m2, l, g, b_cart, b_pivot, k_spring)| Parameters {
                m1,
                m2,
                l,
                g,
                b_cart,
                b_pivot,
                k_spring,
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

        #[test]
        fn every_valid_system_has_four_finite_sorted_eigenvalues_that_are_roots_of_det_lambda_i_minus_a(
            p in params()
        ) {
            for eq in Equilibrium::ALL {
                let lin = Linearization::of(&model(p), eq);
                let e = lin.eigenvalues;
                prop_assert!(e.iter().all(|z| z.re.is_finite() && z.im.is_finite()), "{:?}", e);
                for pair in e.windows(2) {
                    prop_assert!((pair[0].re, pair[0].im) <= (pair[1].re, pair[1].im));
                }
                for &z in &e {
                    let scale: f64 = lin
                        .a
                        .iter()
                        .map(|row| z.abs() + row.iter().map(|v| v.abs()).sum::<f64>())
                        .product();
                    let residual = det_lambda_i_minus_a(&lin.a, z).abs();
                    // Near-double roots (critical damping) are only determined to √ε.
                    prop_assert!(residual <= 1e-7 * scale, "{:?} {}: λ = {:?}, {:e} vs {:e}", p, eq, z, residual, scale);
                }
                // Passive damping and springs never destabilise the hanging position.
                if eq == Equilibrium::Down {
                    prop_assert!(lin.unstable_eigenvalue().is_none(), "{:?}: {:?}", p, e);
                }
            }
        }
    }
}

#[test]
fn a_heavy_cart_on_a_stiff_spring_with_a_whisper_of_hinge_damping_is_still_stable_hanging() {
    // The cart's spring mode barely feels the hinge (Re λ ≈ −2e-7 against |λ| ≈ 3.2): the
    // solver must keep that sign, not round it into growth.
    let p = Parameters {
        m1: 1000.0,
        m2: 0.01,
        b_pivot: 1e-4,
        k_spring: 10_000.0,
        ..report()
    };
    let lin = Linearization::of(&model(p), Equilibrium::Down);
    assert_eq!(lin.unstable_eigenvalue(), None, "{:?}", lin.eigenvalues);
    assert_eq!(lin.modes().count(), 2);
}
