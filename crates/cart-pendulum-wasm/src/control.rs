//! The controller's JS API: `lqr(config)`, the gain and what it does to the plant.

use crate::input::{config_error, parse_config};
use crate::output::to_js;
use cart_pendulum::LqrDesign;
use js_sys::{Float64Array, Reflect};
use serde::ser::{Serialize, SerializeStruct, Serializer};
use wasm_bindgen::prelude::*;

/// `{ closedLoopEigenvalues: [[re, im], …], unstableRate }`; `k` is added as a `Float64Array`.
struct DesignView<'a>(&'a LqrDesign);

impl Serialize for DesignView<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let eigenvalues = self.0.closed_loop_eigenvalues.map(|z| [z.re, z.im]);
        let mut out = s.serialize_struct("Lqr", 2)?;
        out.serialize_field("closedLoopEigenvalues", &eigenvalues)?;
        out.serialize_field("unstableRate", &self.0.unstable_rate())?;
        out.end()
    }
}

/// The LQR design for `config`'s weights and set-up, whichever controller it selects:
/// `{ k: Float64Array(4), closedLoopEigenvalues: [[re, im], …] (sorted by real part),
/// unstableRate: number | null }`. `k` is the gain of `u = −K (x, θ − π, ẋ, θ̇)` designed for
/// `design_m2`; the eigenvalues are those of the plant (its own `m2`) under that gain, so a
/// positive `unstableRate` (1/s) says the controller cannot hold this pendulum. Throws an
/// `Error` naming the field for a bad config, and naming the controller fields (`field` is
/// `"controller"`) when no gain exists.
#[wasm_bindgen]
pub fn lqr(
    #[wasm_bindgen(unchecked_optional_param_type = "object")] config: Option<JsValue>,
) -> Result<JsValue, JsValue> {
    let config = parse_config(&config.unwrap_or(JsValue::UNDEFINED))?;
    let design = config.lqr().map_err(config_error)?;
    let out = to_js(&DesignView(&design));
    // Setting a property on a fresh object cannot fail.
    let _ = Reflect::set(
        &out,
        &JsValue::from_str("k"),
        &Float64Array::from(&design.k[..]),
    );
    Ok(out)
}
