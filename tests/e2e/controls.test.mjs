// The controls drive the simulation: every one changes what is plotted, presets set the
// report's values, and a refused value is explained next to its control while the last
// good run stays on screen.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const open = () => openReadyPage(browser());

// A fingerprint of what the three plots show (sample count and weighted sums of x, θ, f),
// computed in the page so the test compares a short string, not 60 000 numbers.
const DIGEST = `(() => {
  const d = window.cartPendulum.plotData();
  const h = (a) => a.reduce((s, v, i) => s + v * ((i % 97) + 1), 0);
  return JSON.stringify([d.t.length, h(d.x), h(d.theta), h(d.f)]);
})()`;

async function digest(page) {
  return page.evaluate(DIGEST);
}

async function waitForNewPlots(page, previous) {
  // A function, not DIGEST's string: a typed value runs after a pause, so this polls, and
  // the page's CSP forbids polling a string (eval). The body is DIGEST's.
  await page.waitForFunction((prev) => {
    const d = window.cartPendulum.plotData();
    const h = (a) => a.reduce((s, v, i) => s + v * ((i % 97) + 1), 0);
    return JSON.stringify([d.t.length, h(d.x), h(d.theta), h(d.f)]) !== prev;
  }, previous);
}

async function selectPreset(page, number) {
  await page.locator('#preset').selectOption(String(number));
  await page.waitForFunction(
    (n) => document.getElementById('preset').value === String(n),
    number,
  );
}

// How each control is changed, as a person would: typed, dragged by keyboard, clicked, chosen.
const CHANGES = [
  ['m1 (slider, arrow key)', async (p) => { await p.locator('#m1').focus(); await p.keyboard.press('ArrowRight'); }],
  ['m2 (typed)', (p) => p.locator('#m2-number').fill('0.8')],
  ['l (typed)', (p) => p.locator('#l-number').fill('0.9')],
  ['g (slider, arrow key)', async (p) => { await p.locator('#g').focus(); await p.keyboard.press('ArrowLeft'); }],
  ['A (typed)', (p) => p.locator('#amplitude-number').fill('3.5')],
  ['ν (typed)', (p) => p.locator('#frequency-number').fill('0.8')],
  ['φ (typed, degrees)', (p) => p.locator('#phase-number').fill('45')],
  ['waveform (radio)', (p) => p.locator('#waveform-cos').check()],
  ['θ₀ (typed, degrees)', (p) => p.locator('#theta0-number').fill('30')],
  ['x₀ (typed)', (p) => p.locator('#x0-number').fill('0.5')],
  ['integrator (select)', (p) => p.locator('#integrator').selectOption('seed-euler')],
  ['Δt (typed)', (p) => p.locator('#dt').fill('0.002')],
  ['duration (typed)', (p) => p.locator('#duration').fill('12')],
];

