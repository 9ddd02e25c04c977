// The in-page half of `cargo xtask bench`: times wasm `new Simulator(config).run(20)`
// against the plain-JS port of the same integrators (port.mjs) in this one page, runs
// interleaved so both see the same JIT, GC and CPU-frequency conditions. Driven by
// browser.mjs through `window.bench.run(options)`.
import init, { Simulator, presets } from '/pkg/cart_pendulum_wasm.js';
import { runPort } from './port.mjs';

const DURATION = 20;

/** Experiment 2 (2 sin πt) with `integrator` at Δt = 1 ms, every field resolved. */
function configFor(integrator) {
  const base = presets().find((p) => p.number === 2).config;
  const sim = new Simulator({ ...base, integrator, dt: 0.001, duration: DURATION });
  const config = sim.config();
  sim.free();
  return config;
}

function wasmRun(config) {
  const sim = new Simulator(config);
  const rows = sim.run(DURATION);
  sim.free();
  return rows;
}

function maxAbsDiff(a, b) {
  if (a.length !== b.length) return Infinity;
  let max = 0;
  for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i] - b[i]));
  return max;
}

function summary(times) {
  const sorted = [...times].sort((p, q) => p - q);
  const at = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return { runs: sorted.length, best: sorted[0], median: at(0.5), p90: at(0.9) };
}

// Keeps results alive and observable so neither engine can skip the work.
let sink = 0;

/**
 * Times each side `runs` times, alternating which goes first. Without cross-origin
 * isolation Chromium rounds performance.now() to 100 µs, so each sample is then a batch
 * of `batch` runs, divided out.
 */
function timeIntegrator(integrator, runs, warmup) {
  const config = configFor(integrator);
  const wasmRows = wasmRun(config);
  const portRows = runPort(config);
  const diff = maxAbsDiff(wasmRows, portRows);
  for (let i = 0; i < warmup; i++) {
    sink += wasmRun(config)[5];
    sink += runPort(config)[5];
  }
  const batch = self.crossOriginIsolated ? 1 : 10;
  const wasm = [];
  const port = [];
  const once = (fn, into) => {
    const t0 = performance.now();
    for (let b = 0; b < batch; b++) sink += fn(config)[5];
    into.push((performance.now() - t0) / batch);
  };
  for (let i = 0; i < runs; i++) {
    if (i % 2 === 0) {
      once(wasmRun, wasm);
      once(runPort, port);
    } else {
      once(runPort, port);
      once(wasmRun, wasm);
    }
  }
  return {
    integrator,
    samples: wasmRows.length / 5,
    maxAbsDiff: diff,
    batch,
    wasm: summary(wasm),
    port: summary(port),
  };
}

window.bench = {
  run({ integrators = ['seed-euler', 'rk4'], runs = 200, warmup = 50 } = {}) {
    const results = integrators.map((name) => timeIntegrator(name, runs, warmup));
    return {
      crossOriginIsolated: self.crossOriginIsolated,
      userAgent: navigator.userAgent,
      sink,
      results,
    };
  },
};

init().then(
  () => {
    document.getElementById('status').textContent = 'ready';
    document.body.dataset.ready = 'true';
  },
  (error) => {
    document.getElementById('status').textContent = `failed: ${error}`;
    document.body.dataset.ready = 'error';
  },
);
