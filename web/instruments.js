// Teaching instruments: energy and momentum, integrator error, phase portraits and the
// live equation (25) readout. Every number comes from the binding (`energies()`,
// `reversals()`, `dynamicsAt(i)`); this module only aggregates, formats and plots.
import uPlot from './vendor/uPlot.esm.js';
import { Simulator } from './pkg/cart_pendulum_wasm.js';
import { B_STROKE, B_DASH, thinForWidth, thinPath } from './plots.js';

const DEG = 180 / Math.PI;
/** Numbers per row of `sim.energies()`: K, U, E, p, W_f, W_d. */
export const ENERGY_ROW = 6;
/** The accurate method the other integrators are measured against, at the same Δt. */
export const REFERENCE = 'rk4';

const AXIS_FONT = '14px system-ui, sans-serif';
const LABEL_FONT = 'bold 14px system-ui, sans-serif';

const $ = (id) => document.getElementById(id);

/**
 * A number as the instruments show it (and the e2e tests parse back with `Number`):
 * four significant digits, exponent form when very small or large, `0` for an exact zero.
 */
export function fmt(v) {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e-3 && a < 1e5 ? v.toPrecision(4) : v.toExponential(2);
}

/** `+1.23` style, for drifts. */
function signed(v) {
  const s = fmt(v);
  return v > 0 ? `+${s}` : s;
}

// ---- per-run analysis -----------------------------------------------------------------

const referenceCache = new Map(); // JSON of the reference config → its rows

function referenceRows(config) {
  const refConfig = { ...config, integrator: REFERENCE };
  const key = JSON.stringify(refConfig);
  let rows = referenceCache.get(key);
  if (!rows) {
    const sim = new Simulator(refConfig);
    try {
      rows = sim.run();
    } finally {
      sim.free();
    }
    referenceCache.set(key, rows);
    // A few recent set-ups are plenty: A and B, each before and after one change.
    while (referenceCache.size > 4) referenceCache.delete(referenceCache.keys().next().value);
  }
  return rows;
}

/**
 * Everything the instruments need about one run `{ sim, config, rows, forces, samples }`:
 * the energy rows, reversal times, the energy error series (%) and the deviation from the
 * reference run. Adds the results to `run` and returns it.
 */
export function analyse(run) {
  const n = run.samples;
  const e = run.sim.energies();
  const t = new Float64Array(n);
  let maxE = 0;
  for (let i = 0; i < n; i++) {
    t[i] = run.rows[i * 5];
    maxE = Math.max(maxE, Math.abs(e[i * ENERGY_ROW + 2]));
  }
  const e0 = n > 0 ? e[2] : 0;
  // Relative to E₀ when the run starts with energy; from rest (E₀ = 0), to its largest E.
  const byE0 = Math.abs(e0) >= 1e-3 * maxE && e0 !== 0;
  const scale = byE0 ? Math.abs(e0) : maxE || 1;
  const error = new Float64Array(n); // (E − W_f + W_d − E₀) / scale, in %
  let maxError = 0;
  for (let i = 0; i < n; i++) {
    const r = i * ENERGY_ROW;
    error[i] = ((e[r + 2] - e[r + 4] + e[r + 5] - e0) / scale) * 100;
    if (Math.abs(error[i]) > Math.abs(maxError)) maxError = error[i];
  }
  run.t = t;
  run.energies = e;
  run.e0 = e0;
  run.errorScale = { byE0, scale };
  run.error = error;
  run.maxError = maxError;
  run.reversals = run.sim.reversals();
  run.deviation = deviation(run);
  return run;
}

/** Largest |Δx| (m) and |Δθ| (°) from the reference run, or null when this run is it. */
function deviation(run) {
  if (run.config.integrator === REFERENCE) return null;
  const ref = referenceRows(run.config);
  const n = Math.min(run.samples, ref.length / 5);
  let dx = 0;
  let dtheta = 0;
  for (let i = 0; i < n; i++) {
    dx = Math.max(dx, Math.abs(run.rows[i * 5 + 1] - ref[i * 5 + 1]));
    dtheta = Math.max(dtheta, Math.abs(run.rows[i * 5 + 2] - ref[i * 5 + 2]) * DEG);
  }
  return { dx, dtheta };
}

