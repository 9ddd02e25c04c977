//! The theory lab's JS API in a real browser: every number equals the core's to the bit, and
//! bad input throws an `Error` naming the field.
#![cfg(target_arch = "wasm32")]

use cart_pendulum::convergence::{ConvergenceLab, Outcome};
use cart_pendulum::{
    AmplitudeRow, CartPendulum, Config, EquationTerms, Equilibrium, Forcing, LinearDifference,
    LinearResponse, Linearization, NewtonForces, Stroboscope, AMPLITUDE_DEMO_THETA0_RAD,
};
use cart_pendulum_lab::{
    convergence, equation_terms, linear_run, linearize, newton_forces, stroboscope, NEWTON_ROW,
    TERMS_ROW,
};
use js_sys::Array;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "../../cart-pendulum-wasm/tests/common/mod.rs"]
mod common;
use common::{bits, floats, get, num, obj};

/// A number or `null`, as `Option`.
fn opt(o: &JsValue, key: &str) -> Option<f64> {
    let v = get(o, key);
    assert!(v.is_null() || v.as_f64().is_some(), "{key} is {v:?}");
    v.as_f64()
}

fn numbers(v: &JsValue) -> Vec<f64> {
    Array::from(v).iter().map(|x| x.as_f64().unwrap()).collect()
}

fn error_field(e: JsValue) -> String {
    assert!(e.is_instance_of::<js_sys::Error>());
    get(&e, "field").as_string().unwrap()
}

/// A set-up with every extension on: damping, spring, large swing, forcing.
fn busy() -> (JsValue, Config) {
    let js = obj(&[
        ("b_cart", 0.3.into()),
        ("b_pivot", 0.02.into()),
        ("k_spring", 15.0.into()),
        ("theta0", 1.0.into()),
        ("m2", 1.0.into()),
        ("duration", 5.0.into()),
    ]);
    let mut config = Config::default();
    config.params.b_cart = 0.3;
    config.params.b_pivot = 0.02;
    config.params.k_spring = 15.0;
    config.params.m2 = 1.0;
    config.initial.q.y = 1.0;
    config.duration = 5.0;
    (js, config)
}

#[wasm_bindgen_test]
fn linearize_returns_the_cores_matrices_eigenvalues_and_modes_to_the_bit() {
    let (js, config) = busy();
    let model = CartPendulum::new(config.params).unwrap();
    for (about, equilibrium) in [("down", Equilibrium::Down), ("up", Equilibrium::Up)] {
        let out = linearize(js.clone(), about.into()).unwrap();
        let lin = Linearization::of(&model, equilibrium);
        assert_eq!(get(&out, "equilibrium").as_string().unwrap(), about);
        assert_eq!(bits(&floats(&get(&out, "a"))), bits(&lin.a_row_major()));
        assert_eq!(bits(&floats(&get(&out, "b"))), bits(&lin.b));
        let eigenvalues: Vec<f64> = Array::from(&get(&out, "eigenvalues"))
            .iter()
            .flat_map(|pair| numbers(&pair))
            .collect();
        let expected: Vec<f64> = lin.eigenvalues.iter().flat_map(|z| [z.re, z.im]).collect();
        assert_eq!(bits(&eigenvalues), bits(&expected));
        let modes: Vec<_> = lin.modes().collect();
        let frequencies: Vec<f64> = modes.iter().map(|m| m.omega_rad_s).collect();
        let periods: Vec<f64> = modes.iter().map(|m| m.period_s).collect();
        assert_eq!(
            bits(&numbers(&get(&out, "frequencies"))),
            bits(&frequencies)
        );
        assert_eq!(bits(&numbers(&get(&out, "periods"))), bits(&periods));
        assert_eq!(opt(&out, "unstable"), lin.unstable_eigenvalue());
    }
}

