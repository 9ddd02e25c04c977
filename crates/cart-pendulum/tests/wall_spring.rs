//! The wall spring (`k_spring`): its small oscillations are the linear theory's normal
//! modes, it stores ½ k x² of potential energy, and RK4 conserves the total with it.

use cart_pendulum::{CartPendulum, Config, EnergyLedger, Forcing, Integrator, Parameters, State};
use std::f64::consts::PI;

const K_SPRING: f64 = 20.0;

fn spring_params() -> Parameters {
    Parameters {
        k_spring: K_SPRING,
        ..Parameters::default()
    }
}

/// The normal modes of the linearised system about x = 0, θ = 0: the roots ω² of
/// det(K − ω² M₀) = 0 with K = diag(k, m₂ g l) and M₀ = M(θ = 0), and each mode's shape
/// `[x, θ]`, from the closed-form quadratic (no library in the loop).
fn normal_modes(p: &Parameters) -> [(f64, [f64; 2]); 2] {
    let (m11, m12, m22) = (p.m1 + p.m2, p.m2 * p.l, p.m2 * p.l * p.l);
    let (k11, k22) = (p.k_spring, p.m2 * p.g * p.l);
    let a = m11 * m22 - m12 * m12;
    let b = -(k11 * m22 + k22 * m11);
    let c = k11 * k22;
    let root = (b * b - 4.0 * a * c).sqrt();
    [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)].map(|w2| {
        // First row of (K − ω² M₀) v = 0.
        (w2.sqrt(), [w2 * m12, k11 - w2 * m11])
    })
}

/// The mean period (s) of `signal` between its first and last upward zero crossings,
/// located by linear interpolation (exact to O(Δt³) where a sine crosses zero).
fn mean_period(times: &[f64], signal: &[f64]) -> f64 {
    let crossings: Vec<f64> = (1..signal.len())
        .filter(|&i| signal[i - 1] < 0.0 && signal[i] >= 0.0)
        .map(|i| {
            let (a, b) = (signal[i - 1], signal[i]);
            times[i - 1] + (times[i] - times[i - 1]) * (-a / (b - a))
        })
        .collect();
    assert!(crossings.len() >= 10, "{} crossings", crossings.len());
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

#[test]
fn released_in_a_normal_mode_the_cart_and_bob_swing_at_that_modes_linear_frequency() {
    let params = spring_params();
    for (omega, shape) in normal_modes(&params) {
        // 1e-4 of amplitude: the nonlinear frequency shift (~amplitude²) is ~1e-8.
        let scale = 1e-4 / shape[0].abs().max(shape[1].abs());
        let config = Config {
            params,
            forcing: Forcing::ZERO,
            initial: State::new(scale * shape[0], scale * shape[1], 0.0, 0.0),
            integrator: Integrator::Rk4,
            dt: 1e-3,
            duration: 30.0,
            ..Config::default()
        };
        let samples: Vec<_> = config.trajectory().unwrap().collect();
        let times: Vec<f64> = samples.iter().map(|s| s.t).collect();
        // The larger component; in a pure mode both cross zero together.
        let signal: Vec<f64> = samples
            .iter()
            .map(|s| {
                if shape[0].abs() > shape[1].abs() {
                    s.state.q.x
                } else {
                    s.state.q.y
                }
            })
            .collect();
        let measured = mean_period(&times, &signal);
        let expected = 2.0 * PI / omega;
        assert!(
            (measured / expected - 1.0).abs() < 1e-6,
            "mode ω = {omega} rad/s: period {measured} s vs {expected} s"
        );
    }
}

#[test]
fn without_the_spring_the_closed_form_modes_are_the_free_cart_and_specs_pendulum() {
    // Sanity of the closed form against docs/physics.md's spring-less result: with k = 0 the roots
    // are ω² = 0 (the free cart) and g (m₁ + m₂)/(m₁ l).
    let free = Parameters::default();
    let [(slow, _), (fast, _)] = normal_modes(&free);
    assert!(slow.abs() < 1e-12);
    let spec = (free.g * (free.m1 + free.m2) / (free.m1 * free.l)).sqrt();
    assert!((fast / spec - 1.0).abs() < 1e-12, "{fast} vs {spec}");
    // With the spring, both are oscillations and bracket the spring-less pendulum's.
    let [(slow, _), (fast, _)] = normal_modes(&spring_params());
    assert!(
        slow > 0.0 && slow < spec && fast > spec,
        "{slow} {spec} {fast}"
    );
}

#[test]
fn rk4_conserves_energy_with_the_spring_to_the_spring_less_tolerance() {
    let params = spring_params();
    let config = Config {
        params,
        forcing: Forcing::ZERO,
        initial: State::new(0.2, -PI / 3.0, 0.0, 0.0),
        integrator: Integrator::Rk4,
        dt: 1e-3,
        duration: 20.0,
        ..Config::default()
    };
    let model = CartPendulum::new(params).unwrap();
    let e0 = model.total_energy(&config.initial);
    let drift = config
        .trajectory()
        .unwrap()
        .map(|s| (model.total_energy(&s.state) - e0).abs() / e0)
        .fold(0.0, f64::max);
    // The same 5e-11 the spring-less experiment 1 is held to (integrators.rs).
    assert!(drift < 5e-11, "energy drift {drift:e}");
}

#[test]
fn the_spring_stores_half_k_x_squared_and_the_ledger_reports_its_share() {
    let model = CartPendulum::new(spring_params()).unwrap();
    let state = State::new(0.3, 0.0, 0.0, 0.0);
    assert_eq!(model.spring_energy(&state), 0.5 * K_SPRING * 0.09);
    assert_eq!(model.potential_energy(&state), model.spring_energy(&state));
    let row = EnergyLedger::new(model).push(0.0, &state, 0.0);
    assert_eq!(row.spring_j, 0.5 * K_SPRING * 0.09);
    assert_eq!(row.potential_j, row.spring_j);
    // The spring force enters G(q) on the cart's row: −k x pulls the cart to x = 0.
    let qddot = model.acceleration(&state, 0.0);
    assert!(qddot.x < 0.0);
    assert_eq!(model.gravity_vector(state.q).x, K_SPRING * 0.3);
}
