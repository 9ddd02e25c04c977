// Linear vs nonlinear: the linearisation about the hanging position (and the upright's growth
// rate), the linear model's θ(t) overlaid on the run's with their largest gaps, and a one-click
// sweep of θ₀ over 5°, 20°, 60°, 90° showing how the period and the error grow. Every number
// is the binding's: `linearize()`, `linearRun()`.
import { linearize, linearRun } from '../pkg-lab/cart_pendulum_lab.js';
import { runOf } from '../run.js';
import { fmt, panel, element, line, timePlot, overTime } from './kit.js';

const DEG = 180 / Math.PI;
const SWEEP_DEG = [5, 20, 60, 90];

function out(parent, id, v, digits = fmt) {
  const el = element(parent, 'output', id, '', digits(v));
  el.dataset.value = String(v);
  return el;
}

const OVERLAY_STROKE = '#e8590c';

/**
 * Draws the linear model's curve over the page's x(t) and θ(t) plots (ctx.plots) when the
 * toggle is on: a uPlot draw hook per plot, clipped to the plot area, at most two points per
 * pixel column. The plots' own data and autoscale are untouched.
 */
function overlayOn(pagePlots, overlay, toggle) {
  const [xPlot, thetaPlot] = pagePlots.instances();
  const draw = (u, ys) => {
    if (!toggle.checked || !overlay.t) return;
    const { ctx, bbox } = u;
    const n = overlay.t.length;
    const step = Math.max(1, Math.floor(n / (2 * bbox.width)));
    const ratio = window.devicePixelRatio || 1;
    ctx.save();
    ctx.beginPath();
    ctx.rect(bbox.left, bbox.top, bbox.width, bbox.height);
    ctx.clip();
    ctx.beginPath();
    let drawn = 0;
    let pen = false;
    for (let i = 0; i < n; i += step) {
      const y = ys()[i];
      if (!Number.isFinite(y)) {
        pen = false;
        continue;
      }
      const px = u.valToPos(overlay.t[i], 'x', true);
      const py = u.valToPos(y, 'y', true);
      if (pen) ctx.lineTo(px, py);
      else ctx.moveTo(px, py);
      pen = true;
      drawn++;
    }
    ctx.strokeStyle = OVERLAY_STROKE;
    ctx.lineWidth = 2 * ratio;
    ctx.setLineDash([6 * ratio, 4 * ratio]);
    ctx.stroke();
    ctx.restore();
    toggle.dataset.drawn = String(drawn);
  };
  for (const [u, ys] of [
    [xPlot, () => overlay.x],
    [thetaPlot, () => overlay.thetaDeg],
  ]) {
    u.hooks.draw = [...(u.hooks.draw ?? []), (plot) => draw(plot, ys)];
  }
  return () => {
    toggle.dataset.drawn = '0';
    xPlot.redraw(false, false);
    thetaPlot.redraw(false, false);
  };
}

/** `{ linear, response }` for `run` about the hanging position. */
function analyse(run) {
  return { down: linearize(run.config, 'down'), up: linearize(run.config, 'up'), response: linearRun(run.config, 'down') };
}

function showModel(box, { down, up, response }) {
  box.replaceChildren();
  box.append('Hanging (θ = 0): ');
  if (down.periods.length === 0) box.append('no oscillatory mode; ');
  down.frequencies.forEach((w, k) => {
    box.append(`mode ${k + 1}: ω = `);
    out(box, `linear-omega-${k}`, w);
    box.append(' rad/s, period ');
    out(box, `linear-period-${k}`, down.periods[k]);
    box.append(' s; ');
  });
  box.append('upright (θ = π): ');
  if (up.unstable === null) box.append('no growing motion.');
  else {
    box.append('falls with growth rate ');
    out(box, 'linear-unstable', up.unstable);
    box.append(' 1/s.');
  }
  box.append(' Largest gap to the linear model over this run: |Δx| = ');
  out(box, 'linear-max-dx', response.max_dx);
  box.append(' m, |Δθ| = ');
  out(box, 'linear-max-dtheta', response.max_dtheta * DEG);
  box.append('°');
  if (response.diverged_at !== null) box.append(` (the linear model left the plot at t = ${fmt(response.diverged_at)} s)`);
  box.append('.');
}

