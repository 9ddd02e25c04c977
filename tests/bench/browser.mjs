// The browser half of `cargo xtask bench`: drives Debian's Chromium (playwright-core,
// never a downloaded browser) against the bench site that xtask serves, and prints one
// JSON object on stdout. Usage: node tests/bench/browser.mjs http://127.0.0.1:PORT/
//
//   wasm      /bench/bench.html: wasm `new Simulator(config).run(20)` against the plain-JS
//             port (port.mjs) in one page, interleaved, best/median; outputs compared.
//   slider    the real page: 100 `input` events on #m2, each until the plots are redrawn.
//   firstFrame the real page, fresh context each load: navigation start to the first scene.
import { launch } from '../e2e/support/chromium.mjs';

const BASE = process.argv[2];
if (!BASE) {
  console.error('usage: node tests/bench/browser.mjs http://127.0.0.1:PORT/');
  process.exit(2);
}
const RUNS = Number(process.env.BENCH_RUNS ?? 200);
const SLIDER_EVENTS = 100;
const LOADS = Number(process.env.BENCH_LOADS ?? 10);

function log(message) {
  // stdout carries the JSON; progress goes to stderr.
  console.error(`bench/browser: ${message}`);
}

/** A page whose errors fail the bench: a figure from a broken page is no figure. */
async function open(context, path) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  page.on('console', (msg) => {
    if (msg.type() === 'error' && !msg.location()?.url?.endsWith('/favicon.ico')) {
      errors.push(`console: ${msg.text()}`);
    }
  });
  page.errors = errors;
  // As in the e2e tests: a page load once stalled past 30 s right after heavy disk writes.
  await page.goto(new URL(path, BASE).href, { timeout: 90_000 });
  await page.waitForFunction(() => document.body?.dataset.ready, null, { timeout: 60_000 });
  const ready = await page.evaluate(() => document.body.dataset.ready);
  if (ready !== 'true' || errors.length) {
    throw new Error(`${path} did not start: ${errors.join('; ') || ready}`);
  }
  return page;
}

function quantile(sorted, q) {
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

function stats(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return {
    n: sorted.length,
    best: sorted[0],
    p50: quantile(sorted, 0.5),
    p95: quantile(sorted, 0.95),
    max: sorted[sorted.length - 1],
  };
}

async function wasmVsPort(browser) {
  const context = await browser.newContext();
  const page = await open(context, 'bench/bench.html');
  log(`wasm vs plain JS, ${RUNS} interleaved runs each (crossOriginIsolated: ${await page.evaluate(() => self.crossOriginIsolated)})`);
  const result = await page.evaluate((runs) => window.bench.run({ runs, warmup: 50 }), RUNS);
  await context.close();
  return result;
}

async function slider(browser) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await open(context, '');
  log(`slider latency, ${SLIDER_EVENTS} input events on #m2`);
  const result = await page.evaluate(async (events) => {
    const hook = window.cartPendulum;
    const slider = document.getElementById('m2');
    const min = Number(slider.min);
    const max = Number(slider.max);
    const step = Number(slider.step);
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
    // Let the page settle: fonts, the first layout and the plots' first paint.
    for (let i = 0; i < 10; i++) await frame();
    const latencies = [];
    const toFrame = [];
    let previous = slider.value;
    for (let i = 0; i < events; i++) {
      // Values spread over the slider's range, never twice the same in a row.
      const k = Math.round(((i * 37) % 97) / 96 * ((max - min) / step));
      let value = String(Number((min + k * step).toFixed(6)));
      if (value === previous) value = String(Number((min + ((k + 1) % 99) * step).toFixed(6)));
      previous = value;
      slider.value = value;
      const before = hook.redrawn().count;
      const t0 = performance.now();
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      // The handler ran synchronously; uPlot's paint and the app's "redrawn" microtask
      // follow it before the event loop moves on, so one macrotask later both are done.
      await new Promise((resolve) => setTimeout(resolve, 0));
      const after = hook.redrawn();
      if (after.count !== before + 1) throw new Error(`input ${i} (${value}): plots redrawn ${after.count - before} times`);
      latencies.push(after.at - t0);
      // And until the next frame starts (the browser then composites the new canvases).
      await frame();
      toFrame.push(performance.now() - t0);
      // One event per frame, as a dragged slider delivers them.
      await frame();
    }
    return { latencies, toFrame, samples: hook.state().index, config: hook.config() };
  }, SLIDER_EVENTS);
  if (page.errors.length) throw new Error(`slider run logged errors: ${page.errors.join('; ')}`);
  await context.close();
  return {
    events: result.latencies.length,
    integrator: result.config.integrator,
    dt: result.config.dt,
    duration: result.config.duration,
    redrawn: stats(result.latencies),
    nextFrame: stats(result.toFrame),
  };
}

async function firstFrame(browser) {
  log(`first frame, ${LOADS} loads, each in a fresh context`);
  const times = [];
  let requested = [];
  for (let i = 0; i < LOADS; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const urls = [];
    page.on('request', (req) => urls.push(new URL(req.url()).pathname));
    await page.goto(BASE, { timeout: 90_000 });
    await page.waitForFunction(() => performance.getEntriesByName('cart-pendulum:first-frame').length > 0, null, {
      timeout: 60_000,
    });
    // performance.now() and marks count from the navigation's start (timeOrigin).
    times.push(await page.evaluate(() => performance.getEntriesByName('cart-pendulum:first-frame')[0].startTime));
    requested = urls;
    await context.close();
  }
  return { loads: times.length, ms: stats(times), requested: [...new Set(requested)] };
}

const browser = await launch();
try {
  const out = {
    chromium: browser.version(),
    wasm: await wasmVsPort(browser),
    slider: await slider(browser),
    firstFrame: await firstFrame(browser),
  };
  process.stdout.write(`${JSON.stringify(out)}\n`);
} finally {
  await browser.close();
}
