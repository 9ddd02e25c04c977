// The page as a whole: it loads cleanly, every control is labelled with its unit and
// reachable by keyboard, and the scene canvas is sized for the screen's pixel ratio.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

// Every control the brief names, with the label text a person sees.
const LABELS = {
  m1: 'Cart mass m₁ (kg)',
  m2: 'Pendulum mass m₂ (kg)',
  l: 'Rod length l (m)',
  g: 'Gravity g (m/s²)',
  amplitude: 'Force amplitude A (N)',
  frequency: 'Force frequency ν (Hz)',
  phase: 'Force phase φ (°)',
  theta0: 'Initial angle θ₀ (°)',
  x0: 'Initial position x₀ (m)',
  integrator: 'Integrator',
  preset: 'Preset',
  dt: 'Time step Δt (s)',
  duration: 'Duration T (s)',
};

test('the page loads with no console error, no failed request, and its favicon, wasm and uPlot', async () => {
  const page = await openReadyPage(browser());
  try {
    // One animation frame later the first scene is on screen.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
    assert.deepEqual(page.consoleErrors, []);
    const paths = page.requestedUrls.map((u) => new URL(u).pathname);
    for (const want of [
      '/favicon.svg',
      '/app.js',
      '/style.css',
      '/pkg/cart_pendulum_wasm.js',
      '/pkg/cart_pendulum_wasm_bg.wasm',
      '/vendor/uPlot.esm.js',
      '/vendor/uPlot.min.css',
    ]) {
      assert.ok(paths.includes(want), `${want} was not requested; got ${paths.join(', ')}`);
    }
    assert.ok(paths.every((p) => !p.endsWith('/favicon.ico')), 'the favicon link is not used');
    const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    assert.equal(csp, "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'");
    assert.equal(await page.locator('#load-error').isHidden(), true);
  } finally {
    await page.close();
  }
});

test('the page opens on experiment 2 under RK4 with the report values in the controls', async () => {
  const page = await openReadyPage(browser());
  try {
    assert.equal(await page.locator('#preset').inputValue(), '2');
    assert.equal(
      await page.locator('#preset option:checked').textContent(),
      'Experiment 2 · Figure 6 · f = 2 sin πt',
    );
    assert.equal(await page.locator('#integrator').inputValue(), 'rk4');
    assert.equal(await page.locator('#m2-number').inputValue(), '0.3');
    assert.equal(await page.locator('#waveform-sin').isChecked(), true);
    const rows = await page.evaluate(() => window.cartPendulum.rows().length);
    assert.equal(rows, 20001 * 5);
    const labels = await page.evaluate(() =>
      [...document.querySelectorAll('#integrator option')].map((o) => o.textContent),
    );
    assert.deepEqual(labels, [
      "Report's Euler (faithful)",
      'Semi-implicit Euler',
      'RK4',
      'Adaptive Dormand–Prince',
    ]);
  } finally {
    await page.close();
  }
});

test('every control has a visible label with its unit, and the plots name their axes with units', async () => {
  const page = await openReadyPage(browser());
  try {
    for (const [id, text] of Object.entries(LABELS)) {
      const label = page.locator(`label[for="${id}"]`);
      assert.equal((await label.textContent()).trim(), text, `label of #${id}`);
      assert.equal(await label.isVisible(), true, `label of #${id} is visible`);
    }
    for (const id of ['m1', 'm2', 'l', 'g', 'amplitude', 'frequency', 'phase', 'theta0', 'x0']) {
      // The typed box shares the slider's label.
      const name = await page.locator(`#${id}-number`).getAttribute('aria-labelledby');
      assert.equal(name, `${id}-label`);
    }
    assert.equal((await page.locator('#waveform-label').textContent()).trim(), 'Waveform');
    // uPlot paints axis labels on its canvas: read them from the live plots, and check
    // that each plot is named for screen readers too.
    assert.deepEqual(await page.evaluate(() => window.cartPendulum.axisLabels()), [
      ['Time t (s)', 'Cart position x (m)'],
      ['Time t (s)', 'Angle θ (°)'],
      ['Time t (s)', 'Force f (N)'],
    ]);
    for (const [id, name] of [
      ['plot-x', 'Cart position x (m) against Time t (s)'],
      ['plot-theta', 'Angle θ (°) against Time t (s)'],
      ['plot-f', 'Force f (N) against Time t (s)'],
    ]) {
      assert.equal(await page.locator(`#${id}`).getAttribute('aria-label'), name);
    }
  } finally {
    await page.close();
  }
});

test('Tab reaches every control, and a focused slider moves with the arrow keys', async () => {
  const page = await openReadyPage(browser());
  try {
    const wanted = new Set([
      'preset', 'play', 'reset', 'step', 'speed', 'scrubber',
      'm1', 'm1-number', 'm2', 'm2-number', 'l', 'l-number', 'g', 'g-number',
      'amplitude', 'amplitude-number', 'frequency', 'frequency-number', 'phase', 'phase-number',
      'waveform-sin', 'theta0', 'theta0-number', 'x0', 'x0-number', 'integrator', 'dt', 'duration',
    ]);
    const seen = new Set();
    for (let i = 0; i < 80 && seen.size < wanted.size; i++) {
      await page.keyboard.press('Tab');
      const id = await page.evaluate(() => document.activeElement?.id ?? '');
      if (wanted.has(id)) seen.add(id);
    }
    assert.deepEqual([...wanted].filter((id) => !seen.has(id)), []);

    const before = await page.evaluate(() => window.cartPendulum.config().m1);
    await page.locator('#m1').focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction((m1) => window.cartPendulum.config().m1 !== m1, before);
    assert.equal(await page.locator('#m1-number').inputValue(), '1.05');
    // Arrow keys also flip the waveform radios.
    await page.locator('#waveform-sin').focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.cartPendulum.config().waveform === 'cos');
    assert.equal(await page.locator('#waveform-cos').isChecked(), true);
  } finally {
    await page.close();
  }
});

test('on a 2× screen the scene canvas backing store is its CSS size times devicePixelRatio', async () => {
  const page = await openReadyPage(browser(), '', {
    deviceScaleFactor: 2,
    viewport: { width: 1400, height: 900 },
  });
  try {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
    const size = await page.evaluate(() => {
      const c = document.getElementById('scene');
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight, dpr: devicePixelRatio };
    });
    assert.equal(size.dpr, 2);
    assert.equal(size.w, Math.round(size.cw * 2));
    assert.equal(size.h, Math.round(size.ch * 2));
    // The bob, where the wasm geometry says, is black on the 2× backing store.
    const pixel = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const s = window.cartPendulum.state();
      const [px, py] = window.cartPendulum.simulator
        .scene()
        .bobPixel(c.clientWidth, c.clientHeight, s.x, s.theta);
      return [...c.getContext('2d').getImageData(Math.floor(px * 2), Math.floor(py * 2), 1, 1).data];
    });
    assert.deepEqual(pixel, [0, 0, 0, 255]);
  } finally {
    await page.close();
  }
});
