//! The binding in a real browser: defaults, error messages, bit-exact runs, and pixels.
//!
//! Run with `wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver
//! crates/cart-pendulum-wasm`.
#![cfg(target_arch = "wasm32")]

use cart_pendulum::{experiment, Config, Integrator, Waveform};
use cart_pendulum_wasm::{
    default_config, fields, integrators, limits, presets, Scene, SceneGeometry, Simulator,
};
use js_sys::{Array, Object};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::{bits, get, num, obj, text};

/// The rows the native core writes for `config`, and where it diverged.
fn core_rows(config: &Config) -> (Vec<f64>, Option<f64>) {
    let mut out = vec![0.0; (config.steps() + 1) * 5];
    let (n, trajectory) = config.write_rows(&mut out).unwrap();
    out.truncate(n * 5);
    (out, trajectory.diverged_at())
}

fn run(config: JsValue, duration: JsValue) -> (Simulator, Vec<f64>) {
    let mut sim = Simulator::new(Some(config)).unwrap();
    let rows = sim.run(Some(duration)).unwrap().to_vec();
    (sim, rows)
}

/// A small run that must still work: proves an earlier rejection did not trap the module.
fn assert_module_still_works() {
    let config = obj(&[("duration", 0.05.into())]);
    let (_, rows) = run(config, JsValue::UNDEFINED);
    assert_eq!(rows.len(), 51 * 5);
}

#[wasm_bindgen_test]
fn empty_config_and_missing_config_resolve_every_field_to_the_reports_default() {
    for input in [Object::new().into(), JsValue::UNDEFINED, JsValue::NULL] {
        let c = Simulator::new(Some(input)).unwrap().config();
        let expected = [
            ("m1", 1.0),
            ("m2", 0.3),
            ("l", 0.5),
            ("g", 9.81),
            ("b_cart", 0.0),
            ("b_pivot", 0.0),
            ("k_spring", 0.0),
            ("amplitude", 2.0),
            ("frequency", 0.5),
            ("phase", 0.0),
            ("x0", 0.0),
            ("theta0", 0.0),
            ("xdot0", 0.0),
            ("thetadot0", 0.0),
            ("dt", 0.001),
            ("duration", 20.0),
        ];
        for (field, value) in expected {
            assert_eq!(num(&c, field), value, "default of {field}");
        }
        assert_eq!(text(&c, "waveform"), "sin");
        assert_eq!(text(&c, "integrator"), "rk4");
        assert_eq!(
            Object::keys(c.unchecked_ref::<Object>()).length() as usize,
            cart_pendulum::FIELDS.len()
        );
    }
    let d = default_config();
    assert_eq!(num(&d, "m2"), 0.3);
    assert_eq!(text(&d, "integrator"), "rk4");
}

#[wasm_bindgen_test]
fn given_fields_override_defaults_and_the_resolved_config_echoes_them() {
    let input = obj(&[
        ("m1", 2.0.into()),
        ("m2", 1.0.into()),
        ("l", 0.75.into()),
        ("g", 1.62.into()),
        ("b_cart", 0.1.into()),
        ("b_pivot", 0.01.into()),
        ("k_spring", 40.0.into()),
        ("amplitude", 3.0.into()),
        ("frequency", 1.5.into()),
        ("phase", 0.25.into()),
        ("waveform", "cos".into()),
        ("x0", (-1.0).into()),
        ("theta0", 0.5.into()),
        ("xdot0", 0.2.into()),
        ("thetadot0", (-0.3).into()),
        ("dt", 0.002.into()),
        ("duration", 5.0.into()),
        ("integrator", "dopri5".into()),
    ]);
    let c = Simulator::new(Some(input.clone())).unwrap().config();
    for key in Object::keys(input.unchecked_ref::<Object>()).iter() {
        let key = key.as_string().unwrap();
        assert_eq!(get(&c, &key), get(&input, &key), "field {key}");
    }
}

/// One bad input: the field, its value, and text the message must contain.
struct Bad {
    field: &'static str,
    value: JsValue,
    expect: &'static str,
}

fn bad(field: &'static str, value: impl Into<JsValue>, expect: &'static str) -> Bad {
    Bad {
        field,
        value: value.into(),
        expect,
    }
}

