// Long runs in pieces. A run of more than LONG_RUN_SAMPLES samples (a 600 s run holds 600 001)
// would block the page for ~0.4 s per edit, so a slider drag would update twice a second.
// Instead its first seconds are shown at once (a short run, ~1 ms) and the whole run is
// stepped CHUNK_SAMPLES at a time, one chunk per task, so input is handled between chunks;
// a new edit cancels the run in flight. This works on the main thread, so it works in the
// single file opened from file:// too (where no worker can start).
import { Simulator } from './pkg/cart_pendulum_wasm.js';
import { runOf, runFrom, previewOf } from './run.js';

/** Above this many samples a run is computed in pieces. */
export const LONG_RUN_SAMPLES = 100_000;
/** Samples stepped per task: ~15 ms under RK4 on a slow laptop core. */
const CHUNK_SAMPLES = 20_000;

/** Samples of a run of `config` (the resolved one; see run.js). */
const samplesOf = (config) => Math.round(config.duration / config.dt) + 1;

// A zero-delay task: setTimeout is clamped to 4 ms after a few nestings, a message is not.
const channel = new MessageChannel();
const queue = [];
channel.port1.onmessage = () => queue.shift()?.();
function nextTask(fn) {
  queue.push(fn);
  channel.port2.postMessage(0);
}

/**
 * Runs `config`. A short run is finished at once: `{ run }`. A long one gives `{ run, job }`:
 * `run` the preview of its first seconds, and `job` stepping the whole run, which calls
 * `done(run)` with the finished run (the caller then owns it) and `progress(fraction)` on the
 * way; `job.cancel()` stops it and frees its memory. Throws the core's Error for a config
 * that cannot run, before anything is shown.
 */
export function startRun(config, { done, progress }) {
  const sim = new Simulator(config);
  const resolved = sim.config();
  if (samplesOf(resolved) <= LONG_RUN_SAMPLES) {
    sim.free();
    return { run: runOf(config) };
  }
  try {
    // Validates the whole run (sample limit, memory) before the preview is shown.
    sim.runStart();
  } catch (error) {
    sim.free();
    throw error;
  }
  const run = previewOf(resolved, (CHUNK_SAMPLES - 1) * resolved.dt);
  const total = samplesOf(resolved);
  let cancelled = false;
  const step = () => {
    if (cancelled) return;
    const finished = sim.runMore(CHUNK_SAMPLES);
    if (!finished) {
      progress(sim.sampleCount() / total);
      nextTask(step);
      return;
    }
    cancelled = true;
    done(runFrom(sim));
  };
  nextTask(step);
  const job = {
    /** Stops the run in flight and frees it (a no-op once done). */
    cancel() {
      if (cancelled) return;
      cancelled = true;
      sim.free();
    },
  };
  return { run, job };
}
