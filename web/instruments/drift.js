// Integrator error: how far E − W_f + W_d wanders from E₀ over the run (%), and the largest
// deviation of x and θ from an RK4 run of the same set-up.
import { B_STROKE, B_DASH } from '../plots.js';
import { runOf } from '../run.js';
import { fmt, signed, panel, element, line, setShow, timePlot, overTime } from './kit.js';

const DEG = 180 / Math.PI;
/** The accurate method the other integrators are measured against, at the same Δt. */
const REFERENCE = 'rk4';

// A few recent set-ups are plenty: A and B, each before and after one change.
const MAX_REFERENCES = 4;
const references = new Map(); // JSON of the reference config → its { x, theta } columns

function referenceColumns(config) {
  const refConfig = { ...config, integrator: REFERENCE };
  const key = JSON.stringify(refConfig);
  let cols = references.get(key);
  if (!cols) {
    const run = runOf(refConfig);
    cols = { x: run.column('x'), theta: run.column('theta'), divergedAt: run.divergedAt() };
    run.free();
    references.set(key, cols);
    while (references.size > MAX_REFERENCES) references.delete(references.keys().next().value);
  }
  return cols;
}

/**
 * Largest |Δx| (m) and |Δθ| (°) from the reference run, null when this run is it, or
 * `{ refDivergedAt }` when the reference itself diverged (no figure to measure against).
 */
function deviation(run) {
  if (run.config.integrator === REFERENCE) return null;
  // A preview (long-run.js) is measured against as many seconds of RK4, not the whole run.
  const ref = referenceColumns(run.partial ? { ...run.config, duration: run.lastTime } : run.config);
  if (ref.divergedAt !== undefined) return { refDivergedAt: ref.divergedAt };
  const n = Math.min(run.samples, ref.x.length);
  let dx = 0;
  let dtheta = 0;
  for (let i = 0; i < n; i++) {
    dx = Math.max(dx, Math.abs(run.x(i) - ref.x[i]));
    dtheta = Math.max(dtheta, Math.abs(run.theta(i) - ref.theta[i]) * DEG);
  }
  return { dx, dtheta };
}

/** The energy error series (E − W_f + W_d − E₀) in %, as run.js measures it. */
const energyError = (run) => run.energyBalance();

function showStats(driftBox, deviationBox, run, error, dev, label) {
  const end = error.series[run.samples - 1] ?? 0;
  driftBox.textContent =
    `${label}: energy error at the end ${signed(end)} % (largest ${signed(error.max)} %) ` +
    `of ${error.byE0 ? 'E₀' : 'the run’s largest E'}, under ${run.config.integrator}.`;
  const refDiverged = dev && 'refDivergedAt' in dev;
  deviationBox.textContent = refDiverged
    ? `${label}: the RK4 reference run of this set-up diverged at t = ${Math.round(dev.refDivergedAt * 1e6) / 1e6} s, so there is no deviation from it to give.`
    : dev
    ? `${label}: largest deviation from an RK4 run of the same set-up: |Δx| = ${fmt(dev.dx)} m, |Δθ| = ${fmt(dev.dtheta)}°.`
    : `${label}: ${REFERENCE.toUpperCase()} is the reference, so its deviation is 0 by definition.`;
  for (const box of [driftBox, deviationBox]) {
    box.dataset.end = String(end);
    box.dataset.max = String(error.max);
    box.dataset.dx = refDiverged ? '' : dev ? String(dev.dx) : '0';
    box.dataset.dtheta = refDiverged ? '' : dev ? String(dev.dtheta) : '0';
  }
}

/** The integrator-error instrument in `container`; `ctx.seek(t)` moves playback. */
export function create(container, ctx) {
  const section = panel(container, 'drift', 'Integrator error');
  const plotBox = element(section, 'div', 'plot-drift', 'plot-box instrument-plot');
  const stats = {
    a: [element(section, 'p', 'drift-a', 'stat'), element(section, 'p', 'deviation-a', 'stat')],
    b: [element(section, 'p', 'drift-b', 'stat stat-b'), element(section, 'p', 'deviation-b', 'stat stat-b')],
  };
  for (const box of stats.b) box.hidden = true;
  const { plot, moveHead } = timePlot(
    plotBox,
    [line('energy error, run A (%)', '#e03131'), line('energy error, run B (%)', B_STROKE, { dash: B_DASH, show: false })],
    'E − W_f + W_d − E₀ (%)',
    'Energy error of the integrator (%) against Time t (s)',
    ctx.seek,
  );

  return {
    /** New runs: their error curves and statistics. */
    update(a, b) {
      const errA = energyError(a);
      const errB = b && energyError(b);
      setShow(plot, 2, Boolean(b));
      plot.setData(overTime(a, [errA.series], b, [errB?.series], plot.width));
      showStats(...stats.a, a, errA, deviation(a), 'Run A');
      for (const box of stats.b) box.hidden = !b;
      if (b) showStats(...stats.b, b, errB, deviation(b), 'Run B');
      moveHead();
    },
    /** The playhead at time `t_s`. */
    drawAt(t_s) {
      moveHead(t_s);
    },
    /** For tests: the live plot. */
    plots: () => ({ drift: plot }),
  };
}
