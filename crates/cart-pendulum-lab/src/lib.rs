//! The theory lab and the sweeps, as a second WebAssembly module beside the simulator's
//! (`crates/cart-pendulum-wasm`), so that each stays inside its 48 KiB gzipped budget. The
//! page loads it at start beside the main module; the regime map's workers load only it.
//!
//! ```js
//! import init, { linearize, linearRun, newtonForces, equationTerms, stroboscope, convergence,
//!   sweepCells, sweepMeasures, linearResponse, naturalFrequencies }
//!   from "./pkg-lab/cart_pendulum_lab.js";
//! await init();
//! linearize(config, "down");      // { equilibrium, a, b, eigenvalues, frequencies, periods, unstable }
//! linearRun(config, "down");      // the linear model beside the run: { rows, diverged_at, period, … }
//! newtonForces(config);           // Float64Array, 10 per sample (N)
//! equationTerms(config);          // Float64Array, 8 per sample: M q̈, C q̇², G, τ of each row
//! stroboscope(config);            // Float64Array [t, x, θ, ẋ, θ̇ …] at t = k/ν
//! convergence(config);            // { rows, slopes }
//! sweepCells(config, grid, firstCell, count); // Float64Array, one row per cell
//! ```
//!
//! Each call takes a config object as `new Simulator(config)` does (the same reader, shared
//! by `#[path]`) and re-runs it where it needs the samples: a run is deterministic, so the
//! numbers are those of the page's run to the bit. Bad input throws an `Error` naming the
//! field and its allowed range.
#![warn(missing_docs)]

/// Talc instead of dlmalloc: the same allocations in fewer bytes of module (see Cargo.toml).
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

#[allow(dead_code)]
#[path = "../../cart-pendulum-wasm/src/input.rs"]
mod input;
#[allow(dead_code)]
#[path = "../../cart-pendulum-wasm/src/js_value.rs"]
mod js_value;
#[allow(dead_code)]
#[path = "../../cart-pendulum-wasm/src/text.rs"]
mod text;

mod run;
mod sweep;
mod theory;

/// The shared reader names its serialiser `crate::output::to_js`, as in the main module.
mod output {
    pub(crate) use crate::js_value::to_js;
}

pub use run::{equation_terms, linear_run, newton_forces, stroboscope};
pub use sweep::{
    linear_response_js, natural_frequencies, sweep_cells, sweep_measures, MAX_CELLS_PER_CALL,
};
pub use theory::{convergence, linearize, NEWTON_ROW, TERMS_ROW};