#[wasm_bindgen_test]
fn each_bad_field_throws_a_real_error_naming_the_field_and_its_range_and_the_module_survives() {
    let cases = [
        bad("m1", f64::NAN, "0 < m1 ≤ 1000 kg"),
        bad("m1", 0.0, "0 < m1 ≤ 1000 kg"),
        bad("m2", -0.3, "0 < m2 ≤ 1000 kg"),
        bad("m2", "heavy", "0 < m2 ≤ 1000 kg"),
        bad("l", 0.0, "0 < l ≤ 100 m"),
        bad("l", 1e9, "0 < l ≤ 100 m"),
        bad("g", -9.81, "0 ≤ g ≤ 100 m/s²"),
        bad("g", f64::INFINITY, "0 ≤ g ≤ 100 m/s²"),
        bad("b_cart", -1.0, "0 ≤ b_cart ≤ 1000 N·s/m"),
        bad("b_pivot", true, "0 ≤ b_pivot ≤ 1000 N·m·s/rad"),
        bad("amplitude", -2.0, "0 ≤ amplitude ≤ 1000 N"),
        bad("frequency", 1e3, "0 ≤ frequency ≤ 100 Hz"),
        bad("phase", 7.0, "phase ≤ 6.283185307179586 rad"),
        bad("waveform", "square", "waveform must be \"sin\" or \"cos\""),
        bad("waveform", 1.0, "waveform must be \"sin\" or \"cos\""),
        bad("x0", 1e3, "-100 ≤ x0 ≤ 100 m"),
        bad("theta0", f64::NAN, "theta0 ≤ 6.283185307179586 rad"),
        bad("xdot0", f64::NEG_INFINITY, "-100 ≤ xdot0 ≤ 100 m/s"),
        bad("thetadot0", Array::new(), "-100 ≤ thetadot0 ≤ 100 rad/s"),
        bad("dt", 0.0, "0.00001 ≤ dt ≤ 0.1 s"),
        bad("dt", 1.0, "0.00001 ≤ dt ≤ 0.1 s"),
        bad("duration", -1.0, "0 < duration ≤ 600 s"),
        bad("duration", "20", "0 < duration ≤ 600 s"),
        bad("integrator", "euler", "integrator must be one of"),
        bad("integrator", 4.0, "integrator must be one of"),
        bad("mass", 1.0, "unknown field `mass`"),
    ];
    for case in cases {
        let input = obj(&[(case.field, case.value.clone())]);
        let thrown = match Simulator::new(Some(input)) {
            Ok(_) => panic!("{} = {:?} was accepted", case.field, case.value),
            Err(e) => e,
        };
        let error: &js_sys::Error = thrown
            .dyn_ref()
            .unwrap_or_else(|| panic!("{}: thrown value is not an Error", case.field));
        let message: String = error.message().into();
        assert!(
            message.contains(case.field) && message.contains(case.expect),
            "{} = {:?}: message {message:?} lacks {:?}",
            case.field,
            case.value,
            case.expect
        );
        assert_eq!(text(&thrown, "field"), case.field, "field property");
        assert_module_still_works();
    }
}

#[wasm_bindgen_test]
fn a_run_with_too_many_samples_is_refused_naming_duration_and_dt() {
    let input = obj(&[("dt", 1e-5.into()), ("duration", 600.0.into())]);
    let e: js_sys::Error = Simulator::new(Some(input))
        .err()
        .unwrap()
        .dyn_into()
        .unwrap();
    let message: String = e.message().into();
    assert!(
        message.contains("duration / dt") && message.contains("1000000"),
        "{message}"
    );
    assert_module_still_works();
}

#[wasm_bindgen_test]
fn a_config_that_is_not_a_plain_object_is_refused_without_trapping() {
    let array: JsValue = Array::of1(&1.0.into()).into();
    for input in [JsValue::from(5.0), "m1=2".into(), true.into(), array] {
        let e: js_sys::Error = Simulator::new(Some(input))
            .err()
            .unwrap()
            .dyn_into()
            .unwrap();
        assert!(String::from(e.message()).contains("plain object"));
        assert_module_still_works();
    }
}

#[wasm_bindgen_test]
fn a_bad_run_duration_throws_naming_duration_and_keeps_the_previous_run() {
    let (mut sim, first) = run(obj(&[("duration", 1.0.into())]), JsValue::UNDEFINED);
    for duration in [
        JsValue::from(f64::NAN),
        (-1.0).into(),
        0.0.into(),
        601.0.into(),
        "5".into(),
    ] {
        let e: js_sys::Error = sim.run(Some(duration)).err().unwrap().dyn_into().unwrap();
        let message: String = e.message().into();
        assert!(message.contains("0 < duration ≤ 600 s"), "{message}");
        assert_eq!(bits(&sim.rows().to_vec()), bits(&first));
        assert_eq!(num(&sim.config(), "duration"), 1.0);
    }
}