// ---- plots ----------------------------------------------------------------------------

function boxSize(box, minHeight = 160) {
  const r = box.getBoundingClientRect();
  return { width: Math.max(200, Math.floor(r.width)), height: Math.max(minHeight, Math.floor(r.height)) };
}

// Tick labels in the instruments' own format: uPlot's default rounds 1e-9 to "0".
const tick = (v) => (v !== 0 && Math.abs(v) < 1e-3 ? v.toExponential(1) : String(Number(v.toPrecision(6))));
const ticks = (u, splits) => splits.map((v) => (v == null ? '' : tick(v)));

function axes(xLabel, yLabel) {
  return [
    { label: xLabel, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 44 },
    { label: yLabel, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 80, values: ticks },
  ];
}

/** A time plot's size: the box's width, a fixed height (the legend goes below it). */
function timeSize(box) {
  return { width: Math.max(200, Math.floor(box.getBoundingClientRect().width)), height: 260 };
}

function playhead(plot) {
  const head = document.createElement('div');
  head.className = 'playhead';
  plot.over.appendChild(head);
  return head;
}

const line = (label, stroke, extra = {}) => ({
  label,
  stroke,
  width: 2,
  points: { show: false },
  spanGaps: true,
  ...extra,
});

// Energy plot series, in data order after t.
const ENERGY_SERIES = [
  { key: 'k', col: 0, s: line('K (J)', '#1864ab') },
  { key: 'u', col: 1, s: line('U (J)', '#2b8a3e') },
  { key: 'e', col: 2, s: line('E = K + U (J)', '#16202b', { width: 3 }) },
  { key: 'wf', col: 4, s: line('W_f (J)', '#d9480f') },
  { key: 'wd', col: 5, s: line('W_d (J)', '#868e96') },
  { key: 'bal', col: -1, s: line('E − W_f + W_d (J)', '#e03131', { width: 3, dash: [2, 4] }) },
  { key: 'eB', col: 2, b: true, s: line('E, run B (J)', B_STROKE, { dash: B_DASH, width: 3 }) },
  { key: 'balB', col: -1, b: true, s: line('E − W_f + W_d, run B (J)', B_STROKE, { dash: [2, 4], width: 3 }) },
];

function energyColumn(run, col) {
  const n = run.samples;
  const out = new Float64Array(n);
  const e = run.energies;
  for (let i = 0; i < n; i++) {
    const r = i * ENERGY_ROW;
    out[i] = col >= 0 ? e[r + col] : e[r + 2] - e[r + 4] + e[r + 5];
  }
  return out;
}

/** `[t, ...A columns, ...B columns]` on one time axis (joined when the grids differ). */
function joined(a, aCols, b, bCols) {
  if (!b) return [a.t, ...aCols, ...bCols.map(() => aCols[0])];
  const same = b.samples === a.samples && b.t[b.samples - 1] === a.t[a.samples - 1];
  if (same) return [a.t, ...aCols, ...bCols];
  return uPlot.join([
    [a.t, ...aCols],
    [b.t, ...bCols],
  ]);
}

// A polyline through (x, y) pairs in order: uPlot's own line builder assumes sorted x and
// decimates on that assumption, which would scramble a phase portrait.
function xyPath(u, seriesIdx) {
  const [xs, ys] = u.data[seriesIdx];
  const path = new Path2D();
  for (let i = 0; i < xs.length; i++) {
    const px = u.valToPos(xs[i], 'x', true);
    const py = u.valToPos(ys[i], 'y', true);
    if (i === 0) path.moveTo(px, py);
    else path.lineTo(px, py);
  }
  return { stroke: path, fill: null, clip: null, band: null, gaps: null, flags: 0 };
}

