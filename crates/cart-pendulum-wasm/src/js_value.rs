//! Rust values to plain JS values through serde (shared with the lab module by `#[path]`).

use serde::Serialize;
use wasm_bindgen::JsValue;

/// `value` as a JS value: structs become plain objects, `None` becomes `null`.
pub(crate) fn to_js(value: &impl Serialize) -> JsValue {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true);
    // Every value here is strings, numbers, options and structs, which cannot fail to convert.
    value.serialize(&serializer).unwrap_or(JsValue::UNDEFINED)
}
