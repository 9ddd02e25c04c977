// Playback: Play moves the scene and the readouts, Pause holds them, Step advances one
// frame, Reset and the scrubber move the time, Space toggles, and the plots' playhead follows.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const open = () => openReadyPage(browser());

/** Resolves after `n` animation frames: synchronises on rendering, not on a clock. */
async function frames(page, n) {
  await page.evaluate(
    (count) =>
      new Promise((resolve) => {
        let left = count;
        const next = () => (--left <= 0 ? resolve() : requestAnimationFrame(next));
        requestAnimationFrame(next);
      }),
    n,
  );
}

async function sceneImage(page) {
  return page.evaluate(() => document.getElementById('scene').toDataURL());
}

async function readoutT(page) {
  return Number(await page.locator('#readout-t').textContent());
}

test('Play moves the scene, the readouts and the playhead; Pause holds them', async () => {
  const page = await open();
  try {
    const still = await sceneImage(page);
    assert.equal(await readoutT(page), 0);
    await page.locator('#play').click();
    assert.equal(await page.locator('#play').textContent(), 'Pause');
    await page.waitForFunction(() => Number(document.getElementById('readout-t').textContent) > 0.3);
    assert.notEqual(await sceneImage(page), still, 'the canvas changed');
    const head = await page.evaluate(() => document.querySelector('#plot-x .playhead').style.transform);
    assert.match(head, /translateX\((?!0px)/);

    await page.locator('#play').click();
    assert.equal(await page.locator('#play').textContent(), 'Play');
    const t1 = await readoutT(page);
    const image1 = await sceneImage(page);
    await frames(page, 10);
    assert.equal(await readoutT(page), t1, 'paused: t does not move');
    assert.equal(await sceneImage(page), image1, 'paused: the canvas does not move');
    assert.equal(await page.evaluate(() => window.cartPendulum.playbackTime()) > 0, true);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('Step advances one frame (1/60 s × speed, on the Δt grid) and Reset returns to t = 0', async () => {
  const page = await open();
  try {
    const before = await sceneImage(page);
    await page.locator('#step').click();
    // 1/60 s at Δt = 1 ms rounds to 17 samples.
    assert.equal(await page.locator('#readout-t').textContent(), '0.017');
    assert.equal(await page.evaluate(() => window.cartPendulum.state().index), 17);
    await page.locator('#step').click();
    assert.equal(await page.locator('#readout-t').textContent(), '0.034');
    await page.locator('#speed').selectOption('4');
    await page.locator('#step').click();
    // 4/60 s is 67 samples.
    assert.equal(await page.evaluate(() => window.cartPendulum.state().index), 34 + 67);
    assert.notEqual(await sceneImage(page), before);
    assert.equal(await page.evaluate(() => window.cartPendulum.state().playing), false);

    await page.locator('#reset').click();
    assert.equal(await page.locator('#readout-t').textContent(), '0.000');
    assert.equal(await sceneImage(page), before, 'reset draws the first frame again');
  } finally {
    await page.close();
  }
});

test('the scrubber sets the playback time and the readouts show that sample', async () => {
  const page = await open();
  try {
    await page.evaluate(() => {
      const s = document.getElementById('scrubber');
      s.value = '12.5';
      s.dispatchEvent(new Event('input', { bubbles: true }));
    });
    assert.equal(await page.locator('#readout-t').textContent(), '12.500');
    const row = await page.evaluate(() => {
      const r = window.cartPendulum.rows();
      const i = 12500 * 5;
      return { x: r[i + 1], thetaDeg: (r[i + 2] * 180) / Math.PI, f: window.cartPendulum.forces()[12500] };
    });
    assert.equal(await page.locator('#readout-x').textContent(), row.x.toFixed(3));
    assert.equal(await page.locator('#readout-theta').textContent(), row.thetaDeg.toFixed(1));
    assert.equal(await page.locator('#readout-f').textContent(), row.f.toFixed(3));
    assert.equal(await page.locator('#scrubber-value').textContent(), '12.500 s');
    // The scrubber is keyboard-operable too.
    await page.locator('#scrubber').focus();
    await page.keyboard.press('End');
    assert.equal(await page.locator('#readout-t').textContent(), '20.000');
  } finally {
    await page.close();
  }
});

test('Space plays and pauses, except while typing in a number box', async () => {
  const page = await open();
  try {
    await page.locator('#scene').click();
    await page.keyboard.press('Space');
    await page.waitForFunction(() => window.cartPendulum.state().playing === true);
    await page.waitForFunction(() => window.cartPendulum.playbackTime() > 0.1);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => window.cartPendulum.state().playing === false);

    await page.locator('#m1-number').focus();
    await page.keyboard.press('Space');
    await frames(page, 3);
    assert.equal(await page.evaluate(() => window.cartPendulum.state().playing), false);
  } finally {
    await page.close();
  }
});

/**
 * A page whose animation frames and `performance.now()` are a fake clock the test advances
 * (`window.fakeClock.frame(ms)` runs the queued frame callbacks at now + ms), so playback's
 * simulated time per frame is exact, whatever the machine's frame rate.
 */
async function openWithFakeClock() {
  const context = await browser().newContext();
  await context.addInitScript(() => {
    let now = 0;
    let nextId = 1;
    let queue = new Map();
    performance.now = () => now;
    window.requestAnimationFrame = (callback) => {
      queue.set(nextId, callback);
      return nextId++;
    };
    window.cancelAnimationFrame = (id) => queue.delete(id);
    window.fakeClock = {
      frame(ms) {
        now += ms;
        const due = queue;
        queue = new Map();
        for (const callback of due.values()) callback(now);
      },
    };
  });
  const page = await context.newPage();
  await page.goto(new URL('', process.env.CART_PENDULUM_URL).href);
  await page.waitForFunction(() => window.cartPendulum?.ready === true);
  return { page, context };
}

test('playback advances speed × wall time per frame, and a long frame only by 0.1 s × speed', async () => {
  const { page, context } = await openWithFakeClock();
  try {
    const play = async (speed, frameMs, count) => {
      await page.locator('#reset').click();
      await page.locator('#speed').selectOption(speed);
      await page.locator('#play').click();
      await page.evaluate(([ms, n]) => {
        for (let k = 0; k < n; k++) window.fakeClock.frame(ms);
      }, [frameMs, count]);
      await page.locator('#play').click();
      return page.evaluate(() => window.cartPendulum.playbackTime());
    };
    // 20 frames of 16 ms: 0.32 s of wall time, so 0.08 s at ¼× and 1.28 s at 4×.
    assert.ok(Math.abs((await play('0.25', 16, 20)) - 0.08) < 1e-9);
    assert.ok(Math.abs((await play('4', 16, 20)) - 1.28) < 1e-9);
    // A tab back from the background (a 5 s frame) moves only 0.1 s × speed, not to the end.
    assert.ok(Math.abs((await play('4', 5000, 1)) - 0.4) < 1e-9);
  } finally {
    await context.close();
  }
});

test('a run that reaches its end stops, and Play from the end starts again at t = 0', async () => {
  const { page, context } = await openWithFakeClock();
  try {
    await page.locator('#duration').fill('0.5');
    await page.locator('#duration').press('Enter');
    await page.waitForFunction(() => window.cartPendulum.config().duration === 0.5);
    await page.locator('#speed').selectOption('4');
    await page.locator('#play').click();
    // 0.5 s at 4× is 0.125 s of wall time: eight 16 ms frames reach the end and stop there.
    await page.evaluate(() => {
      for (let k = 0; k < 8; k++) window.fakeClock.frame(16);
    });
    assert.equal(await page.evaluate(() => window.cartPendulum.state().playing), false);
    assert.equal(await page.locator('#readout-t').textContent(), '0.500');
    await page.locator('#play').click();
    assert.equal(await page.evaluate(() => window.cartPendulum.playbackTime()), 0);
    assert.equal(await page.evaluate(() => window.cartPendulum.state().playing), true);
  } finally {
    await context.close();
  }
});
