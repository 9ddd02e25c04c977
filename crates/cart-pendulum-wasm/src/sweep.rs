//! The sweep API: any subset of a grid's cells reduced to measures, so page workers can
//! split a map between them and refine it coarse to fine; and the linear prediction a
//! frequency sweep is drawn against.

use crate::input::{config_error, field_error, parse_config};
use crate::text::push_number;
use cart_pendulum::{
    linear_response, natural_frequencies_hz, Axis, Grid, Measure, SweepError, MAX_AXIS_COUNT,
};
use serde::ser::{Serialize, SerializeStruct, Serializer};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The most cells one `sweepCells` call computes: bounds its result (3.5 MB) and how long
/// one call blocks a worker, whatever the grid's size.
pub const MAX_CELLS_PER_CALL: usize = 65_536;

/// The sweep's error as a JS `Error` whose `field` is the field at fault (or `grid`).
fn sweep_error(error: SweepError, prefix: &str) -> JsValue {
    let mut message = String::from(prefix);
    // Writing into a String cannot fail.
    let _ = error.write_to(&mut message, push_number);
    field_error(error.field().unwrap_or("grid"), &message)
}

/// A number property of a JS object, or `None` when it is missing or not a number.
fn number_at(object: &JsValue, key: &str) -> Option<f64> {
    js_sys::Reflect::get(object, &JsValue::from_str(key))
        .ok()
        .and_then(|v| v.as_f64())
}

/// `{ field, start, stop, count }` → an axis; `index` numbers it in messages.
fn parse_axis(value: &JsValue, index: u32) -> Result<Axis, JsValue> {
    let mut prefix = String::from("grid axis ");
    prefix.push(char::from_digit(index % 10, 10).unwrap_or('?'));
    prefix.push_str(": ");
    let shape = "must be { field, start, stop, count } with a field name and three numbers";
    let name = js_sys::Reflect::get(value, &JsValue::from_str("field"))
        .ok()
        .and_then(|v| v.as_string());
    let (Some(name), Some(start), Some(stop), Some(count)) = (
        name,
        number_at(value, "start"),
        number_at(value, "stop"),
        number_at(value, "count"),
    ) else {
        return Err(field_error("grid", &(prefix + shape)));
    };
    if count.fract() != 0.0 || count < 0.0 {
        let mut message = prefix + "count = ";
        let _ = push_number(&mut message, count);
        message.push_str(" is not a whole number: allowed is 1 ≤ count ≤ ");
        let _ = push_number(&mut message, MAX_AXIS_COUNT as f64);
        return Err(field_error(&name, &message));
    }
    // `as` saturates: a count past usize is still refused as too large.
    Axis::new(&name, start, stop, count as usize).map_err(|e| {
        if e == SweepError::UnknownField {
            sweep_error(e, &(prefix + &name + ": "))
        } else {
            sweep_error(e, &prefix)
        }
    })
}

/// The config object and the axes array → the grid, or an `Error` naming what is wrong.
fn parse_grid(config: &JsValue, axes: &JsValue) -> Result<Grid, JsValue> {
    let base = parse_config(config)?;
    let Some(array) = axes.dyn_ref::<js_sys::Array>() else {
        return Err(field_error(
            "grid",
            "grid must be an array of one or two axes { field, start, stop, count }",
        ));
    };
    let mut parsed = [None, None];
    if array.length() as usize > parsed.len() {
        return Err(sweep_error(
            SweepError::AxisCount {
                axes: array.length() as usize,
            },
            "",
        ));
    }
    for (i, slot) in parsed.iter_mut().enumerate().take(array.length() as usize) {
        *slot = Some(parse_axis(&array.get(i as u32), i as u32 + 1)?);
    }
    let axes: Vec<Axis> = parsed.into_iter().flatten().collect();
    Grid::new(base, &axes).map_err(|e| sweep_error(e, ""))
}

/// `{ field, start, stop, count, values }` of one axis.
struct AxisView<'a>(&'a Axis);

impl Serialize for AxisView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let a = self.0;
        let values: Vec<f64> = (0..a.count()).map(|i| a.value(i)).collect();
        let mut out = s.serialize_struct("Axis", 5)?;
        out.serialize_field("field", a.field().name)?;
        out.serialize_field("start", &a.start())?;
        out.serialize_field("stop", &a.stop())?;
        out.serialize_field("count", &a.count())?;
        out.serialize_field("values", &values)?;
        out.end()
    }
}

