// Equation (25) at the playback time, run A: τ = M(q) q̈ + C(q) (q̇ ⊙ q̇) + G(q), every
// entry from the binding's `dynamicsAt(i)`, and the residual it leaves.
import { fmt, panel, element } from './kit.js';

// Terms in reading order; `offset` is where the term starts in dynamicsAt's array (−1: q̇ ⊙ q̇,
// built from the state). Output ids dyn-<part>-<k>, k over the entries in row-major order.
const PARTS = [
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
const RESIDUAL_OFFSET = 14;

function build(box) {
  const eq = element(box, 'div', '', 'equation');
  for (const p of PARTS) {
    if (p.op) {
      element(eq, 'div', '', 'eq-op', p.op);
      continue;
    }
    const term = element(eq, 'div', '', 'eq-term');
    element(term, 'div', '', 'eq-title', p.title);
    const matrix = element(term, 'div', '', `matrix cols-${p.cols}`);
    for (let k = 0; k < 2 * p.cols; k++) element(matrix, 'output', `dyn-${p.part}-${k}`, '');
    element(term, 'div', '', 'eq-unit', `(${p.unit})`);
  }
  const residual = element(box, 'p', '', 'residual');
  element(residual, 'span', '', '', 'Residual τ − (M q̈ + C (q̇ ⊙ q̇) + G) = [ ');
  element(residual, 'output', 'dyn-res-0', '');
  residual.append(' N, ');
  element(residual, 'output', 'dyn-res-1', '');
  residual.append(' N·m ]');
  element(
    box,
    'p',
    '',
    'note',
    'q̈ from the forward dynamics at this sample; τ = [f − b_cart ẋ, −b_pivot θ̇] includes damping. A residual of ~1e-16 is rounding: the model is solved exactly.',
  );
}

function show(id, v) {
  const cell = document.getElementById(id);
  cell.textContent = fmt(v);
  cell.dataset.value = String(v);
}

/** The equation-(25) instrument in `container` (run A only). */
export function create(container) {
  const section = panel(container, 'dynamics', 'Equation (25) at the playback time, run A');
  build(element(section, 'div', 'dynamics', 'dynamics'));
  let run = null;
  return {
    /** New runs: only A is shown. */
    update(a) {
      run = a;
    },
    /** Every entry at the sample of A nearest `t_s`. */
    drawAt(t_s) {
      if (!run) return;
      const i = run.indexAt(t_s);
      const d = run.dynamicsAt(i);
      const qd2 = [run.xdot(i) ** 2, run.thetadot(i) ** 2];
      for (const p of PARTS) {
        if (p.op) continue;
        for (let k = 0; k < 2 * p.cols; k++) show(`dyn-${p.part}-${k}`, p.offset >= 0 ? d[p.offset + k] : qd2[k]);
      }
      for (const k of [0, 1]) show(`dyn-res-${k}`, d[RESIDUAL_OFFSET + k]);
    },
  };
}
