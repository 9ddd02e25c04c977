// The teaching instruments (issue 4): every number the page shows is the binding's, the
// report's lessons come out as measured (energy drift, reversal counts), compare mode
// overlays two runs, and drag-to-set works by pointer and by keyboard.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const open = () => openReadyPage(browser());

async function done(page) {
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
}

async function selectPreset(page, n) {
  await page.locator('#preset').selectOption(String(n));
  await page.waitForFunction((n) => window.cartPendulum.config().theta0 !== undefined && document.getElementById('preset').value === String(n), n);
}

async function selectIntegrator(page, name) {
  await page.locator('#integrator').selectOption(name);
  await page.waitForFunction((name) => window.cartPendulum.config().integrator === name, name);
}

/** Moves playback to `t` (s) through the scrubber, as a person would. */
async function seek(page, t) {
  await page.evaluate((t) => {
    const s = document.getElementById('scrubber');
    s.value = String(t);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, t);
  await page.waitForFunction((t) => Math.abs(window.cartPendulum.playbackTime() - t) < 1e-9, t);
}

/** `Number(text)` of an element, and its exact value (data-value). */
async function shown(page, id) {
  return page.evaluate((id) => {
    const el = document.getElementById(id);
    return { text: Number(el.textContent), exact: Number(el.dataset.value) };
  }, id);
}

function close(actual, expected, rel = 5e-3, abs = 1e-12) {
  assert.ok(
    Math.abs(actual - expected) <= Math.max(abs, rel * Math.abs(expected)),
    `${actual} is not ${expected}`,
  );
}

test('energy readouts, bars and plot show the API energies at the playback time, on all four presets', async () => {
  const page = await open();
  try {
    for (const n of [1, 2, 3, 4]) {
      await selectPreset(page, n);
      await seek(page, 7.25);
      const api = await page.evaluate(() => {
        const cp = window.cartPendulum;
        const i = cp.state().index;
        const e = cp.simulator.energies();
        return { i, row: Array.from(e.slice(i * 6, i * 6 + 6)), n: e.length / 6 };
      });
      assert.equal(api.n, 20001);
      assert.equal(api.i, 7250);
      const [k, u, e, p, wf, wd] = api.row;
      for (const [id, want] of [
        ['energy-k-a', k],
        ['energy-u-a', u],
        ['energy-e-a', e],
        ['energy-wf-a', wf],
        ['energy-wd-a', wd],
        ['energy-bal-a', e - wf + wd],
        ['momentum-a', p],
      ]) {
        const got = await shown(page, id);
        // `+ 0` turns −0 (G's k_spring·x with no spring and x < 0) into the 0 a page shows.
        assert.equal(got.exact, want + 0, `${id} on preset ${n}`);
        close(got.text, want);
      }
      // The bar for E is as long, relative to its track, as E is relative to the run's largest energy.
      const bar = await page.evaluate(() => {
        const e = window.cartPendulum.simulator.energies();
        // The bars share one scale: the largest |K|, |U|, |E|, |W_f|, |W_d| of the run.
        let scale = 0;
        for (let j = 0; j < e.length; j += 6) {
          for (const c of [0, 1, 2, 4, 5]) scale = Math.max(scale, Math.abs(e[j + c]));
        }
        return { width: parseFloat(document.getElementById('energy-e-a-bar').style.width), scale };
      });
      // style.width keeps four decimals of the percentage.
      close(bar.width, (100 * Math.abs(e)) / bar.scale, 0, 1e-3);
      // The energy plot draws the API's E: every plotted point is a sample's E, the run's
      // first, last, smallest and largest E among them; W_f is shown exactly when the force is on.
      const plot = await page.evaluate(() => {
        const cp = window.cartPendulum;
        const u = cp.teaching.instrumentPlots().energy;
        const e = cp.simulator.energies();
        const dt = cp.config().dt;
        const api = (i) => e[i * 6 + 2];
        let mismatches = 0;
        for (let j = 0; j < u.data[0].length; j++) {
          if (u.data[3][j] !== api(Math.round(u.data[0][j] / dt))) mismatches += 1;
        }
        const all = Array.from({ length: e.length / 6 }, (_, i) => api(i));
        const plotted = Array.from(u.data[3]);
        return {
          mismatches,
          len: u.data[0].length,
          ends: [u.data[0][0], u.data[0][u.data[0].length - 1]],
          extremes: [Math.min(...plotted) === Math.min(...all), Math.max(...plotted) === Math.max(...all)],
          shown: u.series.map((s) => s.show),
        };
      });
      assert.equal(plot.mismatches, 0);
      assert.ok(plot.len > 200 && plot.len <= 20001, `${plot.len} points`);
      assert.deepEqual(plot.ends, [0, 20]);
      assert.deepEqual(plot.extremes, [true, true]);
      assert.equal(plot.shown[4], n !== 1, 'W_f series shown only with forcing');
    }
  } finally {
    await done(page);
  }
});

test('the integrator-error figure: report’s Euler gains ~20 % on experiment 1, RK4 ~1e-11 and is the reference', async () => {
  const page = await open();
  try {
    await selectPreset(page, 1);
    await selectIntegrator(page, 'seed-euler');
    await page.waitForFunction(() => /seed-euler/.test(document.getElementById('drift-a').textContent));
    const euler = await page.evaluate(() => {
      const d = document.getElementById('drift-a');
      const v = document.getElementById('deviation-a');
      const e = window.cartPendulum.simulator.energies();
      const api = ((e[e.length - 6 + 2] - e[2]) / e[2]) * 100;
      // The largest deviation, recomputed here from an RK4 run made directly with the API.
      const ref = new window.cartPendulum.simulator.constructor({ ...window.cartPendulum.config(), integrator: 'rk4' });
      const r = ref.run();
      ref.free();
      const rows = window.cartPendulum.rows();
      let dx = 0;
      for (let i = 0; i < rows.length / 5; i++) dx = Math.max(dx, Math.abs(rows[i * 5 + 1] - r[i * 5 + 1]));
      const plot = window.cartPendulum.teaching.instrumentPlots().drift;
      return { text: d.textContent, end: Number(d.dataset.end), api, dx, shownDx: Number(v.dataset.dx), dev: v.textContent, last: plot.data[1][plot.data[1].length - 1] };
    });
    assert.ok(euler.end > 15 && euler.end < 25, `Euler drift ${euler.end} %`);
    close(euler.end, euler.api, 1e-12);
    assert.equal(euler.last, euler.end, 'the figure ends where the readout says');
    assert.match(euler.text, new RegExp(`\\+${euler.end.toPrecision(4)} %`));
    assert.equal(euler.shownDx, euler.dx);
    assert.match(euler.dev, /largest deviation from an RK4 run/);

    await selectIntegrator(page, 'rk4');
    await page.waitForFunction(() => /rk4\./.test(document.getElementById('drift-a').textContent));
    const rk4 = await page.evaluate(() => ({
      end: Number(document.getElementById('drift-a').dataset.end),
      dev: document.getElementById('deviation-a').textContent,
    }));
    assert.ok(Math.abs(rk4.end) < 1e-8, `RK4 drift ${rk4.end} % (relative ${rk4.end / 100})`);
    assert.match(rk4.dev, /RK4 is the reference/);
  } finally {
    await done(page);
  }
});

test('direction reversals: experiment 2 gives 0 under RK4 and 3 under the report’s Euler, experiment 3 gives 19 under both', async () => {
  const page = await open();
  try {
    for (const [n, integrator, want] of [
      [2, 'rk4', 0],
      [2, 'seed-euler', 3],
      [3, 'rk4', 19],
      [3, 'seed-euler', 19],
    ]) {
      await selectPreset(page, n);
      await selectIntegrator(page, integrator);
      const got = await page.evaluate(() => ({
        text: document.getElementById('reversals-a').textContent,
        api: Array.from(window.cartPendulum.simulator.reversals()),
        markers: window.cartPendulum.teaching.markers().a,
        rows: null,
      }));
      assert.equal(got.text, String(want), `experiment ${n} under ${integrator}`);
      assert.equal(got.api.length, want);
      // One marker per reversal on the x(t) plot, at its time and the cart's position then.
      assert.equal(got.markers.length, 2 * want);
      assert.deepEqual(got.markers.filter((_, i) => i % 2 === 0), got.api);
    }
    // Experiment 2 under RK4: the slowest moment is ẋ ≈ 9e-4 m/s near t ≈ 10.01 s, never a reversal.
    await selectPreset(page, 2);
    await selectIntegrator(page, 'rk4');
    const slowest = await page.evaluate(() => {
      const r = window.cartPendulum.rows();
      let best = [Infinity, 0];
      // After the start from rest (t > 1 s).
      for (let i = 1000; i < r.length / 5; i++) if (r[i * 5 + 3] < best[0]) best = [r[i * 5 + 3], r[i * 5]];
      return best;
    });
    assert.ok(slowest[0] > 0 && slowest[0] < 2e-3, `slowest ẋ ${slowest[0]}`);
    assert.ok(Math.abs(slowest[1] - 10.01) < 0.05, `at t = ${slowest[1]}`);
  } finally {
    await done(page);
  }
});

test('compare mode: “sin vs cos” overlays two different runs with a legend, B readouts, ghost and reversal counts', async () => {
  const page = await open();
  try {
    await page.locator('#compare-sin-cos').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().config?.waveform === 'cos');
    const c = await page.evaluate(() => window.cartPendulum.teaching.compare());
    assert.equal(c.on, true);
    assert.deepEqual(c.overrides, { waveform: 'cos' });
    assert.equal((await page.evaluate(() => window.cartPendulum.config())).waveform, 'sin');
    assert.equal(await page.locator('#compare-legend').isVisible(), true);
    assert.equal(await page.locator('#readouts-b').isVisible(), true);
    assert.match(await page.locator('#compare-diff').textContent(), /waveform = cos/);
    // Both runs on each of the x, θ and f plots, and they differ.
    const series = await page.evaluate(() => window.cartPendulum.teaching.plotSeries());
    for (const s of series) {
      assert.deepEqual(s.shown, [true, true, true]);
      assert.ok(s.a.length > 200 && s.a.length === s.b.length && s.t.length === s.a.length);
      assert.deepEqual([s.t[0], s.t[s.t.length - 1]], [0, 20]);
      assert.notDeepEqual(s.a, s.b);
    }
    const rowsB = await page.evaluate(() => window.cartPendulum.teaching.rowsB());
    const xs = series[0];
    const offB = xs.t.filter((t, j) => xs.b[j] !== rowsB[Math.round(t / 0.001) * 5 + 1]).length;
    assert.equal(offB, 0, 'B on the x plot is run B at every plotted time');
    // The report's experiments 2 and 3 side by side: 0 and 19 reversals.
    assert.equal(await page.locator('#reversals-a').textContent(), '0');
    assert.equal(await page.locator('#reversals-b').textContent(), '19');
    // Energy, error and phase plots carry B too.
    const instr = await page.evaluate(() => {
      const p = window.cartPendulum.teaching.instrumentPlots();
      return { energyB: p.energy.series[7].show, driftB: p.drift.series[2].show, phaseB: p.phaseTheta.series[2].show };
    });
    assert.deepEqual(instr, { energyB: true, driftB: true, phaseB: true });
    // The readouts show B's numbers at the playback time.
    await seek(page, 3);
    const b = await page.evaluate(() => {
      const r = window.cartPendulum.teaching.rowsB();
      return { x: r[3000 * 5 + 1], shown: Number(document.getElementById('readout-b-x').textContent) };
    });
    close(b.shown, b.x, 0, 6e-4);
    // The ghost: B's purple pixels are in the scene.
    const purple = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 0x9c) < 30 && d[i + 1] < 110 && Math.abs(d[i + 2] - 0xb5) < 30) n++;
      return n;
    });
    assert.ok(purple > 50, `ghost pixels ${purple}`);
  } finally {
    await done(page);
  }
});

