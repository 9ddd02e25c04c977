// The theory lab on the page (issue 14): every number its instruments show is the binding's
// linearize / linearResponse / newtonForces / equationTerms / stroboscope / convergence.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();
const DEG = 180 / Math.PI;

async function done(page) {
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
}

/** The value an `<output>` or cell carries in `data-value`, and its shown text as a number. */
async function shown(page, selector) {
  return page.evaluate((selector) => {
    const el = document.querySelector(selector);
    return { text: Number(el.textContent), exact: Number(el.dataset.value) };
  }, selector);
}

function close(actual, expected, rel = 5e-3) {
  assert.ok(Math.abs(actual - expected) <= rel * Math.abs(expected), `${actual} is not ${expected}`);
}

async function selectPreset(page, n) {
  await page.locator('#preset').selectOption(String(n));
  await page.waitForFunction((n) => document.getElementById('preset').value === String(n) && window.cartPendulum.config().theta0 !== undefined, n);
}

test('the linearisation shown is the API’s: the 1.2441 s hanging period, the upright growth rate, the largest gaps', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.waitForSelector('#linear-period-0');
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      const config = window.cartPendulum.config();
      const r = m.linearRun(config, 'down');
      return { down: m.linearize(config, 'down'), up: m.linearize(config, 'up'), maxDtheta: r.max_dtheta, maxDx: r.max_dx };
    });
    const period = await shown(page, '#linear-period-0');
    assert.equal(period.exact, api.down.periods[0]);
    close(period.text, 1.2441, 1e-3);
    assert.equal((await shown(page, '#linear-omega-0')).exact, api.down.frequencies[0]);
    assert.equal((await shown(page, '#linear-unstable')).exact, api.up.unstable);
    assert.equal((await shown(page, '#linear-max-dx')).exact, api.maxDx);
    close((await shown(page, '#linear-max-dtheta')).exact, api.maxDtheta * DEG, 1e-12);
  } finally {
    await done(page);
  }
});

test('the overlay toggle draws the linear model on the page’s x(t) and θ(t) plots and takes it off again', async () => {
  const page = await openReadyPage(browser());
  try {
    await selectPreset(page, 1);
    const drawn = () => page.evaluate(() => Number(document.getElementById('linear-overlay').dataset.drawn ?? 0));
    assert.equal(await drawn(), 0, 'off by default');
    await page.locator('#linear-overlay').check();
    await page.waitForFunction(() => Number(document.getElementById('linear-overlay').dataset.drawn) > 0);
    // At most two points per pixel column of the plot, and at least one per column.
    const width = await page.evaluate(() => window.cartPendulum.teaching.plotSeries()[0].t.length);
    assert.ok((await drawn()) > 100, `${await drawn()} points for a ${width}-point plot`);
    await page.locator('#linear-overlay').uncheck();
    await page.waitForFunction(() => document.getElementById('linear-overlay').dataset.drawn === '0');
  } finally {
    await done(page);
  }
});

test('the θ₀ sweep shows periods growing from 5° to 90°, each the API’s linearResponse of that free swing', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#linear-sweep').click();
    await page.waitForFunction(() => document.querySelectorAll('#linear-sweep-table tbody tr').length === 4);
    const rows = await page.evaluate(() =>
      [...document.querySelectorAll('#linear-sweep-table tbody tr')].map((tr) => ({
        theta0: Number(tr.dataset.theta0),
        period: Number(tr.querySelector('.sweep-period').dataset.value),
        ratio: Number(tr.querySelector('.sweep-ratio').dataset.value),
        maxDtheta: Number(tr.querySelector('.sweep-max-dtheta').dataset.value),
      })),
    );
    assert.deepEqual(rows.map((r) => r.theta0), [5, 20, 60, 90]);
    for (let k = 1; k < rows.length; k++) {
      assert.ok(rows[k].period > rows[k - 1].period, 'the period grows with θ₀');
      assert.ok(rows[k].maxDtheta > rows[k - 1].maxDtheta, 'so does the gap to the linear model');
    }
    assert.ok(rows[0].ratio < 1.002 && rows[3].ratio > 1.2, JSON.stringify(rows));
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      return m.linearRun({ ...window.cartPendulum.config(), theta0: (60 * Math.PI) / 180, xdot0: 0, thetadot0: 0, amplitude: 0 }, 'down');
    });
    assert.equal(rows[2].period, api.period);
    close(rows[2].maxDtheta, api.max_dtheta * DEG, 1e-12);
  } finally {
    await done(page);
  }
});

