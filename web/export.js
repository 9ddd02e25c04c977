// The Export group: CSV of the run (and of compare mode's run B), PNG of the plots, and the
// report's looping GIF, encoded by a separate wasm module in a worker (gif-worker.js) that
// is loaded only when the user asks for a GIF.
import { runOf } from './run.js';
import { drawRun } from './scene-view.js';
import { configComment } from './fields.js';
import { plotsCanvas } from './plots-png.js';

/** The CSV header: SI units, radians; f in N, E in J. */
const CSV_HEADER = 't,x,theta,xdot,thetadot,f,E';

/** GIF frames are this size in pixels (CSS px at a pixel ratio of 1). */
const GIF_WIDTH = 640;
const GIF_HEIGHT = 360;
/** The report's GIF: a frame every 0.1 s of simulated time (100 steps at Δt = 1 ms)… */
const GIF_FRAME_EVERY_S = 0.1;
/** …each shown for 0.05 s (5 hundredths), looping forever. */
const GIF_DELAY_CS = 5;
// Frames sent to the worker and not yet encoded; bounds memory (each is ~0.9 MB).
const MAX_IN_FLIGHT = 4;

const $ = (id) => document.getElementById(id);

/**
 * A run as CSV: a `#` line naming its config, the header, then one line per sample with
 * numbers as String(x) (the shortest exact round trip) and E from the binding's energies.
 */
function csvText(run) {
  const n = run.samples;
  const lines = new Array(n + 2);
  lines[0] = `# ${configComment(run.config)}`;
  lines[1] = CSV_HEADER;
  for (let i = 0; i < n; i++) {
    lines[i + 2] = `${run.t(i)},${run.x(i)},${run.theta(i)},${run.xdot(i)},${run.thetadot(i)},${run.f(i)},${run.energyAt(i).E}`;
  }
  return `${lines.join('\n')}\n`;
}

/** Saves `blob` as a download named `name` (a blob: URL, so no request leaves the page). */
function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** Sample indices of the GIF's frames: every round(0.1 s / Δt) samples from t = 0. */
function gifFrameIndices(sampleCount, dt) {
  const every = Math.max(1, Math.round(GIF_FRAME_EVERY_S / dt));
  const indices = [];
  for (let i = 0; i < sampleCount; i += every) indices.push(i);
  return indices;
}

// ---- plots as PNG -------------------------------------------------------------------

function exportPng(status) {
  const canvas = plotsCanvas();
  canvas.toBlob((blob) => {
    if (!blob) {
      status.textContent = 'The plots could not be drawn as PNG.';
      return;
    }
    download(blob, 'cart-pendulum-plots.png');
    status.textContent = `Saved cart-pendulum-plots.png (${canvas.width} × ${canvas.height} px).`;
  }, 'image/png');
}

// ---- GIF ------------------------------------------------------------------------------

function gifWorker() {
  // The single file defines a main-thread stand-in: workers cannot load from file://.
  if (typeof globalThis.cartPendulumGifWorker === 'function') return globalThis.cartPendulumGifWorker();
  return new Worker('gif-worker.js', { type: 'module' });
}

/**
 * Encodes the animation of `config` (re-run here, so later edits cannot change it midway) as
 * the report's GIF. `onProgress(done, total)`; `signal` (an AbortSignal) cancels.
 * Resolves with the GIF's bytes.
 */
