// Divergence and accuracy told honestly: advice that fits the set-up, a diverged reference
// run named as such, an accuracy warning beside the scene when the energy balance drifts,
// and "Report's Euler vs RK4" giving A its integrator back when the comparison ends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

async function enter(page, id, text) {
  await page.locator(`#${id}`).fill(text);
  await page.locator(`#${id}`).press('Enter');
}

test('a stiff set-up under RK4 is told to try the adaptive step, and a diverged RK4 reference gives no deviation', async () => {
  const page = await openReadyPage(browser(), '?m1=0.001&m2=1000');
  try {
    const banner = page.locator('#divergence');
    assert.equal(await banner.isVisible(), true);
    const text = await banner.textContent();
    assert.match(text, /^Note: the RK4 integrator diverged at t = [0-9.]+ s; lower Δt \(now 0\.001 s\) or choose Adaptive Dormand–Prince \(adaptive step\); this set-up is stiff: m₂\/m₁ = 1000000/);
    assert.doesNotMatch(text, /choose RK4/);

    await page.locator('#integrator').selectOption('dopri5');
    await page.waitForFunction(() => document.getElementById('divergence').hidden);
    await page.locator('#deviation-a').scrollIntoViewIfNeeded();
    await page.waitForFunction(() => /reference run/.test(document.getElementById('deviation-a').textContent));
    const deviation = await page.locator('#deviation-a').textContent();
    assert.match(deviation, /^Run A: the RK4 reference run of this set-up diverged at t = [0-9.]+ s, so there is no deviation from it to give\.$/);
    assert.equal(await page.locator('#deviation-a').getAttribute('data-dx'), '');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('the report’s Euler at Δt = 0.1 s on experiment 2 shows an accuracy warning beside the scene; RK4 does not', async () => {
  const page = await openReadyPage(browser());
  try {
    const note = page.locator('#accuracy');
    assert.equal(await note.isHidden(), true, 'RK4 at Δt = 1 ms keeps the energy balance');
    await page.locator('#integrator').selectOption('seed-euler');
    await enter(page, 'dt', '0.1');
    await page.waitForFunction(() => !document.getElementById('accuracy').hidden);
    const text = await note.textContent();
    const m = text.match(/^Accuracy: the report’s Euler has added ([0-9.]+) % energy by t = ([0-9.]+) s that no force or damping accounts for: integrator error, not physics \(the report’s lesson\); RK4 at the same Δt (adds|loses) (\S+) %\.$/);
    assert.ok(m, text);
    assert.ok(Number(m[1]) > 50, `${m[1]} % added`);
    assert.ok(Math.abs(Number(m[4])) < 5, `RK4's ${m[4]} % is within the limit`);
    // The figure is the integrator-error panel's own.
    const largest = Number(await page.locator('#drift-a').getAttribute('data-max'));
    assert.equal(Number(m[1]), Number(Math.abs(largest).toFixed(1)));
    // Beside the scene: it starts within the scene's panel.
    assert.equal(await page.evaluate(() => document.getElementById('accuracy').closest('.scene-panel') !== null), true);
    await page.locator('#integrator').selectOption('rk4');
    await page.waitForFunction(() => document.getElementById('accuracy').hidden);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('“Report’s Euler vs RK4” gives run A its integrator back when the comparison ends', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#integrator').selectOption('semi-implicit-euler');
    await page.waitForFunction(() => window.cartPendulum.config().integrator === 'semi-implicit-euler');
    await page.locator('#compare-euler-rk4').click();
    await page.waitForFunction(() => window.cartPendulum.config().integrator === 'seed-euler');
    assert.equal((await page.evaluate(() => window.cartPendulum.teaching.compare())).config.integrator, 'rk4');
    await page.locator('#compare-toggle').click();
    await page.waitForFunction(() => !window.cartPendulum.teaching.compare().on);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().integrator), 'semi-implicit-euler');
    assert.equal(await page.locator('#integrator').inputValue(), 'semi-implicit-euler');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