/// `{ name, unit }` of one measure.
struct MeasureView(Measure);

impl Serialize for MeasureView {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Measure", 2)?;
        out.serialize_field("name", self.0.name())?;
        out.serialize_field("unit", self.0.unit())?;
        out.end()
    }
}

/// What [`sweep_grid`] returns.
#[derive(serde::Serialize)]
struct GridView<'a> {
    cells: usize,
    axes: Vec<AxisView<'a>>,
    measures: Vec<MeasureView>,
}

/// Checks a grid and describes it: `{ cells, axes: [{ field, start, stop, count, values }],
/// measures: [{ name, unit }] }`. `axes` is an array of one or two
/// `{ field, start, stop, count }` (SI units, radians; both ends included; the last axis
/// varies fastest). `values` are the exact numbers the cells use; `measures` is the order
/// of [`sweep_cells`]'s numbers. Throws an `Error` naming the field and its range.
#[wasm_bindgen(js_name = sweepGrid)]
pub fn sweep_grid(config: JsValue, axes: JsValue) -> Result<JsValue, JsValue> {
    let grid = parse_grid(&config, &axes)?;
    let view = GridView {
        cells: grid.cell_count(),
        axes: grid.axes().iter().map(AxisView).collect(),
        measures: Measure::ALL.into_iter().map(MeasureView).collect(),
    };
    Ok(crate::output::to_js(&view))
}

/// A whole number in `0..=max`, or an `Error` naming `name`.
fn cell_number(value: f64, name: &str, max: usize) -> Result<usize, JsValue> {
    if value.fract() == 0.0 && value >= 0.0 && value <= max as f64 {
        return Ok(value as usize);
    }
    let mut message = String::from(name);
    message.push_str(" = ");
    let _ = push_number(&mut message, value);
    message.push_str(" is out of range: allowed is a whole number 0 ≤ ");
    message.push_str(name);
    message.push_str(" ≤ ");
    let _ = push_number(&mut message, max as f64);
    Err(field_error(name, &message))
}

/// Runs cells `firstCell … firstCell + count − 1` of the grid and returns their measures,
/// `sweepGrid(…).measures.length` (7) numbers per cell in that order: reversals,
/// closest_approach (m/s, NaN when ẋ has no extremum after 1 s), max_abs_theta (rad), x_end
/// (m), x_amplitude (m), theta_amplitude (rad), diverged (0/1). At most 65 536 cells a call.
#[wasm_bindgen(js_name = sweepCells)]
pub fn sweep_cells(
    config: JsValue,
    axes: JsValue,
    first_cell: f64,
    count: f64,
) -> Result<Vec<f64>, JsValue> {
    let grid = parse_grid(&config, &axes)?;
    let cells = grid.cell_count();
    let first = cell_number(first_cell, "firstCell", cells)?;
    let count = cell_number(count, "count", (cells - first).min(MAX_CELLS_PER_CALL))?;
    let mut out = Vec::with_capacity(count * Measure::ALL.len());
    for k in first..first + count {
        let measures = grid.run_cell(k).map_err(config_error)?;
        out.extend_from_slice(&measures.to_array());
    }
    Ok(out)
}

/// The linear prediction for `config`'s system and force amplitude: `[|x| (m), |θ| (rad)]`
/// for each frequency (Hz) of `frequencies`, flattened — the steady-state response of the
/// system linearised about θ = 0, `|(K − ω² M₀ + iω B)⁻¹ [A, 0]ᵀ|`.
#[wasm_bindgen(js_name = linearResponse)]
pub fn linear_response_js(config: JsValue, frequencies: &[f64]) -> Result<Vec<f64>, JsValue> {
    let config = parse_config(&config)?;
    let amplitude = config.forcing.amplitude;
    Ok(frequencies
        .iter()
        .flat_map(|&nu| linear_response(&config.params, amplitude, nu))
        .collect())
}

/// The undamped natural frequencies (Hz) of `config`'s system, `[lower, higher]`: the roots
/// of det(K − ω² M₀) = 0 over 2π (the lower is 0 without a wall spring).
#[wasm_bindgen(js_name = naturalFrequencies)]
pub fn natural_frequencies(config: JsValue) -> Result<Vec<f64>, JsValue> {
    let config = parse_config(&config)?;
    Ok(natural_frequencies_hz(&config.params).to_vec())
}
