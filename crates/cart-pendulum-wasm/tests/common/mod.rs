//! Helpers every wasm-bindgen test file uses to build and read JS values: one copy, included
//! by the main module's tests (`mod common;`) and the lab module's (by `#[path]`).
#![allow(dead_code)] // each test binary uses its own subset

use js_sys::{Float64Array, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

/// A plain JS object with these keys and values.
pub fn obj(fields: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in fields {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

/// `o[key]`.
pub fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

/// `o[key]` as a number, or a panic naming the key.
pub fn num(o: &JsValue, key: &str) -> f64 {
    get(o, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

/// `o[key]` as a string, or a panic naming the key.
pub fn text(o: &JsValue, key: &str) -> String {
    get(o, key)
        .as_string()
        .unwrap_or_else(|| panic!("{key} is not a string"))
}

/// A `Float64Array`'s numbers.
pub fn floats(v: &JsValue) -> Vec<f64> {
    v.dyn_ref::<Float64Array>()
        .expect("a Float64Array")
        .to_vec()
}

/// The bit patterns, so equality is to the bit (−0 ≠ 0, NaN = NaN).
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}
