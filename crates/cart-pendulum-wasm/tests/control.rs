//! The controller's JS API in a real browser: `lqr()` and the run's force columns equal the
//! core's numbers to the bit, and a bad controller set-up throws an `Error` naming its field.
#![cfg(target_arch = "wasm32")]

use cart_pendulum::{Config, Controller, Forcing, State};
use cart_pendulum_wasm::{lqr, Simulator};
use js_sys::{Array, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::{bits, floats, get, obj};

/// The thrown `Error`'s `field` and message.
fn error_of(e: JsValue) -> (String, String) {
    let error = e.dyn_ref::<js_sys::Error>().expect("an Error");
    (
        get(&e, "field").as_string().unwrap(),
        error.message().as_string().unwrap(),
    )
}

/// LQR from 0.2 rad off upright with no forcing: in JS and natively.
fn balancing() -> (JsValue, Config) {
    let js = obj(&[
        ("controller", "lqr".into()),
        ("amplitude", 0.0.into()),
        ("theta0", (core::f64::consts::PI - 0.2).into()),
        ("duration", 5.0.into()),
    ]);
    let mut config = Config {
        forcing: Forcing {
            amplitude: 0.0,
            ..Forcing::default()
        },
        initial: State::new(0.0, core::f64::consts::PI - 0.2, 0.0, 0.0),
        duration: 5.0,
        ..Config::default()
    };
    config.control.controller = Controller::Lqr;
    (js, config)
}

#[wasm_bindgen_test]
fn lqr_of_the_defaults_is_the_cores_gain_and_eigenvalues_to_the_bit() {
    let out = lqr(None).unwrap();
    let native = Config::default().lqr().unwrap();
    assert_eq!(bits(&floats(&get(&out, "k"))), bits(&native.k));
    let eigenvalues: Vec<f64> = Array::from(&get(&out, "closedLoopEigenvalues"))
        .iter()
        .flat_map(|pair| {
            Array::from(&pair)
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect::<Vec<_>>()
        })
        .collect();
    let expected: Vec<f64> = native
        .closed_loop_eigenvalues
        .iter()
        .flat_map(|z| [z.re, z.im])
        .collect();
    assert_eq!(bits(&eigenvalues), bits(&expected));
    assert!(get(&out, "unstableRate").is_null());
}

#[wasm_bindgen_test]
fn lqr_designed_for_a_far_lighter_bob_reports_the_plants_unstable_rate() {
    let out = lqr(Some(obj(&[("m2", 3.0.into()), ("design_m2", 0.05.into())]))).unwrap();
    let mut config = Config::default();
    config.params.m2 = 3.0;
    config.control.design_m2_kg = 0.05;
    let native = config.lqr().unwrap().unstable_rate().unwrap();
    assert_eq!(get(&out, "unstableRate").as_f64(), Some(native));
    assert!(native > 0.0);
}

#[wasm_bindgen_test]
fn a_riccati_solve_that_fails_throws_an_error_naming_the_controller_and_its_weights() {
    let zero_q = obj(&[
        ("q_x", 0.0.into()),
        ("q_theta", 0.0.into()),
        ("q_xdot", 0.0.into()),
        ("q_thetadot", 0.0.into()),
        ("r", 1e-9.into()),
    ]);
    let (field, message) = error_of(lqr(Some(zero_q.clone())).unwrap_err());
    assert_eq!(field, "controller");
    for name in ["q_x", "q_theta", "q_xdot", "q_thetadot", "r"] {
        assert!(message.contains(name), "{message}");
    }
    // A run with that controller is refused at construction, never stepped into NaNs.
    Reflect::set(&zero_q, &"controller".into(), &"lqr".into()).unwrap();
    let (field, _) = error_of(Simulator::new(Some(zero_q)).err().unwrap());
    assert_eq!(field, "controller");
    let no_gravity = obj(&[("controller", "swing-up".into()), ("g", 0.0.into())]);
    let (field, message) = error_of(Simulator::new(Some(no_gravity)).err().unwrap());
    assert_eq!(field, "controller");
    assert!(message.contains("g = 0"), "{message}");
}

#[wasm_bindgen_test]
fn the_weights_sliders_are_logarithmic_and_the_other_control_sliders_linear() {
    let list = Array::from(&cart_pendulum_wasm::fields());
    for row in list.iter() {
        let name = get(&row, "name").as_string().unwrap();
        let slider = get(&row, "slider");
        if slider.is_null() || slider.is_undefined() {
            continue;
        }
        let log = get(&slider, "log").as_bool().unwrap();
        let weight = ["q_x", "q_theta", "q_xdot", "q_thetadot", "r"].contains(&name.as_str());
        assert_eq!(log, weight, "{name}");
    }
}

#[wasm_bindgen_test]
fn controller_fields_are_validated_and_named_like_every_other_field() {
    let cases: [(&str, JsValue, &str); 4] = [
        ("controller", "pid".into(), "controller"),
        ("force_limit", 0.0.into(), "force_limit"),
        ("r", (-1.0).into(), "r"),
        ("kick_at", "rod".into(), "kick_at"),
    ];
    for (name, value, field) in cases {
        let (got, message) = error_of(Simulator::new(Some(obj(&[(name, value)]))).err().unwrap());
        assert_eq!(got, field, "{message}");
    }
    let short_hold = obj(&[("controller", "lqr".into()), ("control_dt", 1e-4.into())]);
    let (field, message) = error_of(Simulator::new(Some(short_hold)).err().unwrap());
    assert_eq!(field, "control_dt");
    assert!(message.contains("dt = 0.001"), "{message}");
}

#[wasm_bindgen_test]
fn a_controlled_run_gives_the_cores_rows_and_u_and_forces_is_f_plus_u_to_the_bit() {
    let (js, config) = balancing();
    let mut sim = Simulator::new(Some(js)).unwrap();
    let rows = sim.run(None).unwrap().to_vec();
    let mut trajectory = config.trajectory().unwrap();
    let (mut native_rows, mut native_u) = (Vec::new(), Vec::new());
    while let Some(sample) = trajectory.next() {
        native_rows.extend_from_slice(&sample.to_row());
        native_u.push(trajectory.control_force_n());
    }
    assert_eq!(bits(&rows), bits(&native_rows));
    let u = sim.control_forces().to_vec();
    assert_eq!(bits(&u), bits(&native_u));
    // No forcing here, so the total is u itself plus an exact zero.
    let total = sim.forces().to_vec();
    let expected: Vec<f64> = rows
        .chunks_exact(5)
        .zip(&u)
        .map(|(row, u)| config.forcing.force_n(row[0]) + u)
        .collect();
    assert_eq!(bits(&total), bits(&expected));
    assert!(u.iter().all(|u| u.abs() <= 20.0) && u[0].abs() > 1.0);
}

#[wasm_bindgen_test]
fn with_a_disturbance_the_total_force_is_forcing_plus_control_and_without_a_controller_u_is_zero() {
    let (js, _) = balancing();
    Reflect::set(&js, &"amplitude".into(), &1.0.into()).unwrap();
    let mut sim = Simulator::new(Some(js.clone())).unwrap();
    sim.run(None).unwrap();
    let (total, u) = (sim.forces().to_vec(), sim.control_forces().to_vec());
    let forcing = Forcing {
        amplitude: 1.0,
        ..Forcing::default()
    };
    for (i, (f, u)) in total.iter().zip(&u).enumerate() {
        assert_eq!(*f, forcing.force_n(i as f64 * 1e-3) + u);
    }
    Reflect::set(&js, &"controller".into(), &"none".into()).unwrap();
    let mut free = Simulator::new(Some(js)).unwrap();
    free.run(None).unwrap();
    assert!(free.control_forces().to_vec().iter().all(|u| *u == 0.0));
    let f = free.forces().to_vec();
    assert_eq!(f[250], forcing.force_n(0.25));
}