/** The θ₀ sweep: a free swing from rest at each angle, beside its linear model. */
function sweep(config, table) {
  const linearPeriod = linearize(config, 'down').periods[0];
  const body = table.tBodies[0];
  body.replaceChildren();
  for (const deg of SWEEP_DEG) {
    const run = runOf({ ...config, theta0: deg / DEG, xdot0: 0, thetadot0: 0, amplitude: 0 });
    try {
      const r = linearRun(run.config, 'down');
      const row = body.insertRow();
      row.dataset.theta0 = String(deg);
      row.insertCell().textContent = `${deg}°`;
      for (const [v, id] of [
        [r.period, 'period'],
        [linearPeriod ?? null, 'linear-period'],
        [r.period !== null && linearPeriod ? r.period / linearPeriod : null, 'ratio'],
        [r.max_dtheta * DEG, 'max-dtheta'],
      ]) {
        const cell = row.insertCell();
        cell.textContent = v === null ? '—' : fmt(v);
        cell.dataset.value = String(v);
        cell.className = `sweep-${id}`;
      }
    } finally {
      run.free();
    }
  }
}

/** The linear-vs-nonlinear instrument in `container` (run A); `ctx.seek(t)` moves playback. */
export function create(container, ctx) {
  const section = panel(container, 'linear', 'Linear vs nonlinear, run A');
  const model = element(section, 'p', 'linear-model', 'stat');
  const plotBox = element(section, 'div', 'plot-linear', 'plot-box instrument-plot');
  const { plot, moveHead } = timePlot(
    plotBox,
    [line('θ, nonlinear (°)', '#1971c2'), line('θ, linearised about θ = 0 (°)', '#e8590c', { dash: [6, 4] })],
    'Angle θ (°)',
    'Pendulum angle of the run and of its linear model (°) against Time t (s)',
    ctx.seek,
  );
  const label = element(section, 'label', '', 'toggle');
  const toggle = element(label, 'input', 'linear-overlay', '');
  toggle.type = 'checkbox';
  label.append(' Overlay the linear model (dashed) on the x(t) and θ(t) plots');
  const overlay = { t: null, x: null, thetaDeg: null };
  const redrawPagePlots = ctx.plots ? overlayOn(ctx.plots, overlay, toggle) : () => {};
  toggle.addEventListener('change', redrawPagePlots);
  const button = element(section, 'button', 'linear-sweep', '', 'Sweep θ₀ = 5°, 20°, 60°, 90° (free swing from rest)');
  button.type = 'button';
  const table = element(section, 'table', 'linear-sweep-table', 'sweep');
  // Scrolls inside its panel on a narrow screen rather than widening the page.
  Object.assign(table.style, { display: 'block', maxWidth: '100%', overflowX: 'auto' });
  table.createTHead().insertRow().append(
    ...['θ₀', 'period (s)', 'linear period (s)', 'ratio', 'largest |Δθ| (°)'].map((h) => {
      const th = document.createElement('th');
      th.textContent = h;
      return th;
    }),
  );
  table.createTBody();
  element(
    section,
    'p',
    '',
    'note',
    'The linear model replaces sin θ by θ and cos θ by 1 about θ = 0 (same forcing, same start). The report’s experiments 1 and 4 start at −60°, far outside its range: the sweep shows the period growing and the error with it. Run B is not linearised.',
  );
  let run = null;
  button.addEventListener('click', () => {
    if (run) sweep(run.config, table);
  });
  return {
    /** New runs: A's linearisation and its linear model over the run. */
    update(a) {
      run = a;
      const analysis = analyse(a);
      showModel(model, analysis);
      const rows = analysis.response.rows;
      const n = Math.min(a.samples, rows.length / 5);
      const lin = new Float64Array(a.samples).fill(NaN);
      for (let i = 0; i < n; i++) lin[i] = rows[i * 5 + 2] * DEG;
      plot.setData(overTime(a, [a.column('theta', DEG), lin], null, [], plot.width));
      overlay.t = new Float64Array(n);
      overlay.x = new Float64Array(n);
      for (let i = 0; i < n; i++) {
        overlay.t[i] = rows[i * 5];
        overlay.x[i] = rows[i * 5 + 1];
      }
      overlay.thetaDeg = lin;
      redrawPagePlots();
      table.tBodies[0].replaceChildren();
      moveHead();
    },
    /** The playhead at time `t_s`. */
    drawAt(t_s) {
      moveHead(t_s);
    },
    /** For tests: the live plot. */
    plots: () => ({ linear: plot }),
  };
}