function phasePlot(box, xLabel, yLabel, stroke) {
  const { width, height } = boxSize(box, 220);
  box.setAttribute('role', 'img');
  box.setAttribute('aria-label', `Phase portrait: ${yLabel} against ${xLabel}`);
  const empty = [new Float64Array(1), new Float64Array(1)];
  const plot = new uPlot(
    {
      mode: 2,
      width,
      height,
      legend: { show: false },
      cursor: { show: false },
      scales: { x: { time: false } },
      series: [
        {},
        { label: 'run A', stroke, width: 1.5, paths: xyPath, points: { show: false } },
        { label: 'run B', stroke: B_STROKE, dash: B_DASH, width: 1.5, paths: xyPath, points: { show: false }, show: false },
      ],
      axes: axes(xLabel, yLabel),
    },
    [null, empty, empty],
    box,
  );
  const dots = ['phase-dot', 'phase-dot phase-dot-b'].map((cls) => {
    const dot = document.createElement('div');
    dot.className = cls;
    plot.over.appendChild(dot);
    return dot;
  });
  return { box, plot, dots };
}

// ---- the instruments ------------------------------------------------------------------

const ENERGY_ROWS = [
  { key: 'k', label: 'K (J)', col: 0 },
  { key: 'u', label: 'U (J)', col: 1 },
  { key: 'e', label: 'E = K + U (J)', col: 2 },
  { key: 'wf', label: 'W_f, work by f (J)', col: 4 },
  { key: 'wd', label: 'W_d, lost to damping (J)', col: 5 },
  { key: 'bal', label: 'E − W_f + W_d (J)', col: -1 },
  { key: 'p', label: 'momentum p (kg·m/s)', col: 3, noBar: true },
];

function energyValue(run, i, col) {
  const r = i * ENERGY_ROW;
  const e = run.energies;
  return col >= 0 ? e[r + col] : e[r + 2] - e[r + 4] + e[r + 5];
}

function buildBars() {
  const box = $('energy-bars');
  box.replaceChildren();
  const head = document.createElement('div');
  head.className = 'bar-row bar-head';
  for (const text of ['at the playback time', 'run A', 'run B']) {
    const span = document.createElement('span');
    span.textContent = text;
    if (text === 'run B') span.className = 'col-b';
    head.append(span);
  }
  box.append(head);
  for (const row of ENERGY_ROWS) {
    const div = document.createElement('div');
    div.className = 'bar-row';
    const label = document.createElement('span');
    label.className = 'bar-label';
    label.textContent = row.label;
    div.append(label);
    for (const run of ['a', 'b']) {
      const cell = document.createElement('span');
      cell.className = `bar-cell${run === 'b' ? ' col-b' : ''}`;
      if (!row.noBar) {
        const track = document.createElement('span');
        track.className = 'bar-track';
        const bar = document.createElement('span');
        bar.className = `bar bar-${row.key}${run === 'b' ? ' bar-b' : ''}`;
        bar.id = `energy-${row.key}-${run}-bar`;
        track.append(bar);
        cell.append(track);
      }
      const value = document.createElement('output');
      value.id = row.key === 'p' ? `momentum-${run}` : `energy-${row.key}-${run}`;
      value.className = 'bar-value';
      cell.append(value);
      div.append(cell);
    }
    box.append(div);
  }
  const e0 = document.createElement('p');
  e0.className = 'note';
  e0.id = 'energy-e0';
  box.append(e0);
}

