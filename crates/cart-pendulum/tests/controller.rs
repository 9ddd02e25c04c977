//! The controller inside the stepping: LQR balancing, energy swing-up with its hand-over, the
//! zero-order hold, saturation, the kick, and that `controller = none` changes nothing.

use cart_pendulum::{
    experiment, CartPendulum, Config, ConfigError, Controller, Equilibrium, Forcing, Integrator,
    KickTarget, Sample, State, CAPTURE_ANGLE_RAD,
};
use core::f64::consts::PI;

/// The run's samples with the control force acting from each.
fn run_with_control(config: &Config) -> (Vec<Sample>, Vec<f64>, Option<f64>) {
    let mut trajectory = config.trajectory().unwrap();
    let (mut samples, mut forces) = (Vec::new(), Vec::new());
    while let Some(sample) = trajectory.next() {
        samples.push(sample);
        forces.push(trajectory.control_force_n());
    }
    (samples, forces, trajectory.diverged_at())
}

fn from_upright_offset(offset_rad: f64, controller: Controller) -> Config {
    let mut config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, PI - offset_rad, 0.0, 0.0),
        duration: 10.0,
        ..Config::default()
    };
    config.control.controller = controller;
    config
}

fn off_upright(sample: &Sample) -> f64 {
    Equilibrium::Up.offset_rad(sample.state.q.y).abs()
}

#[test]
fn lqr_from_0_2_rad_off_upright_settles_within_1e_3_rad_and_5_cm_without_exceeding_the_limit() {
    let config = from_upright_offset(0.2, Controller::Lqr);
    assert_eq!(config.integrator, Integrator::Rk4);
    let (samples, forces, diverged) = run_with_control(&config);
    assert_eq!(diverged, None);
    let last = samples.last().unwrap();
    assert!((last.t - 10.0).abs() < 1e-12);
    assert!(off_upright(last) < 1e-3, "θ − π = {}", off_upright(last));
    assert!(last.state.q.x.abs() < 0.05, "x = {}", last.state.q.x);
    let limit = config.control.force_limit_n;
    assert!(forces.iter().all(|u| u.abs() <= limit));
    // The controller did work: 0.2 rad needs more than a token push at the start.
    assert!(forces[0].abs() > 1.0, "u(0) = {}", forces[0]);
}

#[test]
fn lqr_with_a_tight_force_limit_saturates_exactly_at_the_limit_and_still_catches_the_pendulum() {
    let mut config = from_upright_offset(0.2, Controller::Lqr);
    config.control.force_limit_n = 3.0;
    let (samples, forces, _) = run_with_control(&config);
    let peak = forces.iter().fold(0.0_f64, |m, u| m.max(u.abs()));
    assert_eq!(
        peak, 3.0,
        "the unsaturated law asks for more than 3 N at θ − π = 0.2"
    );
    assert!(off_upright(samples.last().unwrap()) < 1e-3);
}

#[test]
fn lqr_angle_error_is_wrapped_so_a_start_one_turn_away_balances_at_the_same_upright() {
    let mut config = from_upright_offset(0.2, Controller::Lqr);
    let (near, ..) = run_with_control(&config);
    config.initial.q.y -= 2.0 * PI;
    let (turned, ..) = run_with_control(&config);
    let (a, b) = (near.last().unwrap(), turned.last().unwrap());
    assert!(off_upright(b) < 1e-3);
    // The same motion, up to the rounding of θ₀ − 2π: the cart ends at the same place.
    assert!((a.state.q.x - b.state.q.x).abs() < 1e-9);
}

#[test]
fn swing_up_from_0_1_rad_with_10_n_reaches_the_upright_within_20_s_and_stays_the_last_2_s() {
    let mut config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, 0.1, 0.0, 0.0),
        duration: 20.0,
        ..Config::default()
    };
    config.control.controller = Controller::SwingUp;
    config.control.force_limit_n = 10.0;
    let (samples, forces, diverged) = run_with_control(&config);
    assert_eq!(diverged, None);
    assert!(forces.iter().all(|u| u.abs() <= 10.0));
    let reached = samples.iter().position(|s| off_upright(s) < 0.05);
    assert!(reached.is_some(), "never within 0.05 rad of upright");
    let last_2_s = samples.iter().filter(|s| s.t >= 18.0);
    assert!(last_2_s.clone().count() > 1000);
    for s in last_2_s {
        assert!(
            off_upright(s) < 0.05,
            "fell at t = {}: {}",
            s.t,
            off_upright(s)
        );
    }
    // It swung, rather than being pushed straight up: the energy law saturated on the way.
    assert!(forces.iter().any(|u| u.abs() == 10.0));
}

