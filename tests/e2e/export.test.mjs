// Export: the CSV is exactly what Simulator.run returns, the GIF is the report's (a frame
// every 0.1 s, 0.05 s each, looping), the plots come out as a PNG, and the page stays
// responsive while the GIF encodes and can cancel it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';
import { parseGif } from './support/gif.mjs';

const browser = sharedBrowser();

async function downloadOf(page, selector, timeout = 120_000) {
  const [download] = await Promise.all([page.waitForEvent('download', { timeout }), page.click(selector)]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

test("the CSV of experiment 2 under the report's Euler is Simulator.run's rows, f and E", async () => {
  const page = await openReadyPage(browser());
  try {
    await page.selectOption('#preset', '2');
    await page.selectOption('#integrator', 'seed-euler');
    await page.waitForFunction(() => window.cartPendulum.config().integrator === 'seed-euler');
    const { name, bytes } = await downloadOf(page, '#export-csv');
    assert.equal(name, 'cart-pendulum.csv');
    const [comment, ...lines] = bytes.toString('utf8').trimEnd().split('\n');
    // A `#` line names the run's config, every field in SI units, then the header.
    assert.match(comment, /^# m1 = 1 kg, m2 = 0\.3 kg, l = 0\.5 m, /);
    assert.match(comment, /, waveform = sin, /);
    assert.match(comment, /, integrator = seed-euler, controller = none, /);
    assert.equal(lines[0], 't,x,theta,xdot,thetadot,f,E');
    assert.equal(lines.length - 1, 20001, 'one row per Δt from t = 0 to 20 s');

    // A fresh Simulator with the report's own config, not the page's copy.
    const want = await page.evaluate(() => {
      const Simulator = window.cartPendulum.simulator.constructor;
      const config = window.cartPendulum.config();
      const sim = new Simulator(config);
      const rows = Array.from(sim.run());
      const forces = Array.from(sim.forces());
      const energies = typeof sim.energies === 'function' ? Array.from(sim.energies()) : null;
      sim.free();
      return { rows, forces, energies, config };
    });
    assert.equal(want.config.m2, 0.3);
    assert.equal(want.config.waveform, 'sin');
    const { m1, m2, l, g } = want.config;
    const eWidth = want.energies ? want.energies.length / 20001 : 0;
    for (let i = 0; i < 20001; i++) {
      const cells = lines[i + 1].split(',').map(Number);
      assert.equal(cells.length, 7, `row ${i}`);
      for (let c = 0; c < 5; c++) {
        if (cells[c] !== want.rows[i * 5 + c]) {
          assert.fail(`row ${i} column ${c}: CSV ${cells[c]} vs run ${want.rows[i * 5 + c]}`);
        }
      }
      if (cells[5] !== want.forces[i]) assert.fail(`row ${i}: f ${cells[5]} vs ${want.forces[i]}`);
      const [, , theta, xdot, thetadot] = cells;
      const k = 0.5 * ((m1 + m2) * xdot ** 2 + 2 * m2 * l * Math.cos(theta) * xdot * thetadot + m2 * l * l * thetadot ** 2);
      const e = k + m2 * g * l * (1 - Math.cos(theta));
      if (eWidth) {
        if (cells[6] !== want.energies[i * eWidth + 2]) assert.fail(`row ${i}: E ${cells[6]} vs energies() ${want.energies[i * eWidth + 2]}`);
      }
      if (!(Math.abs(cells[6] - e) <= 1e-12 + 1e-9 * Math.abs(e))) assert.fail(`row ${i}: E ${cells[6]} vs K + U ${e}`);
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('the GIF decodes with a frame every 0.1 s of the run, delay 5 and an endless loop', async () => {
  const page = await openReadyPage(browser());
  try {
    assert.equal(await page.locator('#export-gif').textContent(), 'Animation as GIF');
    const downloading = page.waitForEvent('download', { timeout: 120_000 });
    await page.click('#export-gif');
    // While it encodes: the progress bar shows, the page answers, and the button waits.
    await page.waitForFunction(() => document.getElementById('export-gif-progress').value > 0);
    assert.equal(await page.locator('#export-gif-cancel').isVisible(), true);
    assert.equal(await page.locator('#export-gif').isDisabled(), true);
    // The page answers while it encodes (how fast is the bench's business, not a test's).
    await page.locator('#m2-number').fill('0.5');
    await page.locator('#m2-number').press('Enter');
    await page.waitForFunction(() => window.cartPendulum.config().m2 === 0.5);
    const download = await downloading;
    assert.equal(download.suggestedFilename(), 'cart-pendulum.gif');
    const gif = parseGif(await readFile(await download.path()));
    assert.equal(gif.signature, 'GIF89a');
    assert.deepEqual([gif.width, gif.height], [640, 360]);
    assert.equal(gif.frames.length, 201, 't = 0, 0.1, …, 20 s');
    assert.ok(gif.frames.every((f) => f.delay === 5), 'every frame shows for 0.05 s');
    assert.ok(gif.frames.every((f) => f.width === 640 && f.height === 360));
    assert.equal(gif.loopCount, 0, 'NETSCAPE2.0 loop count 0 = forever');
    assert.equal(gif.trailingBytes, 0);
    await page.waitForFunction(() => /Saved cart-pendulum\.gif \(201 frames/.test(document.getElementById('export-status').textContent));
    assert.equal(await page.locator('#export-gif-progress').isHidden(), true);
    // The encoder is a second module, loaded by the worker only now.
    const paths = page.requestedUrls.map((u) => new URL(u).pathname);
    assert.ok(paths.includes('/gif-worker.js'), paths.join(', '));
    assert.ok(paths.includes('/pkg-gif/cart_pendulum_gif_bg.wasm'), paths.join(', '));
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('the GIF encoder is not loaded until asked for, and Cancel stops an export', async () => {
  const page = await openReadyPage(browser());
  try {
    const before = page.requestedUrls.map((u) => new URL(u).pathname);
    assert.ok(!before.some((p) => p.includes('gif')), before.join(', '));
    const downloads = [];
    page.on('download', (d) => downloads.push(d.suggestedFilename()));
    await page.click('#export-gif');
    await page.waitForFunction(() => document.getElementById('export-gif-progress').value > 0);
    await page.click('#export-gif-cancel');
    await page.waitForFunction(() => document.getElementById('export-status').textContent === 'GIF export cancelled.');
    assert.equal(await page.locator('#export-gif').isEnabled(), true);
    assert.equal(await page.locator('#export-gif-cancel').isHidden(), true);
    // No sleep to prove a negative: export again and wait for that GIF. Had the cancelled job
    // gone on, its download (started earlier) would have come first, so there would be two.
    await downloadOf(page, '#export-gif');
    assert.deepEqual(downloads, ['cart-pendulum.gif']);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('the plots export as one PNG with every plot and its caption', async () => {
  const page = await openReadyPage(browser());
  try {
    const { name, bytes } = await downloadOf(page, '#export-png');
    assert.equal(name, 'cart-pendulum-plots.png');
    assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    assert.equal(bytes.toString('latin1', 12, 16), 'IHDR');
    const width = bytes.readUInt32BE(16);
    const height = bytes.readUInt32BE(20);
    const sizes = await page.evaluate(() =>
      [...document.querySelectorAll('figure.plot canvas')].map((c) => [c.width, c.height]),
    );
    assert.ok(sizes.length >= 3);
    assert.ok(width >= Math.max(...sizes.map((s) => s[0])), `${width} px wide`);
    assert.ok(height >= sizes.reduce((h, s) => h + s[1], 0), `${height} px high`);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
