//! Plain JS objects the page builds its controls from: presets, integrators, limits.

use cart_pendulum::{experiment, limits as core_limits, Config, FieldRange, Integrator};
use wasm_bindgen::prelude::*;

/// A plain JS object built field by field; `Reflect::set` on a fresh plain object cannot
/// fail, so its result is ignored.
///
/// Built by hand rather than through serde's `Serialize`: that path pulled in
/// serde-wasm-bindgen's interned-key hash map and cost about 3 KB of the 48 KiB budget.
pub(crate) struct Js(js_sys::Object);

impl Js {
    pub(crate) fn new() -> Self {
        Js(js_sys::Object::new())
    }

    pub(crate) fn set(self, key: &str, value: impl Into<JsValue>) -> Self {
        let _ = js_sys::Reflect::set(&self.0, &JsValue::from_str(key), &value.into());
        self
    }

    pub(crate) fn done(self) -> JsValue {
        self.0.into()
    }
}

/// A config object as JS sees it: the same field names [`crate::Simulator::new`] accepts.
pub(crate) fn config_to_js(c: &Config) -> JsValue {
    Js::new()
        .set("m1", c.params.m1)
        .set("m2", c.params.m2)
        .set("l", c.params.l)
        .set("g", c.params.g)
        .set("b_cart", c.params.b_cart)
        .set("b_pivot", c.params.b_pivot)
        .set("amplitude", c.forcing.amplitude)
        .set("frequency", c.forcing.frequency)
        .set("phase", c.forcing.phase)
        .set("waveform", c.forcing.waveform.name())
        .set("x0", c.initial.q.x)
        .set("theta0", c.initial.q.y)
        .set("xdot0", c.initial.qdot.x)
        .set("thetadot0", c.initial.qdot.y)
        .set("dt", c.dt)
        .set("duration", c.duration)
        .set("integrator", c.integrator.name())
        .done()
}

/// The report's four experiments: `[{ number, figure, label, lesson, config }]`, each
/// config under the report's own integrator (`"seed-euler"`) at Δt = 1 ms for 20 s.
#[wasm_bindgen]
pub fn presets() -> JsValue {
    cart_pendulum::EXPERIMENT_NUMBERS
        .iter()
        .filter_map(|&n| experiment(n))
        .map(|e| {
            Js::new()
                .set("number", e.number)
                .set("figure", e.figure)
                .set("label", e.label)
                .set("lesson", e.lesson)
                .set("config", config_to_js(&e.config))
                .done()
        })
        .collect::<js_sys::Array>()
        .into()
}

/// The label the page's integrator menu shows for each method.
fn integrator_label(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::SeedEuler => "Report's Euler (faithful)",
        Integrator::SemiImplicitEuler => "Semi-implicit Euler",
        Integrator::Rk4 => "RK4",
        Integrator::Dopri5 => "Adaptive Dormand–Prince",
    }
}

/// Every integrator in menu order: `[{ name, label }]`, `name` as the config spells it.
#[wasm_bindgen]
pub fn integrators() -> JsValue {
    Integrator::ALL
        .iter()
        .map(|&i| {
            Js::new()
                .set("name", i.name())
                .set("label", integrator_label(i))
                .done()
        })
        .collect::<js_sys::Array>()
        .into()
}

/// The numeric fields' ranges, keyed by field name:
/// `{ m1: { field, meaning, unit, min, max, minExclusive, text: "0 < m1 ≤ 1000 kg" }, … }`.
#[wasm_bindgen]
pub fn limits() -> JsValue {
    const ALL: [FieldRange; 15] = [
        core_limits::M1,
        core_limits::M2,
        core_limits::L,
        core_limits::G,
        core_limits::B_CART,
        core_limits::B_PIVOT,
        core_limits::AMPLITUDE,
        core_limits::FREQUENCY,
        core_limits::PHASE,
        core_limits::X0,
        core_limits::THETA0,
        core_limits::XDOT0,
        core_limits::THETADOT0,
        core_limits::DT,
        core_limits::DURATION,
    ];
    ALL.iter()
        .fold(Js::new(), |object, range| {
            let limit = Js::new()
                .set("field", range.field)
                .set("meaning", range.meaning)
                .set("unit", range.unit)
                .set("min", range.min)
                .set("max", range.max)
                .set("minExclusive", range.min_exclusive)
                .set("text", crate::text::range_text(range))
                .done();
            object.set(range.field, limit)
        })
        .done()
}

/// The report's defaults (experiment 2 under RK4, Δt = 1 ms, 20 s) as a config object.
#[wasm_bindgen(js_name = defaultConfig)]
pub fn default_config() -> JsValue {
    config_to_js(&Config::default())
}
