// The page's layout at a phone's width and a desktop's: the panels come in the intended
// order (scene, plots, controls, instruments: the DOM and tab order too), and the page
// never scrolls sideways.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const PANELS = {
  scene: '.scene-panel',
  plots: '.plots-panel',
  controls: '#controls',
  instruments: '#instruments',
};

/** The page at `width` × `height` CSS px, started and with its first frame drawn. */
async function openAt(width, height) {
  const page = await openReadyPage(browser(), '', { viewport: { width, height } });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
  return page;
}

/** Each panel's box in page coordinates (not the viewport's, so scrolling cannot matter). */
async function boxes(page) {
  return page.evaluate((panels) => {
    const out = {};
    for (const [name, selector] of Object.entries(panels)) {
      const r = document.querySelector(selector).getBoundingClientRect();
      out[name] = { top: r.top + scrollY, bottom: r.bottom + scrollY, left: r.left, right: r.right };
    }
    return out;
  }, PANELS);
}

async function assertNoSidewaysScroll(page) {
  const { scrollWidth, innerWidth } = await page.evaluate(() => ({
    scrollWidth: document.documentElement.scrollWidth,
    innerWidth: window.innerWidth,
  }));
  assert.ok(scrollWidth <= innerWidth, `document is ${scrollWidth} px wide in a ${innerWidth} px window`);
}

test('at 390 × 844 the panels stack as scene, plots, controls, instruments, and nothing scrolls sideways', async () => {
  const page = await openAt(390, 844);
  try {
    const b = await boxes(page);
    const order = ['scene', 'plots', 'controls', 'instruments'];
    for (let i = 1; i < order.length; i++) {
      const [above, below] = [order[i - 1], order[i]];
      assert.ok(
        b[above].bottom <= b[below].top,
        `${above} (ends at ${b[above].bottom}) must be above ${below} (starts at ${b[below].top})`,
      );
    }
    await assertNoSidewaysScroll(page);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('at 1600 × 1000 scene and plots sit side by side above the controls, then the instruments, and nothing scrolls sideways', async () => {
  const page = await openAt(1600, 1000);
  try {
    const b = await boxes(page);
    assert.ok(b.scene.right <= b.plots.left, 'the plots are right of the scene');
    assert.ok(b.scene.top < b.plots.bottom && b.plots.top < b.scene.bottom, 'scene and plots share a row');
    const aboveControls = Math.max(b.scene.bottom, b.plots.bottom);
    assert.ok(aboveControls <= b.controls.top, 'the controls come after the scene and plots');
    assert.ok(b.controls.bottom <= b.instruments.top, 'the instruments come after the controls');
    await assertNoSidewaysScroll(page);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
