//! The linearised model run beside the nonlinear one, and the period measured from runs.

use cart_pendulum::{
    AmplitudeRow, Config, Equilibrium, Forcing, LinearDifference, LinearResponse, Parameters,
    PeriodMeter, State, AMPLITUDE_DEMO_THETA0_RAD,
};
use std::f64::consts::{PI, TAU};

fn free_swing(theta0_rad: f64) -> Config {
    Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, theta0_rad, 0.0, 0.0),
        ..Config::default()
    }
}

#[test]
fn the_linear_response_starts_at_the_runs_initial_state_on_the_same_time_grid() {
    let config = Config {
        initial: State::new(0.2, 2.0 * PI - 0.1, -0.3, 0.4),
        ..Config::default()
    };
    let linear: Vec<_> = LinearResponse::new(&config, Equilibrium::Down)
        .unwrap()
        .collect();
    let nonlinear: Vec<_> = config.trajectory().unwrap().collect();
    assert_eq!(linear.len(), nonlinear.len());
    // θ₀ = 2π − 0.1 is linearised as −0.1 but written back on the run's own branch.
    assert_eq!(linear[0].state, config.initial);
    for (l, n) in linear.iter().zip(&nonlinear) {
        assert_eq!(l.t, n.t);
    }
}

#[test]
fn the_linear_models_momentum_equals_the_forces_impulse_to_rk4_accuracy() {
    // Row 1 of the linear model about θ = 0 with no spring or damping is
    // d/dt [(m1 + m2) ẋ + m2 l θ̇] = f, so that momentum is ∫ f dt = A (1 − cos 2πνt) / 2πν.
    let config = Config::default();
    let p = config.params;
    let w = TAU * config.forcing.frequency;
    for sample in LinearResponse::new(&config, Equilibrium::Down).unwrap() {
        let s = sample.state;
        let momentum = (p.m1 + p.m2) * s.qdot.x + p.m2 * p.l * s.qdot.y;
        let impulse = config.forcing.amplitude * (1.0 - (w * sample.t).cos()) / w;
        // RK4 at Δt = 1 ms: ~1e-13 per step on terms of order 1.
        assert!((momentum - impulse).abs() < 1e-9, "t = {}", sample.t);
    }
}

#[test]
fn small_swings_agree_with_the_linear_model_and_the_gap_grows_as_theta0_cubed() {
    let gap = |theta0: f64| {
        LinearDifference::of(&free_swing(theta0), Equilibrium::Down)
            .unwrap()
            .max_dtheta_rad
    };
    let (small, double) = (gap(1e-2), gap(2e-2));
    // The nonlinearity is sin θ − θ ≈ θ³/6: a relative gap of order θ₀², never more.
    assert!(small < 1e-2 * 1e-2, "{small}");
    let ratio = double / small;
    assert!((7.0..9.0).contains(&ratio), "ratio {ratio}");
}

#[test]
fn the_upright_linear_model_diverges_and_the_comparison_stops_where_it_does() {
    let config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, PI - 0.01, 0.0, 0.0),
        duration: 20.0,
        ..Config::default()
    };
    let mut linear = LinearResponse::new(&config, Equilibrium::Up).unwrap();
    let count = (&mut linear).count();
    let at = linear
        .diverged_at()
        .expect("e^(5 t) leaves 1e6 within 20 s");
    assert!(at > 1.0 && at < 20.0, "{at}");
    let difference = LinearDifference::of(&config, Equilibrium::Up).unwrap();
    assert_eq!(difference.samples, count);
}

#[test]
fn the_period_meter_recovers_a_sines_period_from_its_upward_crossings() {
    let mut meter = PeriodMeter::default();
    let period = 0.7;
    for i in 0..=10_000 {
        let t = i as f64 * 1e-3;
        meter.push(t, (TAU * t / period + 0.3).sin());
    }
    let measured = meter.period_s().unwrap();
    assert!((measured - period).abs() < 1e-9, "{measured}");
    let mut short = PeriodMeter::default();
    short.push(0.0, -1.0);
    short.push(1.0, 1.0);
    assert_eq!(short.period_s(), None, "one crossing is no period");
}

/// The exact period of the free swing from rest at θ₀: with p = 0,
/// ½ J(θ) θ̇² = m2 g l (cos θ − cos θ₀), J = m2 l² (m1 + m2 sin² θ)/(m1 + m2), and
/// sin(θ/2) = k sin φ (k = sin(θ₀/2)) gives T = 4 ∫₀^{π/2} √(J / (m2 g l)) / √(1 − k² sin² φ) dφ,
/// a smooth integrand: Simpson's rule with 2000 panels is exact to ~1e-13.
fn exact_period(p: &Parameters, theta0: f64) -> f64 {
    let k = (0.5 * theta0).sin();
    let f = |phi: f64| {
        let theta = 2.0 * (k * phi.sin()).asin();
        let j = p.m2 * p.l * p.l * (p.m1 + p.m2 * theta.sin().powi(2)) / (p.m1 + p.m2);
        (j / (p.m2 * p.g * p.l)).sqrt() / (1.0 - (k * phi.sin()).powi(2)).sqrt()
    };
    let n = 2000;
    let h = 0.5 * PI / n as f64;
    let sum: f64 = (0..=n)
        .map(|i| {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(i as f64 * h)
        })
        .sum();
    4.0 * sum * h / 3.0
}

#[test]
fn the_amplitude_demo_periods_match_the_exact_period_integral_and_grow_with_theta0() {
    let config = free_swing(0.0);
    let mut last_period = 0.0;
    for theta0 in AMPLITUDE_DEMO_THETA0_RAD {
        let row = AmplitudeRow::of(&config, theta0).unwrap();
        let period = row.period_s.unwrap();
        let exact = exact_period(&config.params, theta0);
        // Linear interpolation of the crossings at Δt = 1 ms plus RK4: ~1e-7 relative.
        assert!(
            (period / exact - 1.0).abs() < 1e-6,
            "θ₀ = {theta0}: {period} vs {exact}"
        );
        assert!(period > last_period);
        last_period = period;
        let linear = row.linear_period_s.unwrap();
        assert!((linear - 1.2441).abs() < 1e-4, "{linear}");
    }
    let small = AmplitudeRow::of(&config, AMPLITUDE_DEMO_THETA0_RAD[0]).unwrap();
    let large = AmplitudeRow::of(&config, AMPLITUDE_DEMO_THETA0_RAD[3]).unwrap();
    let stretch = |row: &AmplitudeRow| row.period_s.unwrap() / row.linear_period_s.unwrap();
    // The stretch is ~0.14 θ₀² for these masses (the cart's recoil roughly doubles the
    // simple pendulum's θ₀²/16): 1e-3 at 5°, nearly 30 % at 90°.
    assert!(stretch(&small) < 1.002);
    assert!(stretch(&large) > 1.1);
    assert!(large.difference.max_dtheta_rad > 100.0 * small.difference.max_dtheta_rad);
}