test('each control re-simulates at once and changes the plotted data', async () => {
  const page = await open();
  try {
    for (const [name, change] of CHANGES) {
      const previous = await digest(page);
      await change(page);
      await waitForNewPlots(page, previous);
      assert.notEqual(await digest(page), previous, name);
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('changed controls reach the config in SI units and show in the readouts', async () => {
  const page = await open();
  try {
    await page.locator('#x0-number').fill('0.5');
    await page.locator('#theta0-number').fill('30');
    await page.locator('#phase-number').fill('90');
    await page.waitForFunction(() => window.cartPendulum.config().phase > 1.5);
    const c = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(c.x0, 0.5);
    assert.ok(Math.abs(c.theta0 - Math.PI / 6) < 1e-15);
    assert.ok(Math.abs(c.phase - Math.PI / 2) < 1e-15);
    // At t = 0 the readouts show the initial state and f = A sin(φ) = 2 N.
    assert.equal(await page.locator('#readout-t').textContent(), '0.000');
    assert.equal(await page.locator('#readout-x').textContent(), '0.500');
    assert.equal(await page.locator('#readout-theta').textContent(), '30.0');
    assert.equal(await page.locator('#readout-f').textContent(), '2.000');
    // The slider follows the typed box.
    assert.equal(await page.locator('#x0').inputValue(), '0.5');
    // Δt and duration set the sample count: 10 s at 2 ms is 5001 rows.
    await page.locator('#dt').fill('0.002');
    await page.locator('#duration').fill('10');
    await page.waitForFunction(() => window.cartPendulum.plotData().t.length === 5001);
  } finally {
    await page.close();
  }
});

// docs/physics.md's table of the report's experiments, as the controls show it.
const PRESETS = {
  1: { m1: '1', m2: '0.3', l: '0.5', g: '9.81', amplitude: '0', theta0: '-60', waveform: 'sin' },
  2: { m1: '1', m2: '0.3', l: '0.5', g: '9.81', amplitude: '2', theta0: '0', waveform: 'sin' },
  3: { m1: '1', m2: '0.3', l: '0.5', g: '9.81', amplitude: '2', theta0: '0', waveform: 'cos' },
  4: { m1: '1', m2: '1', l: '0.5', g: '9.81', amplitude: '2', theta0: '-60', waveform: 'sin' },
};

test('selecting each preset sets every control to the report values and keeps the integrator', async () => {
  const page = await open();
  try {
    const labels = await page.locator('#preset option').allTextContents();
    assert.ok(labels.includes('Experiment 2 · Figure 6 · f = 2 sin πt'), labels.join(' | '));
    await page.locator('#integrator').selectOption('dopri5');
    // Disturb some controls first so the preset visibly resets them.
    await page.locator('#m1-number').fill('3');
    await page.locator('#x0-number').fill('1');
    await page.locator('#dt').fill('0.005');
    for (const [n, want] of Object.entries(PRESETS)) {
      await selectPreset(page, n);
      for (const field of ['m1', 'm2', 'l', 'g', 'amplitude', 'theta0']) {
        assert.equal(await page.locator(`#${field}-number`).inputValue(), want[field], `preset ${n}: ${field}`);
        assert.equal(await page.locator(`#${field}`).inputValue(), want[field], `preset ${n}: ${field} slider`);
      }
      assert.equal(await page.locator('#x0-number').inputValue(), '0');
      assert.equal(await page.locator('#phase-number').inputValue(), '0');
      assert.equal(await page.locator('#dt').inputValue(), '0.001');
      assert.equal(await page.locator('#duration').inputValue(), '20');
      if (want.amplitude !== '0') {
        // 2 sin πt: ν = 0.5 Hz.
        assert.equal(await page.locator('#frequency-number').inputValue(), '0.5');
      }
      assert.equal(await page.locator(`#waveform-${want.waveform}`).isChecked(), true, `preset ${n}: waveform`);
      assert.equal(await page.locator('#integrator').inputValue(), 'dopri5', `preset ${n} keeps the integrator`);
      const c = await page.evaluate(() => window.cartPendulum.config());
      assert.equal(c.integrator, 'dopri5');
      assert.equal(c.duration, 20);
      assert.equal(await page.evaluate(() => window.cartPendulum.plotData().t.length), 20001);
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('sin and cos forcing give different trajectories (experiments 2 and 3)', async () => {
  const page = await open();
  try {
    const sin = await page.evaluate(() => {
      const d = window.cartPendulum.plotData();
      return { f0: d.f[0], xEnd: d.x.at(-1), minXdot: Math.min(...window.cartPendulum.rows().filter((_, i) => i % 5 === 3)) };
    });
    const previous = await digest(page);
    await page.locator('#waveform-cos').check();
    await waitForNewPlots(page, previous);
    const cos = await page.evaluate(() => {
      const d = window.cartPendulum.plotData();
      return { f0: d.f[0], xEnd: d.x.at(-1), minXdot: Math.min(...window.cartPendulum.rows().filter((_, i) => i % 5 === 3)) };
    });
    assert.equal(sin.f0, 0);
    assert.equal(cos.f0, 2);
    assert.notEqual(sin.xEnd, cos.xEnd);
    // The report's lesson: under sin the cart never moves left; under cos it reverses.
    assert.ok(sin.minXdot >= -1e-9, `sin: min ẋ = ${sin.minXdot}`);
    assert.ok(cos.minXdot < -0.01, `cos: min ẋ = ${cos.minXdot}`);
    assert.equal(await page.locator('#preset').inputValue(), '3');
  } finally {
    await page.close();
  }
});

test('a refused typed value shows its message next to its control and keeps the last good run', async () => {
  const page = await open();
  try {
    // Each message names the field and the bound the typed value breaks, in the box's unit
    // (by its symbol alone where the meaning would take a third line at 390 px).
    const cases = [
      ['m1-number', 'm1', '-1', 'm₁ (cart mass): must be more than 0 kg'],
      ['m2-number', 'm2', '', 'm₂ (pendulum mass): enter a number in kg'],
      ['l-number', 'l', '0', 'l (rod length): must be more than 0 m'],
      ['g-number', 'g', '1000', 'g (gravity): must be at most 100 m/s²'],
      ['amplitude-number', 'amplitude', '-3', 'A (force amplitude): must be at least 0 N'],
      ['frequency-number', 'frequency', '500', 'ν: must be at most 100 Hz'],
      ['phase-number', 'phase', '720', 'φ (force phase): must be at most 360°'],
      ['theta0-number', 'theta0', '-1000', 'θ₀ (initial angle): must be at least −360°'],
      ['x0-number', 'x0', '150', 'x₀: must be at most 100 m'],
      ['dt', 'dt', '0', 'Δt: must be at least 0.00001 s'],
      ['duration', 'duration', '-5', 'T (run length): must be more than 0 s'],
    ];
    for (const [id, field, typed, expected] of cases) {
      const plots = await digest(page);
      const config = await page.evaluate(() => JSON.stringify(window.cartPendulum.config()));
      await page.locator(`#${id}`).fill(typed);
      const errorBox = page.locator(`#${field}-error`);
      await page.waitForFunction((f) => document.getElementById(`${f}-error`).textContent !== '', field);
      const message = await errorBox.textContent();
      assert.ok(message.startsWith(`${expected}; the run still uses `), `${id} = "${typed}": ${message}`);
      assert.equal(await errorBox.isVisible(), true);
      assert.equal(await errorBox.getAttribute('aria-live'), 'polite');
      assert.equal(await page.locator(`#${id}`).getAttribute('aria-invalid'), 'true');
      // The previous run is still what is plotted and configured.
      assert.equal(await digest(page), plots, `${id}: plots unchanged`);
      assert.equal(await page.evaluate(() => JSON.stringify(window.cartPendulum.config())), config);
    }
    // A good value clears the message and runs.
    const plots = await digest(page);
    await page.locator('#m1-number').fill('2');
    await waitForNewPlots(page, plots);
    assert.equal(await page.locator('#m1-error').textContent(), '');
    assert.equal(await page.locator('#m1-number').getAttribute('aria-invalid'), null);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().m1), 2);
    // 20 s at 10 µs is 2 000 001 samples, over the core's million: refused and named.
    await page.locator('#dt').fill('0.00001');
    await page.waitForFunction(() => document.getElementById('dt-error').textContent.includes('samples'));
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('a diverging run shows the divergence message and a stable choice hides it again', async () => {
  const page = await open();
  try {
    await page.locator('#integrator').selectOption('seed-euler');
    await page.locator('#l-number').fill('0.01');
    await page.locator('#g-number').fill('100');
    await page.locator('#theta0-number').fill('30');
    await page.locator('#dt').fill('0.1');
    const banner = page.locator('#divergence');
    await page.waitForFunction(() => !document.getElementById('divergence').hidden);
    const text = await banner.textContent();
    assert.match(text, /the report’s Euler integrator diverged at t = [0-9.]+ s; lower Δt \(now 0\.1 s\) or choose Adaptive Dormand–Prince \(adaptive step\)/);
    assert.equal(await banner.isVisible(), true);
    const rows = await page.evaluate(() => window.cartPendulum.rows().length / 5);
    assert.ok(rows > 1 && rows < 201, `the run stopped early at ${rows} rows`);
    await page.locator('#dt').fill('0.001');
    await page.locator('#integrator').selectOption('rk4');
    await page.waitForFunction(() => document.getElementById('divergence').hidden);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