// Equation (25) readout: ids dyn-<part>-<k>, k over the entries in row-major order.
const DYN_PARTS = [
  { part: 'tau', title: 'τ', unit: 'N; N·m', cols: 1, offset: 12 },
  { op: '=' },
  { part: 'm', title: 'M(q)', unit: 'kg, kg·m; kg·m, kg·m²', cols: 2, offset: 0 },
  { part: 'qdd', title: 'q̈', unit: 'm/s²; rad/s²', cols: 1, offset: 10 },
  { op: '+' },
  { part: 'c', title: 'C(q)', unit: 'kg·m; kg·m²', cols: 2, offset: 4 },
  { part: 'qd2', title: 'q̇ ⊙ q̇', unit: 'm²/s²; rad²/s²', cols: 1, offset: -1 },
  { op: '+' },
  { part: 'g', title: 'G(q)', unit: 'N; N·m', cols: 1, offset: 8 },
];

function buildDynamics() {
  const box = $('dynamics');
  box.replaceChildren();
  const eq = document.createElement('div');
  eq.className = 'equation';
  for (const p of DYN_PARTS) {
    const term = document.createElement('div');
    if (p.op) {
      term.className = 'eq-op';
      term.textContent = p.op;
      eq.append(term);
      continue;
    }
    term.className = 'eq-term';
    const title = document.createElement('div');
    title.className = 'eq-title';
    title.textContent = p.title;
    const matrix = document.createElement('div');
    matrix.className = `matrix cols-${p.cols}`;
    for (let k = 0; k < 2 * p.cols; k++) {
      const cell = document.createElement('output');
      cell.id = `dyn-${p.part}-${k}`;
      matrix.append(cell);
    }
    const unit = document.createElement('div');
    unit.className = 'eq-unit';
    unit.textContent = `(${p.unit})`;
    term.append(title, matrix, unit);
    eq.append(term);
  }
  const residual = document.createElement('p');
  residual.className = 'residual';
  const label = document.createElement('span');
  label.textContent = 'Residual τ − (M q̈ + C (q̇ ⊙ q̇) + G) = [ ';
  const r0 = document.createElement('output');
  r0.id = 'dyn-res-0';
  const r1 = document.createElement('output');
  r1.id = 'dyn-res-1';
  residual.append(label, r0, document.createTextNode(' N, '), r1, document.createTextNode(' N·m ]'));
  const note = document.createElement('p');
  note.className = 'note';
  note.textContent =
    'q̈ from the forward dynamics at this sample; τ = [f − b_cart ẋ, −b_pivot θ̇] includes damping. A residual of ~1e-16 is rounding: the model is solved exactly.';
  box.append(eq, residual, note);
}

/**
 * Builds the instruments into the page. `onSeek(t)` moves playback (a click on the energy
 * or drift plot seeks there).
 */
