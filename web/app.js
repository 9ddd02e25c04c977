// The page: controls → config → Simulator (Rust/wasm) → plots, scene and readouts.
import { wasmReady } from './boot.js';
import { Simulator, presets, integrators, limits } from './pkg/cart_pendulum_wasm.js';
import { createPlots } from './plots.js';
import { createTeaching } from './teaching.js';
import { runConfig } from './compare.js';
import { initPermalink, registerComparePart } from './permalink.js';
import { initExport } from './export.js';

const DEG = 180 / Math.PI;
// Wall-clock time one animation frame may advance; a tab coming back from the
// background must not jump to the end of the run.
const MAX_FRAME_S = 0.1;
// What the Step button advances: one display frame at 60 Hz, times the speed.
const STEP_FRAME_S = 1 / 60;

// Numeric controls: `field` in the config (SI), the element ids, and whether the page
// shows degrees while the config holds radians.
const NUMERIC = [
  { field: 'm1', id: 'm1' },
  { field: 'm2', id: 'm2' },
  { field: 'l', id: 'l' },
  { field: 'g', id: 'g' },
  { field: 'b_cart', id: 'b_cart' },
  { field: 'b_pivot', id: 'b_pivot' },
  { field: 'amplitude', id: 'amplitude' },
  { field: 'frequency', id: 'frequency' },
  { field: 'phase', id: 'phase', degrees: true },
  { field: 'theta0', id: 'theta0', degrees: true },
  { field: 'x0', id: 'x0' },
  { field: 'dt', id: 'dt', typedOnly: true },
  { field: 'duration', id: 'duration', typedOnly: true },
];

const $ = (id) => document.getElementById(id);

/** A number as a short, stable string: no float noise such as 0.30000000000000004. */
function tidy(v) {
  return String(Number(v.toPrecision(10)));
}

function toShown(spec, si) {
  return spec.degrees ? si * DEG : si;
}

function toSi(spec, shown) {
  return spec.degrees ? shown / DEG : shown;
}

function numberInput(spec) {
  return spec.typedOnly ? $(spec.id) : $(`${spec.id}-number`);
}

const app = {
  simulator: null,
  config: null, // the last valid config; what is running
  rows: new Float64Array(0),
  forces: new Float64Array(0),
  samples: 0,
  time: 0,
  playing: false,
  speed: 1,
  lastFrame: 0,
  presets: [],
  plots: null,
  plotData: null,
};

// ---- running a config ---------------------------------------------------------------

/** Runs `candidate`; on success it becomes the running config. Throws the core's Error. */
function simulate(candidate) {
  const run = runConfig(candidate);
  app.simulator?.free();
  app.simulator = run.sim;
  app.config = run.config;
  app.rows = run.rows;
  app.forces = run.forces;
  app.samples = run.samples;
  const sim = run.sim;
  app.teaching.afterRun(); // instruments, compare mode's run B, reversal markers
  updatePlots();
  showDivergence(sim.divergenceMessage());
  const end = lastTime();
  $('scrubber').max = String(end);
  $('scrubber').step = String(app.config.dt);
  app.time = Math.min(app.time, end);
  render();
  // Permalink and export follow every run (the URL, "CSV of run B").
  document.dispatchEvent(new CustomEvent('cartpendulum:run'));
}

function lastTime() {
  return app.samples > 0 ? app.rows[(app.samples - 1) * 5] : 0;
}

function updatePlots() {
  const n = app.samples;
  const t = new Float64Array(n);
  const x = new Float64Array(n);
  const theta = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    t[i] = app.rows[i * 5];
    x[i] = app.rows[i * 5 + 1];
    theta[i] = app.rows[i * 5 + 2] * DEG;
  }
  const f = app.forces.slice(0, n);
  app.plotData = { t, x, theta, f };
  app.plots.setData(t, x, theta, f);
  // uPlot paints in a microtask that setData queues; this one runs after it, so it sees the
  // plots really redrawn. `cargo xtask bench` reads it through the test hook.
  queueMicrotask(() => {
    redrawn.count++;
    redrawn.at = performance.now();
  });
}