test('compare mode: the other one-click comparisons, and the controls editing run B', async () => {
  const page = await open();
  try {
    await page.locator('#compare-m2').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().config?.m2 === 1);
    const a = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(a.m2, 0.3);
    assert.ok(Math.abs(a.theta0 + Math.PI / 3) < 1e-15);
    assert.equal(a.waveform, 'sin');

    await page.locator('#compare-euler-rk4').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().config?.integrator === 'rk4' && window.cartPendulum.config().integrator === 'seed-euler');
    assert.match(await page.locator('#deviation-b').textContent(), /RK4 is the reference/);
    assert.match(await page.locator('#deviation-a').textContent(), /largest deviation/);

    // Stop, then start a fresh B: a copy of A, and the controls now edit B.
    await page.locator('#compare-toggle').click();
    await page.waitForFunction(() => !window.cartPendulum.teaching.compare().on);
    assert.equal(await page.locator('#readouts-b').isHidden(), true);
    await page.locator('#compare-toggle').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().editing === 'B');
    assert.equal(await page.locator('#edit-b').isChecked(), true);
    await page.locator('#m2-number').fill('0.8');
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().config?.m2 === 0.8);
    assert.equal((await page.evaluate(() => window.cartPendulum.config())).m2, 0.3, 'A is unchanged');
    // A change to A carries over to B, which keeps its own m₂.
    await page.locator('#edit-a').check();
    assert.equal(await page.locator('#m2-number').inputValue(), '0.3');
    await page.locator('#l-number').fill('0.7');
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().config?.l === 0.7);
    assert.equal((await page.evaluate(() => window.cartPendulum.teaching.compare().config)).m2, 0.8);
  } finally {
    await done(page);
  }
});

