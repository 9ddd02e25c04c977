//! Sweeps: the grid's cells are the configs they claim to be, the measures are the single
//! run's (reversals by the same count), reversal maps agree with a tight adaptive integrator
//! away from borderline cells, and a lightly damped frequency sweep peaks at the linear
//! natural frequency.

use cart_pendulum::{
    count_direction_reversals, experiment, measure_run, Axis, Config, Forcing, Grid, Integrator,
    Measure, Measures, MeasuresReducer, Parameters, Sample, State, SweepError, FIELDS,
    MAX_AXIS_COUNT,
};
use proptest::prelude::*;
use std::f64::consts::{PI, TAU};

/// Experiment 2's set-up (f = 2 sin πt, from rest, 20 s at Δt = 1 ms) under RK4.
fn experiment_2_rk4() -> Config {
    Config {
        integrator: Integrator::Rk4,
        ..experiment(2).unwrap().config
    }
}

/// The test grid: 16 amplitudes 0–4 N across, 16 phases 0–2π rad up.
fn amplitude_phase_grid(base: Config) -> Grid {
    Grid::new(
        base,
        &[
            Axis::new("amplitude", 0.0, 4.0, 16.0).unwrap(),
            Axis::new("phase", 0.0, TAU, 16.0).unwrap(),
        ],
    )
    .unwrap()
}

fn reversals_of(config: &Config) -> usize {
    count_direction_reversals(config.trajectory().unwrap().map(|s| s.state.qdot.x))
}

#[test]
fn every_cell_of_a_16x16_amplitude_phase_sweep_counts_the_reversals_its_own_single_run_counts() {
    let grid = amplitude_phase_grid(experiment_2_rk4());
    assert_eq!(grid.cell_count(), 256);
    for k in 0..grid.cell_count() {
        let [amplitude, phase] = grid.cell_values(k);
        // The cell's run written out by hand, not through the grid's accessors.
        let single = Config {
            forcing: Forcing {
                amplitude,
                phase,
                ..experiment_2_rk4().forcing
            },
            ..experiment_2_rk4()
        };
        let measures = grid.run_cell(k).unwrap();
        assert_eq!(
            measures.reversals,
            reversals_of(&single),
            "cell {k}: A = {amplitude} N, φ = {phase} rad"
        );
        // Every other measure too, to the bit (NaN included: no extremum at A = 0).
        let bits = |m: Measures| m.to_array().map(f64::to_bits);
        assert_eq!(
            bits(measures),
            bits(measure_run(&single).unwrap()),
            "cell {k}"
        );
    }
}

#[test]
fn away_from_borderline_cells_the_reversal_map_under_rk4_matches_tight_dormand_prince() {
    let rk4 = amplitude_phase_grid(experiment_2_rk4());
    let dopri = amplitude_phase_grid(Config {
        // Default tolerances, rtol = atol = 1e-12: tighter than the 1e-10.
        integrator: Integrator::Dopri5,
        ..experiment_2_rk4()
    });
    let (mut borderline, mut counts) = (0, Vec::new());
    for k in 0..rk4.cell_count() {
        let a = rk4.run_cell(k).unwrap();
        let b = dopri.run_cell(k).unwrap();
        counts.push(a.reversals);
        if a.is_borderline() || b.is_borderline() {
            borderline += 1;
            continue;
        }
        assert_eq!(
            a.reversals,
            b.reversals,
            "cell {k}: {:?}",
            rk4.cell_values(k)
        );
    }
    // The comparison must have covered most of the map, and the map must have structure:
    // the report's never-reversing and often-reversing regimes both appear in it.
    assert!(borderline < 16, "{borderline} borderline cells");
    assert!(counts.contains(&0), "{counts:?}");
    assert!(counts.iter().any(|&n| n >= 19), "{counts:?}");
}

#[test]
fn experiment_2_comes_within_a_millimetre_per_second_of_reversing_near_ten_seconds() {
    let config = experiment_2_rk4();
    let measures = measure_run(&config).unwrap();
    assert_eq!(measures.reversals, 0);
    assert!(
        (8.5e-4..9.5e-4).contains(&measures.closest_approach_mps),
        "{measures:?}"
    );
    // Where it happens, found on the samples independently of the reducer: the sampled
    // minimum sits within ẍ̇ Δt²/8 (~1e-8 m/s here) above the parabola's vertex.
    let samples: Vec<Sample> = config.trajectory().unwrap().collect();
    let (nearest_mps, at_s) = samples
        .windows(3)
        .filter(|w| w[1].t > 1.0)
        .filter(|w| {
            let v = w.iter().map(|s| s.state.qdot.x).collect::<Vec<_>>();
            (v[1] - v[0]) * (v[2] - v[1]) < 0.0
        })
        .map(|w| (w[1].state.qdot.x.abs(), w[1].t))
        .fold(
            (f64::INFINITY, 0.0),
            |best, c| if c.0 < best.0 { c } else { best },
        );
    assert!((9.5..10.5).contains(&at_s), "nearest at t = {at_s} s");
    let excess = nearest_mps - measures.closest_approach_mps;
    assert!(
        (0.0..1e-7).contains(&excess),
        "sampled {nearest_mps} vs {measures:?}"
    );
}

