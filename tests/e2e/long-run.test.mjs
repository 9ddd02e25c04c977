// Long runs keep the page responsive: a 600 s run shows its first seconds at once and the
// rest when it is stepped (with progress shown), and a new edit cancels the run in flight.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const FULL = 600_001;

/** Types `text` into box `id` and presses Enter, inside the page, in the calling task. */
const settleInPage = (id, text) => `(() => {
  const box = document.getElementById(${JSON.stringify(id)});
  box.value = ${JSON.stringify(text)};
  box.dispatchEvent(new Event('input', { bubbles: true }));
  box.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
})()`;

test('a 600 s run shows its first seconds at once, then the whole run, with progress', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.evaluate(settleInPage('duration', '600'));
    // In the same task as the edit: the first seconds are shown, the whole run is under way.
    const atOnce = await page.evaluate(() => ({
      log: window.cartPendulum.runLog().at(-1),
      progress: !document.getElementById('run-progress').hidden,
      exportDisabled: document.getElementById('export-csv').disabled,
    }));
    assert.equal(atOnce.log.partial, true);
    assert.equal(atOnce.log.duration, 600, 'the preview is of the run asked for');
    assert.ok(atOnce.log.samples < FULL);
    assert.equal(atOnce.progress, true, 'progress is shown');
    assert.equal(atOnce.exportDisabled, true, 'no export of a run not finished');
    await page.waitForFunction((n) => window.cartPendulum.rows().length === n * 5, FULL, { timeout: 60_000 });
    const last = await page.evaluate(() => window.cartPendulum.runLog().at(-1));
    assert.deepEqual(last, { samples: FULL, partial: false, m1: 1, duration: 600 });
    assert.equal(await page.locator('#run-progress').isHidden(), true);
    assert.equal(await page.locator('#export-csv').isDisabled(), false);
    assert.equal(new URL(page.url()).searchParams.get('duration'), '600');
    assert.equal(await page.locator('#duration').inputValue(), '600');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('a new edit cancels the long run in flight: only the last edit’s run is ever finished', async () => {
  const page = await openReadyPage(browser());
  try {
    // Both edits in one task, so the first run cannot have advanced between them.
    await page.evaluate(`${settleInPage('duration', '600')}; ${settleInPage('m1-number', '2')}`);
    await page.waitForFunction((n) => window.cartPendulum.rows().length === n * 5, FULL, { timeout: 60_000 });
    const log = await page.evaluate(() => window.cartPendulum.runLog());
    const finished = log.filter((r) => !r.partial && r.duration === 600);
    assert.deepEqual(finished, [{ samples: FULL, partial: false, m1: 2, duration: 600 }], JSON.stringify(log));
    assert.equal((await page.evaluate(() => window.cartPendulum.config())).m1, 2);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('in compare mode both long runs arrive whole and B keeps its difference', async () => {
  const page = await openReadyPage(browser(), '?duration=600&compare=1&B.m2=1');
  try {
    await page.waitForFunction((n) => window.cartPendulum.teaching.rowsB()?.length === n * 5, FULL, { timeout: 60_000 });
    await page.locator('#edit-b').check();
    await page.evaluate(settleInPage('m1-number', '3'));
    await page.waitForFunction(
      (n) => window.cartPendulum.teaching.compare().config?.m1 === 3 && window.cartPendulum.teaching.rowsB()?.length === n * 5,
      FULL,
      { timeout: 60_000 },
    );
    const b = await page.evaluate(() => window.cartPendulum.teaching.compare());
    assert.deepEqual(b.overrides, { m2: 1, m1: 3 });
    assert.equal(await page.evaluate(() => window.cartPendulum.rows().length), FULL * 5);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
