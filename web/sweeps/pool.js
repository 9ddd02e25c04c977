// Runs a sweep's cells in Web Workers (one per core, at most 8), or, where workers cannot
// start (the single file opened from file://), on the main thread in short chunks. Jobs
// are handed out in the order given, so a coarse pass comes back first.
import { sweepCells } from '../pkg-lab/cart_pendulum_lab.js';
import { computeCells } from './cells.js';

const MAX_WORKERS = 8;
/** Cells per job: small, so the first coarse cells come back fast and cancel is prompt. */
const JOB_CELLS = 8;
/** Main-thread budget per chunk (ms): keeps every task well under the 50 ms long-task mark. */
const CHUNK_MS = 12;

let live = 0;

/** Workers alive now, over every sweep (the tests check cancel leaves none). */
export const liveWorkers = () => live;

function canUseWorkers() {
  return typeof Worker === 'function' && location.protocol !== 'file:';
}

/**
 * Computes `cells` (cell numbers, in the order wanted) of the grid `axes` over `config`;
 * `onRows(cells, rows)` gets each finished job (rows as `sweepCells` returns them). Returns
 * `{ cancel(), done }`, `done` resolving when every cell is in (or rejecting on an error).
 */
export function runSweep(config, axes, cells, onRows) {
  const workers = canUseWorkers();
  // On the main thread a job is one cell, so a chunk can stop at its time budget.
  const size = workers ? JOB_CELLS : 1;
  const jobs = [];
  for (let i = 0; i < cells.length; i += size) jobs.push(cells.slice(i, i + size));
  return workers ? onWorkers(config, axes, jobs, onRows) : onMainThread(config, axes, jobs, onRows);
}

function onWorkers(config, axes, jobs, onRows) {
  const count = Math.max(1, Math.min(MAX_WORKERS, navigator.hardwareConcurrency || 2, jobs.length));
  const workers = [];
  let next = 0;
  let pending = jobs.length;
  let finish;
  let fail;
  const done = new Promise((resolve, reject) => {
    finish = resolve;
    fail = reject;
  });
  const stop = () => {
    for (const w of workers.splice(0)) {
      w.terminate();
      live--;
    }
  };
  const give = (worker) => {
    if (next >= jobs.length) return;
    const job = next++;
    worker.postMessage({ job, config, axes, cells: jobs[job] });
  };
  for (let i = 0; i < count; i++) {
    const worker = new Worker(new URL('worker.js', import.meta.url), { type: 'module' });
    live++;
    workers.push(worker);
    worker.onmessage = ({ data }) => {
      if (data.error) {
        stop();
        fail(new Error(data.error));
        return;
      }
      onRows(data.cells, data.rows);
      if (--pending === 0) {
        stop();
        finish();
      } else give(worker);
    };
    worker.onerror = (event) => {
      stop();
      fail(new Error(event.message || 'a sweep worker failed to start'));
    };
    give(worker);
  }
  return { cancel: stop, done };
}

function onMainThread(config, axes, jobs, onRows) {
  let cancelled = false;
  let timer = 0;
  const done = new Promise((resolve, reject) => {
    let job = 0;
    const chunk = () => {
      if (cancelled) return;
      const end = performance.now() + CHUNK_MS;
      try {
        while (job < jobs.length && performance.now() < end) {
          const cells = jobs[job++];
          onRows(cells, computeCells(sweepCells, config, axes, cells));
        }
      } catch (error) {
        reject(error);
        return;
      }
      if (job < jobs.length) timer = setTimeout(chunk, 0);
      else resolve();
    };
    timer = setTimeout(chunk, 0);
  });
  return {
    cancel() {
      cancelled = true;
      clearTimeout(timer);
    },
    done,
  };
}