test('equation (25) readout matches dynamicsAt at the playback time, with a residual of ~0', async () => {
  const page = await open();
  try {
    for (const n of [1, 2, 3, 4]) {
      await selectPreset(page, n);
      await seek(page, 4.321);
      const d = await page.evaluate(() => Array.from(window.cartPendulum.simulator.dynamicsAt(4321)));
      assert.equal(d.length, 16);
      const ids = [
        ...[0, 1, 2, 3].map((k) => [`dyn-m-${k}`, d[k]]),
        ...[0, 1, 2, 3].map((k) => [`dyn-c-${k}`, d[4 + k]]),
        ['dyn-g-0', d[8]],
        ['dyn-g-1', d[9]],
        ['dyn-qdd-0', d[10]],
        ['dyn-qdd-1', d[11]],
        ['dyn-tau-0', d[12]],
        ['dyn-tau-1', d[13]],
        ['dyn-res-0', d[14]],
        ['dyn-res-1', d[15]],
      ];
      for (const [id, want] of ids) {
        const got = await shown(page, id);
        // `+ 0` turns −0 (G's k_spring·x with no spring and x < 0) into the 0 a page shows.
        assert.equal(got.exact, want + 0, `${id} on preset ${n}`);
        close(got.text, want);
      }
      assert.ok(Math.abs(d[14]) < 1e-12 && Math.abs(d[15]) < 1e-12, `residual ${d.slice(14)}`);
      const s = await page.evaluate(() => window.cartPendulum.state());
      const qd2 = await shown(page, 'dyn-qd2-0');
      assert.equal(qd2.exact, s.xdot * s.xdot);
    }
  } finally {
    await done(page);
  }
});