#[wasm_bindgen_test]
fn run_without_a_duration_uses_the_configs_and_returns_one_row_per_step_including_t0() {
    let (sim, rows) = run(
        obj(&[("duration", 2.0.into()), ("dt", 0.01.into())]),
        JsValue::UNDEFINED,
    );
    assert_eq!(rows.len(), 201 * 5);
    assert_eq!(sim.sample_count(), 201);
    assert_eq!(rows[0], 0.0);
    assert!((rows[200 * 5] - 2.0).abs() < 1e-12);
    assert_eq!(sim.diverged_at(), None);
    assert_eq!(sim.divergence_message(), None);
    // An omitted argument (JS `undefined` as None) behaves like an explicit `undefined`.
    let mut omitted = Simulator::new(None).unwrap();
    let full = omitted.run(None).unwrap();
    assert_eq!(full.length(), 20_001 * 5);
}

#[wasm_bindgen_test]
fn run_equals_the_native_core_bit_for_bit_under_every_integrator() {
    for integrator in Integrator::ALL {
        let native = Config {
            integrator,
            duration: 5.0,
            ..Config::default()
        };
        let input = obj(&[
            ("integrator", integrator.name().into()),
            ("duration", 5.0.into()),
        ]);
        let (sim, rows) = run(input, JsValue::UNDEFINED);
        let (expected, _) = core_rows(&native);
        assert_eq!(bits(&rows), bits(&expected), "{}", integrator.name());
        assert_eq!(bits(&sim.rows().to_vec()), bits(&expected));
    }
}

#[wasm_bindgen_test]
fn each_preset_config_runs_bit_for_bit_like_the_cores_experiment_for_the_full_20_s() {
    let list: Array = presets().dyn_into().unwrap();
    assert_eq!(list.length(), 4);
    for (i, preset) in list.iter().enumerate() {
        let n = i as u8 + 1;
        let core = experiment(n).unwrap();
        assert_eq!(num(&preset, "number"), f64::from(n));
        assert_eq!(num(&preset, "figure"), f64::from(core.figure));
        assert_eq!(text(&preset, "label"), core.label);
        let (_, rows) = run(get(&preset, "config"), 20.0.into());
        let (expected, _) = core_rows(&core.config);
        assert_eq!(rows.len(), 20_001 * 5);
        assert_eq!(bits(&rows), bits(&expected), "experiment {n}");
    }
}

#[wasm_bindgen_test]
fn presets_carry_the_reports_table_values() {
    let list: Array = presets().dyn_into().unwrap();
    let sixty = -core::f64::consts::FRAC_PI_3;
    // (m2, amplitude, waveform, theta0) per docs/physics.md's table; all m1 = 1, l = 0.5, g = 9.81, 20 s.
    let table = [
        (0.3, 0.0, "sin", sixty),
        (0.3, 2.0, "sin", 0.0),
        (0.3, 2.0, "cos", 0.0),
        (1.0, 2.0, "sin", sixty),
    ];
    for (preset, (m2, amplitude, waveform, theta0)) in list.iter().zip(table) {
        let c = get(&preset, "config");
        assert_eq!(num(&c, "m1"), 1.0);
        assert_eq!(num(&c, "m2"), m2);
        assert_eq!(num(&c, "l"), 0.5);
        assert_eq!(num(&c, "g"), 9.81);
        assert_eq!(num(&c, "amplitude"), amplitude);
        assert_eq!(text(&c, "waveform"), waveform);
        assert_eq!(num(&c, "theta0"), theta0);
        assert_eq!(num(&c, "duration"), 20.0);
        assert_eq!(num(&c, "dt"), 0.001);
        assert_eq!(text(&c, "integrator"), "seed-euler");
        if amplitude > 0.0 {
            assert_eq!(num(&c, "frequency"), 0.5, "2 sin πt is 0.5 Hz");
        }
    }
}

