//! The teaching instruments' API against the core computed directly: energies and works,
//! reversal times, and equation (25) at a sample.
//!
//! Run with `wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver
//! crates/cart-pendulum-wasm`.
#![cfg(target_arch = "wasm32")]

use cart_pendulum::{experiment, CartPendulum, Config, DVec2, Integrator, ReversalCounter, State};
use cart_pendulum_wasm::{Simulator, DYNAMICS_LEN, ENERGY_ROW};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::obj;

/// Experiment `n` as the JS config object the page would pass, under `integrator`.
fn preset(n: u8, integrator: &str, extra: &[(&str, JsValue)]) -> (Simulator, Config) {
    let e = experiment(n).unwrap().config;
    let mut fields = vec![
        ("m1", e.params.m1.into()),
        ("m2", e.params.m2.into()),
        ("amplitude", e.forcing.amplitude.into()),
        ("frequency", e.forcing.frequency.into()),
        ("waveform", e.forcing.waveform.name().into()),
        ("theta0", e.initial.q.y.into()),
        ("integrator", integrator.into()),
    ];
    fields.extend(extra.iter().cloned());
    let mut sim = Simulator::new(Some(obj(&fields))).unwrap();
    sim.run(None).unwrap();
    let mut config = e;
    config.integrator = integrator.parse::<Integrator>().unwrap();
    for (k, v) in extra {
        let v = v.as_f64().unwrap();
        match *k {
            "b_cart" => config.params.b_cart = v,
            "b_pivot" => config.params.b_pivot = v,
            _ => panic!("unhandled field {k}"),
        }
    }
    (sim, config)
}

fn samples(config: &Config) -> Vec<(f64, State, f64)> {
    config
        .trajectory()
        .unwrap()
        .map(|s| (s.t, s.state, config.forcing.force_n(s.t)))
        .collect()
}

#[wasm_bindgen_test]
fn energies_are_the_cores_k_u_e_p_per_sample_with_trapezoidal_works() {
    let damping = [("b_cart", 0.2.into()), ("b_pivot", 0.01.into())];
    for (n, extra) in [(1, &[][..]), (2, &damping[..]), (4, &[][..])] {
        let (sim, config) = preset(n, "seed-euler", extra);
        let e = sim.energies();
        let core = samples(&config);
        assert_eq!(e.len(), core.len() * ENERGY_ROW, "experiment {n}");
        let model = CartPendulum::new(config.params).unwrap();
        let (mut w_f, mut w_d) = (0.0, 0.0);
        for (i, (t, s, f)) in core.iter().enumerate() {
            if i > 0 {
                let (t0, s0, f0) = &core[i - 1];
                w_f += 0.5 * (t - t0) * (model.force_power(s0, *f0) + model.force_power(s, *f));
                w_d += 0.5 * (t - t0) * (model.damping_power(s0) + model.damping_power(s));
            }
            let want = [
                model.kinetic_energy(s),
                model.potential_energy(s),
                model.total_energy(s),
                model.horizontal_momentum(s),
                w_f,
                w_d,
            ];
            assert_eq!(
                &e[i * ENERGY_ROW..][..ENERGY_ROW],
                &want,
                "experiment {n}, sample {i}"
            );
        }
    }
}

#[wasm_bindgen_test]
fn the_reports_euler_gains_a_fifth_of_the_energy_on_experiment_1_and_rk4_holds_it() {
    let drift = |integrator| {
        let (sim, _) = preset(1, integrator, &[]);
        let e = sim.energies();
        let (e0, end) = (e[2], e[e.len() - ENERGY_ROW + 2]);
        (end - e0) / e0
    };
    let euler = drift("seed-euler");
    assert!((0.15..0.25).contains(&euler), "seed-euler drift {euler}");
    assert!(drift("rk4").abs() < 1e-10);
}

#[wasm_bindgen_test]
fn with_damping_and_forcing_the_balance_holds_under_rk4_and_w_d_grows() {
    let (sim, _) = preset(
        2,
        "rk4",
        &[("b_cart", 0.5.into()), ("b_pivot", 0.02.into())],
    );
    let e = sim.energies();
    let last = &e[e.len() - ENERGY_ROW..];
    assert!(last[5] > 0.1, "W_d = {}", last[5]);
    let balance = last[2] - last[4] + last[5] - e[2];
    // The trapezoidal works on a 1 ms grid are accurate to ~Δt²; far below the energies.
    assert!(balance.abs() < 1e-5 * last[4].abs(), "balance {balance}");
}

#[wasm_bindgen_test]
fn reversal_times_are_where_the_cores_counter_flips_and_match_the_reports_counts() {
    for (n, integrator, count) in [
        (2, "rk4", 0),
        (2, "seed-euler", 3),
        (3, "rk4", 19),
        (3, "seed-euler", 19),
    ] {
        let (sim, config) = preset(n, integrator, &[]);
        let times = sim.reversals();
        let mut counter = ReversalCounter::default();
        let want: Vec<f64> = samples(&config)
            .into_iter()
            .filter(|(_, s, _)| counter.push(s.qdot.x))
            .map(|(t, _, _)| t)
            .collect();
        assert_eq!(times, want, "experiment {n} under {integrator}");
        assert_eq!(times.len(), count, "experiment {n} under {integrator}");
    }
}

#[wasm_bindgen_test]
fn dynamics_at_is_equation_25_at_the_sample_with_a_zero_residual() {
    let (sim, config) = preset(4, "rk4", &[("b_cart", 0.3.into())]);
    let core = samples(&config);
    let model = CartPendulum::new(config.params).unwrap();
    for i in [0, 1234, 20_000] {
        let d = sim.dynamics_at(i as f64);
        assert_eq!(d.len(), DYNAMICS_LEN);
        let (_, s, f) = core[i];
        let m = model.mass_matrix(s.q.y);
        let c = model.centrifugal_matrix(s.q.y);
        let qdd = model.acceleration(&s, f);
        assert_eq!(&d[0..4], &[m.x_axis.x, m.y_axis.x, m.x_axis.y, m.y_axis.y]);
        assert_eq!(&d[4..8], &[c.x_axis.x, c.y_axis.x, c.x_axis.y, c.y_axis.y]);
        assert_eq!(&d[8..10], &model.gravity_vector(s.q).to_array());
        assert_eq!(&d[10..12], &qdd.to_array());
        let tau = DVec2::new(f - 0.3 * s.qdot.x, 0.0);
        assert_eq!(&d[12..14], &tau.to_array());
        // The residual re-multiplies what the solve divided: rounding only.
        assert!(
            d[14].abs() < 1e-12 && d[15].abs() < 1e-12,
            "residual {:?}",
            &d[14..]
        );
        // And the matrices in the layout of eq. (25): C's only entry is −m2 l sin θ at (1, 2).
        assert_eq!(d[5], -config.params.m2 * config.params.l * libm::sin(s.q.y));
    }
    // Out-of-range and NaN indices clamp instead of failing.
    assert_eq!(sim.dynamics_at(1e12).len(), DYNAMICS_LEN);
    assert_eq!(sim.dynamics_at(f64::NAN), sim.dynamics_at(0.0));
}

#[wasm_bindgen_test]
fn before_any_run_the_instruments_are_empty() {
    let sim = Simulator::new(None).unwrap();
    assert!(sim.energies().is_empty());
    assert!(sim.reversals().is_empty());
    assert!(sim.dynamics_at(0.0).is_empty());
}
