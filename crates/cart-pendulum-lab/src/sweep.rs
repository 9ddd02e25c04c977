//! The sweep API: any subset of a grid's cells reduced to measures, so page workers can
//! split a map between them and refine it coarse to fine; and the linear prediction a
//! frequency sweep is drawn against.

use crate::input::{config_error, field_error, parse_config};
use crate::text::push_number;
use cart_pendulum::{
    linear_response, natural_frequencies_hz, Axis, Grid, Measure, SweepError, MAX_AXES,
};
use core::fmt;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The most cells one `sweepCells` call computes: bounds its result (3.5 MB) and how long
/// one call blocks a worker, whatever the grid's size.
pub const MAX_CELLS_PER_CALL: usize = 65_536;

/// A message being written. Its `write_str` is kept out of line on purpose: inlined, each of
/// the ~30 pieces of the sweep's messages (the list of sweepable fields) grew the module by
/// a `String` reservation and copy, about 2 KB in all.
struct Message(String);

impl fmt::Write for Message {
    #[inline(never)]
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0.push_str(s);
        Ok(())
    }
}

/// The sweep's error as a JS `Error` whose `field` is the field at fault (or `grid`).
fn sweep_error(error: SweepError, name: &str) -> JsValue {
    let mut message = Message(String::new());
    if error == SweepError::UnknownField {
        message.0.push_str(name);
        message.0.push_str(": ");
    }
    // Writing into a String cannot fail.
    let _ = error.write_to(&mut message, |out, v| push_number(&mut out.0, v));
    field_error(error.field().unwrap_or("grid"), &message.0)
}

/// A property of a JS object (`undefined` when missing).
fn property(object: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(object, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

/// `{ field, start, stop, count }` → an axis.
fn parse_axis(value: &JsValue) -> Result<Axis, JsValue> {
    let number = |key| property(value, key).as_f64();
    let (Some(name), Some(start), Some(stop), Some(count)) = (
        property(value, "field").as_string(),
        number("start"),
        number("stop"),
        number("count"),
    ) else {
        return Err(field_error(
            "grid",
            "each grid axis must be { field, start, stop, count }: a field name and three numbers",
        ));
    };
    Axis::new(&name, start, stop, count).map_err(|e| sweep_error(e, &name))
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
    let given = array.length() as usize;
    if given > MAX_AXES {
        return Err(sweep_error(SweepError::AxisCount { axes: given }, ""));
    }
    let mut axes = Vec::with_capacity(given);
    for a in array.iter() {
        axes.push(parse_axis(&a)?);
    }
    Grid::new(base, &axes).map_err(|e| sweep_error(e, ""))
}

/// The measures' names in the order `sweepCells` returns them (`reversals`, …, `diverged`).
#[wasm_bindgen(js_name = sweepMeasures)]
pub fn sweep_measures() -> js_sys::Array {
    Measure::ALL
        .iter()
        .map(|m| JsValue::from_str(m.name()))
        .collect()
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

/// Runs cells `firstCell … firstCell + count − 1` of the grid and returns one row per cell,
/// as the CLI's CSV writes it: the swept fields' values (one per axis, the exact numbers the
/// cell ran with), then the measures in `sweepMeasures()` order — reversals,
/// closest_approach (m/s, NaN when ẋ has no extremum after 1 s), max_abs_theta (rad), x_end
/// (m), x_amplitude (m), theta_amplitude (rad), diverged (0/1). `axes` is an array of one or
/// two `{ field, start, stop, count }` (SI units, radians; both ends included; the last axis
/// varies fastest). `count = 0` only checks the grid. At most 65 536 cells a call. Throws an
/// `Error` naming the field and its range.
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
    let dims = grid.axes().len();
    let mut out = Vec::with_capacity(count * (dims + Measure::ALL.len()));
    for k in first..first + count {
        let measures = grid.run_cell(k).map_err(config_error)?;
        out.extend_from_slice(&grid.cell_values(k)[..dims]);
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
