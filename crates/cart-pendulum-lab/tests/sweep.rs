//! The JS sweep API in a real browser: its cells are the core's to the bit, any subset is
//! the same numbers as the whole, its CSV is the CLI's text, and bad grids throw `Error`s
//! naming the field and its range without trapping the module.
#![cfg(target_arch = "wasm32")]

use cart_pendulum::{
    linear_response, natural_frequencies_hz, Axis, Config, Grid, Measure, Parameters,
};
use cart_pendulum_lab::{linear_response_js, natural_frequencies, sweep_cells, sweep_measures};
use cart_pendulum_wasm::Simulator;
use js_sys::Array;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[path = "../../cart-pendulum-wasm/tests/common/mod.rs"]
mod common;
use common::{bits, get, obj};

fn axis(field: &str, start: f64, stop: f64, count: f64) -> JsValue {
    obj(&[
        ("field", field.into()),
        ("start", start.into()),
        ("stop", stop.into()),
        ("count", count.into()),
    ])
}

fn axes(list: &[JsValue]) -> JsValue {
    list.iter().collect::<Array>().into()
}

const PI: f64 = std::f64::consts::PI;

/// The grid of the committed CLI fixture (see the CLI's tests/sweep.rs for its command).
fn fixture_grid_js() -> (JsValue, JsValue) {
    let config = obj(&[("duration", 5.0.into()), ("theta0", 1e-9.into())]);
    let grid = axes(&[
        axis("amplitude", 0.0, 3.0, 4.0),
        axis("phase", -PI, PI, 4.0),
    ]);
    (config, grid)
}

fn fixture_grid_core() -> Grid {
    let base = Config {
        duration: 5.0,
        initial: cart_pendulum::State::new(0.0, 1e-9, 0.0, 0.0),
        ..Config::default()
    };
    Grid::new(
        base,
        &[
            Axis::new("amplitude", 0.0, 3.0, 4.0).unwrap(),
            Axis::new("phase", -PI, PI, 4.0).unwrap(),
        ],
    )
    .unwrap()
}

/// `value` as JavaScript's `String(value)` writes it.
fn js_string(value: f64) -> String {
    js_sys::Number::from(value)
        .to_string_with_radix(10)
        .unwrap()
        .into()
}

/// The message of a thrown `Error`, and its `field`.
fn thrown(result: Result<impl Sized, JsValue>) -> (String, String) {
    let Err(error) = result else {
        panic!("expected an Error")
    };
    assert!(error.is_instance_of::<js_sys::Error>());
    let message = get(&error, "message").as_string().unwrap();
    (
        message,
        get(&error, "field").as_string().unwrap_or_default(),
    )
}

#[wasm_bindgen_test]
fn every_cell_of_the_js_sweep_equals_the_core_sweep_to_the_bit() {
    let (config, grid) = fixture_grid_js();
    let js = sweep_cells(config, grid, 0.0, 16.0).unwrap();
    let core = fixture_grid_core();
    // Each row: the two swept values, then the measures.
    let expected: Vec<f64> = (0..16)
        .flat_map(|k| {
            let mut row = core.cell_values(k).to_vec();
            row.extend(core.run_cell(k).unwrap().to_array());
            row
        })
        .collect();
    assert_eq!(js.len(), 16 * (2 + Measure::ALL.len()));
    assert_eq!(bits(&js), bits(&expected));
}

#[wasm_bindgen_test]
fn any_run_of_cells_is_the_same_numbers_as_that_slice_of_the_whole_grid() {
    let (config, grid) = fixture_grid_js();
    let whole = sweep_cells(config.clone(), grid.clone(), 0.0, 16.0).unwrap();
    let n = 2 + Measure::ALL.len();
    for (first, count) in [(0, 1), (5, 3), (15, 1), (16, 0)] {
        let part = sweep_cells(config.clone(), grid.clone(), first as f64, count as f64).unwrap();
        assert_eq!(
            bits(&part),
            bits(&whole[first * n..(first + count) * n]),
            "{first}+{count}"
        );
    }
}

#[wasm_bindgen_test]
fn the_csv_the_page_writes_from_the_js_sweep_is_the_clis_text() {
    let (config, grid) = fixture_grid_js();
    let mut header = vec!["amplitude".to_owned(), "phase".to_owned()];
    header.extend(sweep_measures().iter().map(|m| m.as_string().unwrap()));
    let rows = sweep_cells(config, grid, 0.0, 16.0).unwrap();
    // What the page does: String(x) for each number, commas, a newline per cell.
    let mut csv = header.join(",") + "\n";
    for row in rows.chunks(header.len()) {
        let text: Vec<String> = row.iter().map(|&v| js_string(v)).collect();
        csv += &(text.join(",") + "\n");
    }
    assert_eq!(csv, include_str!("data/sweep_amplitude_phase.csv"));
}

#[wasm_bindgen_test]
fn a_one_axis_row_is_its_value_then_the_measures_in_the_listed_order() {
    let grid = || axes(&[axis("m2", 0.1, 0.5, 5.0)]);
    let rows = sweep_cells(JsValue::UNDEFINED, grid(), 0.0, 5.0).unwrap();
    let core = Grid::new(
        Config::default(),
        &[Axis::new("m2", 0.1, 0.5, 5.0).unwrap()],
    )
    .unwrap();
    let values: Vec<f64> = rows.chunks(8).map(|r| r[0]).collect();
    let expected: Vec<f64> = (0..5).map(|k| core.cell_values(k)[0]).collect();
    assert_eq!(bits(&values), bits(&expected));
    let names: Vec<String> = sweep_measures()
        .iter()
        .map(|m| m.as_string().unwrap())
        .collect();
    let expected: Vec<&str> = Measure::ALL.iter().map(|m| m.name()).collect();
    assert_eq!(names, expected);
    // count = 0 checks the grid and computes nothing.
    assert!(sweep_cells(JsValue::UNDEFINED, grid(), 0.0, 0.0)
        .unwrap()
        .is_empty());
}

