//! The stroboscopic section: states at multiples of the forcing period.

use cart_pendulum::{Config, Forcing, Integrator, Sample, Stroboscope};

fn section(config: &Config) -> Vec<Sample> {
    let mut strobe = Stroboscope::new(config).unwrap();
    let mut points = Vec::new();
    for sample in config.trajectory().unwrap() {
        strobe.push(sample, |p| points.push(p));
    }
    points
}

#[test]
fn on_a_grid_that_contains_the_strobe_times_the_section_is_those_samples() {
    // ν = 0.5 Hz, Δt = 1 ms: every 2000th sample is a strobe time.
    let config = Config::default();
    let points = section(&config);
    let samples: Vec<_> = config.trajectory().unwrap().collect();
    assert_eq!(points.len(), 11, "t = 0, 2, …, 20 s");
    for (k, p) in points.iter().enumerate() {
        assert_eq!(p.t, k as f64 * 2.0);
        let s = samples[k * 2000].state.to_array();
        for (a, b) in p.state.to_array().iter().zip(s) {
            // Grid time i·Δt may miss k/ν by one ulp, then Hermite at s ≈ 0 or 1 is used.
            assert!((a - b).abs() < 1e-12, "k = {k}");
        }
    }
}

#[test]
fn between_samples_the_hermite_fill_in_matches_a_run_whose_grid_hits_the_strobe_times() {
    // ν = 0.3 Hz: 1/ν = 3.333… s is no multiple of 1 ms. A second run with Δt = 1/(900 Hz)
    // lands on every strobe time (3000 steps per period).
    let config = Config {
        forcing: Forcing {
            frequency: 0.3,
            ..Config::default().forcing
        },
        duration: 20.0,
        ..Config::default()
    };
    let points = section(&config);
    let fine = Config {
        dt: 1.0 / 900.0,
        ..config
    };
    let fine_samples: Vec<_> = fine.trajectory().unwrap().collect();
    assert_eq!(points.len(), 7, "t = 0, 3.33, …, 20 s");
    for (k, p) in points.iter().enumerate() {
        let reference = fine_samples[k * 3000];
        assert!((reference.t - p.t).abs() < 1e-9);
        // Hermite's O(Δt⁴) at 1 ms plus the two RK4 runs' O(Δt⁴) difference: ~1e-10.
        for (a, b) in p.state.to_array().iter().zip(reference.state.to_array()) {
            assert!((a - b).abs() < 1e-8, "k = {k}: {a} vs {b}");
        }
    }
}

#[test]
fn a_damped_forced_pendulum_settles_onto_one_point_of_the_section() {
    let mut config = Config {
        duration: 200.0,
        integrator: Integrator::Rk4,
        dt: 2e-3,
        ..Config::default()
    };
    config.params.b_cart = 1.0;
    config.params.b_pivot = 0.05;
    config.forcing.amplitude = 0.5;
    let points = section(&config);
    let late = &points[points.len() - 10..];
    for p in late {
        for (a, b) in p.state.to_array().iter().zip(late[0].state.to_array()) {
            assert!((a - b).abs() < 1e-6, "t = {}: {a} vs {b}", p.t);
        }
    }
    // And it did move: the section's first points are not the settled one.
    assert!((points[1].state.q.y - late[0].state.q.y).abs() > 1e-3);
}

#[test]
fn without_a_forcing_frequency_there_is_no_section() {
    let config = Config {
        forcing: Forcing::ZERO,
        ..Config::default()
    };
    assert!(Stroboscope::new(&config).is_none());
    assert_eq!(
        Stroboscope::new(&Config::default()).unwrap().period_s(),
        2.0
    );
}
