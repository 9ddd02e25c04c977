// One finished run: the Simulator it came from, its resolved config and its rows, read
// through named accessors. Everything on the page that shows a run receives one of these;
// the row layouts of `sim.run()` and `sim.energies()` are known here and nowhere else.
import { Simulator } from './pkg/cart_pendulum_wasm.js';

/** Numbers per row of `sim.run()`: t, x, θ, ẋ, θ̇. */
const ROW = 5;
const COLUMNS = { t: 0, x: 1, theta: 2, xdot: 3, thetadot: 4 };
/** Numbers per row of `sim.energies()`: K, U, E, p, W_f, W_d. */
const ENERGY_ROW = 6;
const ENERGY_COLUMNS = { K: 0, U: 1, E: 2, p: 3, W_f: 4, W_d: 5 };

/** A run of `config`, finished. Throws the core's Error (naming the bad field) if it cannot run. */
export function runOf(config) {
  const sim = new Simulator(config);
  try {
    return new Run(sim, sim.run());
  } catch (error) {
    sim.free();
    throw error;
  }
}

/** The finished run of a Simulator stepped to its end (see long-run.js). */
export function runFrom(sim) {
  return new Run(sim, sim.rows());
}

/**
 * The first `seconds` of a run of `config`, shown while the whole run is computed: its rows
 * stop early, but `config` is the whole run's, so links, controls and run B read the run the
 * user asked for. `partial` is true.
 */
export function previewOf(config, seconds) {
  const run = runOf({ ...config, duration: seconds });
  run.config = { ...run.config, duration: config.duration };
  run.partial = true;
  return run;
}

/**
 * How many samples of `run` to plot beside `other`: all of them, unless `other` is a preview
 * still being computed and `run` is not, then only up to the preview's end, so the plots
 * share one time span (and joining a preview's grid with a whole run's never happens).
 */
export function shownSamples(run, other) {
  if (!other || !other.partial || run.partial) return run.samples;
  return Math.min(run.samples, run.indexAt(other.lastTime) + 1);
}

/** The first `n` values of `column` (a view, not a copy). */
export const firstOf = (column, n) => (column.length > n ? column.subarray(0, n) : column);

class Run {
  /** True for the first seconds of a run still being computed (`previewOf`). */
  partial = false;

  #rows;
  #forces;
  #energies = null;
  #balance = null;
  #reversals = null;

  constructor(sim, rows) {
    /** The Simulator this run came from (exports and the test hook read it). */
    this.sim = sim;
    /** The resolved config: every field, as the core ran it. */
    this.config = sim.config();
    this.samples = sim.sampleCount();
    this.#rows = rows;
    this.#forces = sim.forces();
  }

  /** Time (s) of sample `i`. */
  t(i) {
    return this.#rows[i * ROW];
  }

  /** Cart position (m) at sample `i`. */
  x(i) {
    return this.#rows[i * ROW + 1];
  }

  /** Pendulum angle (rad) at sample `i`. */
  theta(i) {
    return this.#rows[i * ROW + 2];
  }

  /** Cart velocity (m/s) at sample `i`. */
  xdot(i) {
    return this.#rows[i * ROW + 3];
  }

  /** Angular velocity (rad/s) at sample `i`. */
  thetadot(i) {
    return this.#rows[i * ROW + 4];
  }

  /** Applied force (N) at sample `i`. */
  f(i) {
    return this.#forces[i];
  }

  /** Time of the last sample (s); 0 for an empty run. */
  get lastTime() {
    return this.samples > 0 ? this.t(this.samples - 1) : 0;
  }

  /** The sample nearest time `t_s`, clamped to the run. */
  indexAt(t_s) {
    if (this.samples === 0) return 0;
    return Math.min(this.samples - 1, Math.max(0, Math.round(t_s / this.config.dt)));
  }

  /** `{ index, t, x, theta, xdot, thetadot, f }` at sample `i` (zeros for an empty run). */
  stateAtIndex(i) {
    if (this.samples === 0) return { index: 0, t: 0, x: 0, theta: 0, xdot: 0, thetadot: 0, f: 0 };
    return { index: i, t: this.t(i), x: this.x(i), theta: this.theta(i), xdot: this.xdot(i), thetadot: this.thetadot(i), f: this.f(i) };
  }

