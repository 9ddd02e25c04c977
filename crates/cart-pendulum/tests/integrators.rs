//! Integrator accuracy: conservation laws, convergence order, the small-angle period, and
//! exact agreement with the report's scheme.

use cart_pendulum::{
    experiment, CartPendulum, Config, Forcing, Integrator, Parameters, Sample, State,
};

/// Small-oscillation angular frequency from docs/physics.md: ω² = g (m1 + m2) / (m1 l).
fn omega_small(p: &Parameters) -> f64 {
    (p.g * (p.m1 + p.m2) / (p.m1 * p.l)).sqrt()
}

fn run(config: &Config) -> Vec<Sample> {
    let samples: Vec<Sample> = config.trajectory().unwrap().collect();
    assert_eq!(samples.len(), config.steps() + 1, "run ended early");
    samples
}

fn experiment1(integrator: Integrator, dt: f64, duration: f64) -> Config {
    Config {
        integrator,
        dt,
        duration,
        ..experiment(1).unwrap().config
    }
}

/// Largest relative drift of energy and momentum over the run (momentum relative to the
/// momentum scale (m1+m2)·max|ẋ| + m2 l·max|θ̇|, since p itself is 0 here).
fn drifts(config: &Config) -> (f64, f64) {
    let model = CartPendulum::new(config.params).unwrap();
    let samples = run(config);
    let e0 = model.total_energy(&config.initial);
    let p0 = model.horizontal_momentum(&config.initial);
    let p = &config.params;
    let p_scale = samples
        .iter()
        .map(|s| (p.m1 + p.m2) * s.state.qdot.x.abs() + p.m2 * p.l * s.state.qdot.y.abs())
        .fold(0.0, f64::max);
    let (mut de, mut dp) = (0.0f64, 0.0f64);
    for s in &samples {
        de = de.max((model.total_energy(&s.state) - e0).abs() / e0);
        dp = dp.max((model.horizontal_momentum(&s.state) - p0).abs() / p_scale);
    }
    (de, dp)
}

#[test]
fn rk4_conserves_energy_and_momentum_within_its_fourth_order_bound_on_experiment_1() {
    // A global error bound for an order-p method: (ω Δt)^p · ω T (constant 1). At the
    // report's Δt = 1 ms this is ~7e-8 for RK4; a second-order method would allow 3e-3.
    let config = experiment1(Integrator::Rk4, 1e-3, 20.0);
    let w = omega_small(&config.params);
    let bound = (w * config.dt).powi(4) * w * config.duration;
    let (de, dp) = drifts(&config);
    assert!(de < bound, "energy drift {de:e} ≥ bound {bound:e}");
    assert!(dp < bound, "momentum drift {dp:e} ≥ bound {bound:e}");
    // docs/physics.md: an accurate integrator holds energy to about 1e-11 relative over this run.
    assert!(de < 5e-11, "energy drift {de:e}");
}

#[test]
fn rk4_energy_error_shrinks_at_least_sixteenfold_when_dt_halves() {
    let coarse = drifts(&experiment1(Integrator::Rk4, 0.02, 5.0)).0;
    let fine = drifts(&experiment1(Integrator::Rk4, 0.01, 5.0)).0;
    assert!(
        coarse / fine > 16.0 * 0.8,
        "ratio {} ({coarse:e} / {fine:e})",
        coarse / fine
    );
}

#[test]
fn dopri5_conserves_energy_and_momentum_to_its_tolerance_on_experiment_1() {
    // Each accepted step is held to 1e-12 relative; a 20 s run takes a few thousand
    // steps, so the accumulated drift stays below a few 1e-9 even with every error adding.
    let config = experiment1(Integrator::Dopri5, 1e-3, 20.0);
    let (de, dp) = drifts(&config);
    assert!(de < 2e-10, "energy drift {de:e}");
    assert!(dp < 2e-10, "momentum drift {dp:e}");
}

#[test]
fn seed_euler_gains_about_a_fifth_of_the_starting_energy_on_experiment_1() {
    let config = experiment1(Integrator::SeedEuler, 1e-3, 20.0);
    let model = CartPendulum::new(config.params).unwrap();
    let last = run(&config).pop().unwrap();
    let gain = model.total_energy(&last.state) / model.total_energy(&config.initial) - 1.0;
    assert!((0.15..0.25).contains(&gain), "relative energy gain {gain}");
}