#[wasm_bindgen_test]
fn linearize_of_the_defaults_gives_the_1_2441_s_period_and_no_unstable_rate_hanging() {
    let out = linearize(JsValue::UNDEFINED, "down".into()).unwrap();
    let periods = numbers(&get(&out, "periods"));
    assert_eq!(periods.len(), 1);
    assert!((periods[0] - 1.2441).abs() < 5e-5);
    assert!(get(&out, "unstable").is_null());
    let up = linearize(JsValue::UNDEFINED, "up".into()).unwrap();
    assert!(num(&up, "unstable") > 5.0);
}

#[wasm_bindgen_test]
fn a_bad_equilibrium_name_or_config_throws_an_error_naming_the_field() {
    for about in [
        JsValue::from_str("sideways"),
        JsValue::from_f64(0.0),
        JsValue::UNDEFINED,
    ] {
        let e = linearize(JsValue::UNDEFINED, about).unwrap_err();
        assert_eq!(error_field(e), "about");
    }
    let bad = obj(&[("m1", (-1.0).into())]);
    assert_eq!(
        error_field(linearize(bad.clone(), "down".into()).unwrap_err()),
        "m1"
    );
    assert_eq!(error_field(convergence(bad).unwrap_err()), "m1");
    let typo = obj(&[("k_sprung", 1.0.into())]);
    assert_eq!(error_field(convergence(typo).unwrap_err()), "k_sprung");
    for about in [JsValue::from_str("upright"), JsValue::NULL] {
        assert_eq!(
            error_field(linear_run(JsValue::UNDEFINED, about).unwrap_err()),
            "about"
        );
    }
}

#[wasm_bindgen_test]
fn the_linear_response_and_its_largest_difference_equal_the_cores() {
    let (js, config) = busy();
    let out = linear_run(js, "down".into()).unwrap();
    let expected: Vec<f64> = LinearResponse::new(&config, Equilibrium::Down)
        .unwrap()
        .flat_map(|s| s.to_row())
        .collect();
    assert_eq!(expected.len(), (config.steps() + 1) * 5);
    assert_eq!(bits(&floats(&get(&out, "rows"))), bits(&expected));
    let d = LinearDifference::of(&config, Equilibrium::Down).unwrap();
    assert_eq!(
        num(&out, "max_dtheta").to_bits(),
        d.max_dtheta_rad.to_bits()
    );
    assert_eq!(num(&out, "max_dtheta_at"), d.max_dtheta_at_s);
    assert_eq!(num(&out, "max_dx").to_bits(), d.max_dx_m.to_bits());
    assert!(get(&out, "diverged_at").is_null());
}

#[wasm_bindgen_test]
fn the_linear_response_from_5_20_60_and_90_degrees_gives_the_cores_periods_and_gaps() {
    let config = Config {
        forcing: Forcing {
            amplitude: 0.0,
            ..Forcing::default()
        },
        duration: 10.0,
        ..Config::default()
    };
    for theta0 in AMPLITUDE_DEMO_THETA0_RAD {
        let js = obj(&[
            ("amplitude", 0.0.into()),
            ("duration", 10.0.into()),
            ("theta0", theta0.into()),
        ]);
        let out = linear_run(js, "down".into()).unwrap();
        let core = AmplitudeRow::of(&config, theta0).unwrap();
        assert_eq!(opt(&out, "period"), core.period_s);
        assert_eq!(opt(&out, "linear_period"), core.linear_period_s);
        assert_eq!(num(&out, "max_dtheta"), core.difference.max_dtheta_rad);
        assert!(core.period_s.is_some());
    }
}

