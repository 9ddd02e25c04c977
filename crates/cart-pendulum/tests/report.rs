//! The report's claims about its four experiments, as numbers.

use cart_pendulum::{count_direction_reversals, experiment, Config, Integrator, Sample};

fn run(number: u8, integrator: Integrator) -> Vec<Sample> {
    let config = Config {
        integrator,
        ..experiment(number).unwrap().config
    };
    config.trajectory().unwrap().collect()
}

fn reversals(samples: &[Sample]) -> usize {
    count_direction_reversals(samples.iter().map(|s| s.state.qdot.x))
}

#[test]
fn experiment_2_cart_never_reverses_under_an_accurate_integrator() {
    for integrator in [Integrator::Rk4, Integrator::Dopri5] {
        let samples = run(2, integrator);
        assert_eq!(reversals(&samples), 0, "{integrator}");
        // Its slowest moment after the start from rest: ẋ ≈ 9e-4 m/s near t ≈ 10.01 s (a
        // near miss, not a reversal).
        let slowest = samples
            .iter()
            .filter(|s| s.t > 1.0)
            .min_by(|a, b| a.state.qdot.x.abs().total_cmp(&b.state.qdot.x.abs()))
            .unwrap();
        assert!(
            (slowest.t - 10.01).abs() < 0.01,
            "slowest at t = {}",
            slowest.t
        );
        assert!(
            (5e-4..1.5e-3).contains(&slowest.state.qdot.x),
            "ẋ = {}",
            slowest.state.qdot.x
        );
        assert!(samples.last().unwrap().state.q.x > 5.0);
    }
}

#[test]
fn experiment_2_under_the_reports_euler_shows_three_tiny_reversals() {
    assert_eq!(reversals(&run(2, Integrator::SeedEuler)), 3);
}

#[test]
fn experiment_3_cosine_forcing_reverses_nineteen_times() {
    for integrator in [Integrator::Rk4, Integrator::Dopri5, Integrator::SeedEuler] {
        assert_eq!(reversals(&run(3, integrator)), 19, "{integrator}");
    }
}

#[test]
fn experiment_4_heavier_bob_at_minus_60_degrees_reverses_again() {
    // 31 in scipy's reference (tests/reference/scipy_reversals.csv).
    assert_eq!(reversals(&run(4, Integrator::Rk4)), 31);
}

#[test]
fn experiment_1_without_force_both_cart_and_pendulum_oscillate() {
    let samples = run(1, Integrator::Rk4);
    // 28 in scipy's reference (tests/reference/scipy_reversals.csv).
    assert_eq!(reversals(&samples), 28);
    let angle_reversals = count_direction_reversals(samples.iter().map(|s| s.state.qdot.y));
    assert!(angle_reversals >= 10);
    // Momentum is zero, so the centre of mass stays put: the cart stays near its start.
    assert!(samples.iter().all(|s| s.state.q.x.abs() < 0.2));
}

#[test]
fn presets_carry_the_spec_table_values() {
    let deg60 = 60f64.to_radians();
    let table = [
        (1, 0.0, "sin", -deg60, 0.3),
        (2, 2.0, "sin", 0.0, 0.3),
        (3, 2.0, "cos", 0.0, 0.3),
        (4, 2.0, "sin", -deg60, 1.0),
    ];
    for (n, amplitude, waveform, theta0, m2) in table {
        let e = experiment(n).unwrap();
        assert_eq!(e.figure, n + 4);
        let c = e.config;
        assert_eq!(c.forcing.amplitude, amplitude);
        if amplitude > 0.0 {
            assert_eq!(c.forcing.frequency, 0.5);
            assert_eq!(c.forcing.waveform.name(), waveform);
        }
        assert!((c.initial.q.y - theta0).abs() < 1e-15);
        assert_eq!(
            (c.params.m1, c.params.m2, c.params.l, c.params.g),
            (1.0, m2, 0.5, 9.81)
        );
        assert_eq!((c.dt, c.duration), (1e-3, 20.0));
    }
    assert!(experiment(0).is_none() && experiment(5).is_none());
}

#[test]
fn forcing_of_experiment_2_is_the_reports_two_sin_pi_t_to_the_bit() {
    let f = experiment(2).unwrap().config.forcing;
    for i in 0..2000 {
        let t = i as f64 * 0.01;
        assert_eq!(f.force_n(t), 2.0 * libm::sin(std::f64::consts::PI * t));
    }
}

#[test]
fn cos_forcing_and_a_nonzero_phase_follow_the_closed_form_at_many_times() {
    use cart_pendulum::{Forcing, Waveform};
    use std::f64::consts::PI;
    for (waveform, phase_rad) in [
        (Waveform::Cos, 0.0),
        (Waveform::Sin, PI / 3.0),
        (Waveform::Cos, -1.2),
    ] {
        let f = Forcing {
            amplitude: 1.5,
            frequency: 0.8,
            phase: phase_rad,
            waveform,
        };
        for i in 0..400 {
            let t = i as f64 * 0.0173;
            let angle = 2.0 * PI * 0.8 * t + phase_rad;
            let expected = match waveform {
                Waveform::Sin => 1.5 * angle.sin(),
                Waveform::Cos => 1.5 * angle.cos(),
            };
            assert!(
                (f.force_n(t) - expected).abs() < 1e-14,
                "{waveform:?} φ = {phase_rad} at t = {t}"
            );
        }
        // The cosine is the sine a quarter period later.
        let sine = Forcing {
            waveform: Waveform::Sin,
            phase: phase_rad + PI / 2.0,
            ..f
        };
        if waveform == Waveform::Cos {
            assert!((f.force_n(0.37) - sine.force_n(0.37)).abs() < 1e-14);
        }
    }
}