export function createInstruments(onSeek) {
  buildBars();
  buildDynamics();

  const energyBox = $('plot-energy');
  energyBox.setAttribute('role', 'img');
  energyBox.setAttribute('aria-label', 'Energies K, U, E and the works W_f, W_d against Time t (s)');
  const driftBox = $('plot-drift');
  driftBox.setAttribute('role', 'img');
  driftBox.setAttribute('aria-label', 'Energy error of the integrator (%) against Time t (s)');

  const timeOpts = (box, series, yLabel, legend) => ({
    ...timeSize(box),
    legend: { show: legend, live: false },
    cursor: { drag: { x: false, y: false } },
    scales: { x: { time: false } },
    series: [{ label: 'Time t (s)' }, ...series],
    axes: axes('Time t (s)', yLabel),
  });
  const emptyT = new Float64Array(0);
  const energy = new uPlot(
    timeOpts(energyBox, ENERGY_SERIES.map((s) => s.s), 'Energy (J)', true),
    [emptyT, ...ENERGY_SERIES.map(() => emptyT)],
    energyBox,
  );
  const drift = new uPlot(
    timeOpts(
      driftBox,
      [line('energy error, run A (%)', '#e03131'), line('energy error, run B (%)', B_STROKE, { dash: B_DASH, show: false })],
      'E − W_f + W_d − E₀ (%)',
      true,
    ),
    [emptyT, emptyT, emptyT],
    driftBox,
  );
  const heads = [energy, drift].map((plot) => {
    plot.over.addEventListener('click', (event) => {
      const t = plot.posToVal(event.offsetX, 'x');
      if (Number.isFinite(t)) onSeek(t);
    });
    return { plot, head: playhead(plot) };
  });
  const phases = [
    phasePlot($('plot-phase-theta'), 'Angle θ (°)', 'Angular velocity θ̇ (°/s)', '#c92a2a'),
    phasePlot($('plot-phase-x'), 'Cart position x (m)', 'Cart velocity ẋ (m/s)', '#1864ab'),
  ];

  let runs = { a: null, b: null };
  let barScale = 1;
  let time = 0;

  const resize = new ResizeObserver(() => {
    energy.setSize(timeSize(energyBox));
    drift.setSize(timeSize(driftBox));
    for (const p of phases) p.plot.setSize(boxSize(p.box, 220));
    place();
  });
  for (const box of [energyBox, driftBox, ...phases.map((p) => p.box)]) resize.observe(box);

  function setShow(plot, idx, show) {
    if (plot.series[idx].show !== show) plot.setSeries(idx, { show });
  }

  function place() {
    for (const { plot, head } of heads) {
      const left = plot.valToPos(time, 'x');
      head.hidden = !Number.isFinite(left);
      if (Number.isFinite(left)) head.style.transform = `translateX(${left}px)`;
    }
  }

  function phaseData(run, which) {
    const n = run.samples;
    const xs = new Float64Array(n);
    const ys = new Float64Array(n);
    const [cx, cy, k] = which === 0 ? [2, 4, DEG] : [1, 3, 1];
    for (let i = 0; i < n; i++) {
      xs[i] = run.rows[i * 5 + cx] * k;
      ys[i] = run.rows[i * 5 + cy] * k;
    }
    return [xs, ys];
  }

  function stat(id, run, label) {
    const box = $(id);
    const { byE0 } = run.errorScale;
    const end = run.error[run.samples - 1] ?? 0;
    if (id.startsWith('drift')) {
      box.textContent =
        `${label}: energy error at the end ${signed(end)} % (largest ${signed(run.maxError)} %) ` +
        `of ${byE0 ? 'E₀' : 'the run’s largest E'}, under ${run.config.integrator}.`;
    } else if (!run.deviation) {
      box.textContent = `${label}: ${REFERENCE.toUpperCase()} is the reference, so its deviation is 0 by definition.`;
    } else {
      box.textContent =
        `${label}: largest deviation from an RK4 run of the same set-up: ` +
        `|Δx| = ${fmt(run.deviation.dx)} m, |Δθ| = ${fmt(run.deviation.dtheta)}°.`;
    }
    box.dataset.end = String(end);
    box.dataset.max = String(run.maxError);
    box.dataset.dx = run.deviation ? String(run.deviation.dx) : '0';
    box.dataset.dtheta = run.deviation ? String(run.deviation.dtheta) : '0';
  }

  return {
    /** New runs: `a` always, `b` in compare mode (else null); both already `analyse`d. */
    setRuns(a, b) {
      runs = { a, b };
      // Energy plot: which lines matter for this set-up.
      const forced = (r) => r.config.amplitude !== 0;
      const damped = (r) => r.config.b_cart !== 0 || r.config.b_pivot !== 0;
      const either = (f) => f(a) || (b ? f(b) : false);
      const aCols = ENERGY_SERIES.filter((s) => !s.b).map((s) => energyColumn(a, s.col));
      const bCols = ENERGY_SERIES.filter((s) => s.b).map((s) => (b ? energyColumn(b, s.col) : null));
      const shows = {
        k: true,
        u: true,
        e: true,
        wf: either(forced),
        wd: either(damped),
        bal: either(forced) || either(damped),
        eB: Boolean(b),
        balB: Boolean(b) && (forced(b) || damped(b)),
      };
      ENERGY_SERIES.forEach((s, i) => setShow(energy, i + 1, shows[s.key]));
      energy.setData(thinForWidth(joined(a, aCols, b, b ? bCols : [null, null]), energy.width));
      setShow(drift, 2, Boolean(b));
      drift.setData(thinForWidth(joined(a, [a.error], b, [b?.error]), drift.width));
      for (const [k, p] of phases.entries()) {
        const da = thinPath(phaseData(a, k));
        setShow(p.plot, 2, Boolean(b));
        p.plot.setData([null, da, b ? thinPath(phaseData(b, k)) : da]);
      }
      // One bar scale for both runs and every quantity, so lengths compare.
      barScale = 0;
      for (const r of b ? [a, b] : [a]) {
        for (let i = 0; i < r.samples; i++) {
          for (const c of [0, 1, 2, 4, 5]) barScale = Math.max(barScale, Math.abs(r.energies[i * ENERGY_ROW + c]));
        }
      }
      barScale ||= 1;
      for (const el of document.querySelectorAll('#energy-bars .col-b, .stat-b')) el.hidden = !b;
      stat('drift-a', a, 'Run A');
      stat('deviation-a', a, 'Run A');
      if (b) {
        stat('drift-b', b, 'Run B');
        stat('deviation-b', b, 'Run B');
      }
      $('energy-e0').textContent = `E₀ = ${fmt(a.e0)} J (run A)${b ? `, ${fmt(b.e0)} J (run B)` : ''}.`;
      place();
    },

    /** Moves every playback marker to sample `ia` of A (and `ib` of B) at time `t` (s). */
    render(t, ia, ib) {
      time = t;
      place();
      for (const [key, run, i] of [
        ['a', runs.a, ia],
        ['b', runs.b, ib],
      ]) {
        if (!run) continue;
        for (const row of ENERGY_ROWS) {
          const v = energyValue(run, i, row.col);
          const value = $(row.key === 'p' ? `momentum-${key}` : `energy-${row.key}-${key}`);
          value.textContent = fmt(v);
          value.dataset.value = String(v);
          if (row.noBar) continue;
          const bar = $(`energy-${row.key}-${key}-bar`);
          bar.style.width = `${Math.min(100, (Math.abs(v) / barScale) * 100)}%`;
          bar.classList.toggle('negative', v < 0);
        }
        for (const [k, p] of phases.entries()) {
          const dot = p.dots[key === 'a' ? 0 : 1];
          const [cx, cy, f] = k === 0 ? [2, 4, DEG] : [1, 3, 1];
          const px = p.plot.valToPos(run.rows[i * 5 + cx] * f, 'x');
          const py = p.plot.valToPos(run.rows[i * 5 + cy] * f, 'y');
          const ok = Number.isFinite(px) && Number.isFinite(py);
          dot.hidden = !ok;
          if (ok) dot.style.transform = `translate(${px}px, ${py}px)`;
        }
      }
      for (const p of phases) p.dots[1].hidden ||= !runs.b;
      // Equation (25) for run A.
      const a = runs.a;
      if (!a) return;
      const d = a.sim.dynamicsAt(ia);
      const xdot = a.rows[ia * 5 + 3];
      const thetadot = a.rows[ia * 5 + 4];
      const qd2 = [xdot * xdot, thetadot * thetadot];
      for (const p of DYN_PARTS) {
        if (p.op) continue;
        for (let k = 0; k < 2 * p.cols; k++) {
          const v = p.offset >= 0 ? d[p.offset + k] : qd2[k];
          const cell = $(`dyn-${p.part}-${k}`);
          cell.textContent = fmt(v);
          cell.dataset.value = String(v);
        }
      }
      for (const k of [0, 1]) {
        const cell = $(`dyn-res-${k}`);
        cell.textContent = fmt(d[14 + k]);
        cell.dataset.value = String(d[14 + k]);
      }
    },

    /** For tests: the live uPlot instances. */
    plots: () => ({ energy, drift, phaseTheta: phases[0].plot, phaseX: phases[1].plot }),
  };
}