#[wasm_bindgen_test]
fn newtons_forces_and_the_terms_of_equation_25_are_the_cores_rows_per_sample() {
    let (js, config) = busy();
    let model = CartPendulum::new(config.params).unwrap();
    let mut newton = Vec::new();
    let mut terms = Vec::new();
    for s in config.trajectory().unwrap() {
        let f = config.forcing.force_n(s.t);
        let n = NewtonForces::at(&model, &s.state, f);
        newton.extend_from_slice(&[
            n.tension_n,
            n.shear_n,
            n.applied_n,
            n.rod_on_cart_n,
            n.cart_damping_n,
            n.spring_n,
            n.cart_mass_times_accel_n,
            n.rod_on_bob_n.x,
            n.rod_on_bob_n.y,
            n.bob_weight_n.y,
        ]);
        terms.extend_from_slice(&EquationTerms::at(&model, &s.state, f).to_array());
    }
    let samples = config.steps() + 1;
    assert_eq!(newton.len(), samples * NEWTON_ROW);
    assert_eq!(terms.len(), samples * TERMS_ROW);
    assert_eq!(bits(&newton_forces(js.clone()).unwrap()), bits(&newton));
    assert_eq!(bits(&equation_terms(js).unwrap()), bits(&terms));
}

#[wasm_bindgen_test]
fn the_stroboscopic_section_is_the_cores_and_empty_without_a_forcing_frequency() {
    let js = obj(&[("frequency", 0.3.into())]);
    let config = Config {
        forcing: Forcing {
            frequency: 0.3,
            ..Forcing::default()
        },
        ..Config::default()
    };
    let mut strobe = Stroboscope::new(&config).unwrap();
    let mut expected = Vec::new();
    for s in config.trajectory().unwrap() {
        strobe.push(s, |p| expected.extend_from_slice(&p.to_row()));
    }
    assert_eq!(expected.len(), 7 * 5);
    assert_eq!(bits(&stroboscope(js).unwrap()), bits(&expected));
    let still = obj(&[("frequency", 0.0.into())]);
    assert!(stroboscope(still).unwrap().is_empty());
}

#[wasm_bindgen_test]
fn convergence_rows_and_slopes_equal_the_cores_lab_and_a_diverged_run_has_no_errors() {
    let js = obj(&[
        ("k_spring", 10_000.0.into()),
        ("theta0", (-1.0).into()),
        ("amplitude", 0.0.into()),
    ]);
    let mut config = Config::default();
    config.params.k_spring = 10_000.0;
    config.initial.q.y = -1.0;
    config.forcing.amplitude = 0.0;
    let lab = ConvergenceLab::new(&config).unwrap();
    let points: Vec<_> = lab.points().collect();
    let out = convergence(js).unwrap();
    let rows: Vec<JsValue> = Array::from(&get(&out, "rows")).iter().collect();
    assert_eq!(rows.len(), points.len());
    let mut diverged = 0;
    for (row, point) in rows.iter().zip(&points) {
        assert_eq!(
            get(row, "integrator").as_string().unwrap(),
            point.integrator.name()
        );
        assert_eq!(num(row, "dt"), point.dt_s);
        let ms = num(row, "ms");
        assert!(ms.is_finite() && ms >= 0.0);
        match point.outcome {
            Outcome::Finished {
                error_x_m,
                error_theta_rad,
                energy_error_j,
                ..
            } => {
                assert_eq!(opt(row, "error_x"), Some(error_x_m));
                assert_eq!(opt(row, "error_theta"), Some(error_theta_rad));
                assert_eq!(opt(row, "energy_error"), Some(energy_error_j));
                assert_eq!(opt(row, "error_state"), point.state_error());
            }
            Outcome::Diverged { at_s } => {
                diverged += 1;
                assert_eq!(opt(row, "diverged_at"), Some(at_s));
                assert_eq!(opt(row, "error_x"), None);
                assert_eq!(opt(row, "energy_error"), None);
            }
            other => panic!("{other:?}"),
        }
    }
    assert!(
        diverged > 0,
        "the stiff spring makes the coarse Euler runs diverge"
    );
    let slopes: Vec<JsValue> = Array::from(&get(&out, "slopes")).iter().collect();
    for (js_slope, slope) in slopes.iter().zip(lab.slopes(&points)) {
        assert_eq!(
            get(js_slope, "integrator").as_string().unwrap(),
            slope.integrator.name()
        );
        assert_eq!(opt(js_slope, "slope"), slope.state);
        assert_eq!(opt(js_slope, "energy_slope"), slope.energy);
    }
}
