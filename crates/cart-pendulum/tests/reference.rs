//! Agreement with references made by other tools (tests/reference/, with the scripts that
//! made them): scipy's DOP853 at rtol 1e-12 for the accurate integrators, and the report's
//! own MATLAB listing run in GNU Octave for the faithful mode.

use cart_pendulum::{count_direction_reversals, experiment, Config, Integrator, Sample};

/// Rows of a committed reference CSV (header skipped), parsed as numbers.
fn reference(name: &str) -> Vec<Vec<f64>> {
    let path = format!(
        "{}/../../tests/reference/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .skip(1)
        .map(|line| line.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

fn run(number: u8, integrator: Integrator) -> Vec<Sample> {
    let config = Config {
        integrator,
        ..experiment(number).unwrap().config
    };
    config.trajectory().unwrap().collect()
}

/// The sample at time `t` on the 1 ms grid.
fn at(samples: &[Sample], t: f64) -> [f64; 4] {
    samples[(t * 1000.0).round() as usize].state.to_array()
}

#[test]
fn reversal_counts_and_experiment_2s_near_miss_match_scipys_dop853_under_rk4_and_dopri5() {
    for row in reference("scipy_reversals.csv") {
        let (n, count, slowest_t, slowest_xdot) = (row[0] as u8, row[1] as usize, row[2], row[3]);
        for integrator in [Integrator::Rk4, Integrator::Dopri5] {
            let samples = run(n, integrator);
            let ours = count_direction_reversals(samples.iter().map(|s| s.state.qdot.x));
            assert_eq!(ours, count, "experiment {n} under {integrator}");
            if n == 2 {
                let slowest = samples
                    .iter()
                    .filter(|s| s.t > 1.0)
                    .min_by(|a, b| a.state.qdot.x.abs().total_cmp(&b.state.qdot.x.abs()))
                    .unwrap();
                assert_eq!(slowest.t, slowest_t);
                assert!(
                    (slowest.state.qdot.x - slowest_xdot).abs() < 1e-9,
                    "{slowest:?}"
                );
            }
        }
    }
}

#[test]
fn rk4_trajectories_match_scipys_dop853_within_rk4s_error_at_1_ms() {
    // RK4's global error: (ω Δt)⁴ ω T with ω ≈ 5–8 rad/s, T = 20 s: below ~1e-6 of the scale.
    for row in reference("scipy_experiments.csv") {
        let (n, t) = (row[0] as u8, row[1]);
        let ours = at(&run(n, Integrator::Rk4), t);
        for (k, (a, b)) in ours.iter().zip(&row[2..6]).enumerate() {
            assert!(
                (a - b).abs() <= 1e-6 * (1.0 + b.abs()),
                "experiment {n}, t = {t}, component {k}: {a} vs scipy {b}"
            );
        }
    }
}

#[test]
fn the_faithful_mode_matches_the_reports_listing_run_in_octave_to_1e_9() {
    // Octave steps with t(i+1) − t(i) from 0:0.001:20 (varying by ulps) and solves M with LU;
    // the library uses a constant Δt and Cramer's rule. Both differences are rounding.
    let mut checked = 0;
    for n in 1..=4u8 {
        let samples = run(n, Integrator::SeedEuler);
        for row in reference("report_listing_octave.csv")
            .iter()
            .filter(|r| r[0] as u8 == n)
        {
            let ours = at(&samples, row[1]);
            for (k, (a, b)) in ours.iter().zip(&row[2..6]).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                    "experiment {n}, t = {}, component {k}: {a} vs Octave {b}",
                    row[1]
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 4 * 201);
}

#[test]
fn the_faithful_modes_reversal_counts_match_the_reports_listing_in_octave() {
    // 27, 3, 19 and 30: the report's Euler differs from the accurate 28, 0, 19 and 31.
    for row in reference("report_listing_reversals.csv") {
        let n = row[0] as u8;
        let samples = run(n, Integrator::SeedEuler);
        let ours = count_direction_reversals(samples.iter().map(|s| s.state.qdot.x));
        assert_eq!(ours, row[1] as usize, "experiment {n}");
    }
}
