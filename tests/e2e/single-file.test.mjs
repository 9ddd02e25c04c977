// dist/cart-pendulum.html: the whole page in one file, opened from file:// with no server.
// It is copied alone into an empty folder first, so nothing beside it can be loaded, and
// every request it makes must stay inside the page (file:, data:, blob:).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { copyFile, mkdtemp, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { launch, openReadyPage } from './support/browser.mjs';
import { parseGif } from './support/gif.mjs';

const BUILT = fileURLToPath(new URL('../../dist/cart-pendulum.html', import.meta.url));

let browser;
let dir;
let fileUrl;
before(async () => {
  dir = await mkdtemp(join(tmpdir(), 'cart-pendulum-single-'));
  const copy = join(dir, 'cart-pendulum.html');
  await copyFile(BUILT, copy);
  fileUrl = pathToFileURL(copy).href;
  browser = await launch();
});
after(async () => {
  await browser?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

function assertStaysInside(page) {
  const outside = page.requestedUrls.filter((u) => !/^(file|data|blob):/.test(u));
  assert.deepEqual(outside, [], 'requests that left the file');
  const files = page.requestedUrls.filter((u) => u.startsWith('file:'));
  assert.ok(files.every((u) => u.split('?')[0] === fileUrl), `only the file itself: ${files}`);
}

test('the single file runs from file:// with plots and scene, and no request leaves it', async () => {
  const html = await readFile(BUILT, 'utf8');
  assert.ok(!/<script[^>]+src=/.test(html), 'no external script');
  assert.ok(!/<link[^>]+rel="stylesheet"/.test(html), 'no external stylesheet');
  const page = await openReadyPage(browser, fileUrl);
  try {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
    assert.equal(await page.evaluate(() => window.cartPendulum.rows().length), 20001 * 5);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().integrator), 'rk4');
    // The plots are drawn (uPlot canvases with their data) and the scene is not blank.
    const plotted = await page.evaluate(() => window.cartPendulum.plotData().t.length);
    assert.equal(plotted, 20001);
    assert.ok((await page.locator('figure.plot canvas').count()) >= 3);
    const inked = await page.evaluate(() => {
      const c = document.getElementById('scene');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let dark = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] < 200) dark++;
      return dark;
    });
    assert.ok(inked > 50, `dark scene pixels: ${inked}`);
    // Controls work: a preset and an edit re-run, the URL follows.
    await page.selectOption('#preset', '3');
    await page.waitForFunction(() => window.cartPendulum.config().waveform === 'cos');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('waveform') === 'cos');
    assert.equal(await page.locator('#load-error').isHidden(), true);
    assert.deepEqual(page.consoleErrors, []);
    assertStaysInside(page);
  } finally {
    await page.close();
  }
});

test('the single file exports CSV and a GIF and reads permalinks, all offline', async () => {
  const page = await openReadyPage(browser, `${fileUrl}?m2=-1&theta0=-1.0471975511965976&bogus=1`);
  try {
    const items = (await page.locator('#permalink-note-list li').allTextContents()).join('\n');
    assert.match(items, /^m2: /m);
    assert.match(items, /unknown field “bogus”/);
    assert.equal(await page.evaluate(() => window.cartPendulum.config().theta0), -1.0471975511965976);

    const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const [comment, ...lines] = (await readFile(await csv.path(), 'utf8')).trimEnd().split('\n');
    assert.match(comment, /^# m1 = /);
    assert.equal(lines[0], 't,x,theta,xdot,thetadot,f,E');
    assert.equal(lines.length, 20002);
    assert.equal(Number(lines[1].split(',')[2]), -1.0471975511965976);

    const [gifDownload] = await Promise.all([
      page.waitForEvent('download', { timeout: 170_000 }),
      page.click('#export-gif'),
    ]);
    const gif = parseGif(await readFile(await gifDownload.path()));
    assert.equal(gif.frames.length, 201);
    assert.ok(gif.frames.every((f) => f.delay === 5));
    assert.equal(gif.loopCount, 0);
    assert.deepEqual(page.consoleErrors, []);
    assertStaysInside(page);
  } finally {
    await page.close();
  }
});