test('phase portraits hold the whole run and their dot follows playback', async () => {
  const page = await open();
  try {
    for (const n of [1, 2, 3, 4]) {
      await selectPreset(page, n);
      await seek(page, 2.5);
      const at = await page.evaluate(() => {
        const p = window.cartPendulum.teaching.instrumentPlots();
        const s = window.cartPendulum.state();
        const deg = 180 / Math.PI;
        const dot = document.querySelector('#plot-phase-theta .phase-dot');
        const m = /translate\(([-\d.e]+)px, ([-\d.e]+)px\)/.exec(dot.style.transform);
        return {
          len: p.phaseTheta.data[1][0].length,
          xlen: p.phaseX.data[1][0].length,
          want: [p.phaseTheta.valToPos(s.theta * deg, 'x'), p.phaseTheta.valToPos(s.thetadot * deg, 'y')],
          got: [Number(m[1]), Number(m[2])],
          hidden: dot.hidden,
        };
      });
      // Thinned to a few thousand points of the whole run, first and last included.
      assert.ok(at.len >= 2000 && at.len <= 20001, `${at.len} points`);
      assert.ok(at.xlen >= 2000 && at.xlen <= 20001, `${at.xlen} points`);
      assert.equal(at.hidden, false);
      // style.transform keeps a few decimals of the pixel position.
      close(at.got[0], at.want[0], 0, 1e-3);
      close(at.got[1], at.want[1], 0, 1e-3);
    }
    const before = await page.evaluate(() => document.querySelector('#plot-phase-x .phase-dot').style.transform);
    await seek(page, 9);
    const after = await page.evaluate(() => document.querySelector('#plot-phase-x .phase-dot').style.transform);
    assert.notEqual(before, after);
  } finally {
    await done(page);
  }
});

