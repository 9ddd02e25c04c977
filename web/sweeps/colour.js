// The regime map's sequential colour scale (viridis, sampled at five stops) and its legend.

const STOPS = [
  [68, 1, 84],
  [59, 82, 139],
  [33, 145, 140],
  [94, 201, 98],
  [253, 231, 37],
];

/** The colour of `u` in [0, 1] (clamped) as `rgb(…)`; NaN is grey. */
export function colourAt(u) {
  if (!Number.isFinite(u)) return 'rgb(200,200,200)';
  const x = Math.min(1, Math.max(0, u)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const c = STOPS[i].map((v, n) => Math.round(v + f * (STOPS[i + 1][n] - v)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

/**
 * A scale for values from `min` to `max`, linear or (for `log`) in log10; `u(v)` maps a
 * value into [0, 1].
 */
export function scaleFor(values, log) {
  let min = Infinity;
  let max = -Infinity;
  for (const v of values) {
    if (!Number.isFinite(v) || (log && v <= 0)) continue;
    const w = log ? Math.log10(v) : v;
    min = Math.min(min, w);
    max = Math.max(max, w);
  }
  if (min > max) [min, max] = [0, 1];
  if (min === max) max = min + 1;
  const u = (v) => ((log ? Math.log10(v) : v) - min) / (max - min);
  const value = (w) => (log ? 10 ** w : w);
  return { u, low: value(min), high: value(max) };
}

/** Paints the legend bar of `scale` into `canvas` (CSS size given), low on the left. */
export function paintLegend(canvas, scale, width, height) {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(width * dpr);
  canvas.height = Math.round(height * dpr);
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  for (let x = 0; x < width; x++) {
    ctx.fillStyle = colourAt(x / (width - 1));
    ctx.fillRect(x, 0, 1, height);
  }
  return scale;
}