#[test]
fn swing_up_starts_with_the_energy_law_and_after_the_hand_over_applies_lqrs_law_exactly() {
    let mut config = Config {
        forcing: Forcing::ZERO,
        initial: State::new(0.0, 0.1, 0.0, 0.0),
        duration: 20.0,
        ..Config::default()
    };
    config.control.controller = Controller::SwingUp;
    config.control.force_limit_n = 10.0;
    let (samples, forces, _) = run_with_control(&config);
    let mut lqr = config;
    lqr.control.controller = Controller::Lqr;
    let lqr_force_at = |state: State| {
        let mut one = lqr;
        one.initial = state;
        one.duration = one.dt;
        let mut t = one.trajectory().unwrap();
        t.next();
        t.control_force_n()
    };
    // Hanging, outside the capture region, the energy law pushes, not LQR.
    assert!(off_upright(&samples[0]) > CAPTURE_ANGLE_RAD);
    assert_ne!(forces[0], lqr_force_at(samples[0].state));
    // From the last second on, balancing: the force is LQR's law at the sample's state.
    for (s, u) in samples.iter().zip(&forces).filter(|(s, _)| s.t >= 19.0) {
        assert_eq!(lqr_force_at(s.state), *u, "at t = {}", s.t);
    }
}

#[test]
fn zero_order_hold_keeps_u_constant_between_updates_at_round_k_control_dt_over_dt() {
    let mut config = from_upright_offset(0.2, Controller::Lqr);
    config.control.control_dt_s = 0.0125; // 12.5 steps: updates alternate 12 and 13 apart.
    let (samples, forces, _) = run_with_control(&config);
    let updates: Vec<usize> = (0..samples.len())
        .filter(|&i| i == 0 || forces[i] != forces[i - 1])
        .collect();
    let expected: Vec<usize> = (0..)
        .map(|k| (k as f64 * 12.5_f64).round() as usize)
        .take_while(|&i| i < samples.len())
        .collect();
    // Every observed change is at a scheduled update (an update may repeat the value).
    assert!(updates.iter().all(|i| expected.contains(i)), "{updates:?}");
    assert!(updates.len() > expected.len() / 2);
    assert!(off_upright(samples.last().unwrap()) < 1e-3);
}

#[test]
fn a_hold_period_below_dt_is_refused_naming_control_dt_and_dt() {
    let mut config = from_upright_offset(0.2, Controller::Lqr);
    config.control.control_dt_s = 5e-4;
    let err = config.trajectory().unwrap_err();
    assert_eq!(
        err,
        ConfigError::ControlPeriodBelowStep {
            control_dt_s: 5e-4,
            dt_s: 1e-3
        }
    );
    assert_eq!(err.field(), "control_dt");
    assert!(err.to_string().contains("dt = 0.001"), "{err}");
    config.control.control_dt_s = 1e-3;
    assert!(config.trajectory().is_ok());
}

#[test]
fn adaptive_dormand_prince_balances_like_rk4_with_continuous_and_held_control() {
    for control_dt_s in [0.0, 0.01] {
        let mut config = from_upright_offset(0.2, Controller::Lqr);
        config.control.control_dt_s = control_dt_s;
        let (rk4, ..) = run_with_control(&config);
        config.integrator = Integrator::Dopri5;
        let (dopri, _, diverged) = run_with_control(&config);
        assert_eq!(diverged, None);
        assert!(off_upright(dopri.last().unwrap()) < 1e-3);
        // RK4 at 1 ms is accurate to ~1e-10 on this smooth closed loop; 1e-6 allows for the
        // saturation kink at the start, where both methods lose an order.
        let worst = rk4
            .iter()
            .zip(&dopri)
            .map(|(a, b)| (a.state.q.y - b.state.q.y).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-6,
            "control_dt = {control_dt_s}: max |Δθ| = {worst}"
        );
    }
}

