//! The controller on the command line: `lqr` prints the core's gain as JSON, `simulate
//! --controller …` runs the core's closed loop, and bad controller set-ups exit 2 naming the flag.

use cart_pendulum::{Config, Controller, Forcing, State};
use core::f64::consts::PI;
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cart-pendulum"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn lqr_with_no_flags_prints_the_cores_gain_and_stable_closed_loop_eigenvalues() {
    let value = json(&cli(&["lqr"]));
    let native = Config::default().lqr().unwrap();
    let k: Vec<f64> = value["k"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(k.len(), 4);
    for (printed, expected) in k.iter().zip(native.k) {
        // Shortest round-trip text, parsed back: equal up to the parser's last-bit rounding.
        assert!((printed - expected).abs() <= 2.0 * f64::EPSILON * expected.abs());
    }
    let eigenvalues = value["closedLoopEigenvalues"].as_array().unwrap();
    assert_eq!(eigenvalues.len(), 4);
    for pair in eigenvalues {
        assert!(pair[0].as_f64().unwrap() < 0.0, "{pair}");
    }
    assert!(value["unstableRate"].is_null());
}

#[test]
fn lqr_designed_for_a_far_lighter_bob_prints_a_positive_unstable_rate() {
    let value = json(&cli(&["lqr", "--m2", "3", "--design-m2", "0.05"]));
    let rate = value["unstableRate"].as_f64().expect("a number");
    assert!(rate > 0.0);
    let largest_re = value["closedLoopEigenvalues"][3][0].as_f64().unwrap();
    assert_eq!(rate, largest_re);
}

#[test]
fn lqr_with_every_state_weight_zero_exits_2_with_one_line_naming_the_controller_and_weights() {
    let out = cli(&[
        "lqr",
        "--q-x",
        "0",
        "--q-theta",
        "0",
        "--q-xdot",
        "0",
        "--q-thetadot",
        "0",
        "--r",
        "1e-9",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let message = stderr(&out);
    assert_eq!(message.lines().count(), 1, "{message}");
    assert!(message.starts_with("error: --controller: "), "{message}");
    for name in ["q_x", "q_theta", "q_xdot", "q_thetadot", "r"] {
        assert!(message.contains(name), "{message}");
    }
}

#[test]
fn simulate_with_controller_lqr_prints_the_cores_balancing_run_to_the_bit() {
    let theta0 = PI - 0.2;
    let out = cli(&[
        "simulate",
        "--controller",
        "lqr",
        "--amplitude",
        "0",
        "--theta0",
        &theta0.to_string(),
        "--duration",
        "10",
        "--every",
        "500",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    let printed: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let mut config = Config {
        forcing: Forcing {
            amplitude: 0.0,
            ..Forcing::default()
        },
        initial: State::new(0.0, theta0, 0.0, 0.0),
        duration: 10.0,
        ..Config::default()
    };
    config.control.controller = Controller::Lqr;
    let expected: Vec<Vec<f64>> = config
        .trajectory()
        .unwrap()
        .step_by(500)
        .map(|s| s.to_row().to_vec())
        .collect();
    assert_eq!(printed, expected);
    let last = printed.last().unwrap();
    assert!((last[2] - PI).abs() < 1e-3 && last[1].abs() < 0.05);
}

#[test]
fn simulate_refuses_a_hold_period_below_dt_and_an_unknown_controller_naming_each_flag() {
    let out = cli(&["simulate", "--controller", "lqr", "--control-dt", "0.0001"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).starts_with("error: --control-dt: "),
        "{}",
        stderr(&out)
    );
    let out = cli(&["simulate", "--controller", "pid"]);
    assert_eq!(out.status.code(), Some(2));
    let message = stderr(&out);
    assert!(message.contains("controller must be one of"), "{message}");
    assert_eq!(message.lines().count(), 1, "{message}");
}
