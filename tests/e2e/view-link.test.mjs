// The view in the link: speed, "Follow the cart" and the playback time are optional keys
// that a link restores and the URL follows; bad values are named and fall back.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

test('a link restores speed, Follow and the playback time, and the URL follows changes to them', async () => {
  const page = await openReadyPage(browser(), '?m2=0.5&speed=2&follow=1&t=5.4321');
  try {
    assert.equal(await page.locator('#permalink-note').isHidden(), true);
    assert.equal(await page.locator('#speed').inputValue(), '2');
    assert.equal(await page.locator('#follow-cart').isChecked(), true);
    assert.equal(await page.evaluate(() => window.cartPendulum.playbackTime()), 5.4321);
    assert.equal(await page.evaluate(() => window.cartPendulum.state().speed), 2);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().m2), 0.5);

    await page.locator('#speed').selectOption('4');
    await page.locator('#follow-cart').uncheck();
    await page.waitForFunction(() => {
      const q = new URL(location.href).searchParams;
      return q.get('speed') === '4' && !q.has('follow') && q.get('t') === '5.4321';
    });
    await page.locator('#reset').click();
    await page.waitForFunction(() => !new URL(location.href).searchParams.has('t'));
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('bad view keys are named in the note and the view starts as usual', async () => {
  const page = await openReadyPage(browser(), '?speed=3&follow=yes&t=999');
  try {
    const text = (await page.locator('#permalink-note-list li').allTextContents()).join('\n');
    assert.match(text, /^speed: “3” is not one of 0\.25, 0\.5, 1, 2, 4, so the speed is 1×\.$/m);
    assert.match(text, /^follow: “yes” is not 1 or 0/m);
    assert.match(text, /^t: “999” is not a time within this run \(0 to 20 s\)/m);
    assert.equal(await page.locator('#speed').inputValue(), '1');
    assert.equal(await page.locator('#follow-cart').isChecked(), false);
    assert.equal(await page.evaluate(() => window.cartPendulum.playbackTime()), 0);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
