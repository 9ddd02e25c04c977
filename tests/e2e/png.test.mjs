// "Plots as PNG" holds every visible plot, the instruments' too, with captions a reader sees
// (nothing from hidden elements) and legends (run A / run B in compare mode).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const figures = (page) => page.evaluate(() => window.cartPendulum.teaching.pngFigures());

async function pngSize(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  const bytes = await readFile(await download.path());
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

test('the PNG holds every visible plot with its caption and legend, and only visible text', async () => {
  const page = await openReadyPage(browser());
  try {
    const shown = await page.evaluate(() => [...document.querySelectorAll('.uplot')].filter((u) => u.offsetParent !== null).length);
    const one = await figures(page);
    assert.equal(one.length, shown, 'every visible plot');
    assert.ok(one.length > 3, `${one.length} plots: the instruments' too`);
    assert.match(one[0].title, /^Cart position x\(t\)/);
    assert.doesNotMatch(one[0].title, /run B/, 'no text from the hidden run B parts');
    assert.deepEqual(one[0].legend, [], 'one run: the time plots need no legend');
    const energy = one.find((f) => f.title.startsWith('Energy and momentum'));
    assert.ok(energy, one.map((f) => f.title).join(' | '));
    assert.ok(energy.legend.includes('E = K + U (J)'), energy.legend.join(', '));
    assert.ok(!energy.legend.some((l) => /run B/.test(l)), 'series switched off are not in the legend');
    assert.ok(one.find((f) => f.title.startsWith('Integrator error')).legend.includes('energy error, run A (%)'));
    const size = await pngSize(page);
    assert.ok(size.height >= one.reduce((h, f) => h + f.height, 0), `${size.height} px high`);

    await page.locator('#compare-sin-cos').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().on);
    const two = await figures(page);
    assert.deepEqual(two[0].legend, ['run A (solid)', 'run B (dashed)']);
    assert.match(two[0].title, /run B \(marked ○\)/);
    const energyB = two.find((f) => f.title.startsWith('Energy and momentum'));
    assert.ok(energyB.legend.some((l) => /run B/.test(l)), energyB.legend.join(', '));
    const phase = two.find((f) => f.title.startsWith('Phase'));
    assert.deepEqual(phase.legend, ['run A (solid)', 'run B (dashed)'], 'a plot without its own legend says which run is which');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
