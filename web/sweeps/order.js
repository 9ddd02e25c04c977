// Coarse to fine: the order a sweep's cells are computed in, so a picture shows at once
// and sharpens in place.

/** Strides of the passes, coarsest first; the last pass (1) fills every cell left. */
const STRIDES = [8, 4, 2, 1];

/**
 * Every cell of a grid with `counts` (one or two axis counts, last fastest) once, as
 * `{ k, stride }`: first the cells on a stride-8 lattice, then those new at 4, 2 and 1. A
 * cell computed at stride s stands for the s × s block it starts until finer cells come.
 */
export function progressiveOrder(counts) {
  const [rows, cols] = counts.length === 2 ? counts : [1, counts[0]];
  const seen = new Uint8Array(rows * cols);
  const order = [];
  for (const s of STRIDES) {
    const rowStride = rows === 1 ? 1 : s;
    for (let i = 0; i < rows; i += rowStride) {
      for (let j = 0; j < cols; j += s) {
        const k = i * cols + j;
        if (!seen[k]) {
          seen[k] = 1;
          order.push({ k, stride: s });
        }
      }
    }
  }
  return order;
}