  /** The state at the sample nearest time `t_s`. */
  stateAt(t_s) {
    return this.stateAtIndex(this.indexAt(t_s));
  }

  /** One row column over the whole run (`'t' | 'x' | 'theta' | 'xdot' | 'thetadot' | 'f'`), times `scale`. */
  column(name, scale = 1) {
    const out = new Float64Array(this.samples);
    if (name === 'f') {
      for (let i = 0; i < this.samples; i++) out[i] = this.#forces[i] * scale;
      return out;
    }
    const c = COLUMNS[name];
    for (let i = 0; i < this.samples; i++) out[i] = this.#rows[i * ROW + c] * scale;
    return out;
  }

  /** The binding's energy rows, computed on first use (the scene and plots never need them). */
  energies() {
    this.#energies ??= this.sim.energies();
    return this.#energies;
  }

  /** `{ K, U, E, p, W_f, W_d }` (J; p in kg·m/s) at sample `i`. */
  energyAt(i) {
    const e = this.energies();
    const r = i * ENERGY_ROW;
    return { K: e[r], U: e[r + 1], E: e[r + 2], p: e[r + 3], W_f: e[r + 4], W_d: e[r + 5] };
  }

  /** One energy quantity (`'K' | 'U' | 'E' | 'p' | 'W_f' | 'W_d'`) over the whole run. */
  energyColumn(name) {
    const e = this.energies();
    const c = ENERGY_COLUMNS[name];
    const out = new Float64Array(this.samples);
    for (let i = 0; i < this.samples; i++) out[i] = e[i * ENERGY_ROW + c];
    return out;
  }

  /**
   * The energy balance error (E − W_f + W_d − E₀) over the run, in % of E₀, or of the run's
   * largest E when it starts with (almost) none: `{ series, max, atTime, byE0 }`, `max` the
   * signed value of largest size and `atTime` (s) when it is reached. Computed on first use.
   */
  energyBalance() {
    this.#balance ??= this.#balanceOf();
    return this.#balance;
  }

  #balanceOf() {
    const n = this.samples;
    const [e, wf, wd] = ['E', 'W_f', 'W_d'].map((c) => this.energyColumn(c));
    let maxE = 0;
    for (const v of e) maxE = Math.max(maxE, Math.abs(v));
    const e0 = n > 0 ? e[0] : 0;
    const byE0 = Math.abs(e0) >= 1e-3 * maxE && e0 !== 0;
    const scale = byE0 ? Math.abs(e0) : maxE || 1;
    const series = new Float64Array(n);
    let max = 0;
    let atTime = 0;
    for (let i = 0; i < n; i++) {
      series[i] = ((e[i] - wf[i] + wd[i] - e0) / scale) * 100;
      if (Math.abs(series[i]) > Math.abs(max)) {
        max = series[i];
        atTime = this.t(i);
      }
    }
    return { series, max, atTime, byE0 };
  }

  /** Times (s) where the cart reverses direction, from the binding, computed on first use. */
  reversals() {
    this.#reversals ??= this.sim.reversals();
    return this.#reversals;
  }

  /** Equation (25)'s terms at sample `i`, as the binding's `dynamicsAt` lays them out. */
  dynamicsAt(i) {
    return this.sim.dynamicsAt(i);
  }

  /** When the run diverged (s), or undefined when it ran to the end. */
  divergedAt() {
    return this.sim.divergedAt();
  }

  /** The core's note on a diverged run, or undefined. */
  divergenceMessage() {
    return this.sim.divergenceMessage();
  }

  /** A copy of the rows as `sim.run()` returned them (the test hook's view). */
  rowsCopy() {
    return this.#rows.slice();
  }

  /** A copy of the forces (the test hook's view). */
  forcesCopy() {
    return this.#forces.slice(0, this.samples);
  }

  /** Releases the Simulator's wasm memory; the run is unusable afterwards. */
  free() {
    this.sim.free();
  }
}
