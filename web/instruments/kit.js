// What the instruments share: their number format and the pieces of their uPlot plots.
import uPlot from '../vendor/uPlot.esm.js';
import { thinForWidth } from '../plots.js';
import { shownSamples, firstOf } from '../run.js';

const AXIS_FONT = '14px system-ui, sans-serif';
const LABEL_FONT = 'bold 14px system-ui, sans-serif';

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
export function signed(v) {
  const s = fmt(v);
  return v > 0 ? `+${s}` : s;
}

/** A `<section class="panel instrument">` with heading `title`, appended to `container`. */
export function panel(container, id, title) {
  const section = document.createElement('section');
  section.className = 'panel instrument';
  section.setAttribute('aria-labelledby', `${id}-heading`);
  const heading = document.createElement('h3');
  heading.id = `${id}-heading`;
  heading.textContent = title;
  section.append(heading);
  container.append(section);
  return section;
}

/** A new element `tag` with `id` and `className` (either may be empty), appended to `parent`. */
export function element(parent, tag, id, className, text) {
  const el = document.createElement(tag);
  if (id) el.id = id;
  if (className) el.className = className;
  if (text) el.textContent = text;
  parent.append(el);
  return el;
}

/** A plot box's size: its width, at least `minHeight` tall. */
export function boxSize(box, minHeight = 160) {
  const r = box.getBoundingClientRect();
  return { width: Math.max(200, Math.floor(r.width)), height: Math.max(minHeight, Math.floor(r.height)) };
}

/** A time plot's size: the box's width, a fixed height (the legend goes below it). */
function timeSize(box) {
  return { width: Math.max(200, Math.floor(box.getBoundingClientRect().width)), height: 260 };
}

// Tick labels in the instruments' own format: uPlot's default rounds 1e-9 to "0".
const tick = (v) => (v !== 0 && Math.abs(v) < 1e-3 ? v.toExponential(1) : String(Number(v.toPrecision(6))));
const ticks = (u, splits) => splits.map((v) => (v == null ? '' : tick(v)));

/** uPlot axes labelled `xLabel` and `yLabel`, in the page's fonts. */
export function axes(xLabel, yLabel) {
  return [
    { label: xLabel, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 44 },
    { label: yLabel, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 80, values: ticks },
  ];
}

/** A uPlot line series. */
export function line(label, stroke, extra = {}) {
  return { label, stroke, width: 2, points: { show: false }, spanGaps: true, ...extra };
}

/** Shows or hides series `idx` of `plot`, redrawing only on a change. */
export function setShow(plot, idx, show) {
  if (plot.series[idx].show !== show) plot.setSeries(idx, { show });
}

/**
 * A plot against time in `box` with `series`, labelled `yLabel`: a click seeks playback
 * there (`onSeek(t)`), and `moveHead(t)` places its playhead. Resizes with its box.
 */
export function timePlot(box, series, yLabel, ariaLabel, onSeek) {
  box.setAttribute('role', 'img');
  box.setAttribute('aria-label', ariaLabel);
  const empty = new Float64Array(0);
  const plot = new uPlot(
    {
      ...timeSize(box),
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false } },
      series: [{ label: 'Time t (s)' }, ...series],
      axes: axes('Time t (s)', yLabel),
    },
    [empty, ...series.map(() => empty)],
    box,
  );
  const head = document.createElement('div');
  head.className = 'playhead';
  plot.over.appendChild(head);
  plot.over.addEventListener('click', (event) => {
    const t = plot.posToVal(event.offsetX, 'x');
    if (Number.isFinite(t)) onSeek(t);
  });
  let time = 0;
  const moveHead = (t = time) => {
    time = t;
    const left = plot.valToPos(time, 'x');
    head.hidden = !Number.isFinite(left);
    if (Number.isFinite(left)) head.style.transform = `translateX(${left}px)`;
  };
  new ResizeObserver(() => {
    plot.setSize(timeSize(box));
    moveHead();
  }).observe(box);
  return { plot, moveHead };
}

/** `run` seen as its first `n` samples, as a finished run (overTime's time column and grid test). */
function viewOf(run, n) {
  return { samples: n, lastTime: run.t(n - 1), column: (name) => firstOf(run.column(name), n), partial: false };
}

/**
 * `[t, ...A columns, ...B columns]` on one time axis, thinned to `width`: shared when the
 * grids match, joined by uPlot otherwise. Without B, A's first column stands in for B's.
 */
export function overTime(a, aCols, b, bCols, width) {
  const tA = a.column('t');
  if (!b) return thinForWidth([tA, ...aCols, ...bCols.map(() => aCols[0])], width);
  // While one run is a preview still being computed, both show its span (run.js).
  const nA = shownSamples(a, b);
  const nB = shownSamples(b, a);
  if (nA < a.samples || nB < b.samples) {
    const cutA = (c) => firstOf(c, nA);
    const cutB = (c) => firstOf(c, nB);
    return overTime(viewOf(a, nA), aCols.map(cutA), viewOf(b, nB), bCols.map(cutB), width);
  }
  const same = b.samples === a.samples && b.lastTime === a.lastTime;
  if (same) return thinForWidth([tA, ...aCols, ...bCols], width);
  return thinForWidth(uPlot.join([[tA, ...aCols], [b.column('t'), ...bCols]]), width);
}