#[wasm_bindgen_test]
fn integrators_and_limits_list_what_the_page_builds_its_controls_from() {
    let list: Array = integrators().dyn_into().unwrap();
    let got: Vec<(String, String)> = list
        .iter()
        .map(|i| (text(&i, "name"), text(&i, "label")))
        .collect();
    let want = [
        ("seed-euler", "Report's Euler (faithful)"),
        ("semi-implicit-euler", "Semi-implicit Euler"),
        ("rk4", "RK4"),
        ("dopri5", "Adaptive Dormand–Prince"),
    ];
    assert_eq!(got.len(), want.len());
    for ((name, label), (wn, wl)) in got.iter().zip(want) {
        assert_eq!((name.as_str(), label.as_str()), (wn, wl));
    }
    let l = limits();
    let m1 = get(&l, "m1");
    assert_eq!(num(&m1, "min"), 0.0);
    assert_eq!(num(&m1, "max"), 1000.0);
    assert_eq!(get(&m1, "minExclusive"), JsValue::TRUE);
    assert_eq!(text(&m1, "unit"), "kg");
    assert_eq!(text(&m1, "text"), "0 < m1 ≤ 1000 kg");
    for field in [
        "m2",
        "l",
        "g",
        "amplitude",
        "frequency",
        "phase",
        "x0",
        "theta0",
        "dt",
        "duration",
    ] {
        assert_eq!(text(&get(&l, field), "field"), field);
    }
}

#[wasm_bindgen_test]
fn forces_hold_f_of_t_at_every_sample_and_sin_and_cos_give_different_trajectories() {
    let (sin_sim, sin_rows) = run(obj(&[("duration", 4.0.into())]), JsValue::UNDEFINED);
    let forces = sin_sim.forces().to_vec();
    assert_eq!(forces.len(), sin_rows.len() / 5);
    let forcing = cart_pendulum::Forcing::default();
    for (row, f) in sin_rows.chunks_exact(5).zip(&forces) {
        assert_eq!(f.to_bits(), forcing.force_n(row[0]).to_bits());
    }
    let cos = obj(&[("duration", 4.0.into()), ("waveform", "cos".into())]);
    let (cos_sim, cos_rows) = run(cos, JsValue::UNDEFINED);
    assert_eq!(cos_sim.forces().to_vec()[0], 2.0);
    assert_ne!(bits(&sin_rows), bits(&cos_rows));
    let cos_native = Config {
        forcing: cart_pendulum::Forcing {
            waveform: Waveform::Cos,
            ..forcing
        },
        duration: 4.0,
        ..Config::default()
    };
    assert_eq!(bits(&cos_rows), bits(&core_rows(&cos_native).0));
}

#[wasm_bindgen_test]
fn a_diverging_run_returns_the_good_rows_and_tells_when_and_what_to_do() {
    // ω Δt ≈ 11 under the report's explicit scheme: the amplitude explodes within steps.
    let input = obj(&[
        ("l", 0.01.into()),
        ("g", 100.0.into()),
        ("theta0", 0.5.into()),
        ("dt", 0.1.into()),
        ("integrator", "seed-euler".into()),
    ]);
    let (sim, rows) = run(input, JsValue::UNDEFINED);
    let t = sim.diverged_at().expect("the run diverges");
    assert!(t > 0.0 && t < 20.0);
    let native = Config {
        params: cart_pendulum::Parameters {
            l: 0.01,
            g: 100.0,
            ..Default::default()
        },
        initial: cart_pendulum::State::new(0.0, 0.5, 0.0, 0.0),
        dt: 0.1,
        integrator: Integrator::SeedEuler,
        ..Config::default()
    };
    let (expected, expected_t) = core_rows(&native);
    assert_eq!(bits(&rows), bits(&expected));
    assert_eq!(Some(t), expected_t);
    assert!(rows.iter().all(|v| v.is_finite()));
    let message = sim.divergence_message().unwrap();
    assert!(
        message.starts_with("the report’s Euler integrator diverged at t = "),
        "{message}"
    );
    assert!(
        message.ends_with(
            " s; lower Δt (now 0.1 s) or choose Adaptive Dormand–Prince (adaptive step)"
        ),
        "{message}"
    );
}

#[wasm_bindgen_test]
fn a_run_in_pieces_gives_the_rows_of_one_run_bit_for_bit() {
    for integrator in ["seed-euler", "rk4", "dopri5"] {
        let config = obj(&[("duration", 2.0.into()), ("integrator", integrator.into())]);
        let (_, whole) = run(config.clone(), JsValue::UNDEFINED);
        let mut sim = Simulator::new(Some(config)).unwrap();
        sim.run_start().unwrap();
        let mut calls = 0;
        while !sim.run_more(333) {
            calls += 1;
            assert_eq!(sim.sample_count(), calls * 333);
        }
        assert_eq!(calls, 2001 / 333);
        assert_eq!(bits(&sim.rows().to_vec()), bits(&whole), "{integrator}");
        assert_eq!(sim.diverged_at(), None);
    }
}