#[wasm_bindgen_test]
fn bad_grids_throw_errors_naming_the_field_and_range_and_the_module_keeps_working() {
    let run = |grid: JsValue| thrown(sweep_cells(JsValue::UNDEFINED, grid, 0.0, 1.0));
    let (m, f) = run(axes(&[axis("mass", 0.0, 1.0, 2.0)]));
    assert!(
        m.starts_with("mass: unknown field; sweepable fields are m1, m2,"),
        "{m}"
    );
    assert_eq!(f, "grid");
    let (m, f) = run(axes(&[axis("m1", 0.0, 1.0, 2.0)]));
    assert_eq!(
        m,
        "m1 (cart mass) = 0 is out of range: allowed is 0 < m1 ≤ 1000 kg"
    );
    assert_eq!(f, "m1");
    let (m, _) = run(axes(&[axis("m1", 1.0, 2.0, 4097.0)]));
    assert_eq!(
        m,
        "m1: count = 4097 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"
    );
    let (m, _) = run(axes(&[axis("m1", 1.0, 2.0, 2.5)]));
    assert_eq!(
        m,
        "m1: count = 2.5 is out of range: allowed is a whole number 1 ≤ count ≤ 4096"
    );
    let (m, _) = run(axes(&[
        axis("m1", 1.0, 2.0, 2.0),
        axis("phase", 0.0, 9.0, 2.0),
    ]));
    assert!(
        m.starts_with("phase (force phase) = 9 is out of range"),
        "{m}"
    );
    let three = axis("m1", 1.0, 2.0, 2.0);
    let (m, _) = run(axes(&[three.clone(), three.clone(), three]));
    assert_eq!(m, "3 axes given: a sweep has 1 or 2 (one per swept field)");
    let (m, _) = run(axes(&[]));
    assert_eq!(m, "0 axes given: a sweep has 1 or 2 (one per swept field)");
    let (m, _) = run(axes(&[obj(&[("field", "m1".into())])]));
    assert!(
        m.starts_with("each grid axis must be { field, start, stop, count }"),
        "{m}"
    );
    let (m, _) = run(JsValue::from_str("m1=1:2:3"));
    assert!(m.starts_with("grid must be an array"), "{m}");
    // The config is read as the Simulator reads it.
    let (m, f) = thrown(sweep_cells(
        obj(&[("m2", (-1.0).into())]),
        axes(&[axis("m1", 1.0, 2.0, 2.0)]),
        0.0,
        1.0,
    ));
    assert!(
        m.starts_with("m2 (pendulum mass) = -1 is out of range"),
        "{m}"
    );
    assert_eq!(f, "m2");
    // Cells outside the grid, and a count past what is left of it.
    let grid = || axes(&[axis("m1", 1.0, 2.0, 4.0)]);
    let (m, f) = thrown(sweep_cells(JsValue::UNDEFINED, grid(), 5.0, 1.0));
    assert_eq!(
        (m.as_str(), f.as_str()),
        (
            "firstCell = 5 is out of range: allowed is a whole number 0 ≤ firstCell ≤ 4",
            "firstCell"
        )
    );
    let (m, _) = thrown(sweep_cells(JsValue::UNDEFINED, grid(), 2.0, 3.0));
    assert_eq!(
        m,
        "count = 3 is out of range: allowed is a whole number 0 ≤ count ≤ 2"
    );
    let (m, _) = thrown(sweep_cells(JsValue::UNDEFINED, grid(), f64::NAN, 1.0));
    assert!(m.starts_with("firstCell = NaN is out of range"), "{m}");
    // Nothing above trapped the module.
    let mut sim = Simulator::new(Some(obj(&[("duration", 0.05.into())]))).unwrap();
    assert_eq!(sim.run(None).unwrap().length(), 51 * 5);
    assert_eq!(
        sweep_cells(JsValue::UNDEFINED, grid(), 3.0, 1.0)
            .unwrap()
            .len(),
        8
    );
}

#[wasm_bindgen_test]
fn the_linear_prediction_and_natural_frequencies_are_the_cores() {
    let config = obj(&[
        ("b_cart", 0.5.into()),
        ("b_pivot", 0.02.into()),
        ("k_spring", 20.0.into()),
        ("amplitude", 0.1.into()),
    ]);
    let params = Parameters {
        b_cart: 0.5,
        b_pivot: 0.02,
        k_spring: 20.0,
        ..Parameters::default()
    };
    let nus = [0.05, 0.5, 0.8, 3.0];
    let js = linear_response_js(config.clone(), &nus).unwrap();
    let core: Vec<f64> = nus
        .iter()
        .flat_map(|&nu| linear_response(&params, 0.1, nu))
        .collect();
    assert_eq!(bits(&js), bits(&core));
    assert_eq!(
        bits(&natural_frequencies(config).unwrap()),
        bits(&natural_frequencies_hz(&params))
    );
    let (m, _) = thrown(natural_frequencies(obj(&[("l", 0.0.into())])));
    assert!(m.starts_with("l (rod length) = 0 is out of range"), "{m}");
}