test('drag the bob to set θ₀ and the cart to set x₀; the arrow keys on the scene do the same', async () => {
  const page = await open();
  try {
    await selectPreset(page, 2);
    await page.locator('#scene').scrollIntoViewIfNeeded();
    const box = await page.locator('#scene').boundingBox();
    const { bob, pivot } = await page.evaluate(() => window.cartPendulum.teaching.figurePixels());
    const before = await page.evaluate(() => window.cartPendulum.plotData().theta[5000]);
    // Drag the bob down and to the right of the hinge, at 45° from the vertical: θ₀ = 45°.
    await page.mouse.move(box.x + bob[0], box.y + bob[1]);
    await page.mouse.down();
    await page.mouse.move(box.x + pivot[0] + 40, box.y + pivot[1] + 40, { steps: 4 });
    await page.waitForFunction(() => Math.abs(window.cartPendulum.config().theta0 - Math.PI / 4) < 1e-12);
    // The plots follow while the button is still down.
    const during = await page.evaluate(() => window.cartPendulum.plotData().theta[5000]);
    assert.notEqual(during, before);
    await page.mouse.up();
    assert.equal(await page.locator('#theta0-number').inputValue(), '45');

    // The cart: drag it right by 50 px.
    const p2 = await page.evaluate(() => window.cartPendulum.teaching.figurePixels());
    const scale = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const s = window.cartPendulum.simulator.scene();
      const k = s.pixelsPerMetre(c.clientWidth, c.clientHeight);
      s.free();
      return k;
    });
    await page.mouse.move(box.x + p2.pivot[0], box.y + p2.pivot[1]);
    await page.mouse.down();
    await page.mouse.move(box.x + p2.pivot[0] + 50, box.y + p2.pivot[1], { steps: 5 });
    await page.mouse.up();
    const x0 = await page.evaluate(() => window.cartPendulum.config().x0);
    close(x0, Math.round((50 / scale) * 100) / 100, 1e-9, 0.011);
    assert.ok(x0 > 0);

    // Keyboard: focus the scene; → adds 1° to θ₀, Shift + → adds 0.05 m to x₀.
    await page.locator('#scene').focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => Math.abs(window.cartPendulum.config().theta0 - (46 * Math.PI) / 180) < 1e-12);
    await page.keyboard.press('Shift+ArrowRight');
    await page.waitForFunction((x0) => Math.abs(window.cartPendulum.config().x0 - (x0 + 0.05)) < 1e-9, x0);
    assert.equal(await page.locator('#theta0-number').inputValue(), '46');
    assert.match(await page.locator('#drag-hint').textContent(), /Shift \+ ← → move x₀/);
  } finally {
    await done(page);
  }
});

test('a finger on a touch screen drags the bob to set θ₀ as the mouse does', async () => {
  const context = await browser().newContext({ hasTouch: true, isMobile: false, viewport: { width: 1400, height: 1000 } });
  const page = await openReadyPage(context);
  try {
    await selectPreset(page, 2);
    await page.locator('#scene').scrollIntoViewIfNeeded();
    const box = await page.locator('#scene').boundingBox();
    const { bob, pivot } = await page.evaluate(() => window.cartPendulum.teaching.figurePixels());
    // Real touch input (touchstart/move/end), which Chromium turns into touch pointer events.
    const cdp = await context.newCDPSession(page);
    const touch = (type, x, y) =>
      cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x: box.x + x, y: box.y + y }] });
    await touch('touchStart', bob[0], bob[1]);
    // Down and to the left of the hinge at 45° from the vertical: θ₀ = −45°.
    const target = [pivot[0] - 40, pivot[1] + 40];
    for (let k = 1; k <= 4; k++) {
      await touch('touchMove', bob[0] + ((target[0] - bob[0]) * k) / 4, bob[1] + ((target[1] - bob[1]) * k) / 4);
    }
    await page.waitForFunction(() => Math.abs(window.cartPendulum.config().theta0 + Math.PI / 4) < 1e-12);
    await touch('touchEnd', 0, 0);
    assert.equal(await page.locator('#theta0-number').inputValue(), '-45');
    // The page did not scroll or zoom under the finger: the scene is where it was.
    const after = await page.locator('#scene').boundingBox();
    assert.deepEqual([after.x, after.y], [box.x, box.y]);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await context.close();
  }
});

