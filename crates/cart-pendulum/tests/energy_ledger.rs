//! The energy bookkeeping (`EnergyLedger`): the works W_f and W_d make E − W_f + W_d a
//! constant of an exact solution, to the trapezoidal rule's second order.

use cart_pendulum::{experiment, CartPendulum, Config, EnergyLedger, EnergyRow, Integrator};

fn ledger_rows(config: &Config) -> Vec<EnergyRow> {
    let model = CartPendulum::new(config.params).unwrap();
    let mut ledger = EnergyLedger::new(model);
    config
        .trajectory()
        .unwrap()
        .map(|s| ledger.push(s.t, &s.state, config.forcing.force_n(s.t)))
        .collect()
}

/// Experiment 4 (forced, θ₀ = −60°) with damping on both joints, under RK4.
fn forced_and_damped(dt: f64) -> Config {
    let mut config = experiment(4).unwrap().config;
    config.integrator = Integrator::Rk4;
    config.params.b_cart = 0.3;
    config.params.b_pivot = 0.02;
    config.dt = dt;
    config
}

/// Largest |E − W_f + W_d − E₀| over the run (J).
fn worst_balance_error(rows: &[EnergyRow]) -> f64 {
    let e0 = rows[0].total_j;
    rows.iter()
        .map(|r| (r.balance_j() - e0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn without_force_or_damping_both_works_stay_exactly_zero() {
    let mut config = experiment(1).unwrap().config;
    config.integrator = Integrator::Rk4;
    for r in ledger_rows(&config) {
        assert_eq!((r.force_work_j, r.damping_loss_j), (0.0, 0.0));
        assert_eq!(r.balance_j(), r.total_j);
    }
}

#[test]
fn forced_and_damped_the_balance_holds_and_its_error_falls_fourfold_when_dt_halves() {
    let coarse = ledger_rows(&forced_and_damped(2e-3));
    let fine = ledger_rows(&forced_and_damped(1e-3));
    // Both works are real here: the force does work, damping takes some away.
    let last = fine.last().unwrap();
    assert!(
        last.force_work_j.abs() > 0.1 && last.damping_loss_j > 0.1,
        "{last:?}"
    );
    let scale = last.force_work_j.abs() + last.damping_loss_j;
    let (e_coarse, e_fine) = (worst_balance_error(&coarse), worst_balance_error(&fine));
    assert!(
        e_fine < 1e-5 * scale,
        "balance error {e_fine:e} J of {scale} J"
    );
    // RK4's own error is ~16× smaller again, so the trapezoidal rule's Δt² dominates.
    let ratio = e_coarse / e_fine;
    assert!(
        (3.0..5.0).contains(&ratio),
        "error ratio {ratio} for Δt halved"
    );
}

#[test]
fn the_damping_loss_never_decreases_and_the_report_euler_breaks_the_balance() {
    let rows = ledger_rows(&forced_and_damped(1e-3));
    assert!(rows
        .windows(2)
        .all(|w| w[1].damping_loss_j >= w[0].damping_loss_j));
    let mut euler = experiment(1).unwrap().config;
    let accurate = worst_balance_error(&ledger_rows(&euler));
    assert!(accurate > 0.0); // experiment 1's own config is the report's Euler
    euler.integrator = Integrator::Rk4;
    let rk4 = worst_balance_error(&ledger_rows(&euler));
    // The report's Euler gains ~20 % of E₀ on experiment 1; RK4 holds it to ~1e-11.
    let e0 = ledger_rows(&euler)[0].total_j;
    assert!(
        accurate > 0.1 * e0 && rk4 < 1e-9 * e0,
        "{accurate} {rk4} {e0}"
    );
}
