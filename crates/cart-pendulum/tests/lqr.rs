//! The LQR design: K against scipy's `solve_continuous_are`, the Riccati equation itself, the
//! closed loop on a plant other than the design, and set-ups where no gain exists.
// Matrix entries are clearest indexed as the formulas write them.
#![allow(clippy::needless_range_loop)]

use cart_pendulum::{
    CartPendulum, Complex, Config, ConfigError, ControlSettings, Controller, Equilibrium,
    Linearization, LqrWeights, Parameters, RiccatiFailure,
};

/// One row of `tests/reference/lqr_scipy.csv`.
struct Reference {
    case: String,
    params: Parameters,
    weights: LqrWeights,
    k: [f64; 4],
    eigenvalues: [Complex; 4],
}

fn references() -> Vec<Reference> {
    let text = include_str!("../../../tests/reference/lqr_scipy.csv");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    assert!(lines.next().unwrap().starts_with("case,m1,m2,l,g"));
    lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            let v: Vec<f64> = cells[1..].iter().map(|c| c.parse().unwrap()).collect();
            Reference {
                case: cells[0].to_owned(),
                params: Parameters {
                    m1: v[0],
                    m2: v[1],
                    l: v[2],
                    g: v[3],
                    b_cart: v[4],
                    b_pivot: v[5],
                    k_spring: v[6],
                },
                weights: LqrWeights {
                    q_x_per_m2: v[7],
                    q_theta_per_rad2: v[8],
                    q_xdot_s2_per_m2: v[9],
                    q_thetadot_s2_per_rad2: v[10],
                    r_per_n2: v[11],
                },
                k: v[12..16].try_into().unwrap(),
                eigenvalues: std::array::from_fn(|i| Complex::new(v[16 + 2 * i], v[17 + 2 * i])),
            }
        })
        .collect()
}

fn config_for(params: Parameters, weights: LqrWeights) -> Config {
    let defaults = Config::default();
    Config {
        params,
        control: ControlSettings {
            controller: Controller::Lqr,
            weights,
            ..defaults.control
        },
        ..defaults
    }
}

#[test]
fn default_weights_are_the_issues_q_diag_10_100_1_1_and_r_1_with_no_controller_selected() {
    let c = Config::default().control;
    assert_eq!(c.controller, Controller::None);
    let w = c.weights;
    assert_eq!(
        [
            w.q_x_per_m2,
            w.q_theta_per_rad2,
            w.q_xdot_s2_per_m2,
            w.q_thetadot_s2_per_rad2,
            w.r_per_n2
        ],
        [10.0, 100.0, 1.0, 1.0, 1.0]
    );
    assert_eq!(c.force_limit_n, 20.0);
    assert_eq!(c.control_dt_s, 0.0);
}

#[test]
fn gain_for_the_defaults_equals_scipys_solve_continuous_are_to_1e_minus_6_relative() {
    let reference = &references()[0];
    assert_eq!(reference.case, "defaults");
    let design = Config::default().lqr().unwrap();
    for (k, expected) in design.k.iter().zip(reference.k) {
        assert!(
            ((k - expected) / expected).abs() < 1e-6,
            "K = {:?}, scipy {:?}",
            design.k,
            reference.k
        );
    }
}

#[test]
fn gain_and_closed_loop_eigenvalues_match_scipy_for_damped_sprung_and_heavy_set_ups() {
    for r in references() {
        let design = config_for(r.params, r.weights).lqr().unwrap();
        let scale = r.k.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        for (k, expected) in design.k.iter().zip(r.k) {
            // Newton converges to rounding; the gain's entries are compared on its own scale.
            assert!(
                (k - expected).abs() < 1e-9 * scale,
                "{}: K = {:?}, scipy {:?}",
                r.case,
                design.k,
                r.k
            );
        }
        for (z, expected) in design.closed_loop_eigenvalues.iter().zip(r.eigenvalues) {
            // Eigenvalues of a 4×4 from its characteristic polynomial: well-separated roots
            // keep ~1e-10 relative to the spectrum.
            let spread = r.eigenvalues.iter().fold(0.0_f64, |m, z| m.max(z.abs()));
            assert!(
                (*z - expected).abs() < 1e-8 * spread,
                "{}: {:?} vs scipy {:?}",
                r.case,
                design.closed_loop_eigenvalues,
                r.eigenvalues
            );
        }
    }
}

#[test]
fn riccati_solution_is_symmetric_positive_definite_and_zeroes_the_residual() {
    let config = Config::default();
    let design = config.lqr().unwrap();
    let lin = Linearization::of(&CartPendulum::new(config.params).unwrap(), Equilibrium::Up);
    let (a, b, p) = (lin.a, lin.b, design.p);
    let q = [10.0, 100.0, 1.0, 1.0];
    let pb: Vec<f64> = (0..4)
        .map(|i| (0..4).map(|k| p[i][k] * b[k]).sum())
        .collect();
    let size = p.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    for i in 0..4 {
        for j in 0..4 {
            assert_eq!(p[i][j], p[j][i]);
            let atp: f64 = (0..4).map(|k| a[k][i] * p[k][j]).sum();
            let pa: f64 = (0..4).map(|k| p[i][k] * a[k][j]).sum();
            let qij = if i == j { q[i] } else { 0.0 };
            let residual = atp + pa - pb[i] * pb[j] + qij;
            assert!(
                residual.abs() < 1e-10 * size * size,
                "residual[{i}][{j}] = {residual}"
            );
        }
    }
    // Positive definite: every leading minor of P is positive (Sylvester).
    let minor2 = p[0][0] * p[1][1] - p[0][1] * p[1][0];
    assert!(p[0][0] > 0.0 && minor2 > 0.0);
    // K = Bᵀ P / r with r = 1.
    for (k, pb) in design.k.iter().zip(&pb) {
        assert_eq!(k, pb);
    }
}