#[test]
fn semi_implicit_euler_keeps_energy_bounded_where_seed_euler_grows() {
    let symplectic = drifts(&experiment1(Integrator::SemiImplicitEuler, 1e-3, 20.0)).0;
    let seed = drifts(&experiment1(Integrator::SeedEuler, 1e-3, 20.0)).0;
    assert!(symplectic < seed / 4.0, "{symplectic} vs {seed}");
}

/// Final-state error estimate at Δt: |y(Δt) − y(Δt/2)| (Richardson: no reference needed).
fn final_difference(integrator: Integrator, dt: f64) -> f64 {
    let last = |dt| {
        let mut c = experiment(2).unwrap().config; // forced: the force term is exercised too
        c.integrator = integrator;
        c.dt = dt;
        c.duration = 2.0;
        run(&c).pop().unwrap().state
    };
    let (a, b) = (last(dt), last(dt / 2.0));
    (a.q - b.q).length() + (a.qdot - b.qdot).length()
}

fn measured_order(integrator: Integrator, dt: f64) -> f64 {
    (final_difference(integrator, dt) / final_difference(integrator, dt / 2.0)).log2()
}

#[test]
fn seed_euler_converges_with_first_order() {
    let p = measured_order(Integrator::SeedEuler, 2e-3);
    assert!((0.9..1.1).contains(&p), "measured order {p}");
}

#[test]
fn semi_implicit_euler_converges_with_first_order() {
    let p = measured_order(Integrator::SemiImplicitEuler, 2e-3);
    assert!((0.9..1.1).contains(&p), "measured order {p}");
}

#[test]
fn rk4_converges_with_fourth_order() {
    let p = measured_order(Integrator::Rk4, 0.01);
    assert!((3.8..4.2).contains(&p), "measured order {p}");
}

#[test]
fn small_oscillation_period_matches_spec_formula() {
    let config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, 0.01, 0.0, 0.0),
        integrator: Integrator::Rk4,
        dt: 1e-3,
        duration: 13.0,
        ..Config::default()
    };
    let samples = run(&config);
    // Upward zero crossings of θ, located by linear interpolation between samples.
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].state.q.y < 0.0 && w[1].state.q.y >= 0.0)
        .map(|w| {
            let (a, b) = (w[0].state.q.y, w[1].state.q.y);
            w[0].t + (w[1].t - w[0].t) * (-a / (b - a))
        })
        .collect();
    assert!(crossings.len() >= 9, "{} crossings", crossings.len());
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let expected = 2.0 * std::f64::consts::PI / omega_small(&config.params);
    // docs/physics.md: ≈ 1.2441 s for the defaults. Amplitude 0.01 rad lengthens it by ~θ₀²/16 ≈ 6e-6.
    assert!((expected - 1.2441).abs() < 1e-4);
    assert!(
        (measured / expected - 1.0).abs() < 5e-5,
        "{measured} vs {expected}"
    );
}

#[test]
fn with_forcing_the_energy_gained_equals_the_work_done_by_the_force() {
    let mut config = experiment(4).unwrap().config;
    config.integrator = Integrator::Rk4;
    let model = CartPendulum::new(config.params).unwrap();
    let samples = run(&config);
    // W = ∫ f ẋ dt by the trapezoidal rule (error O(Δt²) relative to the work itself).
    let power = |s: &Sample| model.force_power(&s.state, config.forcing.force_n(s.t));
    let work: f64 = samples
        .windows(2)
        .map(|w| 0.5 * (power(&w[0]) + power(&w[1])) * (w[1].t - w[0].t))
        .sum();
    let gained =
        model.total_energy(&samples.last().unwrap().state) - model.total_energy(&config.initial);
    let total_abs_work: f64 = samples
        .windows(2)
        .map(|w| power(&w[0]).abs() * config.dt)
        .sum();
    assert!(
        (gained - work).abs() < 1e-5 * total_abs_work,
        "gained {gained}, work {work}"
    );
}

#[test]
fn with_damping_and_no_force_energy_only_decreases() {
    let config = Config {
        params: Parameters {
            b_cart: 0.5,
            b_pivot: 0.05,
            ..Parameters::default()
        },
        ..experiment1(Integrator::Rk4, 1e-3, 10.0)
    };
    let model = CartPendulum::new(config.params).unwrap();
    let energies: Vec<f64> = run(&config)
        .iter()
        .map(|s| model.total_energy(&s.state))
        .collect();
    assert!(energies.windows(2).all(|w| w[1] <= w[0] + 1e-12));
    assert!(energies.last().unwrap() < &(0.5 * energies[0]));
}

