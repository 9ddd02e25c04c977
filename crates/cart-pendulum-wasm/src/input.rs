//! The JS config object → [`Config`], with errors that name the field.

use cart_pendulum::{limits, Config, ConfigError, FieldRange, Integrator, Waveform};
use serde::de::value::MapDeserializer;
use serde::de::IntoDeserializer;
use serde::Deserialize;
use wasm_bindgen::{JsCast, JsValue};

/// A JS `Error` carrying `message`, with a `field` property naming the field at fault so the
/// page can put the message next to the right control.
pub(crate) fn field_error(field: &str, message: &str) -> JsValue {
    let error = js_sys::Error::new(message);
    // Setting a property on a fresh Error cannot fail; if it ever did, the message still names the field.
    let _ = js_sys::Reflect::set(
        &error,
        &JsValue::from_str("field"),
        &JsValue::from_str(field),
    );
    error.into()
}

/// The core's error as a JS `Error`.
pub(crate) fn config_error(error: ConfigError) -> JsValue {
    field_error(error.field(), &error.to_string())
}

/// Every field of the JS config, each still the raw JS value (`undefined` when absent).
///
/// Values are kept raw so that a wrong type is reported by *this* crate, with the field's
/// name and range, instead of serde's nameless "invalid type" text.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    m1: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    m2: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    l: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    g: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    b_cart: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    b_pivot: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    amplitude: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    frequency: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    phase: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    waveform: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    x0: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    theta0: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    xdot0: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    thetadot0: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    dt: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    duration: JsValue,
    #[serde(default, with = "serde_wasm_bindgen::preserve")]
    integrator: JsValue,
}

/// One JS value handed to serde as its own deserializer.
struct Entry(JsValue);

impl<'de> IntoDeserializer<'de, serde_wasm_bindgen::Error> for Entry {
    type Deserializer = serde_wasm_bindgen::Deserializer;
    fn into_deserializer(self) -> Self::Deserializer {
        serde_wasm_bindgen::Deserializer::from(self.0)
    }
}

/// `undefined` and `null` both mean "use the default", as JS callers expect.
fn is_unset(value: &JsValue) -> bool {
    value.is_undefined() || value.is_null()
}

/// A numeric field: the default when unset, else a finite number inside `range`.
pub(crate) fn number(range: &FieldRange, value: &JsValue, default: f64) -> Result<f64, JsValue> {
    if is_unset(value) {
        return Ok(default);
    }
    match value.as_f64() {
        Some(v) => range.check(v).map_err(config_error),
        None => {
            let kind = value.js_typeof().as_string().unwrap_or_default();
            let message = format!(
                "{} ({}) must be a number, not a {}: allowed is {}",
                range.field, range.meaning, kind, range
            );
            Err(field_error(range.field, &message))
        }
    }
}

/// A field spelled by name (`waveform`, `integrator`): the default when unset.
fn named<T: core::str::FromStr<Err = ConfigError>>(
    value: &JsValue,
    default: T,
    unknown: ConfigError,
) -> Result<T, JsValue> {
    if is_unset(value) {
        return Ok(default);
    }
    value
        .as_string()
        .ok_or(unknown)
        .and_then(|name| name.parse())
        .map_err(config_error)
}

/// The name inside serde's "unknown field `foo`, expected …" message.
fn quoted_name(message: &str) -> &str {
    message
        .split('`')
        .nth(1)
        .filter(|name| !name.is_empty())
        .unwrap_or("config")
}

/// Parses the constructor's argument: a plain object, `undefined` or `null`.
pub(crate) fn parse_config(value: &JsValue) -> Result<Config, JsValue> {
    let defaults = Config::default();
    if is_unset(value) {
        return Ok(defaults);
    }
    let object = match value.dyn_ref::<js_sys::Object>() {
        Some(object) if value.is_object() && !js_sys::Array::is_array(value) => object,
        _ => {
            return Err(field_error(
                "config",
                "config must be a plain object such as { m2: 1, waveform: \"cos\" }",
            ))
        }
    };
    // serde-wasm-bindgen reads a struct by looking up only the known keys, which would let
    // a misspelt field pass silently; feeding every own entry through a map makes
    // `deny_unknown_fields` see it.
    let entries = js_sys::Object::entries(object).into_iter().map(|entry| {
        let pair: js_sys::Array = entry.unchecked_into();
        let key: String = pair.get(0).as_string().unwrap_or_default();
        (key, Entry(pair.get(1)))
    });
    let raw = RawConfig::deserialize(MapDeserializer::new(entries)).map_err(|e| {
        let message = e.to_string();
        field_error(quoted_name(&message), &message)
    })?;
    resolve(&raw, &defaults)
}

/// Checks each raw field in the order the page lays them out, then the whole config.
fn resolve(raw: &RawConfig, defaults: &Config) -> Result<Config, JsValue> {
    let mut config = *defaults;
    let p = &mut config.params;
    p.m1 = number(&limits::M1, &raw.m1, p.m1)?;
    p.m2 = number(&limits::M2, &raw.m2, p.m2)?;
    p.l = number(&limits::L, &raw.l, p.l)?;
    p.g = number(&limits::G, &raw.g, p.g)?;
    p.b_cart = number(&limits::B_CART, &raw.b_cart, p.b_cart)?;
    p.b_pivot = number(&limits::B_PIVOT, &raw.b_pivot, p.b_pivot)?;
    let f = &mut config.forcing;
    f.amplitude = number(&limits::AMPLITUDE, &raw.amplitude, f.amplitude)?;
    f.frequency = number(&limits::FREQUENCY, &raw.frequency, f.frequency)?;
    f.phase = number(&limits::PHASE, &raw.phase, f.phase)?;
    f.waveform = named::<Waveform>(&raw.waveform, f.waveform, ConfigError::UnknownWaveform)?;
    let s = &mut config.initial;
    s.q.x = number(&limits::X0, &raw.x0, s.q.x)?;
    s.q.y = number(&limits::THETA0, &raw.theta0, s.q.y)?;
    s.qdot.x = number(&limits::XDOT0, &raw.xdot0, s.qdot.x)?;
    s.qdot.y = number(&limits::THETADOT0, &raw.thetadot0, s.qdot.y)?;
    config.dt = number(&limits::DT, &raw.dt, config.dt)?;
    config.duration = number(&limits::DURATION, &raw.duration, config.duration)?;
    config.integrator = named::<Integrator>(
        &raw.integrator,
        config.integrator,
        ConfigError::UnknownIntegrator,
    )?;
    // Catches what no single field shows: too many samples for duration / dt.
    config.validate().map_err(config_error)?;
    Ok(config)
}
