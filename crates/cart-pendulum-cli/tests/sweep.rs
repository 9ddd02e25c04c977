//! `cart-pendulum sweep` as a user runs it: a CSV row per cell in grid order with the
//! library's numbers to the bit, the same text whatever the thread count, and one-line
//! errors (exit 2, nothing on stdout) for every bad `--over`.

use cart_pendulum::{experiment, Axis, Config, Grid, Integrator, Measure};
use std::f64::consts::FRAC_PI_2;
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cart-pendulum"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout_of(args: &[&str]) -> String {
    let out = cli(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Not a terminal here, so no progress bar either.
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
    String::from_utf8(out.stdout).unwrap()
}

/// The header and the rows parsed back to numbers.
fn table(csv: &str) -> (String, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().to_owned();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn bits(row: &[f64]) -> Vec<u64> {
    row.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn a_two_axis_sweep_writes_every_cell_last_axis_fastest_with_the_librarys_measures_to_the_bit() {
    let csv = stdout_of(&[
        "sweep",
        "--preset",
        "2",
        "--duration",
        "4",
        "--over",
        "amplitude=0:4:3",
        "--over",
        "phase=0:1.5707963267948966:2",
    ]);
    let (header, rows) = table(&csv);
    assert_eq!(
        header,
        "amplitude,phase,reversals,closest_approach,max_abs_theta,x_end,x_amplitude,theta_amplitude,diverged"
    );
    // The CLI runs presets under RK4.
    let base = Config {
        integrator: Integrator::Rk4,
        duration: 4.0,
        ..experiment(2).unwrap().config
    };
    let grid = Grid::new(
        base,
        &[
            Axis::new("amplitude", 0.0, 4.0, 3.0).unwrap(),
            Axis::new("phase", 0.0, FRAC_PI_2, 2.0).unwrap(),
        ],
    )
    .unwrap();
    let values: Vec<[f64; 2]> = rows.iter().map(|r| [r[0], r[1]]).collect();
    assert_eq!(
        values,
        [
            [0.0, 0.0],
            [0.0, FRAC_PI_2],
            [2.0, 0.0],
            [2.0, FRAC_PI_2],
            [4.0, 0.0],
            [4.0, FRAC_PI_2]
        ]
    );
    for (k, row) in rows.iter().enumerate() {
        let measures = grid.run_cell(k).unwrap().to_array();
        assert_eq!(bits(&row[2..]), bits(&measures), "cell {k}");
    }
    // No force and no start angle: the cart never moves, so ẋ has no extremum.
    assert!(
        csv.lines()
            .nth(1)
            .unwrap()
            .starts_with("0,0,0,NaN,0,0,0,0,0"),
        "{csv}"
    );
}

#[test]
fn measure_picks_and_orders_the_columns_and_a_one_axis_sweep_has_one_value_column() {
    let csv = stdout_of(&[
        "sweep",
        "--duration",
        "2",
        "--over",
        "m2=0.1:0.5:5",
        "--measure",
        "x_end,reversals",
    ]);
    let (header, rows) = table(&csv);
    assert_eq!(header, "m2,x_end,reversals");
    // Both ends exactly, evenly spaced between (to rounding).
    let m2: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!((m2.len(), m2[0], m2[4]), (5, 0.1, 0.5));
    for (i, v) in m2.iter().enumerate() {
        assert!((v - (0.1 + 0.1 * i as f64)).abs() < 1e-15, "{m2:?}");
    }
    let grid = Grid::new(
        Config {
            duration: 2.0,
            ..Config::default()
        },
        &[Axis::new("m2", 0.1, 0.5, 5.0).unwrap()],
    )
    .unwrap();
    for (k, row) in rows.iter().enumerate() {
        let m = grid.run_cell(k).unwrap();
        assert_eq!(
            bits(&row[1..]),
            bits(&[m.get(Measure::XEnd), m.get(Measure::Reversals)])
        );
    }
}

#[test]
fn one_thread_and_two_threads_write_the_same_text() {
    let args = |threads| {
        vec![
            "sweep",
            "--duration",
            "3",
            "--threads",
            threads,
            "--over",
            "frequency=0.2:2:7",
            "--over",
            "theta0=-1:1:5",
        ]
    };
    assert_eq!(stdout_of(&args("1")), stdout_of(&args("2")));
}

#[test]
fn the_committed_fixture_the_wasm_test_reads_is_what_the_cli_writes_today() {
    // crates/cart-pendulum-lab/tests/sweep.rs builds the same CSV from the JS sweep with
    // JavaScript's String(x); this file ties both to one text.
    let csv = stdout_of(&[
        "sweep",
        "--duration",
        "5",
        "--theta0",
        "1e-9",
        "--over",
        "amplitude=0:3:4",
        "--over",
        "phase=-3.141592653589793:3.141592653589793:4",
    ]);
    let fixture = include_str!("../../cart-pendulum-lab/tests/data/sweep_amplitude_phase.csv");
    assert_eq!(csv, fixture);
    // The fixture exercises the number forms where Rust's `{}` and JS's String(x) differ.
    assert!(fixture.contains("e-10,") && fixture.contains(",-3.141592653589793,"));
}

#[test]
fn every_bad_over_is_one_line_naming_it_with_exit_2_and_nothing_on_stdout() {
    let cases: &[(&[&str], &str)] = &[
        (&["--over", "mass=1:2:3"], "mass: unknown field; sweepable fields are m1, m2, l, g, b_cart, b_pivot, k_spring, amplitude, frequency, phase, x0, theta0, xdot0, thetadot0, dt, duration"),
        (&["--over", "waveform=1:2:3"], "waveform is chosen by name and cannot be swept"),
        (&["--over", "m1=1:2:0"], "m1: count = 0 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"),
        (&["--over", "m1=1:2:4097"], "m1: count = 4097 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"),
        (&["--over", "m1=1:2:-1"], "m1: count = -1 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"),
        (&["--over", "m1=0:2:3"], "m1 (cart mass) = 0 is out of range: allowed is 0 < m1 ≤ 1000 kg"),
        (&["--over", "phase=0:7:3"], "phase (force phase) = 7 is out of range: allowed is -6.283185307179586 ≤ phase ≤ 6.283185307179586 rad"),
        (&["--over", "m1=1:x:3"], "STOP \"x\" is not a number"),
        (&["--over", "m1=1:2:2.5"], "m1: count = 2.5 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"),
        (&["--over", "m1:1:2:3"], "expected FIELD=START:STOP:COUNT"),
        (&["--over", "m1=1:2:2", "--over", "m2=1:2:2", "--over", "l=1:2:2"], "error: --over: 3 axes given: a sweep has 1 or 2 (one per swept field)"),
        (&["--over", "m1=1:2:2", "--over", "m1=1:3:2"], "error: --over: m1 is swept twice"),
        (&["--over", "dt=1e-3:1e-5:3"], "error: --over: a corner of the grid is not a valid set-up: duration / dt gives 2000001 samples"),
        (&["--m1", "-1", "--over", "m2=1:2:2"], "error: --m1: m1 (cart mass) = -1 is out of range"),
        (&["--over", "m1=1:2:2", "--measure", "reversal"], "unknown measure; expected one of reversals, closest_approach,"),
        (&[], "error: --over: 0 axes given: a sweep has 1 or 2"),
    ];
    for (args, expected) in cases {
        let out = cli(&[&["sweep"], *args].concat());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("error: ") && stderr.contains(expected),
            "{args:?}: {stderr}"
        );
    }
}
