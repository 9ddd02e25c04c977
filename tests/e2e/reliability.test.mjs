// Reliability and security in the served page: bad input never kills the wasm instance,
// the CSP really blocks inline code, no request leaves the origin, URL text is never
// parsed as HTML, and a tab that comes back from the background does not fast-forward.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openPage, BASE_URL } from './support/browser.mjs';

const browser = sharedBrowser();

async function open(path = '', init) {
  const context = await browser().newContext();
  if (init) await context.addInitScript(init);
  const page = await openPage(context, path);
  await page.waitForFunction(() => window.cartPendulum?.ready === true);
  return { page, close: () => context.close() };
}

test('after every kind of rejected input the same module and Simulator keep working', async () => {
  const { page, close } = await open();
  try {
    const outcome = await page.evaluate(async () => {
      // The page's own module instance: ES modules are cached, so this is the same wasm.
      const { Simulator } = await import('./pkg/cart_pendulum_wasm.js');
      const sim = new Simulator({ integrator: 'seed-euler' });
      const reference = sim.run(20);
      const badConfigs = [
        { m1: -1 }, { m2: 0 }, { l: NaN }, { g: Infinity }, { b_cart: -1 }, { b_pivot: '1' },
        { amplitude: 1e9 }, { frequency: -1 }, { phase: 100 }, { waveform: 'square' },
        { x0: 1e6 }, { theta0: {} }, { xdot0: [] }, { thetadot0: 1e9 }, { dt: 0 }, { dt: 1 },
        { duration: 1e9 }, { integrator: 'euler' }, { integrator: 3 }, { bogus: 1 },
        { dt: 1e-5, duration: 600 }, 'not an object', 42, [1, 2],
      ];
      const messages = [];
      for (const bad of badConfigs) {
        try {
          new Simulator(bad);
          messages.push(null);
        } catch (error) {
          messages.push(error instanceof Error ? error.message : `not an Error: ${error}`);
        }
      }
      const badDurations = [-1, 0, NaN, Infinity, 1e9, 'x', null];
      for (const d of badDurations) {
        try {
          sim.run(d);
        } catch (error) {
          messages.push(error instanceof Error ? error.message : `not an Error: ${error}`);
        }
      }
      // The same Simulator, after all that, gives the same run to the bit.
      const again = sim.run(20);
      const same = again.length === reference.length && again.every((v, i) => Object.is(v, reference[i]));
      return { messages, same, rows: again.length / 5 };
    });
    assert.equal(outcome.same, true);
    assert.equal(outcome.rows, 20001);
    for (const message of outcome.messages.slice(0, 24)) {
      assert.ok(message && !message.startsWith('not an Error'), `rejected with a real Error: ${message}`);
      assert.doesNotMatch(message, /unreachable|RuntimeError|panicked/);
    }
    // null duration means "the config's", so it runs; the others are refused by name.
    assert.ok(outcome.messages.slice(24).every((m) => m.includes('duration')), outcome.messages.slice(24).join('\n'));
    // The page itself is still alive and re-simulates.
    await page.locator('#m2-number').fill('0.7');
    await page.waitForFunction(() => window.cartPendulum.config().m2 === 0.7);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await close();
  }
});

test('the content security policy blocks inline script and inline style in the page', async () => {
  const { page, close } = await open();
  try {
    const result = await page.evaluate(async () => {
      const violations = [];
      document.addEventListener('securitypolicyviolation', (e) => violations.push(e.violatedDirective));
      const script = document.createElement('script');
      script.textContent = 'window.__inlineRan = true;';
      document.body.append(script);
      const probe = document.createElement('p');
      probe.setAttribute('style', 'color: rgb(255, 0, 0)');
      probe.textContent = 'probe';
      document.body.append(probe);
      const color = getComputedStyle(probe).color;
      await new Promise((resolve) => setTimeout(resolve, 0));
      probe.remove();
      script.remove();
      return { ran: window.__inlineRan === true, color, violations };
    });
    assert.equal(result.ran, false, 'inline script must not run');
    assert.notEqual(result.color, 'rgb(255, 0, 0)', 'inline style must not apply');
    assert.ok(result.violations.some((d) => d.startsWith('script-src')), result.violations.join());
    const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    assert.equal(meta, "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'");
    assert.equal(
      page.mainResponse.headers()['content-security-policy'],
      "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'",
    );
  } finally {
    await close();
  }
});

test('no request leaves the page origin while loading, playing and changing controls', async () => {
  const { page, close } = await open();
  try {
    await page.locator('#play').click();
    await page.waitForFunction(() => window.cartPendulum.playbackTime() > 0.2);
    await page.locator('#play').click();
    await page.locator('#preset').selectOption('3');
    await page.locator('#integrator').selectOption('dopri5');
    await page.locator('#m2-number').fill('1');
    await page.waitForFunction(() => window.cartPendulum.config().m2 === 1);
    const origin = new URL(BASE_URL).origin;
    const foreign = page.requestedUrls.filter((u) => new URL(u).origin !== origin);
    assert.deepEqual(foreign, []);
    assert.ok(page.requestedUrls.some((u) => u.endsWith('.wasm')));
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await close();
  }
});

test('markup in the URL is shown as text, never parsed as HTML', async () => {
  const payload = '<img src=x onerror="window.__pwned=1"><b id=injected>x</b>';
  const query = `?m2=${encodeURIComponent(payload)}&${encodeURIComponent(payload)}=1&integrator=${encodeURIComponent(payload)}`;
  const { page, close } = await open(query);
  try {
    assert.equal(await page.locator('#injected').count(), 0);
    assert.equal(await page.evaluate(() => window.__pwned), undefined);
    assert.equal(await page.locator('img').count(), 0);
    // The page still runs on defaults for the refused fields.
    assert.equal(await page.evaluate(() => window.cartPendulum.config().m2), 0.3);
    const texts = await page.locator('body').innerText();
    assert.ok(texts.includes('<img') || texts.includes('m2'), 'the refused field is named on the page');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await close();
  }
});

// Shifts every requestAnimationFrame timestamp by `window.__rafSkewMs`, so a test can make
// the next frame arrive "a minute later", as when a hidden tab becomes visible again.
const SKEWED_RAF = () => {
  window.__rafSkewMs = 0;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => raf((ts) => callback(ts + window.__rafSkewMs));
};

test('a tab that comes back after a minute does not fast-forward the playback', async () => {
  const { page, close } = await open('', SKEWED_RAF);
  try {
    await page.locator('#play').click();
    await page.waitForFunction(() => window.cartPendulum.playbackTime() > 0.5);
    const before = await page.evaluate(() => {
      window.__rafSkewMs += 60_000;
      return window.cartPendulum.playbackTime();
    });
    // Two more frames: the first sees the minute-long gap, the second a normal one.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const after = await page.evaluate(() => window.cartPendulum.playbackTime());
    await page.locator('#play').click();
    assert.ok(after > before, 'playback continues');
    // Clamped to 0.1 s of wall time per frame at 1×: a few frames add well under a second.
    assert.ok(after - before < 0.5, `jumped ${after - before} s`);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await close();
  }
});
