//! `linearize` and `convergence` as a user runs them: JSON and CSV equal to the library's
//! numbers, one-line errors with exit status 2.

use cart_pendulum::convergence::{ConvergenceLab, Outcome};
use cart_pendulum::{experiment, CartPendulum, Config, Equilibrium, Integrator, Linearization};
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cart-pendulum"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .flat_map(|x| match x.as_array() {
            Some(pair) => pair.iter().map(|y| y.as_f64().unwrap()).collect(),
            None => vec![x.as_f64().unwrap()],
        })
        .collect()
}

#[test]
fn linearize_prints_the_librarys_a_b_eigenvalues_and_modes_as_json_for_both_equilibria() {
    let mut config = experiment(4).unwrap().config;
    config.params.b_cart = 0.2;
    config.params.k_spring = 30.0;
    let model = CartPendulum::new(config.params).unwrap();
    for (about, equilibrium) in [("down", Equilibrium::Down), ("up", Equilibrium::Up)] {
        let out = cli(&[
            "linearize",
            "--preset",
            "4",
            "--b-cart",
            "0.2",
            "--k-spring",
            "30",
            "--about",
            about,
        ]);
        let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
        let lin = Linearization::of(&model, equilibrium);
        assert_eq!(json["equilibrium"], about);
        // serde_json prints shortest round-trip text: the parsed numbers are the same bits.
        assert_eq!(numbers(&json["a"]), lin.a_row_major());
        assert_eq!(numbers(&json["b"]), lin.b);
        let eig: Vec<f64> = lin.eigenvalues.iter().flat_map(|z| [z.re, z.im]).collect();
        assert_eq!(numbers(&json["eigenvalues"]), eig);
        let periods: Vec<f64> = lin.modes().map(|m| m.period_s).collect();
        assert_eq!(numbers(&json["periods"]), periods);
        assert_eq!(json["unstable"].as_f64(), lin.unstable_eigenvalue());
    }
}

#[test]
fn linearize_of_the_report_defaults_shows_the_1_2441_s_period_hanging_and_null_unstable() {
    let json: serde_json::Value = serde_json::from_str(&stdout(&cli(&["linearize"]))).unwrap();
    let periods = numbers(&json["periods"]);
    assert_eq!(periods.len(), 1);
    assert!((periods[0] - 1.2441).abs() < 5e-5);
    assert!(json["unstable"].is_null());
    assert_eq!(json["equilibrium"], "down");
}

#[test]
fn a_bad_equilibrium_or_field_is_one_line_on_stderr_naming_the_flag_with_status_2() {
    for (args, flag) in [
        (&["linearize", "--about", "sideways"][..], "--about"),
        (&["linearize", "--m1", "-1"][..], "--m1"),
        (&["convergence", "--l", "0"][..], "--l"),
    ] {
        let out = cli(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
}

/// The CSV's data rows as cells.
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("integrator,dt,error_x,error_theta,energy_error")
    );
    lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn convergence_prints_one_csv_row_per_integrator_and_step_equal_to_the_librarys_lab() {
    let out = cli(&["convergence", "--preset", "2", "--duration", "5"]);
    let rows = csv_rows(&stdout(&out));
    let config = Config {
        integrator: Integrator::Rk4,
        duration: 5.0,
        ..experiment(2).unwrap().config
    };
    let points: Vec<_> = ConvergenceLab::new(&config).unwrap().points().collect();
    assert_eq!(rows.len(), points.len());
    for (row, point) in rows.iter().zip(&points) {
        assert_eq!(row[0], point.integrator.name());
        assert_eq!(row[1].parse::<f64>().unwrap(), point.dt_s);
        let Outcome::Finished {
            error_x_m,
            error_theta_rad,
            energy_error_j,
            ..
        } = point.outcome
        else {
            panic!("{point:?}");
        };
        let parsed: Vec<f64> = row[2..].iter().map(|c| c.parse().unwrap()).collect();
        assert_eq!(parsed, [error_x_m, error_theta_rad, energy_error_j]);
    }
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("slope rk4:"), "{err}");
}

#[test]
fn a_diverged_run_is_written_as_diverged_not_as_a_number() {
    let out = cli(&[
        "convergence",
        "--preset",
        "1",
        "--k-spring",
        "10000",
        "--duration",
        "5",
    ]);
    let rows = csv_rows(&stdout(&out));
    let coarse = rows
        .iter()
        .find(|r| r[0] == "seed-euler" && r[1] == "0.1")
        .unwrap();
    assert_eq!(coarse[2..], ["diverged", "diverged", "diverged"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("seed-euler at dt = 0.1 s diverged at t ="),
        "{err}"
    );
}