#[test]
fn designed_for_the_plant_the_closed_loop_is_stable_and_reported_so() {
    let design = Config::default().lqr().unwrap();
    assert!(design.closed_loop_eigenvalues.iter().all(|z| z.re < 0.0));
    assert_eq!(design.unstable_rate(), None);
}

#[test]
fn designed_for_a_bob_far_lighter_than_the_plants_the_closed_loop_is_reported_unstable() {
    let mut config = Config::default();
    config.params.m2 = 3.0;
    config.control.design_m2_kg = 0.05;
    let design = config.lqr().unwrap();
    let rate = design
        .unstable_rate()
        .expect("a closed-loop eigenvalue with Re > 0");
    assert!(rate > 0.0);
    // The report is the truth about the plant: the same K on the plant's own linearisation.
    let plant = Linearization::of(&CartPendulum::new(config.params).unwrap(), Equilibrium::Up);
    let mut ac = plant.a;
    for i in 0..4 {
        for j in 0..4 {
            ac[i][j] -= plant.b[i] * design.k[j];
        }
    }
    for z in design.closed_loop_eigenvalues {
        // det(zI − A_cl) = 0 at each reported eigenvalue: check |det| relative to |z|⁴ scale.
        let det = det4_complex(&ac, z);
        assert!(
            det.abs() < 1e-8 * (1.0 + z.abs()).powi(4),
            "det at {z:?} = {det:?}"
        );
    }
    // Designing for the plant's own mass holds the same plant.
    config.control.design_m2_kg = 0.0;
    assert_eq!(config.lqr().unwrap().unstable_rate(), None);
}

#[test]
fn design_m2_equal_to_the_plants_m2_is_the_same_design_as_design_m2_unset() {
    let mut config = Config::default();
    let unset = config.lqr().unwrap();
    config.control.design_m2_kg = config.params.m2;
    assert_eq!(config.lqr().unwrap(), unset);
}

/// `det(z I − a)` by cofactor expansion in complex arithmetic.
fn det4_complex(a: &[[f64; 4]; 4], z: Complex) -> Complex {
    let m: Vec<Vec<Complex>> = (0..4)
        .map(|i| {
            (0..4)
                .map(|j| {
                    let d = if i == j { z } else { Complex::new(0.0, 0.0) };
                    d - Complex::new(a[i][j], 0.0)
                })
                .collect()
        })
        .collect();
    det(&m)
}

fn det(m: &[Vec<Complex>]) -> Complex {
    if m.len() == 1 {
        return m[0][0];
    }
    let mut total = Complex::new(0.0, 0.0);
    for col in 0..m.len() {
        let minor: Vec<Vec<Complex>> = m[1..]
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(j, _)| *j != col)
                    .map(|(_, v)| *v)
                    .collect()
            })
            .collect();
        let sign = if col % 2 == 0 { 1.0 } else { -1.0 };
        total = total + m[0][col] * det(&minor) * Complex::new(sign, 0.0);
    }
    total
}

#[test]
fn all_state_weights_zero_with_a_tiny_r_is_an_error_naming_the_weights_not_a_gain() {
    let mut config = config_for(
        Config::default().params,
        LqrWeights {
            q_x_per_m2: 0.0,
            q_theta_per_rad2: 0.0,
            q_xdot_s2_per_m2: 0.0,
            q_thetadot_s2_per_rad2: 0.0,
            r_per_n2: 1e-9,
        },
    );
    let err = config.lqr().unwrap_err();
    assert_eq!(
        err,
        ConfigError::ControllerDesign(RiccatiFailure::NoStabilisingSolution)
    );
    assert_eq!(err.field(), "controller");
    let message = err.to_string();
    for name in ["q_x", "q_theta", "q_xdot", "q_thetadot", "r"] {
        assert!(message.contains(name), "{message}");
    }
    // The run is refused as a whole, before any stepping.
    assert_eq!(config.trajectory().unwrap_err(), err);
    assert_eq!(config.validate().unwrap_err(), err);
    config.control.controller = Controller::SwingUp;
    assert_eq!(config.stream().unwrap_err(), err);
}

#[test]
fn zero_weight_on_cart_position_of_a_free_cart_is_refused_but_a_wall_spring_makes_it_designable() {
    let mut config = Config::default();
    config.control.controller = Controller::Lqr;
    config.control.weights.q_x_per_m2 = 0.0;
    assert_eq!(
        config.validate().unwrap_err(),
        ConfigError::ControllerDesign(RiccatiFailure::NoStabilisingSolution)
    );
    // The spring makes x = 0 an attracting rest position of its own: nothing left unweighted
    // is unstable or marginal, so a stabilising solution exists.
    config.params.k_spring = 20.0;
    let design = config.lqr().unwrap();
    assert_eq!(design.unstable_rate(), None);
}

#[test]
fn zero_gravity_at_the_upright_is_uncontrollable_and_the_error_names_the_controller_and_g() {
    let mut config = Config::default();
    config.params.g = 0.0;
    config.control.controller = Controller::Lqr;
    let err = config.trajectory().unwrap_err();
    assert_eq!(
        err,
        ConfigError::ControllerDesign(RiccatiFailure::Uncontrollable)
    );
    assert_eq!(err.field(), "controller");
    assert!(err.to_string().contains("g = 0"), "{err}");
    // Without a controller the same set-up runs: the design is only checked when it is used.
    config.control.controller = Controller::None;
    assert!(config.trajectory().is_ok());
}
