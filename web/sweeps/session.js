// One sweep being computed: its rows as they arrive, coarse to fine, and which computed
// cell stands for each cell until that cell's own result comes.
import { sweepCells, sweepMeasures } from '../pkg-lab/cart_pendulum_lab.js';
import { progressiveOrder } from './order.js';
import { runSweep } from './pool.js';

let measureNames = null;

/** The measures' names, in the order of a row's numbers after the swept values. */
export function measures() {
  measureNames ??= Array.from(sweepMeasures());
  return measureNames;
}

/**
 * Starts the sweep of `axes` (`{ field, start, stop, count }`, SI) over `config`.
 * `onProgress(done, total)` follows each job; `onEnd(error?)` comes once, when every cell is
 * in, or with the error. Returns the session: `value(c, m)` is measure `m`'s value shown at
 * cell `c` (its own, or the coarse cell standing for it), `row(c)` a computed cell's row.
 * A bad grid throws the binding's Error (naming the field and its range) before any work.
 */
export function startSweep(config, axes, onProgress, onEnd) {
  sweepCells(config, axes, 0, 0);
  const counts = axes.map((a) => a.count);
  const total = counts.reduce((a, b) => a * b, 1);
  const dims = axes.length;
  const stride = dims + measures().length;
  const rows = new Float64Array(total * stride).fill(NaN);
  const have = new Uint8Array(total);
  const order = progressiveOrder(counts);
  const strideOf = new Uint8Array(total);
  for (const { k, stride: s } of order) strideOf[k] = s;
  const source = new Int32Array(total).fill(-1);
  const sourceStride = new Uint8Array(total).fill(255);
  const [nRows, nCols] = dims === 2 ? counts : [1, counts[0]];
  let done = 0;
  let running = true;

  function stand(k) {
    const s = strideOf[k];
    const i = Math.floor(k / nCols);
    const j = k % nCols;
    const di = dims === 2 ? s : 1;
    for (let a = i; a < Math.min(nRows, i + di); a++) {
      for (let b = j; b < Math.min(nCols, j + s); b++) {
        const c = a * nCols + b;
        if (sourceStride[c] > s) {
          source[c] = k;
          sourceStride[c] = s;
        }
      }
    }
  }

  const handle = runSweep(
    config,
    axes,
    order.map((o) => o.k),
    (cells, got) => {
      cells.forEach((k, n) => {
        rows.set(got.subarray(n * stride, (n + 1) * stride), k * stride);
        have[k] = 1;
        stand(k);
      });
      done += cells.length;
      onProgress(done, total);
    },
  );
  handle.done.then(
    () => {
      running = false;
      onEnd();
    },
    (error) => {
      running = false;
      onEnd(error);
    },
  );

  return {
    config,
    axes,
    counts,
    total,
    stride,
    rows,
    have,
    nRows,
    nCols,
    get done() {
      return done;
    },
    get running() {
      return running;
    },
    cancel() {
      if (!running) return;
      running = false;
      handle.cancel();
    },
    /** Measure `m` (index into `measures()`) as shown at cell `c`; NaN before any value. */
    value(c, m) {
      const k = source[c];
      return k < 0 ? NaN : rows[k * stride + dims + m];
    },
    /** Whether cell `c` shows its own result (not a coarser cell's). */
    exact: (c) => have[c] === 1,
    /** Cell `c`'s own row, or null before it is computed. */
    row: (c) => (have[c] ? rows.subarray(c * stride, (c + 1) * stride) : null),
  };
}
