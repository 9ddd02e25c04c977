//! Plain JS values the page builds itself from — the field table, presets, integrators,
//! limits, configs — serialised through serde and `serde-wasm-bindgen`.

use cart_pendulum::{experiment, field, Choice, Config, Field, FieldKind, FieldRange, FIELDS};
use serde::ser::{Serialize, SerializeStruct, Serializer};
use wasm_bindgen::prelude::*;

pub(crate) use crate::js_value::to_js;

/// A config as JS sees it: one key per row of the field table, as the constructor takes it.
struct ConfigView<'a>(&'a Config);

impl Serialize for ConfigView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Config", FIELDS.len())?;
        for f in FIELDS {
            match &f.kind {
                FieldKind::Number(n) => out.serialize_field(f.name, &(n.get)(self.0))?,
                FieldKind::Choice(c) => out.serialize_field(f.name, (c.get)(self.0))?,
            }
        }
        out.end()
    }
}

/// The config object for `config`.
pub(crate) fn config_to_js(config: &Config) -> JsValue {
    to_js(&ConfigView(config))
}

/// `{ field, meaning, unit, min, max, minExclusive, text }` of one numeric field.
struct RangeView<'a>(&'a FieldRange);

impl Serialize for RangeView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let r = self.0;
        let mut out = s.serialize_struct("Range", 7)?;
        out.serialize_field("field", r.field)?;
        out.serialize_field("meaning", r.meaning)?;
        out.serialize_field("unit", r.unit)?;
        out.serialize_field("min", &r.min)?;
        out.serialize_field("max", &r.max)?;
        out.serialize_field("minExclusive", &r.min_exclusive)?;
        out.serialize_field("text", &crate::text::range_text(r))?;
        out.end()
    }
}

/// `{ name, label }` of one allowed value.
struct ChoiceView<'a>(&'a Choice);

impl Serialize for ChoiceView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Choice", 2)?;
        out.serialize_field("name", self.0.name)?;
        out.serialize_field("label", self.0.label)?;
        out.end()
    }
}

/// One row of the field table, in the shape documented on [`fields`].
struct FieldView<'a>(&'a Field);

impl Serialize for FieldView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let f = self.0;
        let mut out = s.serialize_struct("Field", 14)?;
        out.serialize_field("name", f.name)?;
        out.serialize_field("symbol", f.symbol)?;
        out.serialize_field("label", f.label)?;
        out.serialize_field("meaning", f.meaning)?;
        out.serialize_field("group", f.group.name())?;
        out.serialize_field("unit", f.unit)?;
        match &f.kind {
            FieldKind::Number(n) => {
                out.serialize_field("kind", "number")?;
                out.serialize_field("default", &n.default)?;
                out.serialize_field("min", &n.range.min)?;
                out.serialize_field("max", &n.range.max)?;
                out.serialize_field("minExclusive", &n.range.min_exclusive)?;
                out.serialize_field("text", &crate::text::range_text(&n.range))?;
                out.serialize_field("display", &Display(n.display.unit, n.display.scale))?;
                out.serialize_field(
                    "slider",
                    &n.slider.map(|s| Step(s.min, s.max, s.step, s.log)),
                )?;
            }
            FieldKind::Choice(c) => {
                out.serialize_field("kind", "choice")?;
                out.serialize_field("default", c.default)?;
                let choices: Vec<ChoiceView> = c.choices.iter().map(ChoiceView).collect();
                out.serialize_field("choices", &choices)?;
            }
        }
        out.end()
    }
}

/// `{ unit, scale }`.
struct Display(&'static str, f64);

impl Serialize for Display {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Display", 2)?;
        out.serialize_field("unit", self.0)?;
        out.serialize_field("scale", &self.1)?;
        out.end()
    }
}

/// `{ min, max, step }`.
struct Step(f64, f64, f64, bool);

impl Serialize for Step {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut out = s.serialize_struct("Slider", 4)?;
        out.serialize_field("min", &self.0)?;
        out.serialize_field("max", &self.1)?;
        out.serialize_field("step", &self.2)?;
        out.serialize_field("log", &self.3)?;
        out.end()
    }
}

/// The field table, in order: one object per config field,
/// `{ name, symbol, label, meaning, group, unit, kind, default, … }` where a `"number"`
/// field adds `min, max, minExclusive, text` (its allowed range), `display: { unit, scale }`
/// (the page shows SI value × scale in that unit) and `slider: { min, max, step, log } | null` (`log`: even in log₁₀ of the value, `step` in decades)
/// (in display units; null for typed-only fields), and a `"choice"` field adds
/// `choices: [{ name, label }]`. `group` is `system`, `forcing`, `initial` or `simulation`.
#[wasm_bindgen]
pub fn fields() -> JsValue {
    let rows: Vec<FieldView> = FIELDS.iter().map(FieldView).collect();
    to_js(&rows)
}

/// `{ number, figure, label, lesson, config }` of one experiment.
#[derive(serde::Serialize)]
struct PresetView<'a> {
    number: u8,
    figure: u8,
    label: &'a str,
    lesson: &'a str,
    config: ConfigView<'a>,
}

/// The report's four experiments: `[{ number, figure, label, lesson, config }]`, each
/// config under the report's own integrator (`"seed-euler"`) at Δt = 1 ms for 20 s.
#[wasm_bindgen]
pub fn presets() -> JsValue {
    let experiments: Vec<_> = cart_pendulum::EXPERIMENT_NUMBERS
        .iter()
        .filter_map(|&n| experiment(n))
        .collect();
    let views: Vec<PresetView> = experiments
        .iter()
        .map(|e| PresetView {
            number: e.number,
            figure: e.figure,
            label: e.label,
            lesson: e.lesson,
            config: ConfigView(&e.config),
        })
        .collect();
    to_js(&views)
}

/// Every integrator in menu order: `[{ name, label }]`, `name` as the config spells it.
#[wasm_bindgen]
pub fn integrators() -> JsValue {
    let choices = field("integrator")
        .and_then(Field::choice)
        .map_or(&[][..], |c| c.choices);
    let views: Vec<ChoiceView> = choices.iter().map(ChoiceView).collect();
    to_js(&views)
}

/// The numeric fields' ranges, keyed by field name:
/// `{ m1: { field, meaning, unit, min, max, minExclusive, text: "0 < m1 ≤ 1000 kg" }, … }`.
#[wasm_bindgen]
pub fn limits() -> JsValue {
    struct Limits;
    impl Serialize for Limits {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            let mut out = s.serialize_struct("Limits", FIELDS.len())?;
            for f in FIELDS {
                if let Some(n) = f.number() {
                    out.serialize_field(f.name, &RangeView(&n.range))?;
                }
            }
            out.end()
        }
    }
    to_js(&Limits)
}

/// The report's defaults (experiment 2 under RK4), every field filled in.
#[wasm_bindgen(js_name = defaultConfig)]
pub fn default_config() -> JsValue {
    config_to_js(&Config::default())
}
