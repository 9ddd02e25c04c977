//! WebAssembly binding of the [`cart_pendulum`] core for the browser page.
//!
//! The physics stays in the core; this crate converts a plain JS config object into a
//! [`cart_pendulum::Config`], runs it, keeps the result on the Rust side (like the
//! Rust-and-WebAssembly book's game of life, the `Simulator` owns its state) and draws the
//! report's scene into a 2D canvas.
//!
//! Build with `wasm-pack build crates/cart-pendulum-wasm --target web --release`.
//!
//! # JS API
//!
//! ```js
//! import init, { Simulator, Scene, fields, presets, integrators, limits, defaultConfig }
//!   from "./pkg/cart_pendulum_wasm.js";
//! await init();
//!
//! const sim = new Simulator({ m2: 1, waveform: "cos" }); // every field optional
//! const rows = sim.run(20);      // Float64Array, rows [t, x, θ, ẋ, θ̇], one per Δt incl. t = 0
//! sim.run();                     // uses config.duration: run(d) stored d there, so 20 s again
//! sim.rows();                    // Float64Array: copy of the last run's rows
//! sim.forces();                  // Float64Array: total force f(t) + u (N) at each sample of the last run
//! sim.controlForces();           // Float64Array: the controller's part u (N), zeros without one
//! sim.sampleCount();             // rows in the last run
//! sim.divergedAt();              // number (s) or undefined
//! sim.divergenceMessage();       // "the RK4 integrator diverged at t = … s; lower Δt (now …) or choose …" or undefined
//! sim.config();                  // the full resolved config, same shape as the input
//! sim.scene();                   // Scene framed to the whole last run
//! sim.drawFrame(ctx, i, cssWidth, cssHeight, devicePixelRatio); // draws sample i of the last run (its spring too)
//! sim.energies();              // Float64Array, rows [K, U, E, p, W_f, W_d] (J, J, J, kg·m/s, J, J) per sample
//! sim.reversals();             // Float64Array: times (s) where ẋ changes sign (zeros skipped)
//! sim.dynamicsAt(i);           // Float64Array(16) at sample i: M (4, row-major), C (4), G (2), q̈ (2), τ (2), residual (2)
//!
//! const scene = new Scene(l, xMin, xMax, forceMax); // getters scene.l, .xMin, .xMax, .forceMax
//! scene.draw(ctx, cssWidth, cssHeight, devicePixelRatio, x, theta, force, spring);  // spring optional: wall spring
//! scene.drawGhost(ctx, cssWidth, cssHeight, devicePixelRatio, x, theta, l, spring); // run B over it, dashed purple
//! scene.bobPixel(cssWidth, cssHeight, x, theta);   // Float64Array [px, py] in CSS pixels
//! scene.toPixel(cssWidth, cssHeight, wx, wy);      // any world point (m) to CSS pixels
//! scene.pixelsPerMetre(cssWidth, cssHeight);
//!
//! fields();        // the field table: [{ name, symbol, label, meaning, group, unit, kind, default, … }]
//! presets();       // [{ number, figure, label, lesson, config }] for experiments 1–4
//! integrators();   // [{ name: "seed-euler", label: "Report's Euler (faithful)" }, …]
//! limits();        // { m1: { field, meaning, unit, min, max, minExclusive, text }, … }
//! defaultConfig(); // the report's defaults (experiment 2 under RK4)
//! lqr(config);     // { k: Float64Array(4), closedLoopEigenvalues: [[re, im], …], unstableRate }
//! ```
//!
//! ## Teaching instruments
//!
//! `energies()` is the core's [`cart_pendulum::EnergyLedger`]: it integrates the force's work `W_f = ∫ f ẋ dt` and the damping loss
//! `W_d = ∫ (b_cart ẋ² + b_pivot θ̇²) dt` on the samples with the trapezoidal rule, so
//! `E − W_f + W_d − E₀` is the integrator's energy error (exactly 0 would be a perfect
//! integrator; the report's Euler gains ~20 % of E₀ on experiment 1). `dynamicsAt(i)` gives
//! equation (25) at one sample with `q̈` from the forward dynamics and
//! `τ = [f − b_cart ẋ, −b_pivot θ̇]`; its residual `τ − (M q̈ + C (q̇ ⊙ q̇) + G)` is rounding.
//!
//! ## The config object
//!
//! Fields, all optional, SI units, radians, hertz; missing, `undefined` or `null` means the
//! report's default ([`cart_pendulum::Config::default`]): `m1` (1 kg), `m2` (0.3 kg), `l`
//! (0.5 m), `g` (9.81 m/s²), `b_cart` (0), `b_pivot` (0), `k_spring` (0), `amplitude` (2 N), `frequency`
//! (0.5 Hz), `phase` (0 rad), `waveform` (`"sin"` | `"cos"`), `x0`, `theta0`, `xdot0`,
//! `thetadot0` (all 0), `dt` (0.001 s), `duration` (20 s), `integrator` (`"seed-euler"` |
//! `"semi-implicit-euler"` | `"rk4"` | `"dopri5"`, default `"rk4"`).
//!
//! The `control` group (see README, "The controller"): `controller` (`"none"` | `"lqr"` |
//! `"swing-up"`), `q_x`, `q_theta`, `q_xdot`, `q_thetadot` (10, 100, 1, 1), `r` (1),
//! `force_limit` (20 N), `control_dt` (0 s: continuous), `design_m2` (0: the plant's m2),
//! `kick_time` (s), `kick_impulse` (0 N·s: no kick), `kick_at` (`"bob"` | `"cart"`).
//!
//! ## Errors
//!
//! A bad config or duration throws a JS `Error` whose message names the field and its
//! allowed range (the core's [`cart_pendulum::ConfigError`] text, e.g.
//! `m1 (cart mass) = -1 is out of range: allowed is 0 < m1 ≤ 1000 kg`) and whose `field`
//! property is the field's name. Unknown fields, wrong types and non-objects are errors
//! too. Nothing the caller passes can trap the module: the release build aborts on panic,
//! so the binding never unwraps or indexes on user input.
//!
//! ## Drawing
//!
//! The scene follows docs/physics.md's "report's pictures": track `y = 0`, cart `W × H` centred at
//! `(x, d + H/2)`, wheels of diameter `d` with left edges at `x − 2d` and `x + d`, rod from
//! the cart centre to a black bob of radius `r`, with `H = l/4`, `W = 2.5 l/4`,
//! `r = 0.15 l/4`, `d = 0.5 l/4`; view `[min x − l − d, max x + l + d]` ×
//! `[d + H/2 − l − d, d + H/2 + l + d]` at equal scales, centred in the canvas; plus an
//! arrow from the cart centre, length ∝ f (0.9 l at |f| = A). The caller sizes
//! the backing store as CSS size × devicePixelRatio and passes both, so lines stay crisp.
#![warn(missing_docs)]

/// Talc instead of dlmalloc: the same allocations in fewer bytes of module (see Cargo.toml).
#[cfg(all(
    feature = "allocator",
    target_arch = "wasm32",
    not(target_feature = "atomics")
))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

mod control;
mod input;
mod js_value;
mod output;
mod scene;
mod simulator;
mod text;

pub use control::lqr;
pub use output::{default_config, fields, integrators, limits, presets};
pub use scene::{Scene, SceneGeometry};
pub use simulator::{Simulator, DYNAMICS_LEN, ENERGY_ROW};

use wasm_bindgen::prelude::*;

/// Installs the panic hook once, when the module is instantiated (debug builds only).
#[wasm_bindgen(start)]
fn start() {
    // A panic would be a bug (user input never panics); in a debug build this makes its
    // message visible. The release build aborts with a bare trap instead: the hook links
    // the panic message's formatting, ~2 KB of the 48 KiB budget.
    #[cfg(debug_assertions)]
    console_error_panic_hook::set_once();
}
