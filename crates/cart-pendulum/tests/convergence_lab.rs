//! The convergence lab: end-of-run errors against Dormand–Prince at rtol 1e-12, the fitted
//! order of each integrator, and divergence reported as such.

use cart_pendulum::convergence::{
    ConvergenceLab, ConvergencePoint, Outcome, CONVERGENCE_DT_S, CONVERGENCE_INTEGRATORS,
};
use cart_pendulum::{experiment, Config, Integrator};

fn lab_points(config: &Config) -> (ConvergenceLab, Vec<ConvergencePoint>) {
    let lab = ConvergenceLab::new(config).unwrap();
    let points = lab.points().collect();
    (lab, points)
}

#[test]
fn the_lab_covers_at_least_seven_steps_from_a_tenth_to_a_ten_thousandth_of_a_second() {
    assert!(CONVERGENCE_DT_S.len() >= 7);
    assert_eq!(CONVERGENCE_DT_S[0], 0.1);
    assert_eq!(CONVERGENCE_DT_S[CONVERGENCE_DT_S.len() - 1], 1e-4);
    let (_, points) = lab_points(&Config::default());
    assert_eq!(
        points.len(),
        CONVERGENCE_DT_S.len() * CONVERGENCE_INTEGRATORS.len()
    );
    for p in &points {
        // Every Δt of the ladder divides 20 s, so every run ends at 20 s.
        assert!((p.end_s - 20.0).abs() < 1e-9, "{p:?}");
    }
}

#[test]
fn on_experiment_2_the_fitted_orders_are_about_1_1_and_4() {
    let (lab, points) = lab_points(&Config::default());
    let slopes = lab.slopes(&points);
    let expected = [
        (Integrator::SeedEuler, 1.0),
        (Integrator::SemiImplicitEuler, 1.0),
        (Integrator::Rk4, 4.0),
    ];
    for (slope, (integrator, order)) in slopes.iter().zip(expected) {
        assert_eq!(slope.integrator, integrator);
        let state = slope.state.unwrap();
        // A least-squares fit over 5–8 points of a method of order p: within 0.3 of p.
        assert!((state - order).abs() < 0.3, "{integrator}: {state}");
    }
    let rk4_energy = slopes[2].energy.unwrap();
    assert!((rk4_energy - 4.0).abs() < 0.3, "{rk4_energy}");
}

#[test]
fn with_damping_and_the_spring_the_orders_are_still_1_1_and_4_for_state_and_energy() {
    let mut config = Config::default();
    config.params.b_cart = 0.5;
    config.params.b_pivot = 0.02;
    config.params.k_spring = 20.0;
    let (lab, points) = lab_points(&config);
    for (slope, order) in lab.slopes(&points).iter().zip([1.0, 1.0, 4.0]) {
        for fitted in [slope.state.unwrap(), slope.energy.unwrap()] {
            assert!(
                (fitted - order).abs() < 0.3,
                "{}: {fitted}",
                slope.integrator
            );
        }
    }
}

#[test]
fn a_lab_point_is_the_trajectorys_own_last_sample_compared_with_the_reference() {
    let config = Config::default();
    let (_, points) = lab_points(&config);
    let point = points
        .iter()
        .find(|p| p.integrator == Integrator::Rk4 && p.dt_s == 1e-2)
        .unwrap();
    let run = Config {
        integrator: Integrator::Rk4,
        dt: 1e-2,
        ..config
    };
    let last = run.trajectory().unwrap().last().unwrap();
    // The reference at a looser tolerance but a fine grid (an independent Dopri5 run).
    let reference = Config {
        integrator: Integrator::Dopri5,
        dt: 1e-2,
        ..config
    };
    let truth = reference.trajectory().unwrap().last().unwrap();
    let Outcome::Finished {
        error_x_m,
        error_theta_rad,
        ..
    } = point.outcome
    else {
        panic!("{point:?}");
    };
    let x_gap = (last.state.q.x - truth.state.q.x).abs();
    let theta_gap = (last.state.q.y - truth.state.q.y).abs();
    // Both references are good to ~1e-11 here; RK4's error at Δt = 10 ms is ~1e-7.
    assert!((error_x_m - x_gap).abs() < 1e-10, "{error_x_m} vs {x_gap}");
    assert!((error_theta_rad - theta_gap).abs() < 1e-10);
}

#[test]
fn rk4_errors_shrink_by_about_two_to_the_fourth_when_the_step_halves_in_the_asymptotic_range() {
    let (_, points) = lab_points(&Config::default());
    let rk4 = |dt: f64| {
        points
            .iter()
            .find(|p| p.integrator == Integrator::Rk4 && p.dt_s == dt)
            .and_then(ConvergencePoint::state_error)
            .unwrap()
    };
    let ratio = rk4(1e-2) / rk4(5e-3);
    assert!((12.0..20.0).contains(&ratio), "{ratio}");
}

#[test]
fn a_stiff_spring_makes_the_reports_euler_diverge_and_the_lab_says_so_instead_of_a_point() {
    let mut config = experiment(1).unwrap().config;
    config.params.k_spring = 10_000.0;
    let (lab, points) = lab_points(&config);
    let coarse = points
        .iter()
        .find(|p| p.integrator == Integrator::SeedEuler && p.dt_s == 0.1)
        .unwrap();
    assert!(
        matches!(coarse.outcome, Outcome::Diverged { at_s } if at_s > 0.0 && at_s <= 20.0),
        "{coarse:?}"
    );
    assert_eq!(coarse.state_error(), None);
    assert_eq!(coarse.energy_error_j(), None);
    // RK4 at 0.1 ms resolves the 92 rad/s spring mode: a finished point.
    let fine = lab.point(Integrator::Rk4, CONVERGENCE_DT_S.len() - 1);
    assert!(matches!(fine.outcome, Outcome::Finished { .. }), "{fine:?}");
}

#[test]
fn the_lab_refuses_a_bad_set_up_with_the_fields_error_but_ignores_the_configs_own_step() {
    let mut bad = Config::default();
    bad.params.m1 = -1.0;
    assert_eq!(ConvergenceLab::new(&bad).unwrap_err().field(), "m1");
    // 600 s at Δt = 1e-5 is too many samples to store, but the lab stores none.
    let long = Config {
        dt: 1e-5,
        duration: 600.0,
        ..Config::default()
    };
    assert!(long.validate().is_err());
    assert!(ConvergenceLab::new(&long).is_ok());
}

#[test]
fn a_run_shorter_than_half_a_lab_step_is_reported_too_short_not_as_a_zero_error() {
    let config = Config {
        duration: 0.04,
        ..Config::default()
    };
    let lab = ConvergenceLab::new(&config).unwrap();
    assert_eq!(lab.point(Integrator::Rk4, 0).outcome, Outcome::TooShort);
    assert!(matches!(
        lab.point(Integrator::Rk4, 1).outcome,
        Outcome::Finished { .. }
    ));
}