/** How many times the plots have been redrawn, and when last (performance.now()). */
const redrawn = { count: 0, at: 0 };

function showDivergence(message) {
  const box = $('divergence');
  box.hidden = !message;
  box.textContent = message ? `Note: ${message}.` : '';
}

// ---- controls -----------------------------------------------------------------------

function setError(id, message) {
  const box = $(`${id}-error`);
  box.textContent = message;
  for (const el of document.querySelectorAll(`#${id}, #${id}-number`)) {
    if (message) el.setAttribute('aria-invalid', 'true');
    else el.removeAttribute('aria-invalid');
  }
}

/** Tries one field change; on failure the message goes next to the control `id`. */
function commit(id, field, value) {
  // In compare mode the controls may edit run B instead (teaching.js).
  const editingB = app.teaching.editingB();
  const candidate = { ...(editingB ? app.teaching.configB() : app.config), [field]: value };
  try {
    if (editingB) app.teaching.setB(candidate);
    else simulate(candidate);
  } catch (error) {
    const spec = NUMERIC.find((s) => s.field === field);
    let message = error instanceof Error ? error.message : String(error);
    if (spec?.degrees) message += ' (the box takes degrees: −360° to 360°)';
    setError(id, message);
    return false;
  }
  setError(id, '');
  markPreset();
  return true;
}

/** Shows the running config in every control. */
function showConfig(config) {
  for (const spec of NUMERIC) {
    const shown = tidy(toShown(spec, config[spec.field]));
    numberInput(spec).value = shown;
    if (!spec.typedOnly) $(spec.id).value = shown;
  }
  $(`waveform-${config.waveform}`).checked = true;
  $('integrator').value = config.integrator;
}

/** Sets one field of the run the controls edit from outside them (drag-to-set, its keys). */
function setField(field, value) {
  if (commit(field, field, value)) {
    showConfig(app.teaching.editingB() ? app.teaching.configB() : app.config);
  }
}

function clearErrors() {
  for (const spec of NUMERIC) setError(spec.id, '');
  setError('waveform', '');
  setError('integrator', '');
}

function wireNumeric(spec) {
  const typed = numberInput(spec);
  typed.addEventListener('input', () => {
    // An empty or half-typed box is NaN, which the core refuses with the field's range.
    const shown = typed.valueAsNumber;
    if (commit(spec.id, spec.field, toSi(spec, shown)) && !spec.typedOnly) {
      $(spec.id).value = String(shown);
    }
  });
  // Leaving a box that holds a refused value: the message stays, the run stays as it was.
  if (spec.typedOnly) return;
  const slider = $(spec.id);
  slider.addEventListener('input', () => {
    const shown = Number(slider.value);
    typed.value = tidy(shown);
    commit(spec.id, spec.field, toSi(spec, shown));
  });
}

function applyLimits() {
  const all = limits();
  for (const spec of NUMERIC) {
    const range = all[spec.field];
    if (!range) continue;
    const typed = numberInput(spec);
    typed.min = tidy(toShown(spec, range.min));
    typed.max = tidy(toShown(spec, range.max));
  }
}

function samePhysics(a, b) {
  return Object.keys(a).every((k) => k === 'integrator' || a[k] === b[k]);
}

/** Selects the preset the running config matches, or "Custom" once edited. */
function markPreset() {
  const match = app.presets.find((p) => samePhysics(p.config, app.config));
  $('preset').value = match ? String(match.number) : 'custom';
  $('preset-lesson').textContent = match
    ? `The report: ${match.lesson}.`
    : 'Edited: no longer one of the report’s experiments.';
}

function applyPreset(number) {
  const preset = app.presets.find((p) => p.number === number);
  if (!preset) return;
  // The preset's exact radians (−π/3) are kept, not a round trip through degrees, so the
  // run is the report's to the bit. The chosen integrator stays.
  const candidate = { ...preset.config, integrator: app.config?.integrator ?? 'rk4' };
  app.time = 0;
  simulate(candidate);
  clearErrors();
  showConfig(app.config);
  markPreset();
}

