//! The `Simulator` class: one config, the rows of its last run, kept on the Rust side.

use crate::input::{config_error, field_error, number, parse_config};
use crate::output::config_to_js;
use crate::scene::Scene;
use cart_pendulum::{limits, Config, Trajectory};
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

mod control;
mod instruments;
pub use instruments::{DYNAMICS_LEN, ENERGY_ROW};

/// Numbers per row: `t, x, θ, ẋ, θ̇`.
const ROW: usize = 5;

/// A validated config and the result of its last run.
#[wasm_bindgen]
pub struct Simulator {
    config: Config,
    rows: Vec<f64>,
    /// f(t) + u and u at each sample, computed on first use: `run` stays pure stepping, and
    /// callers that never ask (the benchmark, a CSV of rows only) never pay the 20 001 `sin` calls.
    forces: core::cell::OnceCell<control::ForceColumns>,
    diverged_at: Option<f64>,
    /// The stepping state of a run begun by `runStart` and not yet complete.
    pending: Option<Trajectory>,
    /// Framing of the last run, cached because every animation frame needs it.
    scene: Scene,
}

#[wasm_bindgen]
impl Simulator {
    /// Validates `config` (a plain object, every field optional; see the crate docs).
    /// Throws an `Error` naming the first bad field and its allowed range.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_optional_param_type = "object")] config: Option<JsValue>,
    ) -> Result<Simulator, JsValue> {
        let config = parse_config(&config.unwrap_or(JsValue::UNDEFINED))?;
        let x0 = config.initial.q.x;
        Ok(Simulator {
            config,
            rows: Vec::new(),
            forces: core::cell::OnceCell::new(),
            diverged_at: None,
            pending: None,
            scene: Scene::new(config.params.l, x0, x0, 0.0),
        })
    }

    /// Runs for `duration` seconds (the config's `duration` when omitted) and returns the
    /// rows `[t, x, θ, ẋ, θ̇]`, one per Δt step including `t = 0`. A diverging run returns
    /// the rows up to its last good sample and sets [`Simulator::diverged_at`]. On error
    /// the previous run is kept.
    pub fn run(
        &mut self,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] duration: Option<JsValue>,
    ) -> Result<Float64Array, JsValue> {
        let mut config = self.config;
        let duration = duration.unwrap_or(JsValue::UNDEFINED);
        config.duration = number(&limits::DURATION, &duration, config.duration)?;
        config.validate().map_err(config_error)?;
        let len = (config.steps() + 1) * ROW;
        let mut rows = core::mem::take(&mut self.rows);
        rows.clear();
        // Up to MAX_SAMPLES rows (40 MB): ask rather than let a failed allocation abort.
        if rows.try_reserve_exact(len).is_err() {
            self.rows = rows;
            return Err(field_error(
                "duration",
                "not enough memory for this run: shorten duration or raise dt",
            ));
        }
        rows.resize(len, 0.0);
        let (count, trajectory) = match config.write_rows(&mut rows) {
            Ok(done) => done,
            Err(e) => {
                self.rows = rows;
                return Err(config_error(e));
            }
        };
        rows.truncate(count * ROW);
        self.pending = None;
        self.forces = core::cell::OnceCell::new();
        self.rows = rows;
        self.diverged_at = trajectory.diverged_at();
        self.config = config;
        self.scene = self.frame_run();
        Ok(self.rows())
    }

    /// Begins a run of the config's duration in pieces, for a page that must stay responsive
    /// through a long run: validates, reserves every row, and keeps the stepping state for
    /// [`Simulator::run_more`]. The rows come out bit for bit as [`Simulator::run`]'s. Throws
    /// (keeping the previous run) as `run` does.
    #[wasm_bindgen(js_name = runStart)]
    pub fn run_start(&mut self) -> Result<(), JsValue> {
        let config = self.config;
        let trajectory = config.trajectory().map_err(config_error)?;
        let len = (config.steps() + 1) * ROW;
        let mut rows = core::mem::take(&mut self.rows);
        rows.clear();
        if rows.try_reserve_exact(len).is_err() {
            self.rows = rows;
            return Err(field_error(
                "duration",
                "not enough memory for this run: shorten duration or raise dt",
            ));
        }
        self.rows = rows;
        self.forces = core::cell::OnceCell::new();
        self.diverged_at = None;
        self.pending = Some(trajectory);
        Ok(())
    }

    /// Steps up to `max_samples` more samples of the run begun by [`Simulator::run_start`].
    /// Returns true once the run is complete (or diverged, or none was begun); until then
    /// `sampleCount` counts the samples so far.
    #[wasm_bindgen(js_name = runMore)]
    pub fn run_more(&mut self, max_samples: usize) -> bool {
        let Some(trajectory) = self.pending.as_mut() else {
            return true;
        };
        let mut taken = 0;
        for sample in trajectory.by_ref().take(max_samples) {
            self.rows.extend_from_slice(&sample.to_row());
            taken += 1;
        }
        if taken == max_samples {
            // Maybe more to come (a zero-sample call never completes a run).
            return false;
        }
        self.diverged_at = trajectory.diverged_at();
        self.pending = None;
        self.scene = self.frame_run();
        true
    }

    /// A copy of the last run's rows (empty before the first run).
    pub fn rows(&self) -> Float64Array {
        Float64Array::from(&self.rows[..])
    }

    /// The total force on the cart (N) at each sample of the last run: `f(t)`, plus the
    /// controller's `u` when there is one (see `controlForces`).
    pub fn forces(&self) -> Float64Array {
        Float64Array::from(self.force_column())
    }

    /// Rows in the last run.
    #[wasm_bindgen(js_name = sampleCount)]
    pub fn sample_count(&self) -> usize {
        self.rows.len() / ROW
    }

    /// When the last run diverged (s), or `undefined` if it completed.
    #[wasm_bindgen(js_name = divergedAt)]
    pub fn diverged_at(&self) -> Option<f64> {
        self.diverged_at
    }

    /// The message the page shows for a diverged run, or `undefined`.
    #[wasm_bindgen(js_name = divergenceMessage)]
    pub fn divergence_message(&self) -> Option<String> {
        self.diverged_at
            .map(|t| crate::text::divergence_message(&self.config, t))
    }

    /// The full resolved config as a plain object (the same fields the constructor takes).
    pub fn config(&self) -> JsValue {
        config_to_js(&self.config)
    }

    /// A scene framed to the whole last run (or to the initial state before any run).
    pub fn scene(&self) -> Scene {
        self.scene
    }

    /// Draws sample `index` of the last run (clamped to the run) into `ctx`, framed to the
    /// whole run, with the wall spring when `k_spring > 0`; see [`Scene::draw`] for the
    /// size arguments.
    #[wasm_bindgen(js_name = drawFrame)]
    pub fn draw_frame(
        &self,
        ctx: &CanvasRenderingContext2d,
        index: f64,
        css_width: f64,
        css_height: f64,
        pixel_ratio: f64,
    ) {
        let last = self.sample_count().saturating_sub(1);
        // `as` saturates NaN and negatives to 0, so any number is a valid index here.
        let i = (index.round() as usize).min(last);
        let (x, theta) = self
            .rows
            .get(i * ROW..i * ROW + ROW)
            .map_or((self.config.initial.q.x, self.config.initial.q.y), |r| {
                (r[1], r[2])
            });
        let force = self.force_column().get(i).copied().unwrap_or(0.0);
        let spring = self.config.params.k_spring > 0.0;
        self.scene.draw(
            ctx,
            css_width,
            css_height,
            pixel_ratio,
            x,
            theta,
            force,
            Some(spring),
        );
    }
}

impl Simulator {
    /// The view that frames every cart position of the last run.
    /// The total force on the cart, f(t) + u, at each sample of the last run.
    pub(crate) fn force_column(&self) -> &[f64] {
        &self.force_columns().total
    }

    fn frame_run(&self) -> Scene {
        let xs = self.rows.chunks_exact(ROW).map(|row| row[1]);
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
        let (lo, hi) = if lo <= hi {
            (lo, hi)
        } else {
            (self.config.initial.q.x, self.config.initial.q.x)
        };
        // The arrow's scale: A (plus the controller's limit) bounds |f + u| with no pass over the run.
        let control = &self.config.control;
        let force_max = self.config.forcing.amplitude
            + match control.controller {
                cart_pendulum::Controller::None => 0.0,
                _ => control.force_limit_n,
            };
        Scene::new(self.config.params.l, lo, hi, force_max)
    }
}
