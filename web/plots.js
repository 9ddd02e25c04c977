// The three time plots (the report's Figures 5–8 style), with a playhead that follows playback.
import uPlot from './vendor/uPlot.esm.js';

const SPECS = [
  { id: 'plot-x', label: 'Cart position x (m)', short: 'x (m)', stroke: '#1864ab' },
  { id: 'plot-theta', label: 'Angle θ (°)', short: 'θ (°)', stroke: '#c92a2a' },
  { id: 'plot-f', label: 'Force f (N)', short: 'f (N)', stroke: '#2b8a3e' },
];

// Compare mode's run B: one colour and a dash on every plot, so solid = A, dashed = B.
export const B_STROKE = '#9c36b5';
export const B_DASH = [10, 6];

const AXIS_FONT = '14px system-ui, sans-serif';
const LABEL_FONT = 'bold 14px system-ui, sans-serif';

function options(spec, width, height) {
  return {
    width,
    height,
    legend: { show: false },
    // One sync key: hovering one plot shows the same time on the other two.
    cursor: { sync: { key: 'cart-pendulum' }, drag: { x: false, y: false } },
    scales: { x: { time: false } },
    series: [
      { label: 'Time t (s)' },
      { label: `${spec.short} A`, stroke: spec.stroke, width: 2, points: { show: false }, spanGaps: true },
      // Run B (compare mode): hidden, and left out of the autoscale, until there is one.
      { label: `${spec.short} B`, stroke: B_STROKE, dash: B_DASH, width: 2, points: { show: false }, spanGaps: true, show: false },
    ],
    hooks: { draw: [drawMarkers] },
    axes: [
      { label: 'Time t (s)', font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 44 },
      { label: spec.label, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 64 },
    ],
  };
}

// Direction-reversal markers (x plot only): filled discs for A, rings for B.
const markers = new WeakMap();

function drawMarkers(u) {
  const m = markers.get(u);
  if (!m) return;
  const ctx = u.ctx;
  const r = 6 * uPlot.pxRatio;
  ctx.save();
  ctx.lineWidth = 2 * uPlot.pxRatio;
  for (const [points, filled, colour] of [
    [m.a, true, '#1864ab'],
    [m.b, false, B_STROKE],
  ]) {
    ctx.fillStyle = colour;
    ctx.strokeStyle = colour;
    for (let i = 0; i + 1 < points.length; i += 2) {
      const px = u.valToPos(points[i], 'x', true);
      const py = u.valToPos(points[i + 1], 'y', true);
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      ctx.beginPath();
      ctx.arc(px, py, r, 0, 2 * Math.PI);
      if (filled) ctx.fill();
      else ctx.stroke();
    }
  }
  ctx.restore();
}

/**
 * What to plot of `[x, ...ys]` at `width` CSS px: in each of ~width buckets, the first, last,
 * smallest and largest sample of every series (M4 downsampling), so the drawn pixels are
 * the same as with every sample. Drawing all 20 001 points of each curve was most of the
 * time a slider event took; this keeps a few thousand.
 */
export function thinForWidth(data, width) {
  const n = data[0].length;
  const buckets = Math.max(100, Math.round(width));
  if (n <= 4 * buckets) return data;
  const size = Math.ceil(n / buckets);
  // A column given twice (hidden run-B placeholders repeat run A's) is scanned once.
  const ys = [...new Set(data.slice(1).filter((y) => y && y.length === n))];
  const keep = new Int32Array(buckets * (2 + 2 * ys.length) + 2);
  let kept = 0;
  const picks = [];
  for (let start = 0; start < n; start += size) {
    const end = Math.min(n, start + size);
    picks.length = 0;
    picks.push(start, end - 1);
    for (const y of ys) {
      let lo = -1;
      let hi = -1;
      let loV = Infinity;
      let hiV = -Infinity;
      for (let i = start; i < end; i++) {
        const v = y[i];
        // uPlot.join's gaps are null, which would compare as 0; NaN fails both tests.
        if (v == null) continue;
        if (v < loV) {
          loV = v;
          lo = i;
        }
        if (v > hiV) {
          hiV = v;
          hi = i;
        }
      }
      if (lo >= 0) picks.push(lo, hi);
    }
    picks.sort((a, b) => a - b);
    for (const i of picks) if (kept === 0 || keep[kept - 1] !== i) keep[kept++] = i;
  }
  return data.map((col) => {
    if (!col || col.length !== n) return col;
    const out = new Float64Array(kept);
    for (let j = 0; j < kept; j++) out[j] = col[keep[j]];
    return out;
  });
}

