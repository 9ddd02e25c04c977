//! The JS config object → [`Config`], with errors that name the field.

use cart_pendulum::{limits, Config, ConfigError, FieldRange, Integrator, Waveform};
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
    field_error(error.field(), &crate::text::error_message(&error))
}

/// The config fields the constructor accepts, in the order the page lays them out.
pub(crate) const FIELDS: [&str; 17] = [
    "m1",
    "m2",
    "l",
    "g",
    "b_cart",
    "b_pivot",
    "amplitude",
    "frequency",
    "phase",
    "waveform",
    "x0",
    "theta0",
    "xdot0",
    "thetadot0",
    "dt",
    "duration",
    "integrator",
];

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
            let message = crate::text::not_a_number_message(range, &kind);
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

/// Parses the constructor's argument: a plain object, `undefined` or `null`.
///
/// Read field by field through `Reflect` rather than serde: serde-wasm-bindgen's error
/// paths link Rust's float formatting, which alone cost more than the 48 KiB budget allowed.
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
    // A misspelt field would otherwise fall back to its default without a word.
    for key in js_sys::Object::keys(object) {
        let key = key.as_string().unwrap_or_default();
        if !FIELDS.contains(&key.as_str()) {
            let mut message = String::from("unknown field `");
            message.push_str(&key);
            message.push_str("`, expected one of ");
            message.push_str(&FIELDS.join(", "));
            return Err(field_error(&key, &message));
        }
    }
    let get = |field: &str| {
        js_sys::Reflect::get(object, &JsValue::from_str(field)).unwrap_or(JsValue::UNDEFINED)
    };
    resolve(get, &defaults)
}

/// Checks each raw field in the order the page lays them out, then the whole config.
fn resolve(get: impl Fn(&str) -> JsValue, defaults: &Config) -> Result<Config, JsValue> {
    let mut config = *defaults;
    let p = &mut config.params;
    p.m1 = number(&limits::M1, &get("m1"), p.m1)?;
    p.m2 = number(&limits::M2, &get("m2"), p.m2)?;
    p.l = number(&limits::L, &get("l"), p.l)?;
    p.g = number(&limits::G, &get("g"), p.g)?;
    p.b_cart = number(&limits::B_CART, &get("b_cart"), p.b_cart)?;
    p.b_pivot = number(&limits::B_PIVOT, &get("b_pivot"), p.b_pivot)?;
    let f = &mut config.forcing;
    f.amplitude = number(&limits::AMPLITUDE, &get("amplitude"), f.amplitude)?;
    f.frequency = number(&limits::FREQUENCY, &get("frequency"), f.frequency)?;
    f.phase = number(&limits::PHASE, &get("phase"), f.phase)?;
    f.waveform = named::<Waveform>(&get("waveform"), f.waveform, ConfigError::UnknownWaveform)?;
    let s = &mut config.initial;
    s.q.x = number(&limits::X0, &get("x0"), s.q.x)?;
    s.q.y = number(&limits::THETA0, &get("theta0"), s.q.y)?;
    s.qdot.x = number(&limits::XDOT0, &get("xdot0"), s.qdot.x)?;
    s.qdot.y = number(&limits::THETADOT0, &get("thetadot0"), s.qdot.y)?;
    config.dt = number(&limits::DT, &get("dt"), config.dt)?;
    config.duration = number(&limits::DURATION, &get("duration"), config.duration)?;
    config.integrator = named::<Integrator>(
        &get("integrator"),
        config.integrator,
        ConfigError::UnknownIntegrator,
    )?;
    // Catches what no single field shows: too many samples for duration / dt.
    config.validate().map_err(config_error)?;
    Ok(config)
}
