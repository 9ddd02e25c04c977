// The sweeps on the page (issue 13): the regime map's cells are the JS sweep API's numbers
// (read back through the map's own CSV export), experiment 2's and 3's points sit in cells
// of 0 and 19 reversals, a click loads a cell, cancel leaves no worker running and the page
// usable, and the frequency response draws the binding's linear prediction.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { copyFile, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

async function done(page) {
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
}

/** Clicks Compute and waits until every cell of the map is in. */
async function computeMap(page) {
  await page.click('#regime-compute');
  await page.waitForFunction(() => document.getElementById('regime-canvas').dataset.state === 'done', undefined, { timeout: 120_000 });
}

/** The map's CSV export, as the user would save it. */
async function mapCsv(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#regime-csv')]);
  return readFile(await download.path(), 'utf8');
}

test('every cell of a 16 × 16 map of experiment 2 is the sweep API’s row, and experiments 2 and 3 sit in 0- and 19-reversal cells', async () => {
  const page = await openReadyPage(browser());
  await computeMap(page);
  const csv = await mapCsv(page);
  const lines = csv.trim().split('\n');
  assert.equal(lines[0], 'amplitude,phase,reversals,closest_approach,max_abs_theta,x_end,x_amplitude,theta_amplitude,diverged');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  assert.equal(rows.length, 17 * 17);
  // The default axes: 0–4 N across, 0–360° up, both ends included.
  assert.deepEqual([rows[0][0], rows[0][1]], [0, 0]);
  assert.equal(rows.at(-1)[0], 4);
  assert.ok(Math.abs(rows.at(-1)[1] - 2 * Math.PI) < 1e-12, String(rows.at(-1)[1]));
  // The same grid through the API, from the map's own ends and the run's config.
  const expected = await page.evaluate(async ([a0, a1, p0, p1]) => {
    const api = await import('./pkg-lab/cart_pendulum_lab.js');
    const config = { ...window.cartPendulum.config(), integrator: 'rk4', dt: 0.005 };
    const axes = [
      { field: 'amplitude', start: a0, stop: a1, count: 17 },
      { field: 'phase', start: p0, stop: p1, count: 17 },
    ];
    const out = api.sweepCells(config, axes, 0, 17 * 17);
    const lines = [];
    for (let k = 0; k < 17 * 17; k++) lines.push(Array.from(out.subarray(k * 9, (k + 1) * 9), String).join(','));
    return lines;
  }, [rows[0][0], rows.at(-1)[0], rows[0][1], rows.at(-1)[1]]);
  assert.deepEqual(lines.slice(1), expected);
  // Experiment 2 (A = 2 N, φ = 0) and experiment 3 (φ = 90°) are grid points.
  const at = (amplitude, phase) => rows.find((r) => r[0] === amplitude && Math.abs(r[1] - phase) < 1e-12);
  assert.equal(at(2, 0)[2], 0);
  assert.equal(at(2, Math.PI / 2)[2], 19);
  await done(page);
});

test('clicking a cell loads its amplitude and phase into run A, and the map goes stale only for other changes', async () => {
  const page = await openReadyPage(browser());
  await computeMap(page);
  await page.locator('#regime-canvas').scrollIntoViewIfNeeded();
  const box = await page.locator('#regime-canvas').boundingBox();
  // The cell of the 13th amplitude (3 N) and the 5th phase (90°): cells are centred on values.
  const cell = box.width / 17;
  await page.mouse.click(box.x + 12.5 * cell, box.y + box.height - 4.5 * cell);
  await page.waitForFunction(() => window.cartPendulum.config().amplitude === 3);
  const config = await page.evaluate(() => window.cartPendulum.config());
  assert.ok(Math.abs(config.phase - Math.PI / 2) < 1e-12, String(config.phase));
  assert.equal(await page.locator('#regime-compute').textContent(), 'Compute map');
  // Another field changes what every cell would be.
  await page.locator('#preset').selectOption('4');
  await page.waitForFunction(() => window.cartPendulum.config().m2 === 1);
  await page.waitForFunction(() => document.getElementById('regime-compute').textContent === 'Recompute');
  assert.match(await page.locator('#regime-status').textContent(), /Stale/);
  await done(page);
});

test('cancel stops every sweep worker and leaves the page usable', async () => {
  const page = await openReadyPage(browser());
  await page.locator('#regime-resolution').selectOption('128');
  await page.click('#regime-compute');
  await page.waitForFunction(() => Number(document.querySelector('[aria-label="Regime map progress"]').getAttribute('aria-valuenow')) > 0);
  assert.ok((await page.evaluate(() => window.cartPendulum.liveSweepWorkers())) > 0);
  await page.click('.sweep-progress button');
  assert.equal(await page.evaluate(() => window.cartPendulum.liveSweepWorkers()), 0);
  assert.equal(await page.locator('.sweep-progress').first().isHidden(), true);
  assert.match(await page.locator('#regime-status').textContent(), /Cancelled/);
  // The page still runs: a preset loads and re-simulates.
  await page.locator('#preset').selectOption('3');
  await page.waitForFunction(() => window.cartPendulum.config().waveform === 'cos');
  await done(page);
});

test('the frequency response draws the binding’s linear prediction and marks the natural frequency', async () => {
  const page = await openReadyPage(browser());
  await page.click('#response-damping');
  await page.waitForFunction(() => window.cartPendulum.config().b_cart === 0.5);
  const shown = await page.evaluate(async () => {
    const api = await import('./pkg-lab/cart_pendulum_lab.js');
    const u = window.cartPendulum.teaching.instrumentPlots().response;
    const nu = Float64Array.from(u.data[0]);
    const linear = api.linearResponse(window.cartPendulum.config(), nu);
    return {
      thetaShown: Array.from(u.data[4]),
      thetaApi: Array.from(nu, (_, i) => linear[2 * i + 1]),
      nu: Array.from(nu),
      note: document.getElementById('response-note').textContent,
    };
  });
  assert.deepEqual(shown.thetaShown, shown.thetaApi);
  assert.equal(shown.nu.length, 200);
  assert.match(shown.note, /Natural frequencies: 0\.8038 Hz/);
  await page.click('#response-compute');
  await page.waitForFunction(() => /200 of 200 frequencies\./.test(document.getElementById('response-status').textContent), undefined, { timeout: 120_000 });
  const theta = await page.evaluate(() => Array.from(window.cartPendulum.teaching.instrumentPlots().response.data[3]));
  assert.ok(theta.every(Number.isFinite));
  await done(page);
});

test('in the single file opened from file:// the map is computed on the main thread, with no worker', async () => {
  const dir = await mkdtemp(join(tmpdir(), 'cart-pendulum-sweeps-'));
  const copy = join(dir, 'cart-pendulum.html');
  await copyFile(fileURLToPath(new URL('../../dist/cart-pendulum.html', import.meta.url)), copy);
  const page = await openReadyPage(browser(), pathToFileURL(copy).href);
  try {
    await computeMap(page);
    assert.equal(await page.evaluate(() => window.cartPendulum.liveSweepWorkers()), 0);
    const rows = (await mapCsv(page)).trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
    assert.equal(rows.length, 17 * 17);
    const at = (amplitude, phase) => rows.find((r) => r[0] === amplitude && Math.abs(r[1] - phase) < 1e-12);
    assert.deepEqual([at(2, 0)[2], at(2, Math.PI / 2)[2]], [0, 19]);
    await done(page);
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
});
