// The regime map: for which force amplitudes and phases (or any two fields) does the cart
// reverse? Every cell is a whole run of the current set-up with the two fields replaced,
// reduced to measures by the binding's sweep, computed in workers coarse to fine.
import { fieldTable, fieldNamed, toDisplay, toSi, labelText } from '../fields.js';
import { panel, element, fmt } from './kit.js';
import { startSweep, measures } from '../sweeps/session.js';
import { colourAt, scaleFor, paintLegend } from '../sweeps/colour.js';
import { sweepCsv, download, progressBar } from '../sweeps/export.js';

/** Intervals per axis; an axis has one more value, so both ends and the middle are cells. */
const RESOLUTIONS = [16, 32, 64, 128];
/** ẋ coming closer than this (m/s) to zero: whether it reversed depends on Δt, not physics. */
const BORDERLINE_MPS = 1e-6;
/** The report's lesson in one picture: amplitude across, phase up (display units). */
const DEFAULT_AXES = [
  { field: 'amplitude', from: 0, to: 4 },
  { field: 'phase', from: 0, to: 360 },
];
/** The map's own default stepping: at Δt = 5 ms RK4 reverses exactly as at 1 ms (README). */
const MAP_DT_S = 0.005;

const option = (select, value, text) => select.append(new Option(text, value));

/** Axis `n`'s controls: a field menu and its range, in the field's display unit. */
function axisControls(row, n, initial, changed) {
  const numeric = fieldTable().filter((f) => f.kind === 'number' && f.slider);
  const label = element(row, 'label', '', 'sweep-axis', n === 0 ? 'Across ' : 'Up ');
  const select = element(label, 'select', `regime-axis-${n}`);
  for (const f of numeric) option(select, f.name, labelText(f));
  select.value = initial.field;
  const from = element(label, 'input', `regime-from-${n}`);
  const to = element(label, 'input', `regime-to-${n}`);
  for (const input of [from, to]) {
    input.type = 'number';
    input.step = 'any';
    input.addEventListener('change', changed);
  }
  from.setAttribute('aria-label', `${n === 0 ? 'Across' : 'Up'} from`);
  to.setAttribute('aria-label', `${n === 0 ? 'Across' : 'Up'} to`);
  const reset = () => {
    const f = fieldNamed(select.value);
    const preset = DEFAULT_AXES.find((a) => a.field === f.name);
    from.value = String(preset ? preset.from : f.slider.min);
    to.value = String(preset ? preset.to : f.slider.max);
  };
  select.addEventListener('change', () => {
    reset();
    changed();
  });
  reset();
  /** The axis in SI units with `count` values. */
  return (count) => {
    const f = fieldNamed(select.value);
    return { field: f.name, start: toSi(f, Number(from.value)), stop: toSi(f, Number(to.value)), count };
  };
}

