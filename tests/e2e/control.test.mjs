// The Control panel: its set-ups run the core's controllers (the pendulum ends upright),
// K and the closed-loop eigenvalues shown are the binding's `lqr()` for the running config,
// an unstable design says so, the controller's force is plotted, and Kick recomputes the run
// from the playback time without changing what came before it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

/** Clicks a Control set-up and waits for its run. */
async function choose(page, id, controller) {
  await page.locator(`#control-preset-${id}`).click();
  await page.waitForFunction((c) => window.cartPendulum.config().controller === c, controller);
}

/** |θ − π| wrapped, and x, at the run's last sample. */
const END = `(() => {
  const rows = window.cartPendulum.rows();
  const n = rows.length / 5 - 1;
  const theta = rows[5 * n + 2];
  const off = Math.abs(Math.atan2(Math.sin(theta - Math.PI), Math.cos(theta - Math.PI)));
  return { off, x: rows[5 * n + 1], t: rows[5 * n] };
})()`;

test('the balance set-up runs LQR to the upright and shows K and stable eigenvalues from lqr()', async () => {
  const page = await openReadyPage(browser());
  try {
    await choose(page, 'balance', 'lqr');
    const end = await page.evaluate(END);
    assert.ok(end.off < 1e-3 && Math.abs(end.x) < 0.05, JSON.stringify(end));
    const shown = await page.evaluate(() => [0, 1, 2, 3].map((i) => Number(document.getElementById(`control-k-${i}`).textContent)));
    const k = await page.evaluate(async () => {
      const { lqr } = await import('./pkg/cart_pendulum_wasm.js');
      return Array.from(lqr(window.cartPendulum.config()).k);
    });
    // Shown to four significant digits.
    shown.forEach((v, i) => assert.ok(Math.abs(v - k[i]) <= 5e-4 * Math.abs(k[i]), `K[${i}] ${v} vs ${k[i]}`));
    assert.equal(await page.locator('#control-unstable').isHidden(), true);
    const eigenvalues = await page.locator('#control-eigenvalues').textContent();
    assert.equal(eigenvalues.split(',').length, 4, eigenvalues);
    // The controller's force is plotted, and stays within the force limit.
    const u = await page.evaluate(() => Array.from(window.cartPendulum.simulator.controlForces()));
    assert.ok(u.every((v) => Math.abs(v) <= 20) && Math.abs(u[0]) > 1);
    const plotted = await page.evaluate(() => window.cartPendulum.teaching.instrumentPlots().control.data[1].length);
    assert.ok(plotted > 10);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('swing-up from hanging reaches the upright and the robustness set-up holds the heavier bob', async () => {
  const page = await openReadyPage(browser());
  try {
    await choose(page, 'swing-up', 'swing-up');
    const swung = await page.evaluate(END);
    assert.ok(swung.off < 0.05 && swung.t === 20, JSON.stringify(swung));
    await choose(page, 'robust', 'lqr');
    const config = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(config.m2, 0.6);
    assert.equal(config.design_m2, 0.3);
    assert.ok((await page.evaluate(END)).off < 1e-3);
    assert.equal(await page.locator('#control-unstable').isHidden(), true);
  } finally {
    await page.close();
  }
});

test('a design far from the plant says the closed loop is unstable instead of pretending', async () => {
  const page = await openReadyPage(browser());
  try {
    await choose(page, 'balance', 'lqr');
    await page.locator('#m2-number').fill('3');
    await page.waitForFunction(() => window.cartPendulum.config().m2 === 3);
    await page.locator('#design_m2-number').fill('0.05');
    await page.waitForFunction(() => window.cartPendulum.config().design_m2 === 0.05);
    const warning = page.locator('#control-unstable');
    await warning.waitFor({ state: 'visible' });
    assert.match(await warning.textContent(), /Unstable closed loop/);
    // Back to a design for the plant: the warning goes.
    await page.locator('#design_m2-number').fill('0');
    await page.waitForFunction(() => window.cartPendulum.config().design_m2 === 0);
    await warning.waitFor({ state: 'hidden' });
  } finally {
    await page.close();
  }
});

test('weights with no stabilising gain are refused next to the controller, keeping the last run', async () => {
  const page = await openReadyPage(browser());
  try {
    await choose(page, 'balance', 'lqr');
    await page.locator('#q_x-number').fill('0');
    const error = page.locator('#controller-error, #q_x-error');
    await page.waitForFunction(() => /q_x/.test(document.getElementById('controller-error')?.textContent + document.getElementById('q_x-error')?.textContent));
    assert.match((await error.allTextContents()).join(' '), /Riccati/);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().q_x), 10);
  } finally {
    await page.close();
  }
});

test('Kick at the playback time recomputes the run from there and leaves the samples before it alone', async () => {
  const page = await openReadyPage(browser());
  try {
    await choose(page, 'balance', 'lqr');
    const before = await page.evaluate(() => Array.from(window.cartPendulum.rows()));
    await page.evaluate(() => document.getElementById('scrubber').value = '4');
    await page.locator('#scrubber').dispatchEvent('input');
    await page.waitForFunction(() => Math.abs(window.cartPendulum.playbackTime() - 4) < 1e-9);
    await page.locator('#control-kick').click();
    await page.waitForFunction(() => window.cartPendulum.config().kick_impulse !== 0);
    const config = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(config.kick_time, 4);
    assert.equal(config.kick_impulse, 0.5);
    assert.equal(await page.evaluate(() => window.cartPendulum.playbackTime()), 4);
    const after = await page.evaluate(() => Array.from(window.cartPendulum.rows()));
    const kick = 4000 * 5;
    assert.deepEqual(after.slice(0, kick), before.slice(0, kick));
    assert.notDeepEqual(after.slice(kick, kick + 5), before.slice(kick, kick + 5));
    // LQR catches it again.
    assert.ok((await page.evaluate(END)).off < 1e-2);
  } finally {
    await page.close();
  }
});

test('Balance it yourself steps live from 3° off upright, the timer runs, and untouched it falls and sets a best time', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#live-start').click();
    // Live: the angle readout moves away from −3° as the frames step the core.
    await page.waitForFunction(() => Number(document.getElementById('live-timer').textContent) > 0.2);
    const angle = Number(await page.locator('#live-angle').textContent());
    assert.ok(Math.abs(angle) > 3, `θ − 180° = ${angle}`);
    // With no push the upright is unstable: it leaves 30° within a few seconds.
    await page.waitForFunction(() => /Fell after/.test(document.getElementById('live-status').textContent), null, { timeout: 30_000 });
    const best = Number(await page.locator('#live-best').textContent());
    const timer = Number(await page.locator('#live-timer').textContent());
    assert.ok(best > 0 && best === timer, `best ${best}, timer ${timer}`);
    // The scrolling plot holds the live samples.
    const n = await page.evaluate(() => window.cartPendulum.teaching.instrumentPlots().live.data[0].length);
    assert.ok(n > 5, `${n} live samples plotted`);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('holding → pushes the cart right and holding the on-screen ◀ button pushes it left', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#live-start').click();
    await page.keyboard.down('ArrowRight');
    await page.waitForFunction(() => Number(document.getElementById('live-timer').textContent) > 0.15);
    await page.keyboard.up('ArrowRight');
    const pushes = await page.evaluate(() => window.cartPendulum.teaching.instrumentPlots().live.data[2]);
    assert.ok(pushes.some((f) => f === 20), 'a +20 N push was recorded');
    await page.locator('#live-start').click();
    const button = page.locator('#live-left');
    await button.hover();
    await page.mouse.down();
    await page.waitForFunction(() => Number(document.getElementById('live-timer').textContent) > 0.15);
    await page.mouse.up();
    const left = await page.evaluate(() => window.cartPendulum.teaching.instrumentPlots().live.data[2]);
    assert.ok(left.some((f) => f === -20), 'a −20 N push was recorded');
    assert.ok(!left.some((f) => f === 20), 'the restart cleared the earlier run');
  } finally {
    await page.close();
  }
});

test('the weight sliders move in decades: End and Home reach 1000 and 0.01, and the box shows the value', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#q_theta').focus();
    await page.keyboard.press('End');
    await page.waitForFunction(() => window.cartPendulum.config().q_theta === 1000);
    assert.equal(await page.locator('#q_theta-number').inputValue(), '1000');
    await page.keyboard.press('Home');
    await page.waitForFunction(() => window.cartPendulum.config().q_theta === 0.01);
    // One step right is a hundredth of a decade: ×1.023, shown to three digits.
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.cartPendulum.config().q_theta === 0.0102);
    // A typed weight puts the slider at its logarithm.
    await page.locator('#r-number').fill('10');
    await page.waitForFunction(() => window.cartPendulum.config().r === 10);
    assert.equal(Number(await page.locator('#r').inputValue()), 1);
  } finally {
    await page.close();
  }
});
