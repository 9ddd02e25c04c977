// A long session: play at 4× for minutes while a "student" keeps moving a slider, and check
// that neither the JS heap nor the wasm memory grows. CART_PENDULUM_SOAK_SECONDS sets the
// length (default 150 s; `cargo xtask test` uses the default).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openPage } from './support/browser.mjs';

const SOAK_S = Number(process.env.CART_PENDULUM_SOAK_SECONDS ?? 150);
const WARM_UP_S = Math.min(20, SOAK_S / 4);

const browser = sharedBrowser();

/** JS heap after a full garbage collection, and the wasm memory size, in bytes. */
async function memory(page, cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const wasm = await page.evaluate(() => window.cartPendulum.wasmMemoryBytes());
  return { heap: usedSize, wasm };
}

test(`playing at 4× for ${SOAK_S} s with slider changes keeps JS heap and wasm memory flat`, { timeout: (SOAK_S + 120) * 1000 }, async () => {
  const page = await openPage(browser());
  try {
    await page.waitForFunction(() => window.cartPendulum?.ready === true);
    const cdp = await page.context().newCDPSession(page);
    await page.locator('#speed').selectOption({ label: '4×' });
    const start = Date.now();
    const elapsed = () => (Date.now() - start) / 1000;
    let baseline = null;
    let changes = 0;
    let plays = 0;
    const m2Values = ['0.3', '0.5', '0.8', '1', '0.4'];
    while (elapsed() < SOAK_S) {
      if (baseline === null && elapsed() >= WARM_UP_S) baseline = await memory(page, cdp);
      // Each lap: a slider change (a full re-simulation), then play the run to its end
      // (20 s of simulated time at 4× is 5 s of wall time).
      await page.locator('#m2-number').fill(m2Values[changes % m2Values.length]);
      changes += 1;
      await page.locator('#reset').click();
      await page.locator('#play').click();
      plays += 1;
      await page.waitForFunction(() => document.getElementById('play').textContent === 'Play', null, {
        timeout: 60_000,
        polling: 250,
      });
    }
    const end = await memory(page, cdp);
    const report = {
      seconds: Math.round(elapsed()),
      laps: plays,
      heapStartMiB: +(baseline.heap / 2 ** 20).toFixed(2),
      heapEndMiB: +(end.heap / 2 ** 20).toFixed(2),
      wasmStartMiB: +(baseline.wasm / 2 ** 20).toFixed(2),
      wasmEndMiB: +(end.wasm / 2 ** 20).toFixed(2),
    };
    console.log(`soak: ${JSON.stringify(report)}`);
    // wasm memory never shrinks, so any leak of a Simulator or its rows shows as growth.
    assert.equal(end.wasm, baseline.wasm, 'wasm memory grew');
    // The JS heap may wobble by a run's arrays (3 × 160 KB); a leak of one run per lap
    // would add ≥ 0.5 MB per lap over dozens of laps.
    assert.ok(end.heap - baseline.heap < 2 * 2 ** 20, `JS heap grew by ${(end.heap - baseline.heap) / 2 ** 20} MiB`);
    assert.ok(plays >= 3, `only ${plays} laps`);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
