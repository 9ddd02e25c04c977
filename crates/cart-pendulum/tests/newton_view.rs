//! Newton's view of the same motion (the report's eqs. 1–9) and the terms of equation (25),
//! checked along RK4 runs against the Lagrangian model.

use cart_pendulum::{
    experiment, CartPendulum, Config, DVec2, EquationTerms, Integrator, NewtonForces, Parameters,
    State,
};

/// Experiment 4 (large swing, forced) with every extension on: damping at both joints and
/// the wall spring, so each force of both free-body diagrams is non-zero.
fn busy_config() -> Config {
    let mut config = rk4_experiment(4);
    config.params.b_cart = 0.3;
    config.params.b_pivot = 0.02;
    config.params.k_spring = 15.0;
    config
}

/// The report's experiment `n` under RK4 (the presets carry the report's Euler).
fn rk4_experiment(n: u8) -> Config {
    Config {
        integrator: Integrator::Rk4,
        ..experiment(n).unwrap().config
    }
}

fn along_run(config: &Config, mut check: impl FnMut(&CartPendulum, f64, &State, f64)) {
    let model = CartPendulum::new(config.params).unwrap();
    let mut n = 0;
    for sample in config.trajectory().unwrap() {
        check(
            &model,
            sample.t,
            &sample.state,
            config.forcing.force_n(sample.t),
        );
        n += 1;
    }
    assert_eq!(n, config.steps() + 1);
}

#[test]
fn the_carts_horizontal_forces_add_up_to_m1_xddot_along_an_rk4_run_to_1e_9() {
    for config in [rk4_experiment(1), busy_config()] {
        along_run(&config, |model, t, state, f| {
            let forces = NewtonForces::at(model, state, f);
            assert!(
                forces.cart_balance_residual_n().abs() < 1e-9,
                "t = {t}: {forces:?}"
            );
            let bob = forces.bob_balance_residual_n();
            assert!(bob.abs().max_element() < 1e-9, "t = {t}: bob {bob:?}");
        });
    }
}

#[test]
fn the_tension_equals_the_reports_csc_formula_wherever_that_formula_is_defined() {
    // Eq. (2), T = (m1 ẍ − f) csc θ: the report's model has no damping or spring.
    let config = rk4_experiment(1);
    let mut compared = 0;
    along_run(&config, |model, t, state, f| {
        let forces = NewtonForces::at(model, state, f);
        let sin = state.q.y.sin();
        if sin.abs() > 0.1 {
            let report = (model.params().m1 * forces.qddot.x - f) / sin;
            // csc θ ≤ 10 here amplifies rounding in m1 ẍ − f tenfold at most.
            assert!(
                (forces.tension_n - report).abs() < 1e-12 * 10.0 * (1.0 + report.abs()),
                "t = {t}"
            );
            compared += 1;
        }
    });
    assert!(compared > 10_000, "{compared}");
}

#[test]
fn the_tension_stays_finite_through_theta_zero_where_csc_is_singular() {
    let model = CartPendulum::new(Parameters::default()).unwrap();
    let p = *model.params();
    // Hanging at rest: the rod carries the bob's weight.
    let rest = NewtonForces::at(&model, &State::new(0.0, 0.0, 0.0, 0.0), 0.0);
    assert!((rest.tension_n - p.m2 * p.g).abs() < 1e-15);
    // Swinging through the bottom at 3 rad/s, unforced: weight plus centripetal force.
    let swing = NewtonForces::at(&model, &State::new(0.0, 0.0, 0.0, 3.0), 0.0);
    assert!((swing.tension_n - p.m2 * (p.g + p.l * 9.0)).abs() < 1e-13);
    // Horizontal rod at rest: no tension at that instant, the bob is in free fall.
    let flat = NewtonForces::at(
        &model,
        &State::new(0.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        0.0,
    );
    assert!(
        flat.tension_n.abs() < 1e-12 * p.m2 * p.g,
        "{}",
        flat.tension_n
    );
}

#[test]
fn newtons_eqs_8_and_9_written_out_equal_m_qddot_plus_c_qdot_squared_plus_g_along_a_run() {
    let config = busy_config();
    along_run(&config, |model, t, state, f| {
        let p = model.params();
        let forces = NewtonForces::at(model, state, f);
        let (xdd, thdd) = (forces.qddot.x, forces.qddot.y);
        let (s, c) = state.q.y.sin_cos();
        let thd = state.qdot.y;
        // Eqs. (8) and (9) as the report prints them, plus the spring in (8)'s potential.
        let eq8 = (p.m1 + p.m2) * xdd + p.m2 * p.l * c * thdd - p.m2 * p.l * s * thd * thd
            + p.k_spring * state.q.x;
        let eq9 = p.m2 * p.l * c * xdd + p.m2 * p.l * p.l * thdd + p.m2 * p.g * p.l * s;
        let lagrange = model.inverse_dynamics(state.q, state.qdot, forces.qddot);
        let scale = 1.0 + lagrange.abs().max_element();
        assert!((eq8 - lagrange.x).abs() < 1e-12 * scale, "t = {t}");
        assert!((eq9 - lagrange.y).abs() < 1e-12 * scale, "t = {t}");
        // Newton's sum over both bodies (cart + bob horizontally, bob along e_θ times l)
        // is the same pair: the two derivations agree force by force.
        let cart_plus_bob =
            forces.cart_mass_times_accel_n + forces.bob_mass_times_accel_n.x - forces.spring_n;
        let e_theta = DVec2::new(c, s);
        let bob_tangential =
            p.l * (forces.bob_mass_times_accel_n.dot(e_theta) - forces.bob_weight_n.dot(e_theta));
        assert!(
            (cart_plus_bob - lagrange.x).abs() < 1e-12 * scale,
            "t = {t}"
        );
        assert!(
            (bob_tangential - lagrange.y).abs() < 1e-12 * scale,
            "t = {t}"
        );
    });
}

#[test]
fn the_terms_of_equation_25_add_up_to_tau_at_every_sample_of_a_run() {
    let config = busy_config();
    along_run(&config, |model, t, state, f| {
        let terms = EquationTerms::at(model, state, f);
        let sum = terms.inertia + terms.centrifugal + terms.potential;
        let scale = 1.0 + terms.inertia.abs().max_element() + terms.potential.abs().max_element();
        assert!(
            (sum - terms.tau).abs().max_element() < 1e-12 * scale,
            "t = {t}"
        );
        let a = terms.to_array();
        assert_eq!(
            a[0..4],
            [
                terms.inertia.x,
                terms.centrifugal.x,
                terms.potential.x,
                terms.tau.x
            ]
        );
        assert_eq!(
            a[4..8],
            [
                terms.inertia.y,
                terms.centrifugal.y,
                terms.potential.y,
                terms.tau.y
            ]
        );
    });
}

#[test]
fn unforced_and_springless_the_cart_rows_inertia_term_cancels_its_centrifugal_term() {
    // Experiment 1: the cart row reads M q̈ + C q̇² + 0 = 0, so the centrifugal pull of the
    // swinging bob, −m2 l sin θ θ̇², is exactly what moves the cart (and it is not small).
    let config = rk4_experiment(1);
    let mut largest = 0.0f64;
    along_run(&config, |model, _, state, f| {
        let terms = EquationTerms::at(model, state, f);
        assert!((terms.inertia.x + terms.centrifugal.x).abs() < 1e-12);
        largest = largest.max(terms.centrifugal.x.abs());
    });
    assert!(largest > 0.1, "{largest}");
}
