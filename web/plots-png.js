// The "Plots as PNG" image: every visible plot of the page (the three time plots and the
// instruments'), stacked, each under its caption and above its legend, on white. Captions and
// legends are the text a reader sees: hidden elements (run B's parts outside compare mode,
// series switched off) are left out.
import { B_STROKE, B_DASH } from './plots.js';

/** True when `el` is rendered (not inside anything hidden or display: none). */
const rendered = (el) => el.offsetParent !== null || el.getClientRects().length > 0;

/** The visible text of `el`, spaces collapsed (innerText skips hidden children). */
const visibleText = (el) => (el?.innerText ?? '').replace(/\s+/g, ' ').trim();

/** `{ label, color, dashed }` of each series a uPlot legend shows (series switched off left out). */
function legendOf(root) {
  // With `live: false` uPlot's legend has no row for the x axis.
  const rows = [...root.querySelectorAll('.u-legend .u-series')];
  return rows
    .filter((row) => !row.classList.contains('u-off') && rendered(row))
    .map((row) => {
      const marker = getComputedStyle(row.querySelector('.u-marker'));
      return { label: visibleText(row.querySelector('.u-label')), color: marker.borderTopColor, dashed: marker.borderTopStyle === 'dashed' };
    })
    .filter((entry) => entry.label);
}

/**
 * The plots the image holds, in page order: `{ canvas, title, legend }`. A time plot's caption
 * is its figcaption; an instrument's is its panel's heading and the plot's description. In
 * compare mode the time plots (which have no legend of their own) get run A's and B's.
 */
export function pngFigures() {
  const compareLegend = document.getElementById('compare-legend');
  const compare = compareLegend && !compareLegend.hidden;
  // A plot without a legend of its own draws A solid and B dashed: say so in compare mode.
  const runs = compare
    ? [
        { label: 'run A (solid)', color: '#16202b', dashed: false },
        { label: 'run B (dashed)', color: B_STROKE, dashed: true },
      ]
    : [];
  return [...document.querySelectorAll('.uplot')]
    .filter(rendered)
    .map((root) => {
      const canvas = root.querySelector('canvas');
      const own = root.querySelector('.u-legend') ? legendOf(root) : null;
      const legend = own ?? runs;
      const figure = root.closest('figure');
      if (figure) return { canvas, title: visibleText(figure.querySelector('figcaption')), legend };
      const panel = root.closest('section');
      const heading = visibleText(panel?.querySelector('h2, h3'));
      const what = root.closest('[aria-label]')?.getAttribute('aria-label') ?? '';
      return { canvas, title: [heading, what].filter(Boolean).join(': '), legend };
    })
    .filter((p) => p.canvas && p.canvas.width > 0 && p.canvas.height > 0);
}

/** `text` cut into lines no wider than `width` px in `ctx`'s font. */
function wrap(ctx, text, width) {
  const lines = [];
  let line = '';
  for (const word of text.split(' ')) {
    const next = line ? `${line} ${word}` : word;
    if (line && ctx.measureText(next).width > width) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line) lines.push(line);
  return lines;
}

/** One canvas holding every figure of `pngFigures()`, each with its caption and legend. */
export function plotsCanvas() {
  const figures = pngFigures();
  const ratio = window.devicePixelRatio || 1;
  const px = (v) => Math.round(v * ratio);
  const pad = px(10);
  const lineH = px(20);
  const width = Math.max(px(320), ...figures.map((f) => f.canvas.width)) + 2 * pad;
  const measure = document.createElement('canvas').getContext('2d');
  const titleFont = `bold ${px(15)}px system-ui, sans-serif`;
  const legendFont = `${px(13)}px system-ui, sans-serif`;
  measure.font = titleFont;
  const laid = figures.map((f) => ({ ...f, lines: wrap(measure, f.title, width - 2 * pad) }));
  const legendH = (f) => (f.legend.length ? lineH * Math.ceil(f.legend.length / 3) + pad : 0);
  const height = laid.reduce((h, f) => h + f.lines.length * lineH + pad + f.canvas.height + legendH(f) + pad, pad);
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  ctx.textBaseline = 'middle';
  let y = pad;
  for (const f of laid) {
    ctx.fillStyle = '#1f2d3d';
    ctx.font = titleFont;
    for (const line of f.lines) {
      ctx.fillText(line, pad, y + lineH / 2);
      y += lineH;
    }
    y += pad;
    ctx.drawImage(f.canvas, pad, y);
    y += f.canvas.height;
    if (f.legend.length) {
      y += pad;
      ctx.font = legendFont;
      const column = (width - 2 * pad) / 3;
      f.legend.forEach((entry, i) => {
        const x = pad + (i % 3) * column;
        const ly = y + Math.floor(i / 3) * lineH + lineH / 2;
        ctx.strokeStyle = entry.color;
        ctx.lineWidth = px(3);
        ctx.setLineDash(entry.dashed ? B_DASH.map(px) : []);
        ctx.beginPath();
        ctx.moveTo(x, ly);
        ctx.lineTo(x + px(28), ly);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = '#1f2d3d';
        ctx.fillText(entry.label, x + px(36), ly, column - px(40));
      });
      y += legendH(f) - pad;
    }
    y += pad;
  }
  return out;
}