async function encodeGif(config, { onProgress = () => {}, signal } = {}) {
  const run = runOf(config);
  // The report's framing: the whole run.
  const scene = run.sim.scene();
  const worker = gifWorker();
  try {
    const indices = gifFrameIndices(run.samples, run.config.dt);
    const canvas = document.createElement('canvas');
    canvas.width = GIF_WIDTH;
    canvas.height = GIF_HEIGHT;
    const ctx = canvas.getContext('2d', { willReadFrequently: true });

    let encoded = 0;
    let stopped = false;
    let wake = () => {};
    let finished = null;
    let rejected = null;
    const done = new Promise((resolve, reject) => {
      finished = resolve;
      rejected = reject;
    });
    // Any failure or a cancel stops the frame loop too.
    const fail = (error) => {
      stopped = true;
      rejected(error);
      wake();
    };
    done.catch(() => {});
    const abort = () => fail(new DOMException('GIF export cancelled', 'AbortError'));
    signal?.addEventListener('abort', abort, { once: true });
    worker.onmessage = ({ data }) => {
      if (data.type === 'progress') {
        encoded = data.frames;
        onProgress(encoded, indices.length);
        wake();
      } else if (data.type === 'done') {
        finished(data.bytes);
      } else if (data.type === 'error') {
        fail(new Error(data.message));
      }
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      fail(new Error(event.message || 'the GIF encoder could not be loaded'));
    };

    onProgress(0, indices.length);
    worker.postMessage({ type: 'start', width: GIF_WIDTH, height: GIF_HEIGHT });
    for (let k = 0; k < indices.length && !stopped; k++) {
      while (k - encoded >= MAX_IN_FLIGHT && !stopped) {
        await new Promise((resolve) => {
          wake = resolve;
        });
      }
      if (stopped) break;
      drawRun(ctx, scene, GIF_WIDTH, GIF_HEIGHT, 1, run, indices[k]);
      const rgba = ctx.getImageData(0, 0, GIF_WIDTH, GIF_HEIGHT).data;
      worker.postMessage({ type: 'frame', rgba: rgba.buffer, delay: GIF_DELAY_CS }, [rgba.buffer]);
    }
    if (!stopped) worker.postMessage({ type: 'finish' });
    const bytes = await done;
    signal?.removeEventListener('abort', abort);
    return bytes;
  } finally {
    worker.terminate();
    scene.free();
    run.free();
  }
}

function wireGif(hooks, status) {
  const start = $('export-gif');
  const cancel = $('export-gif-cancel');
  const progress = $('export-gif-progress');
  let controller = null;
  start.addEventListener('click', async () => {
    if (controller) return;
    const config = hooks.runA()?.config;
    if (!config) return;
    controller = new AbortController();
    start.disabled = true;
    cancel.hidden = false;
    cancel.disabled = false;
    progress.hidden = false;
    progress.value = 0;
    status.textContent = 'Encoding the GIF…';
    try {
      const bytes = await encodeGif(config, {
        signal: controller.signal,
        onProgress(done, total) {
          progress.max = total;
          progress.value = done;
          status.textContent = `Encoding the GIF: frame ${done} of ${total}`;
        },
      });
      download(new Blob([bytes], { type: 'image/gif' }), 'cart-pendulum.gif');
      status.textContent = `Saved cart-pendulum.gif (${progress.max} frames, ${(bytes.length / 1e6).toFixed(1)} MB).`;
    } catch (error) {
      status.textContent =
        error?.name === 'AbortError' ? 'GIF export cancelled.' : `The GIF could not be made: ${error?.message ?? error}`;
    } finally {
      controller = null;
      start.disabled = false;
      cancel.hidden = true;
      progress.hidden = true;
    }
  });
  cancel.addEventListener('click', () => controller?.abort());
}

/** Saves `run` as the CSV download `name` and says so in `status`. */
function saveCsv(run, name, status) {
  download(new Blob([csvText(run)], { type: 'text/csv' }), name);
  status.textContent = `Saved ${name} (${run.samples} rows).`;
}

/**
 * Wires the Export group. `hooks.runA()` is the page's run, `hooks.runB()` compare mode's
 * run B or null. Call the returned `refresh()` after every run so "CSV of run B" shows only
 * when there is a run B.
 */
export function initExport(hooks) {
  const status = $('export-status');
  $('export-csv').addEventListener('click', () => {
    const run = hooks.runA();
    if (run) saveCsv(run, 'cart-pendulum.csv', status);
  });
  const csvB = $('export-csv-b');
  csvB.addEventListener('click', () => {
    const run = hooks.runB();
    if (run) saveCsv(run, 'cart-pendulum-B.csv', status);
  });
  $('export-png').addEventListener('click', () => exportPng(status));
  wireGif(hooks, status);
  const refresh = () => {
    csvB.hidden = !hooks.runB();
  };
  refresh();
  return { refresh };
}
