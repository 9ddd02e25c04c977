//! The JS config object → [`Config`], with errors that name the field.

use cart_pendulum::{field, Config, ConfigError, FieldKind, FieldRange, FIELDS};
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

/// Parses the constructor's argument: a plain object, `undefined` or `null`.
///
/// Read field by field through `Reflect`, driven by the field table, rather than by
/// serde's `Deserialize`: see ARCHITECTURE.md for what that path measured.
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
        if field(&key).is_none() {
            let mut message = String::from("unknown field `");
            message.push_str(&key);
            message.push_str("`, expected one of ");
            for (i, f) in FIELDS.iter().enumerate() {
                if i > 0 {
                    message.push_str(", ");
                }
                message.push_str(f.name);
            }
            return Err(field_error(&key, &message));
        }
    }
    let get = |field: &str| {
        js_sys::Reflect::get(object, &JsValue::from_str(field)).unwrap_or(JsValue::UNDEFINED)
    };
    resolve(get, &defaults)
}

/// Checks each raw field in table order (the order the page lays them out), then the
/// whole config.
fn resolve(get: impl Fn(&str) -> JsValue, defaults: &Config) -> Result<Config, JsValue> {
    let mut config = *defaults;
    for f in FIELDS {
        let value = get(f.name);
        match &f.kind {
            FieldKind::Number(n) => {
                let v = number(&n.range, &value, (n.get)(&config))?;
                (n.set)(&mut config, v);
            }
            FieldKind::Choice(c) if !is_unset(&value) => {
                // A non-string is no valid name either: `set` refuses "" with the field's message.
                let name = value.as_string().unwrap_or_default();
                (c.set)(&mut config, &name).map_err(config_error)?;
            }
            FieldKind::Choice(_) => {}
        }
    }
    // Catches what no single field shows: too many samples for duration / dt.
    config.validate().map_err(config_error)?;
    Ok(config)
}