/** Makes `config` (any subset of fields; the rest default) the running one, as a link asks. */
function applyConfig(config) {
  app.time = 0;
  simulate(config);
  clearErrors();
  showConfig(app.config);
  markPreset();
}

function buildMenus() {
  const presetSelect = $('preset');
  for (const p of app.presets) {
    const option = document.createElement('option');
    option.value = String(p.number);
    option.textContent = p.label;
    presetSelect.append(option);
  }
  const custom = document.createElement('option');
  custom.value = 'custom';
  custom.textContent = 'Custom (edited)';
  presetSelect.append(custom);

  const integratorSelect = $('integrator');
  for (const i of integrators()) {
    const option = document.createElement('option');
    option.value = i.name;
    option.textContent = i.label;
    integratorSelect.append(option);
  }
}

function wireControls() {
  for (const spec of NUMERIC) wireNumeric(spec);
  for (const radio of document.querySelectorAll('input[name="waveform"]')) {
    radio.addEventListener('change', () => {
      if (radio.checked) commit('waveform', 'waveform', radio.value);
    });
  }
  $('integrator').addEventListener('change', () => {
    commit('integrator', 'integrator', $('integrator').value);
  });
  $('preset').addEventListener('change', () => {
    const value = $('preset').value;
    if (value === 'custom') markPreset();
    else applyPreset(Number(value));
  });
  $('controls').addEventListener('submit', (event) => event.preventDefault());
}

// ---- playback -----------------------------------------------------------------------

function sampleIndex(t) {
  if (app.samples === 0) return 0;
  return Math.min(app.samples - 1, Math.max(0, Math.round(t / app.config.dt)));
}

function setPlaying(playing) {
  app.playing = playing;
  $('play').textContent = playing ? 'Pause' : 'Play';
  $('play').setAttribute('aria-pressed', String(playing));
  if (playing) {
    if (app.time >= lastTime()) app.time = 0;
    app.lastFrame = performance.now();
    requestAnimationFrame(tick);
  }
}

function tick(now) {
  if (!app.playing) return;
  const wall = Math.min(Math.max(0, (now - app.lastFrame) / 1000), MAX_FRAME_S);
  app.lastFrame = now;
  app.time += wall * app.speed;
  const end = lastTime();
  if (app.time >= end) {
    app.time = end;
    render();
    setPlaying(false);
    return;
  }
  render();
  requestAnimationFrame(tick);
}

function step() {
  if (app.playing) setPlaying(false);
  const frames = Math.max(1, Math.round((STEP_FRAME_S * app.speed) / app.config.dt));
  const i = Math.min(app.samples - 1, sampleIndex(app.time) + frames);
  app.time = app.rows[i * 5];
  render();
}

function seek(t) {
  app.time = Math.min(Math.max(0, t), lastTime());
  render();
}

function wirePlayback() {
  $('play').addEventListener('click', () => setPlaying(!app.playing));
  $('reset').addEventListener('click', () => {
    setPlaying(false);
    seek(0);
  });
  $('step').addEventListener('click', step);
  $('speed').addEventListener('change', () => {
    app.speed = Number($('speed').value);
  });
  $('scrubber').addEventListener('input', () => seek(Number($('scrubber').value)));
  document.addEventListener('keydown', (event) => {
    if (event.code !== 'Space' && event.key !== ' ') return;
    const el = event.target;
    // Space types in boxes and presses buttons, radios and menus natively; elsewhere
    // (the page, the canvas, a slider) it plays and pauses.
    const native =
      el instanceof HTMLButtonElement ||
      el instanceof HTMLSelectElement ||
      el instanceof HTMLTextAreaElement ||
      (el instanceof HTMLInputElement && el.type !== 'range');
    if (native) return;
    event.preventDefault();
    setPlaying(!app.playing);
  });
}

// ---- drawing ------------------------------------------------------------------------

