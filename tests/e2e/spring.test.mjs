// The wall spring in the scene: drawn from the view's left edge to the cart when the run
// has k_spring > 0, in the whole-run view and in "Follow the cart"; nothing when it is 0.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

/** Non-white pixels in a band at the hinge's height, from the left edge to 40 % of the way to the hinge. */
async function springPixels(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  return page.evaluate(() => {
    const canvas = document.getElementById('scene');
    const ratio = canvas.width / canvas.clientWidth;
    const { pivot } = window.cartPendulum.teaching.figurePixels();
    const band = 6;
    const width = Math.floor(0.4 * pivot[0] * ratio);
    const data = canvas.getContext('2d').getImageData(2, Math.round((pivot[1] - band) * ratio), width, Math.round(2 * band * ratio)).data;
    let count = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i] < 200 || data[i + 1] < 200 || data[i + 2] < 200) count++;
    return count;
  });
}

for (const view of ['whole run', 'follow the cart']) {
  test(`a wall spring is drawn left of the cart only when k_spring > 0 (${view})`, async () => {
    const counts = {};
    for (const k of [0, 20]) {
      const page = await openReadyPage(browser(), `?k_spring=${k}&x0=0.5&amplitude=0`);
      try {
        assert.equal(await page.evaluate(() => window.cartPendulum.config().k_spring), k);
        if (view === 'follow the cart') await page.check('#follow-cart');
        counts[k] = await springPixels(page);
        assert.deepEqual(page.consoleErrors, []);
      } finally {
        await page.close();
      }
    }
    assert.equal(counts[0], 0, 'no spring without k_spring');
    assert.ok(counts[20] > 50, `the spring's pixels: ${counts[20]}`);
  });
}