#[test]
fn experiment_3_reverses_19_times_in_the_sweeps_count() {
    let config = Config {
        integrator: Integrator::Rk4,
        ..experiment(3).unwrap().config
    };
    assert_eq!(measure_run(&config).unwrap().reversals, 19);
}

/// Feeds the reducer `x(t)`, `θ(t)`, `ẋ(t)` on the grid `t = i Δt` up to `duration_s`.
fn reduce(
    duration_s: f64,
    dt_s: f64,
    x: impl Fn(f64) -> f64,
    theta: impl Fn(f64) -> f64,
    xdot: impl Fn(f64) -> f64,
) -> Measures {
    let mut reducer = MeasuresReducer::new(duration_s);
    let steps = (duration_s / dt_s).round() as usize;
    for i in 0..=steps {
        let t = i as f64 * dt_s;
        reducer.push(&Sample {
            t,
            state: State::new(x(t), theta(t), xdot(t), 0.0),
        });
    }
    reducer.finish(false)
}

#[test]
fn the_reducer_finds_a_velocity_minimum_between_samples_and_the_last_quarters_half_peak_to_peak() {
    // ẋ = 1.001 + sin t dips to 1e-3 at t = 3π/2 + 2πn: between samples at Δt = 0.1 s,
    // where the samples alone miss the vertex by up to Δt²/8 = 1.25e-3. The parabola
    // through three samples of a sine errs by O(Δt³) = 1e-3 · 1/6 … of that: < 1e-4.
    // The x and θ transients (a decaying offset) are gone by the last quarter.
    let m = reduce(
        40.0,
        0.1,
        |t| 3.0 + 2.0 * (1.7 * t).sin() + 5.0 * (-t).exp(),
        |t| 0.25 * (2.3 * t).cos(),
        |t| 1.001 + t.sin(),
    );
    assert_eq!(m.reversals, 0);
    assert!((m.closest_approach_mps - 1e-3).abs() < 1e-4, "{m:?}");
    // Over 10 s the sampled peaks of a 1.7 rad/s sine fall within (1.7 Δt)²/8 of ±2.
    assert!((m.x_amplitude_m - 2.0).abs() < 2.0 * 0.0037, "{m:?}");
    assert!((m.theta_amplitude_rad - 0.25).abs() < 0.25 * 0.007, "{m:?}");
    assert!((m.max_abs_theta_rad - 0.25).abs() < 1e-12, "{m:?}");
    assert_eq!(
        m.x_end_m,
        3.0 + 2.0 * (1.7f64 * 40.0).sin() + 5.0 * (-40f64).exp()
    );
}

#[test]
fn extrema_in_the_first_second_do_not_count_as_closest_approach() {
    // ẋ = cos(2π t): extrema at t = 0.5 (−1) and 1.0 (+1) only within the first second, then
    // 1.5, 2, … all of |ẋ| = 1; the start, where ẋ changes fastest, would give 0 otherwise.
    let m = reduce(3.0, 0.01, |_| 0.0, |_| 0.0, |t| (TAU * t).cos());
    assert!((m.closest_approach_mps - 1.0).abs() < 1e-3, "{m:?}");
    assert_eq!(m.reversals, 6);
    // A cart at rest has no extremum at all.
    let rest = reduce(3.0, 0.01, |_| 0.0, |_| 0.0, |_| 0.0);
    assert!(rest.closest_approach_mps.is_nan() && rest.reversals == 0);
    assert!(!rest.is_borderline());
}

#[test]
fn grid_values_include_both_ends_and_the_last_axis_varies_fastest() {
    let grid = Grid::new(
        Config::default(),
        &[
            Axis::new("m1", 1.0, 2.0, 3.0).unwrap(),
            Axis::new("theta0", -0.3, 0.1, 2.0).unwrap(),
        ],
    )
    .unwrap();
    let values: Vec<[f64; 2]> = (0..grid.cell_count())
        .map(|k| grid.cell_values(k))
        .collect();
    assert_eq!(
        values,
        [
            [1.0, -0.3],
            [1.0, 0.1],
            [1.5, -0.3],
            [1.5, 0.1],
            [2.0, -0.3],
            [2.0, 0.1]
        ]
    );
    let c = grid.cell_config(3);
    assert_eq!((c.params.m1, c.initial.q.y), (1.5, 0.1));
    assert_eq!(
        Config {
            params: Parameters {
                m1: 1.0,
                ..c.params
            },
            initial: Config::default().initial,
            ..c
        },
        Config::default()
    );
    // One value is the start; an axis from high to low runs downward.
    let single = Axis::new("frequency", 0.7, 3.0, 1.0).unwrap();
    assert_eq!(single.value(0), 0.7);
    let down = Axis::new("phase", PI, -PI, 5.0).unwrap();
    assert_eq!(
        (down.value(0), down.value(2), down.value(4)),
        (PI, 0.0, -PI)
    );
}