function state() {
  const i = sampleIndex(app.time);
  const r = app.rows;
  const base = i * 5;
  return {
    index: i,
    t: r[base] ?? 0,
    x: r[base + 1] ?? 0,
    theta: r[base + 2] ?? 0,
    xdot: r[base + 3] ?? 0,
    thetadot: r[base + 4] ?? 0,
    f: app.forces[i] ?? 0,
    playing: app.playing,
    speed: app.speed,
  };
}

function drawScene(i) {
  const canvas = $('scene');
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  // The backing store follows CSS size × devicePixelRatio so lines stay crisp.
  const w = Math.max(1, Math.round(width * ratio));
  const h = Math.max(1, Math.round(height * ratio));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  const ctx = canvas.getContext('2d');
  // Framed to both runs in compare mode, with run B as a ghost (teaching.js).
  if (ctx && app.simulator) app.teaching.drawScene(ctx, i, width, height, ratio);
}

function render() {
  const s = state();
  $('readout-t').textContent = s.t.toFixed(3);
  $('readout-x').textContent = s.x.toFixed(3);
  $('readout-theta').textContent = (s.theta * DEG).toFixed(1);
  $('readout-xdot').textContent = s.xdot.toFixed(3);
  $('readout-thetadot').textContent = (s.thetadot * DEG).toFixed(1);
  $('readout-f').textContent = s.f.toFixed(3);
  $('scrubber').value = String(app.time);
  $('scrubber-value').textContent = `${app.time.toFixed(3)} s`;
  app.plots.setTime(s.t);
  drawScene(s.index);
  app.teaching.render(s.index);
}

// ---- start --------------------------------------------------------------------------

function exposeTestHook() {
  // Read-only view for the e2e tests; the page itself never reads it.
  window.cartPendulum = Object.freeze({
    ready: true,
    get simulator() {
      return app.simulator;
    },
    state,
    rows: () => app.rows.slice(),
    forces: () => app.forces.slice(),
    config: () => ({ ...app.config }),
    playbackTime: () => app.time,
    // The soak test watches this: wasm memory only grows, so a leak shows as growth.
    wasmMemoryBytes: () => app.wasm.memory.buffer.byteLength,
    axisLabels: () => app.plots.axisLabels(),
    teaching: app.teaching.testHook,
    redrawn: () => ({ ...redrawn }),
    plotData: () => {
      const d = app.plotData;
      return { t: Array.from(d.t), x: Array.from(d.x), theta: Array.from(d.theta), f: Array.from(d.f) };
    },
  });
}

async function main() {
  app.wasm = await wasmReady;
  app.presets = presets();
  app.plots = createPlots(seek);
  buildMenus();
  applyLimits();
  wireControls();
  wirePlayback();
  app.teaching = createTeaching({
    app,
    loadConfig: applyConfig,
    showConfig,
    seek,
    render,
    pause: () => setPlaying(false),
    set: setField,
  });
  // A link's state wins; without one, the report's experiment 2 under RK4 (the page's default).
  const compareLink = app.teaching.compareLink;
  if (compareLink) registerComparePart(compareLink, Simulator);
  const link = initPermalink({ Simulator, apply: applyConfig, current: () => app.config });
  if (!link.restored) applyPreset(2);
  // The first scene is drawn; `cargo xtask bench` reads this against navigation start.
  performance.mark('cart-pendulum:first-frame');
  const exporter = initExport({
    simulator: () => app.simulator,
    config: () => app.config,
    simulatorB: () => compareLink?.simulator() ?? null,
  });
  document.addEventListener('cartpendulum:run', () => {
    link.changed();
    exporter.refresh();
  });
  new ResizeObserver(() => drawScene(sampleIndex(app.time))).observe($('scene'));
  exposeTestHook();
  document.body.dataset.ready = 'true';
}

main().catch((error) => {
  const box = $('load-error');
  box.hidden = false;
  box.textContent = `The simulator could not start: ${error?.message ?? error}`;
  console.error(error);
});
