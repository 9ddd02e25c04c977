// The terms of equation (25) over the run, τ = M q̈ + C (q̇ ⊙ q̇) + G, one plot per row, so
// the student sees which term dominates when. Every number is the binding's
// `equationTerms(config)`; at the playback time the largest term of each row is named.
import { equationTerms } from '../pkg-lab/cart_pendulum_lab.js';
import { fmt, panel, element, line, timePlot, overTime } from './kit.js';

/** Numbers per sample of `equationTerms(config)`: [M q̈, C q̇², G, τ] of each row. */
const ROW = 8;
const TERMS = ['M q̈', 'C (q̇ ⊙ q̇)', 'G', 'τ'];
const STROKES = ['#1971c2', '#e03131', '#2f9e44', '#495057'];
const ROWS = [
  { key: 'cart', title: 'cart row', unit: 'N', offset: 0 },
  { key: 'pendulum', title: 'pendulum row', unit: 'N·m', offset: 4 },
];

/** The equation-(25) terms instrument in `container` (run A); `ctx.seek(t)` moves playback. */
export function create(container, ctx) {
  const section = panel(container, 'terms', 'Terms of equation (25) over time, run A');
  const views = ROWS.map((row) => {
    const box = element(section, 'div', `plot-terms-${row.key}`, 'plot-box instrument-plot');
    const { plot, moveHead } = timePlot(
      box,
      TERMS.map((t, k) => line(`${t} (${row.unit})`, STROKES[k], k === 3 ? { dash: [6, 4] } : {})),
      `${row.title} (${row.unit})`,
      `The four terms of the ${row.title} of equation (25) (${row.unit}) against Time t (s)`,
      ctx.seek,
    );
    const stat = element(section, 'p', `terms-${row.key}-at`, 'stat');
    return { row, plot, moveHead, stat };
  });
  element(
    section,
    'p',
    '',
    'note',
    'Each row reads M q̈ + C (q̇ ⊙ q̇) + G = τ. The centrifugal term C (q̇ ⊙ q̇) = [−m₂ l sin θ θ̇², 0] only acts on the cart, and is largest where the bob swings fast away from the bottom.',
  );
  let run = null;
  let data = null;
  return {
    /** New runs: run A's terms over the run. */
    update(a) {
      run = a;
      data = equationTerms(a.config);
      const n = a.samples;
      for (const v of views) {
        const cols = TERMS.map((_, k) => {
          const out = new Float64Array(n);
          for (let i = 0; i < n; i++) out[i] = data[i * ROW + v.row.offset + k];
          return out;
        });
        v.plot.setData(overTime(a, cols, null, [], v.plot.width));
        v.moveHead();
      }
    },
    /** The largest term of each row at the sample of A nearest `t_s`. */
    drawAt(t_s) {
      for (const v of views) v.moveHead(t_s);
      if (!run) return;
      const r = run.indexAt(t_s) * ROW;
      for (const v of views) {
        let largest = 0;
        for (let k = 1; k < 3; k++) {
          if (Math.abs(data[r + v.row.offset + k]) > Math.abs(data[r + v.row.offset + largest])) largest = k;
        }
        const value = data[r + v.row.offset + largest];
        v.stat.textContent = `At t = ${fmt(run.t(run.indexAt(t_s)))} s the largest term of the ${v.row.title} is ${TERMS[largest]} = ${fmt(value)} ${v.row.unit}.`;
        v.stat.dataset.term = TERMS[largest];
        v.stat.dataset.value = String(value);
      }
    },
    /** For tests: the live plots. */
    plots: () => ({ termsCart: views[0].plot, termsPendulum: views[1].plot }),
  };
}
