//! The CLI as a user runs it: CSV on stdout, one-line errors with exit status 2.

use cart_pendulum::{experiment, Integrator};
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cart-pendulum"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn rows(stdout: &[u8]) -> Vec<[f64; 5]> {
    let text = std::str::from_utf8(stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x,theta,xdot,thetadot"));
    lines
        .map(|line| {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect()
}

#[test]
fn preset_2_under_the_reports_euler_prints_every_sample_exactly_as_the_library_computes_it() {
    let out = cli(&["simulate", "--preset", "2", "--integrator", "seed-euler"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = rows(&out.stdout);
    let expected: Vec<[f64; 5]> = experiment(2)
        .unwrap()
        .config
        .trajectory()
        .unwrap()
        .map(|s| s.to_row())
        .collect();
    assert_eq!(printed.len(), 20_001);
    // Round-trip precision: the parsed text equals the computed numbers to the bit.
    assert_eq!(printed, expected);
}

#[test]
fn every_k_keeps_t_zero_and_the_last_step_even_when_k_does_not_divide_the_run() {
    let out = cli(&["simulate", "--preset", "1", "--every", "3000"]);
    assert!(out.status.success());
    let times: Vec<f64> = rows(&out.stdout).iter().map(|r| r[0]).collect();
    assert_eq!(times, [0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0, 20.0]);
}

#[test]
fn flags_override_the_preset_and_the_default_integrator_is_rk4() {
    let out = cli(&[
        "simulate",
        "--preset",
        "3",
        "--m2",
        "1",
        "--duration",
        "0.5",
        "--dt",
        "0.01",
        "--theta0",
        "-0.5",
    ]);
    assert!(out.status.success());
    let mut config = experiment(3).unwrap().config;
    config.params.m2 = 1.0;
    config.duration = 0.5;
    config.dt = 0.01;
    config.initial.q.y = -0.5;
    config.integrator = Integrator::Rk4;
    let expected: Vec<[f64; 5]> = config.trajectory().unwrap().map(|s| s.to_row()).collect();
    assert_eq!(rows(&out.stdout), expected);
}

fn assert_usage_error(args: &[&str], must_mention: &[&str]) {
    let out = cli(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    for word in must_mention {
        assert!(stderr.contains(word), "{args:?}: {stderr:?} lacks {word:?}");
    }
}

#[test]
fn bad_values_give_one_line_naming_the_flag_and_range_with_exit_status_2() {
    assert_usage_error(&["simulate", "--m2", "-1"], &["--m2", "0 < m2 ≤ 1000 kg"]);
    assert_usage_error(&["simulate", "--dt", "0"], &["--dt", "dt ≤ 0.1 s"]);
    assert_usage_error(
        &["simulate", "--l", "nan"],
        &["--l", "is not a number", "0 < l ≤ 100 m"],
    );
    assert_usage_error(&["simulate", "--b-cart", "-2"], &["--b-cart", "N·s/m"]);
    assert_usage_error(&["simulate", "--duration", "1e9"], &["--duration"]);
    assert_usage_error(
        &["simulate", "--dt", "0.00001", "--duration", "600"],
        &["--duration", "at most 1000000"],
    );
    assert_usage_error(&["simulate", "--m1", "heavy"], &["--m1", "heavy"]);
    assert_usage_error(
        &["simulate", "--integrator", "euler"],
        &["--integrator", "seed-euler"],
    );
    assert_usage_error(&["simulate", "--waveform", "tan"], &["--waveform", "sin"]);
    assert_usage_error(&["simulate", "--preset", "5"], &["--preset", "5"]);
    assert_usage_error(&["simulate", "--every", "0"], &["--every", "≥ 1"]);
    assert_usage_error(&["simulate", "--every", "-1"], &["--every", "≥ 1"]);
    assert_usage_error(&["simulate", "--m1", "abc"], &["--m1", "0 < m1 ≤ 1000 kg"]);
    assert_usage_error(
        &["simulate", "--duration", "0.0004", "--dt", "0.001"],
        &["--duration", "0.0004 s", "dt = 0.001 s"],
    );
}

#[test]
fn no_arguments_show_the_usage_and_the_subcommands_with_exit_status_2() {
    let out = cli(&[]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8(out.stderr).unwrap();
    for needle in ["error:", "Usage: cart-pendulum <COMMAND>", "simulate"] {
        assert!(stderr.contains(needle), "{stderr}");
    }
}

#[test]
fn a_misspelt_flag_or_subcommand_keeps_clap_tip_and_usage() {
    for (args, tip) in [
        (&["simulate", "--integrater", "rk4"][..], "'--integrator'"),
        (&["simulat"][..], "'simulate'"),
    ] {
        let out = cli(args);
        assert_eq!(out.status.code(), Some(2));
        assert!(out.stdout.is_empty());
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains("tip:") && stderr.contains(tip), "{stderr}");
        assert!(stderr.contains("Usage:"), "{stderr}");
    }
}

#[test]
fn streaming_caps_the_rows_written_not_the_steps_streamed_through() {
    // 2 000 000 steps of 10 µs, one row in a thousand: 2 001 rows and the header.
    let args = [
        "simulate",
        "--duration",
        "20",
        "--dt",
        "1e-5",
        "--every",
        "1000",
    ];
    let out = cli(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = rows(&out.stdout);
    assert_eq!(printed.len(), 2001);
    assert_eq!(printed.last().unwrap()[0], 20.0);
}

#[test]
fn print_config_writes_a_comment_line_that_reproduces_the_run_when_run_as_a_command() {
    let out = cli(&[
        "simulate",
        "--preset",
        "4",
        "--duration",
        "0.5",
        "--print-config",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let (comment, csv) = text.split_once('\n').unwrap();
    let command = comment.strip_prefix("# cart-pendulum ").expect(comment);
    assert!(
        command.contains("--m2 1 ") && command.contains("--integrator rk4"),
        "{command}"
    );
    let again = cli(&command.split(' ').collect::<Vec<_>>());
    assert!(again.status.success());
    assert_eq!(String::from_utf8(again.stdout).unwrap(), csv);
}

#[test]
fn divergence_advice_fits_the_set_up_and_prints_a_rounded_time() {
    // RK4 already: the advice must not be "choose RK4". A microgram cart under a 300 g bob.
    let out = cli(&["simulate", "--m1", "1e-300", "--duration", "1"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr.contains("the rk4 integrator diverged at t = 0.001 s"),
        "{stderr}"
    );
    assert!(
        stderr.contains("--integrator dopri5") && stderr.contains("stiff"),
        "{stderr}"
    );
    assert!(!stderr.contains("--integrator rk4"), "{stderr}");
}

#[test]
fn help_documents_every_parameter_with_its_own_unit() {
    let out = cli(&["simulate", "--help"]);
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    // Each named flag's own help line carries its unit, not just any line of the text.
    for (flag, unit) in [
        ("--m1", "(kg)"),
        ("--l", "(m)"),
        ("--g", "(m/s²)"),
        ("--amplitude", "(N)"),
        ("--frequency", "(Hz)"),
        ("--phase", "(rad)"),
        ("--theta0", "(rad)"),
        ("--thetadot0", "(rad/s)"),
        ("--dt", "(s)"),
        ("--duration", "(s)"),
        ("--k-spring", "(N/m)"),
        ("--integrator", "seed-euler (Report's Euler (faithful))"),
    ] {
        let line = help
            .lines()
            .find(|line| line.trim_start().starts_with(&format!("{flag} ")))
            .unwrap_or_else(|| panic!("no {flag} line"));
        assert!(line.contains(unit), "{flag}: {line}");
    }
    for flag in ["--every", "--preset", "--print-config"] {
        assert!(help.contains(flag), "help lacks {flag}");
    }
}

#[test]
fn a_diverging_run_keeps_its_rows_and_says_when_it_diverged() {
    let out = cli(&[
        "simulate",
        "--preset",
        "1",
        "--integrator",
        "seed-euler",
        "--dt",
        "0.1",
        "--every",
        "50",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("diverged at t = "), "{stderr}");
    let printed = rows(&out.stdout);
    assert!(printed.len() >= 2);
    assert!(printed.iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn every_field_of_the_table_has_a_flag_listed_in_help_with_its_unit_and_range() {
    let out = cli(&["simulate", "--help"]);
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    for field in cart_pendulum::FIELDS {
        let flag = format!("--{} ", field.name.replace('_', "-"));
        let line = help
            .lines()
            .find(|line| line.trim_start().starts_with(&flag))
            .unwrap_or_else(|| panic!("no {flag} in --help:\n{help}"));
        if let Some(n) = field.number() {
            assert!(line.contains(&n.range.to_string()), "{line}");
        }
    }
}

#[test]
fn the_wall_spring_flag_reaches_the_run() {
    let out = cli(&[
        "simulate",
        "--k-spring",
        "50",
        "--amplitude",
        "0",
        "--x0",
        "0.1",
        "--duration",
        "1",
    ]);
    assert!(out.status.success());
    let mut config = cart_pendulum::Config::default();
    config.params.k_spring = 50.0;
    config.forcing.amplitude = 0.0;
    config.initial.q.x = 0.1;
    config.duration = 1.0;
    let expected: Vec<[f64; 5]> = config.trajectory().unwrap().map(|s| s.to_row()).collect();
    let printed = rows(&out.stdout);
    assert_eq!(printed, expected);
    // Released at x0 = 0.1 m, the spring pulls the cart through its rest point x = 0.
    assert!(printed.iter().any(|row| row[1] < 0.0));
}

#[test]
fn the_reports_euler_at_a_coarse_step_finishes_with_an_accuracy_warning_and_exit_0() {
    let out = cli(&[
        "simulate",
        "--preset",
        "2",
        "--integrator",
        "seed-euler",
        "--dt",
        "0.1",
    ]);
    assert_eq!(out.status.code(), Some(0), "the run finished");
    assert_eq!(rows(&out.stdout).len(), 201);
    let stderr = String::from_utf8(out.stderr).unwrap();
    // The sentence the page shows beside its scene for the same set-up (e2e accuracy.test.mjs).
    assert_eq!(
        stderr,
        "warning: the report’s Euler has added 103.5 % energy by t = 19.9 s that no force or damping accounts for: integrator error, not physics (the report’s lesson); RK4 at the same Δt adds 0.7 %\n"
    );
    let accurate = cli(&["simulate", "--preset", "2"]);
    assert_eq!(accurate.status.code(), Some(0));
    assert!(
        accurate.stderr.is_empty(),
        "RK4 at 1 ms keeps the balance: no warning"
    );
}

#[test]
fn numbers_follow_the_pages_grammar_hex_and_decimal_commas_are_refused() {
    for text in ["0x10", "1,5", "inf", "NaN"] {
        assert_usage_error(
            &["simulate", "--m1", text],
            &["--m1", "is not a number", "0 < m1 ≤ 1000 kg"],
        );
    }
    let out = cli(&["simulate", "--m1", "1.5e0", "--duration", "0.01"]);
    assert!(out.status.success());
}