test('"Follow the cart" keeps the cart centred in a zoomed view, and drag-to-set maps in it', async () => {
  const page = await open();
  try {
    await selectPreset(page, 2);
    await seek(page, 20);
    const measure = () =>
      page.evaluate(() => {
        const c = document.getElementById('scene');
        const { bob, pivot } = window.cartPendulum.teaching.figurePixels();
        return { w: c.clientWidth, bob, pivot };
      });
    // The report's framing spans the whole 10 m run: at t = 20 s the cart is at the far right.
    const report = await measure();
    assert.ok(report.pivot[0] > 0.8 * report.w, `report framing: pivot at ${report.pivot[0]} of ${report.w}`);
    await page.locator('#follow-cart').check();
    await page.waitForFunction(() => {
      const c = document.getElementById('scene');
      return Math.abs(window.cartPendulum.teaching.figurePixels().pivot[0] - c.clientWidth / 2) < 1;
    });
    const followed = await measure();
    // Zoomed: the rod, hinge to bob, is many times longer on screen.
    const rod = (m) => Math.hypot(m.bob[0] - m.pivot[0], m.bob[1] - m.pivot[1]);
    assert.ok(rod(followed) > 4 * rod(report), `rod ${rod(followed)} px vs ${rod(report)} px`);
    // Still centred while playing from another time.
    await seek(page, 7);
    const later = await measure();
    close(later.pivot[0], later.w / 2, 0, 1);
    // Drag-to-set maps in the zoomed view too: at t = 0, drag the bob to 45° below the hinge.
    await seek(page, 0);
    await page.locator('#scene').scrollIntoViewIfNeeded();
    const box = await page.locator('#scene').boundingBox();
    const start = await measure();
    await page.mouse.move(box.x + start.bob[0], box.y + start.bob[1]);
    await page.mouse.down();
    await page.mouse.move(box.x + start.pivot[0] + 60, box.y + start.pivot[1] + 60, { steps: 4 });
    await page.waitForFunction(() => Math.abs(window.cartPendulum.config().theta0 - Math.PI / 4) < 1e-12);
    await page.mouse.up();
    assert.equal(await page.locator('#theta0-number').inputValue(), '45');
    await page.locator('#follow-cart').uncheck();
    await seek(page, 20);
    await page.waitForFunction(() => window.cartPendulum.teaching.figurePixels().pivot[0] > document.getElementById('scene').clientWidth / 2);
  } finally {
    await done(page);
  }
});

test('damping controls (labelled with units, default 0) change the run and the energy plot shows W_d with the balance holding', async () => {
  const page = await open();
  try {
    await selectPreset(page, 1);
    assert.equal(await page.locator('#b_cart-number').inputValue(), '0');
    assert.equal(await page.locator('#b_pivot-number').inputValue(), '0');
    assert.equal(await page.locator('label[for="b_cart"]').textContent(), 'Cart damping b_cart (N·s/m)');
    assert.equal(await page.locator('label[for="b_pivot"]').textContent(), 'Pivot damping b_pivot (N·m·s/rad)');
    const before = await page.evaluate(() => window.cartPendulum.rows()[10000 * 5 + 1]);
    await page.locator('#b_cart-number').fill('0.5');
    await page.waitForFunction(() => window.cartPendulum.config().b_cart === 0.5);
    await page.locator('#b_pivot-number').fill('0.01');
    await page.waitForFunction(() => window.cartPendulum.config().b_pivot === 0.01);
    const after = await page.evaluate(() => {
      const cp = window.cartPendulum;
      const u = cp.teaching.instrumentPlots().energy;
      const e = cp.simulator.energies();
      const last = e.length - 6;
      return {
        x: cp.rows()[10000 * 5 + 1],
        wdShown: u.series[5].show,
        wd: u.data[5][u.data[5].length - 1],
        apiWd: e[last + 5],
        balance: e[last + 2] - e[last + 4] + e[last + 5] - e[2],
        e0: e[2],
      };
    });
    assert.notEqual(after.x, before);
    assert.equal(after.wdShown, true);
    assert.equal(after.wd, after.apiWd);
    assert.ok(after.wd > 0.3, `W_d = ${after.wd} J`);
    assert.ok(Math.abs(after.balance) < 1e-6 * after.e0, `balance error ${after.balance} J`);
    await seek(page, 20);
    const wd = await shown(page, 'energy-wd-a');
    assert.equal(wd.exact, after.apiWd);
  } finally {
    await done(page);
  }
});