#[test]
fn every_numeric_field_of_the_table_can_be_swept_and_lands_in_its_own_field() {
    for f in FIELDS {
        let Some(n) = f.number() else {
            assert!(matches!(
                Axis::new(f.name, 0.0, 1.0, 2.0),
                Err(SweepError::NotNumeric { .. })
            ));
            continue;
        };
        // From the default to the midpoint of the allowed range, or double the default for
        // the fields whose range is wide but whose sample count is not (Δt, duration).
        let stop = match f.name {
            "dt" | "duration" => 2.0 * n.default,
            _ => 0.5 * (n.range.min + n.range.max),
        };
        let grid = Grid::new(
            Config::default(),
            &[Axis::new(f.name, n.default, stop, 2.0).unwrap()],
        )
        .unwrap_or_else(|e| panic!("{}: {e}", f.name));
        let got = (n.get)(&grid.cell_config(1));
        assert_eq!(got, stop, "{}", f.name);
        assert_eq!((n.get)(&grid.cell_config(0)), n.default, "{}", f.name);
    }
}

#[test]
fn bad_axes_and_grids_are_refused_with_the_field_and_its_range() {
    let message = |r: Result<Axis, SweepError>| r.unwrap_err().to_string();
    assert!(message(Axis::new("mass", 0.0, 1.0, 2.0))
        .starts_with("unknown field; sweepable fields are m1, m2, l, g,"));
    assert!(!message(Axis::new("mass", 0.0, 1.0, 2.0)).contains("waveform"));
    assert!(message(Axis::new("waveform", 0.0, 1.0, 2.0)).starts_with("waveform is chosen by name"));
    for count in [0.0, -1.0, 2.5, (MAX_AXIS_COUNT + 1) as f64, f64::NAN] {
        assert_eq!(
            message(Axis::new("phase", 0.0, 1.0, count)),
            format!("phase: count = {count} is out of range: allowed is a whole number 1 ≤ count ≤ 4096")
        );
    }
    assert_eq!(
        Axis::new("phase", 0.0, 1.0, MAX_AXIS_COUNT as f64)
            .unwrap()
            .count(),
        4096
    );
    assert_eq!(
        message(Axis::new("m1", 0.0, 2.0, 3.0)),
        "m1 (cart mass) = 0 is out of range: allowed is 0 < m1 ≤ 1000 kg"
    );
    assert_eq!(
        message(Axis::new("m1", 1.0, f64::NAN, 3.0)),
        "m1 (cart mass) = NaN is out of range: allowed is 0 < m1 ≤ 1000 kg"
    );
    let a = Axis::new("m1", 1.0, 2.0, 2.0).unwrap();
    let b = Axis::new("m2", 1.0, 2.0, 2.0).unwrap();
    let grid = |axes: &[Axis]| Grid::new(Config::default(), axes).unwrap_err();
    assert_eq!(grid(&[]), SweepError::AxisCount { axes: 0 });
    assert_eq!(
        grid(&[a, b, a]).to_string(),
        "3 axes given: a sweep has 1 or 2 (one per swept field)"
    );
    assert_eq!(grid(&[a, a]).field(), Some("m1"));
    // Δt = 1e-5 s over 20 s is 2 000 001 samples: only the grid's corner shows it.
    let dt = Axis::new("dt", 1e-3, 1e-5, 3.0).unwrap();
    let e = Grid::new(Config::default(), &[a, dt]).unwrap_err();
    assert_eq!(e.field(), Some("duration"));
    assert!(
        e.to_string().starts_with(
            "a corner of the grid is not a valid set-up: duration / dt gives 2000001 samples"
        ),
        "{e}"
    );
    assert_eq!("reversals".parse::<Measure>(), Ok(Measure::Reversals));
    assert_eq!(
        "reversal".parse::<Measure>().unwrap_err().to_string(),
        "unknown measure; expected one of reversals, closest_approach, max_abs_theta, x_end, x_amplitude, theta_amplitude, diverged"
    );
}

