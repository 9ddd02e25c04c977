// Newton's view (the report's eqs. 1–4): the rod tension T(t) and the cart's horizontal
// force balance f + (T sin θ − P cos θ) − b_cart ẋ − k x = m₁ẍ over the run, and every force
// at the playback time. All numbers are the binding's `newtonForces()` (no csc θ: T comes
// from the bob's equation along the rod, so it is defined at θ = 0 too).
import { newtonForces } from '../pkg-lab/cart_pendulum_lab.js';
import { fmt, panel, element, line, timePlot, overTime } from './kit.js';

/** Numbers per sample of `newtonForces(config)` and where each force sits in a row. */
const ROW = 10;
const COL = { T: 0, P: 1, f: 2, rod: 3, damping: 4, spring: 5, m1a: 6 };
/** The forces shown at the playback time, in reading order. */
const SHOWN = [
  ['T', 'rod tension T'],
  ['f', 'applied force f'],
  ['rod', 'rod on cart T sin θ − P cos θ'],
  ['damping', 'track damping −b_cart ẋ'],
  ['spring', 'wall spring −k x'],
  ['m1a', 'm₁ẍ'],
];

function column(rows, c, samples) {
  const out = new Float64Array(samples);
  for (let i = 0; i < samples; i++) out[i] = rows[i * ROW + c];
  return out;
}

function show(id, v) {
  const cell = document.getElementById(id);
  cell.textContent = fmt(v);
  cell.dataset.value = String(v);
}

/** The Newton's-view instrument in `container` (run A); `ctx.seek(t)` moves playback. */
export function create(container, ctx) {
  const section = panel(container, 'newton', 'Newton’s view: rod tension and the cart’s forces, run A');
  const plotBox = element(section, 'div', 'plot-newton', 'plot-box instrument-plot');
  const { plot, moveHead } = timePlot(
    plotBox,
    [
      line('rod tension T (N)', '#1971c2'),
      line('applied force f (N)', '#e8590c'),
      line('rod on cart (N)', '#2f9e44'),
      line('m₁ẍ (N)', '#862e9c', { dash: [6, 4] }),
    ],
    'Force (N)',
    'Rod tension and the horizontal forces on the cart (N) against Time t (s)',
    ctx.seek,
  );
  const at = element(section, 'p', 'newton-at', 'stat');
  for (const [key, label] of SHOWN) {
    at.append(`${label} = `);
    element(at, 'output', `newton-${key}`, '');
    at.append(' N; ');
  }
  const balance = element(section, 'p', 'newton-balance', 'stat');
  element(
    section,
    'p',
    '',
    'note',
    'T = m₂ (g cos θ + l θ̇² − ẍ sin θ), from the bob’s equation along the rod; the report’s T = (m₁ẍ − f) csc θ is the same number wherever sin θ ≠ 0. With hinge damping the massless rod also carries a shear P = −b_pivot θ̇ / l.',
  );
  let run = null;
  let rows = null;
  return {
    /** New runs: run A's forces over the run and the balance's largest residual. */
    update(a) {
      run = a;
      rows = newtonForces(a.config);
      const n = a.samples;
      const cols = [COL.T, COL.f, COL.rod, COL.m1a].map((c) => column(rows, c, n));
      plot.setData(overTime(a, cols, null, [], plot.width));
      let worst = 0;
      for (let i = 0; i < n; i++) {
        const r = i * ROW;
        const residual = rows[r + COL.f] + rows[r + COL.rod] + rows[r + COL.damping] + rows[r + COL.spring] - rows[r + COL.m1a];
        worst = Math.max(worst, Math.abs(residual));
      }
      balance.textContent = `Largest |f + rod on cart − b_cart ẋ − k x − m₁ẍ| over the run: ${fmt(worst)} N (rounding: Newton and Lagrange agree).`;
      balance.dataset.value = String(worst);
      moveHead();
    },
    /** Every force at the sample of A nearest `t_s`. */
    drawAt(t_s) {
      moveHead(t_s);
      if (!run) return;
      const r = run.indexAt(t_s) * ROW;
      for (const [key] of SHOWN) show(`newton-${key}`, rows[r + COL[key]]);
    },
    /** For tests: the live plot. */
    plots: () => ({ newton: plot }),
  };
}