/// The report's listing, transcribed independently of the library (with docs/physics.md's
/// corrections): M \ (τ − C − G) by Gaussian elimination, then its two update lines.
fn report_listing(config: &Config) -> Vec<[f64; 4]> {
    let Parameters { m1, m2, l, g, .. } = config.params;
    let f = |t: f64| config.forcing.force_n(t);
    let steps = config.steps();
    let dt = config.dt;
    let (mut q, mut qd) = (
        [config.initial.q.x, config.initial.q.y],
        [config.initial.qdot.x, config.initial.qdot.y],
    );
    let mut out = vec![[q[0], q[1], qd[0], qd[1]]];
    for i in 0..steps {
        let t = i as f64 * dt;
        let (c, s) = (q[1].cos(), q[1].sin());
        let (a11, a12, a21, a22) = (m1 + m2, m2 * l * c, m2 * l * c, m2 * l * l);
        let cc = [-m2 * l * s * qd[1] * qd[1], 0.0];
        let gg = [0.0, m2 * g * l * s];
        let b = [f(t) - cc[0] - gg[0], 0.0 - cc[1] - gg[1]];
        let l21 = a21 / a11;
        let qdd1 = (b[1] - l21 * b[0]) / (a22 - l21 * a12);
        let qdd0 = (b[0] - a12 * qdd1) / a11;
        let qdd = [qdd0, qdd1];
        for k in 0..2 {
            q[k] = q[k] + qd[k] * dt + 0.5 * qdd[k] * dt * dt;
            qd[k] += qdd[k] * dt;
        }
        out.push([q[0], q[1], qd[0], qd[1]]);
    }
    out
}

#[test]
fn seed_euler_reproduces_the_report_listing_on_all_four_experiments() {
    for n in 1..=4 {
        let config = experiment(n).unwrap().config;
        assert_eq!(config.integrator, Integrator::SeedEuler);
        let ours = run(&config);
        let listing = report_listing(&config);
        assert_eq!(ours.len(), 20_001);
        for (a, b) in ours.iter().zip(&listing) {
            let a = a.state.to_array();
            // The two linear solves differ only in rounding (≈1e-16 per step); over 20 000
            // steps of a chaotic-free but energy-gaining scheme that stays well below 1e-9.
            for k in 0..4 {
                assert!(
                    (a[k] - b[k]).abs() <= 1e-9 * (1.0 + b[k].abs()),
                    "exp {n}: {a:?} vs {b:?}"
                );
            }
        }
    }
}

#[test]
fn seed_euler_first_step_is_the_spec_formula_to_the_bit() {
    let config = experiment(1).unwrap().config;
    let model = CartPendulum::new(config.params).unwrap();
    let y0 = config.initial;
    let qdd = model.acceleration(&y0, 0.0);
    let dt = config.dt;
    let second = config.trajectory().unwrap().nth(1).unwrap();
    assert_eq!(second.state.qdot, y0.qdot + qdd * dt);
    assert_eq!(second.state.q, y0.q + y0.qdot * dt + qdd * 0.5 * (dt * dt));
    assert_eq!(second.t, 0.001);
}

#[test]
fn every_integrator_samples_the_grid_zero_to_duration_inclusive() {
    for integrator in Integrator::ALL {
        let config = Config {
            integrator,
            ..Config::default()
        };
        let samples = run(&config);
        assert_eq!(samples.len(), 20_001);
        assert_eq!(samples[0].t, 0.0);
        assert_eq!(samples[0].state, config.initial);
        assert_eq!(samples.last().unwrap().t, 20.0);
        assert!(samples
            .iter()
            .enumerate()
            .all(|(i, s)| s.t == i as f64 * 1e-3));
    }
}

#[test]
fn dopri5_and_rk4_agree_on_experiment_3() {
    let base = experiment(3).unwrap().config;
    let a = run(&Config {
        integrator: Integrator::Rk4,
        ..base
    });
    let b = run(&Config {
        integrator: Integrator::Dopri5,
        ..base
    });
    let worst = a
        .iter()
        .zip(&b)
        .map(|(a, b)| (a.state.q - b.state.q).abs().max_element())
        .fold(0.0, f64::max);
    assert!(worst < 1e-8, "largest position difference {worst:e}");
}