#[test]
fn a_diverging_cell_reports_diverged_and_the_measures_of_its_good_samples() {
    // The report's Euler at Δt = 0.1 s on a 10 cm rod (period ~0.6 s) blows up.
    let config = Config {
        integrator: Integrator::SeedEuler,
        dt: 0.1,
        duration: 600.0,
        params: Parameters {
            l: 0.1,
            ..Parameters::default()
        },
        ..Config::default()
    };
    let trajectory_diverges = {
        let mut t = config.trajectory().unwrap();
        t.by_ref().for_each(drop);
        t.diverged_at().is_some()
    };
    let m = measure_run(&config).unwrap();
    assert_eq!(m.diverged, trajectory_diverges);
    assert!(m.diverged, "{m:?}");
    assert_eq!(m.get(Measure::Diverged), 1.0);
    assert!(m.x_end_m.is_finite());
}

proptest! {
    #[test]
    fn axis_values_run_from_start_to_stop_exactly_without_stepping_outside_them(
        start in -6.0f64..6.0,
        stop in prop_oneof![Just(f64::NAN), -6.0f64..6.0],
        count in 1usize..4097,
        pick in 0.0f64..1.0,
    ) {
        // NaN stands for "stop = start": a constant axis, where rounding would otherwise
        // give values an ulp beside the one value.
        let stop = if stop.is_nan() { start } else { stop };
        let axis = Axis::new("phase", start, stop, count as f64).unwrap();
        let (low, high) = (start.min(stop), start.max(stop));
        prop_assert_eq!(axis.value(0), start);
        if count > 1 {
            prop_assert_eq!(axis.value(count - 1), stop);
        }
        let i = ((count - 1) as f64 * pick) as usize;
        let v = axis.value(i);
        prop_assert!((low..=high).contains(&v), "value({}) = {} outside [{}, {}]", i, v, low, high);
        if i + 1 < count {
            // Monotone from start towards stop.
            prop_assert!((axis.value(i + 1) - v) * (stop - start) >= 0.0);
        }
    }
}

#[test]
fn a_constant_axis_at_the_top_of_a_fields_range_runs_every_cell() {
    // m1 = 1000 kg is the range's top; without the clamp, middle cells came out an ulp above
    // it and were refused halfway through the sweep.
    let grid = Grid::new(
        Config {
            duration: 0.01,
            ..Config::default()
        },
        &[Axis::new("m1", 1000.0, 1000.0, 64.0).unwrap()],
    )
    .unwrap();
    for k in 0..grid.cell_count() {
        assert_eq!(grid.cell_values(k)[0], 1000.0);
        assert!(grid.run_cell(k).is_ok(), "cell {k}");
    }
}

/// Short runs of random valid set-ups under every integrator, diverging ones included.
fn random_config() -> impl Strategy<Value = Config> {
    (
        (0.1f64..5.0, 0.05f64..5.0, 0.1f64..2.0),
        (0.0f64..10.0, 0.0f64..3.0, -PI..PI, -PI..PI),
        (0usize..4, 1e-3f64..0.05),
    )
        .prop_map(
            |((m1, m2, l), (amplitude, frequency, phase, theta0), (i, dt))| Config {
                params: Parameters {
                    m1,
                    m2,
                    l,
                    ..Parameters::default()
                },
                forcing: Forcing {
                    amplitude,
                    frequency,
                    phase,
                    ..Forcing::default()
                },
                initial: State::new(0.0, theta0, 0.0, 0.0),
                integrator: Integrator::ALL[i],
                dt,
                duration: 3.0,
                ..Config::default()
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn the_reducer_agrees_with_the_runs_own_samples_on_random_set_ups(config in random_config()) {
        let mut trajectory = config.trajectory().unwrap();
        let samples: Vec<Sample> = trajectory.by_ref().collect();
        let m = measure_run(&config).unwrap();
        let xdot = samples.iter().map(|s| s.state.qdot.x);
        prop_assert_eq!(m.reversals, count_direction_reversals(xdot));
        prop_assert_eq!(m.diverged, trajectory.diverged_at().is_some());
        let max_theta = samples.iter().map(|s| s.state.q.y.abs()).fold(0.0, f64::max);
        prop_assert_eq!(m.max_abs_theta_rad, max_theta);
        prop_assert_eq!(m.x_end_m, samples.last().unwrap().state.q.x);
        let last_quarter = samples.iter().filter(|s| s.t >= 0.75 * config.duration);
        let (lo, hi) = last_quarter.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.state.q.x), hi.max(s.state.q.x))
        });
        if lo <= hi {
            prop_assert_eq!(m.x_amplitude_m, 0.5 * (hi - lo));
        } else {
            prop_assert!(m.diverged && m.x_amplitude_m.is_nan());
        }
        prop_assert!(m.closest_approach_mps.is_nan() || m.closest_approach_mps >= 0.0);
    }
}