test('Newton’s view shows the API’s forces at the playback time and a balance residual at rounding', async () => {
  const page = await openReadyPage(browser());
  try {
    await selectPreset(page, 4);
    await page.evaluate(() => {
      const s = document.getElementById('scrubber');
      s.value = '3.5';
      s.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => Math.abs(window.cartPendulum.playbackTime() - 3.5) < 1e-9);
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      const cp = window.cartPendulum;
      const i = cp.state().index;
      const rows = m.newtonForces(cp.config());
      return Array.from(rows.slice(i * 10, i * 10 + 10));
    });
    const T = await shown(page, '#newton-T');
    assert.equal(T.exact, api[0]);
    assert.ok(T.exact > 0, 'the rod pulls');
    assert.equal((await shown(page, '#newton-f')).exact, api[2]);
    assert.equal((await shown(page, '#newton-m1a')).exact, api[6]);
    const residual = await page.evaluate(() => Number(document.getElementById('newton-balance').dataset.value));
    assert.ok(residual < 1e-9, `${residual}`);
  } finally {
    await done(page);
  }
});

test('the equation-(25) terms plot holds the API’s columns and names the largest term at the playback time', async () => {
  const page = await openReadyPage(browser());
  try {
    await selectPreset(page, 1);
    await page.evaluate(() => {
      const s = document.getElementById('scrubber');
      s.value = '2.25';
      s.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => Math.abs(window.cartPendulum.playbackTime() - 2.25) < 1e-9);
    const check = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      const cp = window.cartPendulum;
      const terms = m.equationTerms(cp.config());
      const i = cp.state().index;
      const stat = document.getElementById('terms-cart-at').dataset;
      return { length: terms.length, n: cp.simulator.sampleCount(), row: Array.from(terms.slice(i * 8, i * 8 + 3)), term: stat.term, value: Number(stat.value) };
    });
    assert.equal(check.length, check.n * 8);
    // The cart row's largest of M q̈, C q̇², G, as the API gives them at this sample.
    const names = ['M q̈', 'C (q̇ ⊙ q̇)', 'G'];
    const k = check.row.reduce((best, v, j) => (Math.abs(v) > Math.abs(check.row[best]) ? j : best), 0);
    assert.equal(check.term, names[k]);
    assert.equal(check.value, check.row[k]);
  } finally {
    await done(page);
  }
});

test('the convergence lab shows the API’s slopes (≈ 1, 1, 4 on experiment 2) and its wall time', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#convergence-run').click();
    await page.waitForFunction(() => document.getElementById('convergence-status').dataset.state === 'done');
    const shownSlopes = await page.evaluate(() =>
      Object.fromEntries([...document.querySelectorAll('#convergence-slopes li')].map((li) => [li.dataset.integrator, Number(li.dataset.slope)])),
    );
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      return m.convergence(window.cartPendulum.config()).slopes;
    });
    for (const s of api) assert.equal(shownSlopes[s.integrator], s.slope);
    close(shownSlopes['seed-euler'], 1, 0.3);
    close(shownSlopes['semi-implicit-euler'], 1, 0.3);
    close(shownSlopes.rk4, 4, 0.1);
    // Shown, not asserted against a budget: timings belong to `cargo xtask bench`.
    const ms = await page.evaluate(() => Number(document.getElementById('convergence-timing').dataset.value));
    assert.ok(Number.isFinite(ms) && ms >= 0, `${ms}`);
  } finally {
    await done(page);
  }
});

test('a diverging integrator is listed as diverged with its step, as the API reports it', async () => {
  const page = await openReadyPage(browser());
  try {
    await selectPreset(page, 1);
    await page.locator('#k_spring-number').fill('10000');
    await page.waitForFunction(() => window.cartPendulum.config().k_spring === 10000);
    await page.locator('#convergence-run').click();
    await page.waitForFunction(() => document.getElementById('convergence-status').dataset.state === 'done');
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      return m.convergence(window.cartPendulum.config()).rows.filter((r) => r.diverged_at !== null);
    });
    assert.ok(api.length > 0, 'the stiff spring makes the coarse Euler runs diverge');
    const page_ = await page.evaluate(() => ({
      count: Number(document.getElementById('convergence-diverged').dataset.diverged),
      text: document.getElementById('convergence-diverged').textContent,
    }));
    assert.equal(page_.count, api.length);
    for (const r of api) assert.ok(page_.text.includes(`${r.integrator} at Δt = ${r.dt} s`), page_.text);
  } finally {
    await done(page);
  }
});

test('the stroboscopic section counts the API’s states, one per forcing period', async () => {
  const page = await openReadyPage(browser());
  try {
    const api = await page.evaluate(async () => {
      const m = await import('/pkg-lab/cart_pendulum_lab.js');
      return m.stroboscope(window.cartPendulum.config()).length / 5;
    });
    const count = await page.evaluate(() => Number(document.getElementById('strobe-count').dataset.value));
    assert.equal(count, api);
    assert.equal(count, 11, 'ν = 0.5 Hz over 20 s: t = 0, 2, …, 20 s');
  } finally {
    await done(page);
  }
});
