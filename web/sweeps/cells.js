// One job of a sweep: the rows of some cells, as the worker and the main-thread fallback
// both compute them.

/** The rows of `cells` (cell numbers) from `sweep` (the binding's `sweepCells`), concatenated. */
export function computeCells(sweep, config, axes, cells) {
  let rows = null;
  cells.forEach((k, i) => {
    const row = sweep(config, axes, k, 1);
    rows ??= new Float64Array(cells.length * row.length);
    rows.set(row, i * row.length);
  });
  return rows ?? new Float64Array(0);
}