#[wasm_bindgen_test]
fn a_stiff_set_up_under_rk4_is_told_to_try_the_adaptive_step_not_rk4() {
    let input = js_sys::Object::new();
    for (k, v) in [("m1", 0.001), ("m2", 1000.0)] {
        js_sys::Reflect::set(&input, &k.into(), &v.into()).unwrap();
    }
    let (sim, _) = run(input.clone().into(), JsValue::UNDEFINED);
    let message = sim.divergence_message().expect("RK4 diverges");
    assert!(
        message.starts_with("the RK4 integrator diverged at t = "),
        "{message}"
    );
    assert!(!message.contains("choose RK4"), "{message}");
    assert!(
        message
            .contains("lower Δt (now 0.001 s) or choose Adaptive Dormand–Prince (adaptive step)"),
        "{message}"
    );
    assert!(
        message.ends_with(
            "; this set-up is stiff: m₂/m₁ = 1000000, so try a lighter bob or a heavier cart"
        ),
        "{message}"
    );
    js_sys::Reflect::set(&input, &"integrator".into(), &"dopri5".into()).unwrap();
    let (sim, _) = run(input.into(), JsValue::UNDEFINED);
    assert_eq!(sim.divergence_message(), None, "Dormand–Prince runs it");
}

fn canvas(css_w: u32, css_h: u32, ratio: f64) -> CanvasRenderingContext2d {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    canvas.set_width((f64::from(css_w) * ratio) as u32);
    canvas.set_height((f64::from(css_h) * ratio) as u32);
    canvas
        .get_context("2d")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap()
}