/** The map panel: controls, progress, the map and its legend, a tooltip. */
export function create(container, ctx) {
  const root = panel(container, 'regime', 'Regime map: when does the cart reverse?');
  element(root, 'p', '', 'note', 'Each cell is a whole run of the current set-up with two fields changed. Hover for its numbers, click to load it. Hatched cells are borderline: ẋ came within 1e-6 m/s of zero, so the count depends on Δt.');
  const row1 = element(root, 'div', '', 'sweep-controls');
  const axis = [0, 1].map((n) => axisControls(row1, n, DEFAULT_AXES[n], () => markStale()));
  const row2 = element(root, 'div', '', 'sweep-controls');
  const measureLabel = element(row2, 'label', '', '', 'Colour ');
  const measureSelect = element(measureLabel, 'select', 'regime-measure');
  measures().forEach((m, i) => option(measureSelect, String(i), m));
  const resLabel = element(row2, 'label', '', '', 'Resolution ');
  const resSelect = element(resLabel, 'select', 'regime-resolution');
  for (const r of RESOLUTIONS) option(resSelect, String(r), `${r} × ${r}`);
  const integLabel = element(row2, 'label', '', '', 'Integrator ');
  const integSelect = element(integLabel, 'select', 'regime-integrator');
  for (const c of fieldNamed('integrator').choices) option(integSelect, c.name, c.label);
  integSelect.value = 'rk4';
  const dtLabel = element(row2, 'label', '', '', 'Δt (s) ');
  const dtInput = element(dtLabel, 'input', 'regime-dt');
  dtInput.type = 'number';
  dtInput.step = 'any';
  dtInput.value = String(MAP_DT_S);
  const compute = element(row2, 'button', 'regime-compute', '', 'Compute map');
  compute.type = 'button';
  const status = element(root, 'p', 'regime-status', 'note');
  status.setAttribute('aria-live', 'polite');
  const progress = progressBar(root, 'Regime map progress', () => cancel());
  const figure = element(root, 'div', '', 'regime-figure');
  const canvas = element(figure, 'canvas', 'regime-canvas');
  canvas.setAttribute('aria-label', 'Regime map');
  const tooltip = element(figure, 'div', 'regime-tooltip', 'sweep-tooltip');
  tooltip.hidden = true;
  const legendRow = element(root, 'div', '', 'sweep-legend');
  const legendLow = element(legendRow, 'span', 'regime-legend-low');
  const legend = element(legendRow, 'canvas', 'regime-legend');
  const legendHigh = element(legendRow, 'span', 'regime-legend-high');
  const exports = element(root, 'div', '', 'sweep-controls');
  const png = element(exports, 'button', 'regime-png', '', 'Map as PNG');
  const csv = element(exports, 'button', 'regime-csv', '', 'Map as CSV');
  png.type = csv.type = 'button';

  let runA = null;
  let runB = null;
  let session = null;
  let baseKey = '';
  let frame = 0;

  const sweptFields = () => (session ? session.axes.map((a) => a.field) : []);
  /** The set-up a map depends on: every field but the swept ones (the map's own Δt, integrator). */
  const keyOf = (config, swept) =>
    JSON.stringify(Object.entries(config).filter(([k]) => !swept.includes(k) && k !== 'dt' && k !== 'integrator'));

  function markStale() {
    if (!session) return;
    const stale = !runA || keyOf(runA.config, sweptFields()) !== baseKey;
    root.classList.toggle('stale', stale);
    compute.textContent = stale ? 'Recompute' : 'Compute map';
    showStatus(stale);
  }

  function showStatus(stale) {
    if (!session) {
      status.textContent = 'Not computed yet.';
      return;
    }
    const integ = fieldNamed('integrator').choices.find((c) => c.name === session.config.integrator)?.label;
    const state = session.running ? `computing, ${session.done} of ${session.total} cells` : `${session.done} of ${session.total} cells`;
    status.textContent = `${integ}, Δt = ${session.config.dt} s, ${state}.${stale ? ' Stale: the set-up changed since; press Recompute.' : ''}`;
  }

  function start() {
    cancel();
    const n = Number(resSelect.value) + 1;
    const axes = axis.map((a) => a(n));
    const config = { ...runA.config, integrator: integSelect.value, dt: Number(dtInput.value) };
    const swept = axes.map((a) => a.field);
    try {
      session = startSweep(config, axes, (done, total) => {
        progress.set(done, total);
        showStatus(false);
        redraw();
      }, (error) => {
        progress.set(0, 0);
        if (error) status.textContent = `The map could not be computed: ${error.message}`;
        else markStale();
        redraw();
      });
    } catch (error) {
      session = null;
      status.textContent = `The map could not be computed: ${error.message}`;
      return;
    }
    baseKey = keyOf(runA.config, swept);
    root.classList.remove('stale');
    compute.textContent = 'Compute map';
    progress.set(0, session.total);
    showStatus(false);
    redraw();
  }

  function cancel() {
    if (!session?.running) return;
    session.cancel();
    progress.set(0, 0);
    showStatus(false);
    status.textContent += ' Cancelled.';
  }

  function redraw() {
    frame ||= requestAnimationFrame(draw);
  }

  /** Cell geometry in CSS pixels: map area, cell size, cell at a point. */
  function layout() {
    const width = Math.max(240, Math.floor(figure.getBoundingClientRect().width) || 480);
    const size = Math.min(width, 520);
    return { size, cw: size / session.nRows, ch: size / session.nCols };
  }

  function draw() {
    frame = 0;
    if (!session) return;
    const { size, cw, ch } = layout();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(size * dpr);
    canvas.height = Math.round(size * dpr);
    canvas.style.width = `${size}px`;
    canvas.style.height = `${size}px`;
    const g = canvas.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    const m = Number(measureSelect.value);
    const log = measures()[m] === 'closest_approach';
    const values = [];
    for (let c = 0; c < session.total; c++) values.push(session.value(c, m));
    const scale = scaleFor(values, log);
    const closest = measures().indexOf('closest_approach');
    // Cell (i, j): first axis across, second up.
    for (let i = 0; i < session.nRows; i++) {
      for (let j = 0; j < session.nCols; j++) {
        const c = i * session.nCols + j;
        const v = values[c];
        const x = i * cw;
        const y = size - (j + 1) * ch;
        g.fillStyle = colourAt(log && v <= 0 ? 0 : scale.u(v));
        g.fillRect(x, y, Math.ceil(cw), Math.ceil(ch));
        if (session.exact(c) && session.value(c, closest) < BORDERLINE_MPS) {
          g.strokeStyle = 'rgba(0,0,0,0.8)';
          g.lineWidth = 1;
          g.beginPath();
          g.moveTo(x, y + ch);
          g.lineTo(x + cw, y);
          g.moveTo(x, y + ch / 2);
          g.lineTo(x + cw / 2, y);
          g.stroke();
        }
      }
    }
    drawRun(g, runA, 'A', size, true);
    if (runB) drawRun(g, runB, 'B', size, false);
    paintLegend(legend, scale, 200, 14);
    legendLow.textContent = fmt(scale.low);
    legendHigh.textContent = `${fmt(scale.high)} ${measures()[m]}${log ? ' (log scale)' : ''}`;
    canvas.dataset.cellsDone = String(session.done);
    canvas.dataset.state = session.running ? 'computing' : session.done === session.total ? 'done' : 'stopped';
  }

  /** Where a config's swept values fall on the map (CSS px), or null when off it. */
  function pointOf(config, size) {
    const [a, b] = session.axes;
    const u = (config[a.field] - a.start) / (a.stop - a.start || 1);
    const w = (config[b.field] - b.start) / (b.stop - b.start || 1);
    const pad = 0.5 / (a.count - 1 || 1);
    const padW = 0.5 / (b.count - 1 || 1);
    // Cells are centred on their values, so the map spans half a cell past each end.
    const x = ((u + pad) / (1 + 2 * pad)) * size;
    const y = size - ((w + padW) / (1 + 2 * padW)) * size;
    return x >= 0 && x <= size && y >= 0 && y <= size ? [x, y] : null;
  }

  function drawRun(g, run, name, size, filled) {
    const p = run && pointOf(run.config, size);
    if (!p) return;
    g.beginPath();
    g.arc(p[0], p[1], 7, 0, 2 * Math.PI);
    g.lineWidth = 3;
    g.strokeStyle = '#fff';
    g.stroke();
    g.lineWidth = 2;
    g.strokeStyle = filled ? '#d62728' : '#1f77b4';
    g.stroke();
    g.fillStyle = '#000';
    g.font = 'bold 13px system-ui, sans-serif';
    g.fillText(name, p[0] + 9, p[1] - 9);
  }

  /** The cell under a pointer event, or -1. */
  function cellAt(event) {
    if (!session) return -1;
    const r = canvas.getBoundingClientRect();
    const i = Math.floor(((event.clientX - r.left) / r.width) * session.nRows);
    const j = Math.floor(((r.bottom - event.clientY) / r.height) * session.nCols);
    if (i < 0 || j < 0 || i >= session.nRows || j >= session.nCols) return -1;
    return i * session.nCols + j;
  }

  function describe(c) {
    const row = session.row(c);
    if (!row) return 'Not computed yet.';
    const parts = session.axes.map((a, n) => {
      const f = fieldNamed(a.field);
      return `${f.symbol} = ${fmt(toDisplay(f, row[n]))} ${f.display?.unit ?? f.unit}`;
    });
    measures().forEach((name, m) => parts.push(`${name} = ${fmt(row[session.axes.length + m])}`));
    const closest = row[session.axes.length + measures().indexOf('closest_approach')];
    if (closest < BORDERLINE_MPS) parts.push('borderline: ẋ came within 1e-6 m/s of zero, so the count depends on Δt');
    return parts.join('\n');
  }

  canvas.addEventListener('mousemove', (event) => {
    const c = cellAt(event);
    tooltip.hidden = c < 0;
    if (c < 0) return;
    tooltip.textContent = describe(c);
    const r = figure.getBoundingClientRect();
    tooltip.style.left = `${event.clientX - r.left + 12}px`;
    tooltip.style.top = `${event.clientY - r.top + 12}px`;
  });
  canvas.addEventListener('mouseleave', () => {
    tooltip.hidden = true;
  });
  canvas.addEventListener('click', (event) => {
    const c = cellAt(event);
    const row = c >= 0 && session.row(c);
    if (!row) return;
    ctx.edit(Object.fromEntries(session.axes.map((a, n) => [a.field, row[n]])));
  });
  compute.addEventListener('click', start);
  measureSelect.addEventListener('change', redraw);
  for (const input of [resSelect, integSelect, dtInput]) input.addEventListener('change', markStale);
  png.addEventListener('click', () => canvas.toBlob((blob) => blob && download(blob, 'regime-map.png')));
  csv.addEventListener('click', () => {
    if (!session) return;
    const header = [...session.axes.map((a) => a.field), ...measures()];
    download(new Blob([sweepCsv(header, session.rows, session.stride, session.have)], { type: 'text/csv' }), 'regime-map.csv');
  });
  showStatus(false);

  return {
    /** New runs: their markers move, and a changed set-up marks the map stale. */
    update(a, b) {
      runA = a;
      runB = b;
      markStale();
      redraw();
    },
    /** The map does not move with playback. */
    drawAt() {},
  };
}