#[test]
fn with_no_controller_the_other_control_fields_change_no_bit_of_the_reports_runs() {
    for number in [1, 2, 3, 4] {
        let plain = experiment(number).unwrap().config;
        let mut tuned = plain;
        tuned.control.weights.q_theta_per_rad2 = 3.0;
        tuned.control.force_limit_n = 1.0;
        tuned.control.control_dt_s = 0.05;
        tuned.control.design_m2_kg = 7.0;
        tuned.kick.time_s = 3.0;
        assert_eq!(tuned.control.controller, Controller::None);
        let a: Vec<Sample> = plain.trajectory().unwrap().collect();
        let b: Vec<Sample> = tuned.trajectory().unwrap().collect();
        assert_eq!(a, b, "experiment {number}");
    }
}

#[test]
fn a_kick_changes_nothing_before_its_sample_and_jumps_the_momentum_by_exactly_the_impulse() {
    for target in [KickTarget::Bob, KickTarget::Cart] {
        let plain = experiment(1).unwrap().config;
        let mut kicked = plain;
        kicked.kick.time_s = 2.5;
        kicked.kick.impulse_n_s = 0.4;
        kicked.kick.target = target;
        let a: Vec<Sample> = plain.trajectory().unwrap().collect();
        let b: Vec<Sample> = kicked.trajectory().unwrap().collect();
        let k = 2500;
        assert_eq!(a[..k], b[..k]);
        let model = CartPendulum::new(plain.params).unwrap();
        // Both targets are horizontal: p = (M q̇)ₓ jumps by J; the angle row by J l cos θ on the bob.
        let before = model.mass_matrix(a[k].state.q.y) * a[k].state.qdot;
        let after = model.mass_matrix(b[k].state.q.y) * b[k].state.qdot;
        assert_eq!(a[k].state.q, b[k].state.q);
        assert!((after.x - before.x - 0.4).abs() < 1e-12);
        let arm = match target {
            KickTarget::Bob => 0.4 * plain.params.l * a[k].state.q.y.cos(),
            KickTarget::Cart => 0.0,
        };
        assert!((after.y - before.y - arm).abs() < 1e-12, "{target:?}");
        assert_ne!(a[k + 1], b[k + 1]);
    }
}

#[test]
fn lqr_recovers_from_a_kick_to_the_bob_while_balancing() {
    let mut config = from_upright_offset(0.05, Controller::Lqr);
    config.duration = 15.0;
    config.kick.time_s = 5.0;
    config.kick.impulse_n_s = 0.3;
    let (samples, forces, diverged) = run_with_control(&config);
    assert_eq!(diverged, None);
    let kick = 5000;
    // The kick knocked it visibly off upright, and LQR pushed hard against it.
    let knocked = samples[kick..kick + 1000]
        .iter()
        .map(off_upright)
        .fold(0.0, f64::max);
    assert!(knocked > 0.05, "max |θ − π| after the kick = {knocked}");
    assert!(forces[kick].abs() > forces[kick - 1].abs());
    let last = samples.last().unwrap();
    assert!(off_upright(last) < 1e-3 && last.state.q.x.abs() < 0.05);
}

#[test]
fn a_kick_scheduled_after_the_run_ends_is_no_kick() {
    let plain = experiment(1).unwrap().config;
    let mut late = plain;
    late.kick.time_s = 30.0;
    late.kick.impulse_n_s = 1.0;
    assert!(plain.trajectory().unwrap().eq(late.trajectory().unwrap()));
}

#[test]
fn robustness_design_for_0_3_kg_still_holds_a_0_6_kg_bob_and_the_design_reports_it_stable() {
    let mut config = from_upright_offset(0.1, Controller::Lqr);
    config.params.m2 = 0.6;
    config.control.design_m2_kg = 0.3;
    assert_eq!(config.lqr().unwrap().unstable_rate(), None);
    let (samples, ..) = run_with_control(&config);
    assert!(off_upright(samples.last().unwrap()) < 1e-3);
}

#[test]
fn a_design_whose_closed_loop_is_unstable_on_the_plant_loses_the_pendulum_as_reported() {
    let mut config = from_upright_offset(0.02, Controller::Lqr);
    config.params.m2 = 3.0;
    config.control.design_m2_kg = 0.05;
    config.control.force_limit_n = 1000.0;
    assert!(config.lqr().unwrap().unstable_rate().is_some());
    let (samples, _, _) = run_with_control(&config);
    assert!(samples.iter().any(|s| off_upright(s) > 0.5));
}
