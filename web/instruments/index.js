// The teaching instruments, in page order. Each module exports
// `create(container, ctx) → { update(runA, runB), drawAt(t_s), plots?() }`: `update` gets
// new runs (B is null outside compare mode), `drawAt` the playback time, and `ctx` is
// `{ seek(t_s), plots, load(config), edit(config) }` (plots: the page's time plots; `load`
// starts a new set-up from t = 0, `edit` changes the running one keeping the playback time). Adding an instrument is one file
// and one line here.
import * as energy from './energy.js';
import * as drift from './drift.js';
import * as phase from './phase.js';
import * as dynamics from './dynamics.js';
import * as reversals from './reversals.js';
import * as linear from './linear.js';
import * as newton from './newton.js';
import * as terms from './terms.js';
import * as convergence from './convergence.js';
import * as strobe from './strobe.js';
import * as control from './control.js';
import * as live from './live.js';

const INSTRUMENTS = [control, live, energy, drift, phase, dynamics, reversals, linear, newton, terms, convergence, strobe];

/**
 * Builds every instrument into `container`. New runs are analysed in the next animation
 * frame, once however many arrive before it, so a dragged slider costs one analysis per
 * frame; until then `drawAt` leaves the instruments showing the previous runs.
 */
export function mountInstruments(container, ctx) {
  const instruments = INSTRUMENTS.map((m) => m.create(container, ctx));
  let pending = null; // { a, b } not yet shown
  let frame = 0;
  let time = 0;

  function apply() {
    frame = 0;
    const { a, b } = pending;
    pending = null;
    for (const i of instruments) i.update(a, b);
    for (const i of instruments) i.drawAt(time);
  }

  return {
    /** Shows runs `a` and `b` (or null) from the next animation frame on. */
    update(a, b) {
      pending = { a, b };
      frame ||= requestAnimationFrame(apply);
    },
    /** Moves every instrument's playback marker to `t_s` (s). */
    drawAt(t_s) {
      time = t_s;
      if (pending) return;
      for (const i of instruments) i.drawAt(t_s);
    },
    /** Brings the instruments up to date now (the test hook reads them without waiting). */
    flush() {
      if (!frame) return;
      cancelAnimationFrame(frame);
      apply();
    },
    /** For tests: every instrument's live plots, by name. */
    plots: () => Object.assign({}, ...instruments.map((i) => i.plots?.() ?? {})),
  };
}