fn pixel(ctx: &CanvasRenderingContext2d, x: f64, y: f64) -> [u8; 4] {
    let data = ctx
        .get_image_data(x.floor(), y.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    [data[0], data[1], data[2], data[3]]
}

const BLACK: [u8; 4] = [0, 0, 0, 255];
const WHITE: [u8; 4] = [255, 255, 255, 255];
const CART_FILL: [u8; 4] = [0x9e, 0xc5, 0xe8, 255];
const WHEEL: [u8; 4] = [0x3a, 0x3a, 0x3a, 255];
const ARROW: [u8; 4] = [0xd9, 0x48, 0x0f, 255];

#[wasm_bindgen_test]
fn the_bob_is_black_where_the_geometry_puts_it_and_far_pixels_are_background_at_any_pixel_ratio() {
    let preset = get(&presets().dyn_into::<Array>().unwrap().get(0), "config");
    let (sim, rows) = run(preset, JsValue::UNDEFINED);
    let scene = sim.scene();
    let (w, h) = (480.0, 300.0);
    for ratio in [1.0, 2.0] {
        for i in [0usize, 700, 1300, 20_000] {
            let ctx = canvas(w as u32, h as u32, ratio);
            sim.draw_frame(&ctx, i as f64, w, h, ratio);
            let (x, theta) = (rows[i * 5 + 1], rows[i * 5 + 2]);
            let bob = scene.bob_pixel(w, h, x, theta);
            assert_eq!(scene.bob_pixel_xy(w, h, x, theta), (bob[0], bob[1]));
            assert_eq!(
                pixel(&ctx, bob[0] * ratio, bob[1] * ratio),
                BLACK,
                "bob at sample {i}, ratio {ratio}"
            );
            // Top corners: above the track, beyond any reach of the rod from the hinge.
            assert_eq!(pixel(&ctx, 2.0 * ratio, 2.0 * ratio), WHITE);
            assert_eq!(pixel(&ctx, (w - 3.0) * ratio, 2.0 * ratio), WHITE);
        }
    }
}

#[wasm_bindgen_test]
fn the_cart_and_wheels_sit_where_the_reports_drawing_code_puts_them() {
    let scene = Scene::new(0.5, -0.2, 0.3, 2.0);
    let g = scene.geometry();
    assert_eq!(g.cart_height, 0.125);
    assert_eq!(g.cart_width, 0.3125);
    assert_eq!(g.bob_radius, 0.01875);
    assert_eq!(g.wheel_diameter, 0.0625);
    let (w, h, x, theta) = (600.0, 400.0, 0.1, 0.0);
    let ctx = canvas(600, 400, 1.0);
    scene.draw(&ctx, w, h, 1.0, x, theta, 0.0, None);
    let d = g.wheel_diameter;
    let at = |wx: f64, wy: f64| {
        let p = scene.to_pixel(w, h, wx, wy);
        pixel(&ctx, p[0], p[1])
    };
    // Cart body, away from the rod and the hinge pin.
    assert_eq!(
        at(x - g.cart_width / 4.0, d + 0.75 * g.cart_height),
        CART_FILL
    );
    assert_eq!(
        at(x + g.cart_width / 4.0, d + 0.25 * g.cart_height),
        CART_FILL
    );
    // Wheel centres: left edges at x − 2d and x + d, diameter d, resting on y = 0.
    assert_eq!(at(x - 1.5 * d, d / 2.0), WHEEL);
    assert_eq!(at(x + 1.5 * d, d / 2.0), WHEEL);
    // Between the wheels, under the cart, is empty.
    assert_eq!(at(x - 0.5 * d, d / 2.0), WHITE);
    // The bob hangs straight down at θ = 0.
    assert_eq!(at(x, d + g.cart_height / 2.0 - 0.5), BLACK);
    // No force: no arrow colour anywhere along the cart's centre line.
    let y = d + g.cart_height / 2.0;
    assert_ne!(at(x + 0.3, y), ARROW);
    assert_ne!(at(x - 0.3, y), ARROW);
}

#[wasm_bindgen_test]
fn the_view_frames_the_whole_motion_at_equal_scales_centred_in_the_canvas() {
    let (l, x_min, x_max) = (0.5, -0.4, 1.6);
    let scene = Scene::new(l, x_min, x_max, 0.0);
    let d = scene.geometry().wheel_diameter;
    let centre_y = d + l / 8.0;
    let (w, h) = (800.0, 300.0);
    let span_x = x_max - x_min + 2.0 * (l + d);
    let span_y = 2.0 * (l + d);
    let s = (w / span_x).min(h / span_y);
    assert!((scene.pixels_per_metre(w, h) - s).abs() < 1e-9);
    let mid = scene.to_pixel(w, h, (x_min + x_max) / 2.0, centre_y);
    assert!((mid[0] - w / 2.0).abs() < 1e-9 && (mid[1] - h / 2.0).abs() < 1e-9);
    // A bob swung horizontal at either end of the range, or straight up, stays inside.
    for (x, theta) in [
        (x_min, -core::f64::consts::FRAC_PI_2),
        (x_max, core::f64::consts::FRAC_PI_2),
        (x_max, core::f64::consts::PI),
    ] {
        let p = scene.bob_pixel(w, h, x, theta);
        assert!(
            p[0] >= 0.0 && p[0] <= w && p[1] >= 0.0 && p[1] <= h,
            "{p:?}"
        );
    }
    // Equal scales: one metre is as many pixels across as up.
    let a = scene.to_pixel(w, h, 0.0, 0.0);
    let b = scene.to_pixel(w, h, 1.0, 1.0);
    assert!(((b[0] - a[0]) - (a[1] - b[1])).abs() < 1e-9);
}

#[wasm_bindgen_test]
fn the_force_arrow_points_the_way_the_force_pushes_and_grows_with_it() {
    let scene = Scene::new(0.5, 0.0, 0.0, 2.0);
    let g = scene.geometry();
    let y = g.pivot_height();
    let (w, h) = (600.0, 400.0);
    // Beyond the cart's half width (0.156 m), inside 0.9 l · |f| / max.
    let probe = 0.3;
    for (force, right, left) in [(2.0, true, false), (-2.0, false, true), (0.5, false, false)] {
        let ctx = canvas(600, 400, 1.0);
        scene.draw(&ctx, w, h, 1.0, 0.0, 0.0, force, None);
        let at = |wx: f64| {
            let p = scene.to_pixel(w, h, wx, y);
            pixel(&ctx, p[0], p[1])
        };
        assert_eq!(at(probe) == ARROW, right, "f = {force}: right side");
        assert_eq!(at(-probe) == ARROW, left, "f = {force}: left side");
    }
}

/// Purple of run B's ghost (#9c36b5), seen through its 0.85 alpha over white.
fn is_ghost_purple([r, g, b, _]: [u8; 4]) -> bool {
    r > g + 40 && b > g + 60
}

#[wasm_bindgen_test]
fn run_b_is_drawn_as_a_purple_ring_and_outline_over_run_a_by_the_same_scene() {
    let scene = Scene::new(0.5, 0.0, 1.0, 0.0);
    let (w, h) = (600.0, 400.0);
    let ctx = canvas(600, 400, 1.0);
    scene.draw(&ctx, w, h, 1.0, 0.0, 0.0, 0.0, None);
    // B: a longer rod, swung left, at the other end of the range.
    let (bx, btheta, bl) = (1.0, -core::f64::consts::FRAC_PI_2, 0.6);
    scene.draw_ghost(&ctx, w, h, 1.0, bx, btheta, bl, None);
    let s = scene.pixels_per_metre(w, h);
    let gb = SceneGeometry::new(bl);
    let pivot_y = gb.pivot_height();
    let bob = scene.to_pixel(w, h, bx - bl, pivot_y);
    let radius = (0.15 * bl / 4.0 * s).max(5.0);
    // The ring's stroke is purple; inside it, off the (horizontal) rod, is left unfilled,
    // and run A's bob is still black.
    assert!(is_ghost_purple(pixel(&ctx, bob[0], bob[1] + radius)));
    assert_eq!(pixel(&ctx, bob[0], bob[1] + radius / 2.0), WHITE);
    let a_bob = scene.bob_pixel(w, h, 0.0, 0.0);
    assert_eq!(pixel(&ctx, a_bob[0], a_bob[1]), BLACK);
    // The cart outline's bottom-left corner (a dash starts there) is purple; inside is white.
    let corner = scene.to_pixel(w, h, bx - gb.cart_width / 2.0, gb.wheel_diameter);
    assert!(is_ghost_purple(pixel(
        &ctx,
        corner[0] + 1.0,
        corner[1] - 1.0
    )));
    let inside = scene.to_pixel(
        w,
        h,
        bx - gb.cart_width / 4.0,
        pivot_y + gb.cart_height / 4.0,
    );
    assert_eq!(pixel(&ctx, inside[0], inside[1]), WHITE);
}

#[wasm_bindgen_test]
fn a_wall_spring_zig_zags_from_the_left_edge_to_the_cart_and_is_left_out_off_screen() {
    let scene = Scene::new(0.5, 0.0, 1.0, 0.0);
    let g = scene.geometry();
    let (w, h) = (600.0, 400.0);
    let ctx = canvas(600, 400, 1.0);
    scene.draw(&ctx, w, h, 1.0, 1.0, 0.0, 0.0, Some(true));
    let (end_x, y) = {
        let p = scene.to_pixel(w, h, 1.0 - g.cart_width / 2.0, g.pivot_height());
        (p[0], p[1])
    };
    // Along the cart's centre line the zig-zag crosses y at every half pitch: some pixel
    // in each tenth of the span is drawn, and nothing right above the zig-zag is.
    let amplitude = (g.cart_height * scene.pixels_per_metre(w, h) / 4.0).max(3.0);
    for k in 0..10 {
        let (from, to) = (end_x * f64::from(k) / 10.0, end_x * f64::from(k + 1) / 10.0);
        let drawn = (from as u32..to as u32).any(|px| {
            (-amplitude as i32..=amplitude as i32)
                .any(|dy| pixel(&ctx, f64::from(px), y + f64::from(dy)) != WHITE)
        });
        assert!(drawn, "spring drawn between {from} and {to} px");
    }
    assert_eq!(pixel(&ctx, end_x / 2.0, y - amplitude - 4.0), WHITE);
    // A cart whose left side is off the canvas has no spring to show.
    let ctx = canvas(600, 400, 1.0);
    let far = Scene::new(0.5, 50.0, 50.0, 0.0);
    far.draw(&ctx, w, h, 1.0, -10.0, 0.0, 0.0, Some(true));
    let left = far.to_pixel(w, h, -10.0, g.pivot_height());
    assert_eq!(pixel(&ctx, 2.0, left[1]), WHITE);
}

#[wasm_bindgen_test]
fn draw_frame_draws_the_wall_spring_only_for_a_run_with_one() {
    let (w, h) = (600.0, 300.0);
    // Left of the cart at its centre height, where only a spring can be.
    let spring_pixels = |k_spring: f64| {
        let config = obj(&[
            ("k_spring", k_spring.into()),
            ("x0", 0.5.into()),
            ("amplitude", 0.0.into()),
            ("duration", 0.01.into()),
        ]);
        let (sim, _) = run(config, JsValue::UNDEFINED);
        let ctx = canvas(600, 300, 1.0);
        sim.draw_frame(&ctx, 0.0, w, h, 1.0);
        let scene = sim.scene();
        let g = scene.geometry();
        let end = scene.to_pixel(w, h, 0.5 - g.cart_width / 2.0, g.pivot_height());
        let amplitude = (g.cart_height * scene.pixels_per_metre(w, h) / 4.0).max(3.0) as i32;
        (1..end[0] as u32 - 1)
            .filter(|&px| {
                (-amplitude..=amplitude)
                    .any(|dy| pixel(&ctx, f64::from(px), end[1] + f64::from(dy)) != WHITE)
            })
            .count()
    };
    assert_eq!(spring_pixels(0.0), 0);
    assert!(spring_pixels(20.0) > 20);
}

#[wasm_bindgen_test]
fn drawing_with_nonsense_numbers_neither_traps_nor_throws() {
    let sim = Simulator::new(None).unwrap();
    let ctx = canvas(100, 100, 1.0);
    // No run yet, index out of range, NaN sizes: all must draw something harmless.
    sim.draw_frame(&ctx, 1e12, 100.0, 100.0, 1.0);
    sim.draw_frame(&ctx, f64::NAN, f64::NAN, -5.0, f64::INFINITY);
    let scene = Scene::new(f64::NAN, f64::INFINITY, -f64::INFINITY, f64::NAN);
    scene.draw(
        &ctx,
        0.0,
        0.0,
        0.0,
        f64::NAN,
        f64::NAN,
        f64::NAN,
        Some(true),
    );
    assert!(scene.l() > 0.0);
    assert_module_still_works();
}

#[wasm_bindgen_test]
fn fields_lists_every_row_of_the_core_table_in_order_with_its_range_display_and_slider() {
    let list: Array = fields().dyn_into().unwrap();
    assert_eq!(list.length() as usize, cart_pendulum::FIELDS.len());
    for (row, f) in list.iter().zip(cart_pendulum::FIELDS) {
        assert_eq!(text(&row, "name"), f.name);
        assert_eq!(text(&row, "symbol"), f.symbol);
        assert_eq!(text(&row, "group"), f.group.name());
        match f.number() {
            Some(n) => {
                assert_eq!(text(&row, "kind"), "number");
                assert_eq!(num(&row, "default"), n.default);
                assert_eq!(
                    (num(&row, "min"), num(&row, "max")),
                    (n.range.min, n.range.max)
                );
                assert_eq!(text(&row, "text"), n.range.to_string());
                assert_eq!(num(&get(&row, "display"), "scale"), n.display.scale);
                let slider = get(&row, "slider");
                match n.slider {
                    Some(s) => assert_eq!(num(&slider, "step"), s.step),
                    None => assert!(slider.is_null(), "{} slider", f.name),
                }
            }
            None => {
                assert_eq!(text(&row, "kind"), "choice");
                let choices: Array = get(&row, "choices").dyn_into().unwrap();
                assert_eq!(choices.length() as usize, f.choice().unwrap().choices.len());
            }
        }
    }
    // Spot checks of the shape the page relies on.
    let theta0 = list.iter().find(|r| text(r, "name") == "theta0").unwrap();
    assert_eq!(text(&get(&theta0, "display"), "unit"), "°");
    assert_eq!(num(&get(&theta0, "slider"), "max"), 180.0);
    let cos = get(
        &get(&list.get(10), "choices")
            .dyn_into::<Array>()
            .unwrap()
            .get(1),
        "label",
    );
    assert_eq!(cos.as_string().unwrap(), "cos (sin shifted by 90°)");
}

#[wasm_bindgen_test]
fn a_wall_spring_given_through_the_js_config_runs_as_the_core_runs_it_to_the_bit() {
    let input = obj(&[("k_spring", 50.0.into()), ("x0", 0.2.into())]);
    let (sim, rows) = run(input, JsValue::UNDEFINED);
    let mut config = Config::default();
    config.params.k_spring = 50.0;
    config.initial.q.x = 0.2;
    assert_eq!(bits(&rows), bits(&core_rows(&config).0));
    assert_eq!(num(&sim.config(), "k_spring"), 50.0);
    let bad = Simulator::new(Some(obj(&[("k_spring", (-1.0).into())])));
    let message = bad
        .err()
        .unwrap()
        .dyn_into::<js_sys::Error>()
        .unwrap()
        .message();
    assert_eq!(
        String::from(message),
        "k_spring (wall spring stiffness) = -1 is out of range: allowed is 0 ≤ k_spring ≤ 10000 N/m"
    );
}