/** Every k-th point of an (x, y) path, and its last, so that at most `max` remain. */
export function thinPath([xs, ys], max = 4000) {
  const n = xs.length;
  if (n <= max) return [xs, ys];
  const k = Math.ceil(n / max);
  const m = Math.ceil(n / k) + ((n - 1) % k === 0 ? 0 : 1);
  const ox = new Float64Array(m);
  const oy = new Float64Array(m);
  let j = 0;
  for (let i = 0; i < n; i += k, j++) {
    ox[j] = xs[i];
    oy[j] = ys[i];
  }
  if (j < m) {
    ox[j] = xs[n - 1];
    oy[j] = ys[n - 1];
  }
  return [ox, oy];
}

/** Both runs on one time axis: shared when the grids match, else uPlot.join (gaps spanned). */
function overlay(t, a, b) {
  if (!b) return [t, a, a];
  const sameGrid = b.t.length === t.length && b.t[b.t.length - 1] === t[t.length - 1];
  return sameGrid ? [t, a, b.y] : uPlot.join([[t, a], [b.t, b.y]]);
}

function boxSize(box) {
  const r = box.getBoundingClientRect();
  return { width: Math.max(200, Math.floor(r.width)), height: Math.max(120, Math.floor(r.height)) };
}

/**
 * Builds the plots inside #plot-x, #plot-theta and #plot-f. `onSeek(t)` is called when a plot
 * is clicked, so a click on a curve moves playback there.
 */
export function createPlots(onSeek) {
  const empty = [new Float64Array(0), new Float64Array(0)];
  const plots = SPECS.map((spec) => {
    const box = document.getElementById(spec.id);
    // uPlot paints its axis labels on canvas; this names the plot for screen readers.
    box.setAttribute('role', 'img');
    box.setAttribute('aria-label', `${spec.label} against Time t (s)`);
    const { width, height } = boxSize(box);
    const plot = new uPlot(options(spec, width, height), empty, box);
    const head = document.createElement('div');
    head.className = 'playhead';
    plot.over.appendChild(head);
    plot.over.addEventListener('click', (event) => {
      const t = plot.posToVal(event.offsetX, 'x');
      if (Number.isFinite(t)) onSeek(t);
    });
    return { box, plot, head };
  });

  let time = 0;
  let runB = null; // { t, x, theta, f } of compare mode's run B, or null

  function placeHeads() {
    for (const { plot, head } of plots) {
      const left = plot.valToPos(time, 'x');
      // Hidden until there is data: valToPos is NaN on an empty scale.
      head.hidden = !Number.isFinite(left);
      if (Number.isFinite(left)) head.style.transform = `translateX(${left}px)`;
    }
  }

  const resize = new ResizeObserver(() => {
    for (const { box, plot } of plots) plot.setSize(boxSize(box));
    placeHeads();
  });
  for (const { box } of plots) resize.observe(box);

  return {
    /** Replaces every curve (drawn thinned to the plot's width; the caller keeps every sample). */
    setData(t, x, thetaDeg, f) {
      const ys = [x, thetaDeg, f];
      const keys = ['x', 'theta', 'f'];
      plots.forEach(({ plot }, i) => {
        const b = runB && { t: runB.t, y: runB[keys[i]] };
        if (plot.series[2].show !== Boolean(b)) plot.setSeries(2, { show: Boolean(b) });
        plot.setData(thinForWidth(overlay(t, ys[i], b), plot.width));
      });
      placeHeads();
    },
    /** Sets (or clears, with null) compare mode's run B `{ t, x, theta (°), f }`; call setData after. */
    setRunB(b) {
      runB = b;
    },
    /** Marks direction reversals on the x plot: flat `[t, x, t, x, …]` for A and for B. */
    setMarkers(a, b) {
      markers.set(plots[0].plot, { a, b });
      plots[0].plot.redraw(false, false);
    },
    /** The markers drawn on the x plot, `{ a, b }` as given to setMarkers. */
    markers() {
      return markers.get(plots[0].plot) ?? { a: [], b: [] };
    },
    /** The live uPlot instances, `[x, θ, f]`, for tests and export. */
    instances() {
      return plots.map(({ plot }) => plot);
    },
    /** Moves the playhead (vertical line) to time `t` (s). */
    setTime(t) {
      time = t;
      placeHeads();
    },
    /** The live plots' axis labels, `[[x label, y label], …]`, as uPlot draws them. */
    axisLabels() {
      return plots.map(({ plot }) => plot.axes.map((axis) => axis.label));
    },
  };
}
