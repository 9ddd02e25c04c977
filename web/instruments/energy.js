// Energy and momentum: K, U, E and the works W_f, W_d over the run, and bars at the playback
// time. Every number is the binding's `energies()`; this only plots and formats them.
import { B_STROKE, B_DASH } from '../plots.js';
import { fmt, panel, element, line, setShow, timePlot, overTime } from './kit.js';

// Plot series after t, in data order: a column of energies() or the balance E − W_f + W_d.
const SERIES = [
  { key: 'k', col: 'K', s: line('K (J)', '#1864ab') },
  { key: 'u', col: 'U', s: line('U (J)', '#2b8a3e') },
  { key: 'e', col: 'E', s: line('E = K + U (J)', '#16202b', { width: 3 }) },
  { key: 'wf', col: 'W_f', s: line('W_f (J)', '#d9480f') },
  { key: 'wd', col: 'W_d', s: line('W_d (J)', '#868e96') },
  { key: 'bal', col: 'balance', s: line('E − W_f + W_d (J)', '#e03131', { width: 3, dash: [2, 4] }) },
  { key: 'eB', col: 'E', b: true, s: line('E, run B (J)', B_STROKE, { dash: B_DASH, width: 3 }) },
  { key: 'balB', col: 'balance', b: true, s: line('E − W_f + W_d, run B (J)', B_STROKE, { dash: [2, 4], width: 3 }) },
];

// The bars and values at the playback time; ids energy-<key>-<a|b>, momentum-<a|b>.
const ROWS = [
  { key: 'k', label: 'K (J)', col: 'K' },
  { key: 'u', label: 'U (J)', col: 'U' },
  { key: 'e', label: 'E = K + U (J)', col: 'E' },
  { key: 'wf', label: 'W_f, work by f (J)', col: 'W_f' },
  { key: 'wd', label: 'W_d, lost to damping (J)', col: 'W_d' },
  { key: 'bal', label: 'E − W_f + W_d (J)', col: 'balance' },
  { key: 'p', label: 'momentum p (kg·m/s)', col: 'p', noBar: true },
];

const BAR_COLUMNS = ['K', 'U', 'E', 'W_f', 'W_d'];

function valueAt(run, i, col) {
  const e = run.energyAt(i);
  return col === 'balance' ? e.E - e.W_f + e.W_d : e[col];
}

function column(run, col) {
  if (col !== 'balance') return run.energyColumn(col);
  const [e, wf, wd] = ['E', 'W_f', 'W_d'].map((c) => run.energyColumn(c));
  return e.map((v, i) => v - wf[i] + wd[i]);
}

function buildBars(box) {
  const head = element(box, 'div', '', 'bar-row bar-head');
  for (const text of ['at the playback time', 'run A', 'run B']) element(head, 'span', '', text === 'run B' ? 'col-b' : '', text);
  for (const row of ROWS) {
    const div = element(box, 'div', '', 'bar-row');
    element(div, 'span', '', 'bar-label', row.label);
    for (const run of ['a', 'b']) {
      const cell = element(div, 'span', '', `bar-cell${run === 'b' ? ' col-b' : ''}`);
      if (!row.noBar) {
        const track = element(cell, 'span', '', 'bar-track');
        element(track, 'span', `energy-${row.key}-${run}-bar`, `bar bar-${row.key}${run === 'b' ? ' bar-b' : ''}`);
      }
      element(cell, 'output', row.key === 'p' ? `momentum-${run}` : `energy-${row.key}-${run}`, 'bar-value');
    }
  }
  return element(box, 'p', 'energy-e0', 'note');
}

/** The energy and momentum instrument in `container`; `ctx.seek(t)` moves playback. */
export function create(container, ctx) {
  const section = panel(container, 'energy', 'Energy and momentum');
  const plotBox = element(section, 'div', 'plot-energy', 'plot-box instrument-plot');
  const bars = element(section, 'div', 'energy-bars', 'energy-bars');
  bars.setAttribute('aria-label', 'Energies at the playback time');
  const e0Note = buildBars(bars);
  element(
    section,
    'p',
    'energy-balance-note',
    'note',
    'K kinetic, U potential (0 with the bob straight down, plus ½ k_spring x² for the wall spring), E = K + U; W_f = ∫ f ẋ dt is the work done by the force, W_d = ∫ (b_cart ẋ² + b_pivot θ̇²) dt the energy lost to damping. A perfect integrator keeps E − W_f + W_d = E₀.',
  );
  const { plot, moveHead } = timePlot(
    plotBox,
    SERIES.map((s) => s.s),
    'Energy (J)',
    'Energies K, U, E and the works W_f, W_d against Time t (s)',
    ctx.seek,
  );

  let runs = { a: null, b: null };
  let barScale = 1;

  return {
    /** New runs: which lines matter for them, their curves, one bar scale for both. */
    update(a, b) {
      runs = { a, b };
      const forced = (r) => r.config.amplitude !== 0;
      const damped = (r) => r.config.b_cart !== 0 || r.config.b_pivot !== 0;
      const either = (f) => f(a) || (b ? f(b) : false);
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
      SERIES.forEach((s, i) => setShow(plot, i + 1, shows[s.key]));
      const aCols = SERIES.filter((s) => !s.b).map((s) => column(a, s.col));
      const bCols = SERIES.filter((s) => s.b).map((s) => (b ? column(b, s.col) : null));
      plot.setData(overTime(a, aCols, b, bCols, plot.width));
      // One scale for both runs and every quantity, so bar lengths compare.
      barScale = 0;
      for (const r of b ? [a, b] : [a]) {
        for (const c of BAR_COLUMNS) for (const v of r.energyColumn(c)) barScale = Math.max(barScale, Math.abs(v));
      }
      barScale ||= 1;
      for (const el of bars.querySelectorAll('.col-b')) el.hidden = !b;
      const e0 = (r) => (r.samples > 0 ? r.energyAt(0).E : 0);
      e0Note.textContent = `E₀ = ${fmt(e0(a))} J (run A)${b ? `, ${fmt(e0(b))} J (run B)` : ''}.`;
      moveHead();
    },

    /** The playhead and the bars at time `t_s`. */
    drawAt(t_s) {
      moveHead(t_s);
      for (const [key, run] of [['a', runs.a], ['b', runs.b]]) {
        if (!run) continue;
        const i = run.indexAt(t_s);
        for (const row of ROWS) {
          const v = valueAt(run, i, row.col);
          const value = document.getElementById(row.key === 'p' ? `momentum-${key}` : `energy-${row.key}-${key}`);
          value.textContent = fmt(v);
          value.dataset.value = String(v);
          if (row.noBar) continue;
          const bar = document.getElementById(`energy-${row.key}-${key}-bar`);
          bar.style.width = `${Math.min(100, (Math.abs(v) / barScale) * 100)}%`;
          bar.classList.toggle('negative', v < 0);
        }
      }
    },

    /** For tests: the live plot. */
    plots: () => ({ energy: plot }),
  };
}
