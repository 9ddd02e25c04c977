// The page: controls → config → a run (Rust/wasm) → plots, scene, readouts and instruments.
import { wasmReady } from './boot.js';
import { presets } from './pkg/cart_pendulum_wasm.js';
import { startRun } from './long-run.js';
import { shownSamples, firstOf } from './run.js';
import { createPlots } from './plots.js';
import { createControls } from './controls.js';
import { createCompare } from './compare.js';
import { createSceneView } from './scene-view.js';
import { wireDrag } from './drag.js';
import { mountInstruments } from './instruments/index.js';
import { initPermalink, registerComparePart } from './permalink.js';
import { registerViewPart } from './view-link.js';
import { initExport } from './export.js';
import { pngFigures } from './plots-png.js';
import { fieldTable } from './fields.js';
import { liveWorkers } from './sweeps/pool.js';
import { createAccuracyNote } from './accuracy.js';

const DEG = 180 / Math.PI;
// Wall-clock time one animation frame may advance; a tab coming back from the
// background must not jump to the end of the run.
const MAX_FRAME_S = 0.1;
// What the Step button advances: one display frame at 60 Hz, times the speed.
const STEP_FRAME_S = 1 / 60;

const $ = (id) => document.getElementById(id);

/** Tells the link that the view (speed, Follow, playback time) changed. */
const viewChanged = () => document.dispatchEvent(new CustomEvent('cartpendulum:view'));

/** Run A as each redraw showed it (samples, partial?), for the long-run tests. */
const runLog = [];

/** How many times the plots have been redrawn, and when last (performance.now()). */
const redrawn = { count: 0, at: 0 };

/** `v` to `digits` decimals, never "-0.000": a tiny negative rounds to a plain zero. */
function fixed(v, digits) {
  const text = v.toFixed(digits);
  return Number(text) === 0 ? (0).toFixed(digits) : text;
}

/** Shows a run's state in the readouts whose ids start with `prefix`. */
function showReadouts(prefix, s) {
  $(`${prefix}t`).textContent = fixed(s.t, 3);
  $(`${prefix}x`).textContent = fixed(s.x, 3);
  $(`${prefix}theta`).textContent = fixed(s.theta * DEG, 1);
  $(`${prefix}xdot`).textContent = fixed(s.xdot, 3);
  $(`${prefix}thetadot`).textContent = fixed(s.thetadot * DEG, 1);
  $(`${prefix}f`).textContent = fixed(s.f, 3);
}

function showDivergence(message) {
  const box = $('divergence');
  box.hidden = !message;
  box.textContent = message ? `Note: ${message}.` : '';
}

/** Builds the page once the wasm is ready. */
function start(wasm) {
  const presetList = presets();
  // The long run in flight for A (long-run.js), and how far A's and B's have come (0–1).
  let jobA = null;
  const inFlight = { A: null, B: null };
  /** Shows the progress of the long runs in flight; `fraction` null when `which` is done. */
  function computing(which, fraction) {
    inFlight[which] = fraction;
    const parts = Object.values(inFlight).filter((f) => f !== null);
    const bar = $('run-progress');
    bar.hidden = parts.length === 0;
    if (parts.length > 0) bar.value = Math.min(...parts);
    $('run-progress-label').textContent = parts.length ? `Computing the whole run: ${Math.round(100 * Math.min(...parts))} %` : '';
    // A preview is not the run: exports wait for the whole of it.
    for (const id of ['export-csv', 'export-csv-b', 'export-png']) $(id).disabled = parts.length > 0;
    // A GIF being encoded keeps its button disabled until export.js ends it.
    if (parts.length > 0 || $('export-gif-cancel').hidden) $('export-gif').disabled = parts.length > 0;
  }
  const playback = { time: 0, playing: false, speed: 1, lastFrame: 0 };
  let runA = null;
  let plotData = null;

  const plots = createPlots((t) => seek(t));
  const sceneView = createSceneView($('scene'), $('follow-cart'));
  const accuracy = createAccuracyNote($('accuracy'));
  const instruments = mountInstruments($('instruments'), {
    seek: (t) => seek(t),
    plots,
    load: (config) => applyConfig(config),
    edit: (changes) => editFields(changes),
  });
  const compare = createCompare({
    runA: () => runA,
    computing: (fraction) => computing('B', fraction),
    presets: presetList,
    loadConfig: (config) => applyConfig(config),
    showConfig: (config) => controls.show(config),
    changed: () => runsChanged(),
  });
  const controls = createControls($('controls'), {
    apply(name, value) {
      const candidate = { ...compare.editedConfig(), [name]: value };
      if (compare.editingB()) compare.setB(candidate);
      else simulate(candidate);
      markPreset();
    },
    running: (name) => compare.editedConfig()[name],
  });

  // ---- runs ---------------------------------------------------------------------------

  /** Runs `candidate` as run A (B re-runs beside it). Throws the core's Error, keeping A. */
  function simulate(candidate) {
    const started = startRun(candidate, {
      done(run) {
        jobA = null;
        computing('A', null);
        // The whole run of the same config: run B, computed from that config, stays.
        install(run);
      },
      progress: (fraction) => computing('A', fraction),
    });
    jobA?.cancel();
    jobA = started.job ?? null;
    computing('A', jobA ? 0 : null);
    runA?.free();
    runA = started.run;
    compare.rerun();
    install(runA);
  }

  /** Shows run A (new, or the whole run after its first seconds) everywhere. */
  function install(run) {
    if (run !== runA) {
      runA?.free();
      runA = run;
    }
    showDivergence(runA.divergenceMessage());
    const end = runA.lastTime;
    $('scrubber').max = String(end);
    $('scrubber').step = String(runA.config.dt);
    playback.time = Math.min(playback.time, end);
    runsChanged();
  }

  /** A or B changed: the plots, the scene's framing, the instruments, link and export follow. */
  function runsChanged() {
    const b = compare.runB();
    // While one of the two is a preview (long-run.js), both plot the preview's span.
    const nA = shownSamples(runA, b);
    const nB = b && shownSamples(b, runA);
    const columns = (run, n) => ({ t: firstOf(run.column('t'), n), x: firstOf(run.column('x'), n), theta: firstOf(run.column('theta', DEG), n), f: firstOf(run.column('f'), n) });
    plots.setRunB(b && columns(b, nB));
    plotData = columns(runA, nA);
    plots.setData(plotData.t, plotData.x, plotData.theta, plotData.f);
    // uPlot paints in a microtask that setData queues; this one runs after it, so it sees the
    // plots really redrawn. `cargo xtask bench` reads it through the test hook.
    queueMicrotask(() => {
      redrawn.count++;
      redrawn.at = performance.now();
    });
    runLog.push({ samples: runA.samples, partial: runA.partial, m1: runA.config.m1, duration: runA.config.duration });
    if (runLog.length > 50) runLog.shift();
    $('compare-legend').hidden = !b;
    $('readouts-b').hidden = !b;
    sceneView.setRuns(runA, b);
    accuracy.update(runA, b);
    instruments.update(runA, b);
    render();
    document.dispatchEvent(new CustomEvent('cartpendulum:run'));
  }

  const samePhysics = (a, b) => Object.keys(a).every((k) => k === 'integrator' || a[k] === b[k]);

  /** Selects the preset the running config matches, or "Custom" once edited. */
  function markPreset() {
    const match = presetList.find((p) => samePhysics(p.config, runA.config));
    $('preset').value = match ? String(match.number) : 'custom';
    $('preset-lesson').textContent = match ? `The report: ${match.lesson}.` : 'Edited: no longer one of the report’s experiments.';
  }

  /** Writes `changes` (field → SI value) into the run the controls edit, as the controls would. */
  function editFields(changes) {
    const candidate = { ...compare.editedConfig(), ...changes };
    if (compare.editingB()) compare.setB(candidate);
    else simulate(candidate);
    controls.clearErrors();
    controls.show(compare.editedConfig());
    markPreset();
  }

  /** Makes `config` (any subset of fields; the rest default) run A, as a preset or link asks. */
  function applyConfig(config) {
    playback.time = 0;
    simulate(config);
    controls.clearErrors();
    controls.show(runA.config);
    markPreset();
  }

  function applyPreset(number) {
    const preset = presetList.find((p) => p.number === number);
    // The preset's exact radians (−π/3) are kept, not a round trip through degrees, so the
    // run is the report's to the bit. The chosen integrator stays.
    if (preset) applyConfig({ ...preset.config, integrator: runA?.config.integrator ?? 'rk4' });
  }

  function buildPresetMenu() {
    const select = $('preset');
    for (const p of presetList) select.append(new Option(p.label, String(p.number)));
    select.append(new Option('Custom (edited)', 'custom'));
    select.addEventListener('change', () => {
      if (select.value === 'custom') markPreset();
      else applyPreset(Number(select.value));
    });
  }

  // ---- playback -----------------------------------------------------------------------

  function setPlaying(playing) {
    playback.playing = playing;
    if (!playing) viewChanged();
    $('play').textContent = playing ? 'Pause' : 'Play';
    $('play').setAttribute('aria-pressed', String(playing));
    if (playing) {
      if (playback.time >= runA.lastTime) playback.time = 0;
      playback.lastFrame = performance.now();
      requestAnimationFrame(tick);
    }
  }

  function tick(now) {
    if (!playback.playing) return;
    const wall = Math.min(Math.max(0, (now - playback.lastFrame) / 1000), MAX_FRAME_S);
    playback.lastFrame = now;
    playback.time += wall * playback.speed;
    const end = runA.lastTime;
    if (playback.time >= end) {
      playback.time = end;
      render();
      setPlaying(false);
      return;
    }
    render();
    requestAnimationFrame(tick);
  }

  function step() {
    if (playback.playing) setPlaying(false);
    const frames = Math.max(1, Math.round((STEP_FRAME_S * playback.speed) / runA.config.dt));
    const i = Math.min(runA.samples - 1, runA.indexAt(playback.time) + frames);
    playback.time = runA.t(i);
    render();
  }

  function seek(t) {
    playback.time = Math.min(Math.max(0, t), runA.lastTime);
    render();
    viewChanged();
  }

  function wirePlayback() {
    $('play').addEventListener('click', () => setPlaying(!playback.playing));
    $('reset').addEventListener('click', () => {
      setPlaying(false);
      seek(0);
    });
    $('step').addEventListener('click', step);
    $('speed').addEventListener('change', () => {
      playback.speed = Number($('speed').value);
      viewChanged();
    });
    $('scrubber').addEventListener('input', () => seek(Number($('scrubber').value)));
    $('follow-cart').addEventListener('change', () => {
      render();
      viewChanged();
    });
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
      setPlaying(!playback.playing);
    });
  }

  // ---- drawing ------------------------------------------------------------------------

  function state() {
    return { ...runA.stateAt(playback.time), playing: playback.playing, speed: playback.speed };
  }

  function render() {
    const s = runA.stateAt(playback.time);
    showReadouts('readout-', s);
    const b = compare.runB();
    if (b) showReadouts('readout-b-', b.stateAt(s.t));
    $('scrubber').value = String(playback.time);
    $('scrubber-value').textContent = `${playback.time.toFixed(3)} s`;
    plots.setTime(s.t);
    sceneView.drawAt(s.t);
    instruments.drawAt(s.t);
  }

  // ---- start --------------------------------------------------------------------------

  function exposeTestHook() {
    // Read-only view for the e2e tests; the page itself never reads it.
    const withFlush = (f) => () => (instruments.flush(), f());
    window.cartPendulum = Object.freeze({
      ready: true,
      get simulator() {
        return runA.sim;
      },
      state,
      rows: () => runA.rowsCopy(),
      forces: () => runA.forcesCopy(),
      config: () => ({ ...runA.config }),
      playbackTime: () => playback.time,
      // The soak test watches this: wasm memory only grows, so a leak shows as growth.
      wasmMemoryBytes: () => wasm.memory.buffer.byteLength,
      axisLabels: () => plots.axisLabels(),
      fields: () => structuredClone(fieldTable()),
      redrawn: () => ({ ...redrawn }),
      liveSweepWorkers: () => liveWorkers(),
      runLog: () => runLog.map((r) => ({ ...r })),
      plotData: () => ({ t: Array.from(plotData.t), x: Array.from(plotData.x), theta: Array.from(plotData.theta), f: Array.from(plotData.f) }),
      teaching: Object.freeze({
        compare: () => compare.snapshot(),
        get simulatorB() {
          return compare.runB()?.sim ?? null;
        },
        rowsB: () => compare.runB()?.rowsCopy() ?? null,
        reversals: withFlush(() => ({ a: Array.from(runA.reversals()), b: compare.runB() ? Array.from(compare.runB().reversals()) : null })),
        markers: withFlush(() => plots.markers()),
        plotSeries: () =>
          plots.instances().map((u) => ({
            shown: u.series.map((s) => s.show),
            lengths: u.data.map((d) => d.length),
            t: Array.from(u.data[0] ?? []),
            b: Array.from(u.data[2] ?? []),
            a: Array.from(u.data[1] ?? []),
          })),
        instrumentPlots: withFlush(() => instruments.plots()),
        /** What "Plots as PNG" holds: each plot's caption and legend labels, in order. */
        pngFigures: withFlush(() => pngFigures().map((f) => ({ title: f.title, legend: f.legend.map((e) => e.label), width: f.canvas.width, height: f.canvas.height }))),
        /** CSS pixels of run A's bob and hinge as drawn now: `{ bob: [px, py], pivot: [px, py] }`. */
        figurePixels: () => sceneView.figurePixels(runA),
      }),
    });
  }

  buildPresetMenu();
  wirePlayback();
  wireDrag({
    canvas: $('scene'),
    view: sceneView,
    editedRun: () => (compare.editingB() ? compare.runB() : runA),
    begin() {
      setPlaying(false);
      seek(0);
      sceneView.freeze();
    },
    end() {
      sceneView.unfreeze();
      render();
    },
    set(name, value) {
      if (controls.set(name, value)) controls.show(compare.editedConfig());
    },
  });
  // A link's state wins; without one, the report's experiment 2 under RK4 (the page's default).
  registerComparePart(compare);
  registerViewPart({
    speeds: [...$('speed').options].map((o) => o.value),
    speed: () => $('speed').value,
    setSpeed(text) {
      $('speed').value = text;
      playback.speed = Number(text);
    },
    follow: () => $('follow-cart').checked,
    setFollow(on) {
      $('follow-cart').checked = on;
      render();
    },
    time: () => playback.time,
    seek: (t) => seek(t),
    lastTime: () => runA.lastTime,
  });
  const link = initPermalink({ apply: applyConfig, runA: () => runA });
  if (!link.restored) applyPreset(2);
  // The first scene is drawn; `cargo xtask bench` reads this against navigation start.
  performance.mark('cart-pendulum:first-frame');
  const exporter = initExport({ runA: () => runA, runB: () => compare.runB() });
  document.addEventListener('cartpendulum:run', () => {
    link.changed();
    exporter.refresh();
  });
  document.addEventListener('cartpendulum:view', () => link.changed());
  new ResizeObserver(() => sceneView.drawAt(runA.stateAt(playback.time).t)).observe($('scene'));
  exposeTestHook();
  document.body.dataset.ready = 'true';
}

wasmReady.then(start).catch((error) => {
  const box = $('load-error');
  box.hidden = false;
  box.textContent = `The simulator could not start: ${error?.message ?? error}`;
  console.error(error);
});
