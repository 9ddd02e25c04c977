// Permalinks: the URL holds the whole state and follows every change; opening it restores
// the state exactly; a bad field falls back to its default with a note naming it and why.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

// Every config field at a value that is not its default; some need all 17 digits.
const STATE = {
  m1: 1.2345678901234567,
  m2: 0.30000000000000004,
  l: 0.75,
  g: 9.7,
  b_cart: 0.05,
  b_pivot: 0.01,
  k_spring: 12.5,
  amplitude: 1.5,
  frequency: 0.7,
  phase: 0.1 + 0.2,
  waveform: 'cos',
  x0: 0.25,
  theta0: -Math.PI / 3,
  xdot0: 0.1,
  thetadot0: -0.2,
  dt: 0.002,
  duration: 5,
  integrator: 'dopri5',
  controller: 'lqr',
  q_x: 12.5,
  q_theta: 90,
  q_xdot: 1.5,
  q_thetadot: 0.5,
  r: 0.1 + 0.2,
  force_limit: 15,
  control_dt: 0.004,
  design_m2: 0.35,
  kick_time: 2.5,
  kick_impulse: -0.25,
  kick_at: 'cart',
};
// Fields whose box shows degrees (or degrees per second) while the link holds radians.
const DEGREES = new Set(['phase', 'theta0', 'thetadot0']);

function query(state) {
  return `?${new URLSearchParams(Object.entries(state).map(([k, v]) => [k, String(v)]))}`;
}

/** The state the URL of `page` holds, as strings. */
async function urlState(page) {
  const params = new URL(page.url()).searchParams;
  return Object.fromEntries(params.entries());
}

async function checkControls(page, state) {
  const shown = await page.evaluate((fields) => {
    const out = {};
    for (const f of fields) {
      const el = document.getElementById(`${f}-number`) ?? document.getElementById(f);
      // An empty box is a control the page has not wired up (yet); it shows nothing to check.
      if (el && el.value !== '') out[f] = el.value;
    }
    out.waveform = document.querySelector('input[name="waveform"]:checked')?.value;
    out.integrator = document.getElementById('integrator').value;
    return out;
  }, Object.keys(state));
  for (const [field, value] of Object.entries(shown)) {
    const want = state[field];
    if (typeof want === 'string') {
      assert.equal(value, want, field);
    } else {
      const si = DEGREES.has(field) ? (Number(value) * Math.PI) / 180 : Number(value);
      assert.ok(Math.abs(si - want) <= 1e-9 * Math.max(1, Math.abs(want)), `${field}: control shows ${value}, state is ${want}`);
    }
  }
  return Object.keys(shown);
}

test('a link with every field opens that exact state, and the URL follows edits', async () => {
  const page = await openReadyPage(browser(), query(STATE));
  try {
    assert.deepEqual(await page.evaluate(() => window.cartPendulum.config()), STATE);
    const controlled = await checkControls(page, STATE);
    assert.ok(controlled.length >= 13, `controls checked: ${controlled}`);
    assert.equal(await page.locator('#permalink-note').isHidden(), true);
    // The URL spells every field at full precision.
    await page.waitForFunction((n) => new URL(location.href).searchParams.size >= n, Object.keys(STATE).length);
    const written = await urlState(page);
    for (const [k, v] of Object.entries(STATE)) assert.equal(written[k], String(v), k);

    // An edit through a control reaches the URL; that URL opens the edited state.
    await page.fill('#m2-number', '0.7');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('m2') === '0.7');
    await page.selectOption('#integrator', 'semi-implicit-euler');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('integrator') === 'semi-implicit-euler');
    const edited = await page.evaluate(() => window.cartPendulum.config());
    const link = page.url();

    const fresh = await openReadyPage(browser(), link);
    try {
      assert.deepEqual(await fresh.evaluate(() => window.cartPendulum.config()), edited);
      await checkControls(fresh, edited);
      const a = await page.evaluate(() => Array.from(window.cartPendulum.rows()));
      const b = await fresh.evaluate(() => Array.from(window.cartPendulum.rows()));
      assert.equal(a.length, b.length);
      assert.ok(a.every((v, i) => Object.is(v, b[i])), 'the same run to the bit');
      assert.deepEqual(fresh.consoleErrors, []);
    } finally {
      await fresh.close();
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('a bad link opens with defaults for its bad fields and a note naming each', async () => {
  const evil = encodeURIComponent('<img src=x onerror="window.pwned=1">');
  const page = await openReadyPage(browser(), `?m2=-1&dt=abc&bogus=1&l=0.8&${evil}=2&integrator=warp`);
  try {
    const note = page.locator('#permalink-note');
    assert.equal(await note.isVisible(), true);
    assert.equal(await note.getAttribute('role'), 'status');
    const items = await page.locator('#permalink-note-list li').allTextContents();
    const text = items.join('\n');
    assert.match(text, /^m2: “-1” was ignored: m2 \(.*\) = -1 is out of range: allowed is 0 < m2 ≤ 1000 kg/m);
    assert.match(text, /^dt: “abc” is not a number/m);
    assert.match(text, /^unknown field “bogus” ignored/m);
    assert.match(text, /^integrator: “warp” was ignored/m);
    assert.match(text, /unknown field “<img src=x/, 'URL text is shown as text');
    assert.equal(await page.locator('#permalink-note img').count(), 0, 'never inserted as HTML');
    assert.equal(await page.evaluate(() => window.pwned), undefined);
    // The good field is kept, the bad ones are the defaults, and the page runs.
    const config = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(config.l, 0.8);
    assert.equal(config.m2, 0.3);
    assert.equal(config.dt, 0.001);
    assert.equal(config.integrator, 'rk4');
    assert.equal(await page.evaluate(() => window.cartPendulum.rows().length), 20001 * 5);
    // The URL is rewritten to the state actually running.
    await page.waitForFunction(() => new URL(location.href).searchParams.get('m2') === '0.3');
    assert.equal(new URL(page.url()).searchParams.has('bogus'), false);
    await page.click('#permalink-note-dismiss');
    assert.equal(await note.isHidden(), true);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('fields fine alone but too many samples together drop the one the core names', async () => {
  // Each passes alone (200 001 and 600 001 samples); together they ask for 6 000 001, so
  // the clash loop must drop the field the core names (duration) and keep dt.
  const page = await openReadyPage(browser(), '?dt=0.0001&duration=600');
  try {
    const notes = await page.locator('#permalink-note-list li').allTextContents();
    assert.equal(notes.length, 1, notes.join('\n'));
    assert.match(notes[0], /^duration: “600” was ignored: .*at most 1000000/);
    const config = await page.evaluate(() => window.cartPendulum.config());
    assert.equal(config.dt, 0.0001);
    assert.equal(config.duration, 20);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('"Copy link" puts the current link on the clipboard and says so', async () => {
  const context = await browser().newContext({ permissions: ['clipboard-read', 'clipboard-write'] });
  const page = await openReadyPage(context, '?m2=0.9');
  try {
    await page.focus('#copy-link');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.getElementById('copy-link-status').textContent === 'Link copied');
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    assert.equal(new URL(copied).searchParams.get('m2'), '0.9');
    assert.equal(new URL(copied).searchParams.get('integrator'), 'rk4');
  } finally {
    await context.close();
  }
});

test("compare mode's run B is in the link too, and its CSV is run B's rows", async () => {
  const page = await openReadyPage(browser(), '?m2=0.5&compare=1&B.m2=1&B.waveform=cos&B.dt=oops&B.nope=3');
  try {
    const compare = await page.evaluate(() => window.cartPendulum.teaching?.compare?.() ?? null);
    const b = compare ?? (await page.evaluate(() => null));
    assert.ok(b, 'the page exposes compare mode to tests');
    assert.equal(b.on, true);
    assert.deepEqual(b.overrides, { m2: 1, waveform: 'cos' });
    assert.equal(b.config.m2, 1);
    const text = (await page.locator('#permalink-note-list li').allTextContents()).join('\n');
    assert.match(text, /^B\.dt: “oops” is not a number/m);
    assert.match(text, /unknown field “B\.nope” ignored/);
    await page.waitForFunction(() => {
      const p = new URL(location.href).searchParams;
      return p.get('compare') === '1' && p.get('B.m2') === '1' && p.get('B.waveform') === 'cos' && p.get('m2') === '0.5';
    });
    // The link reopens the same pair of runs.
    const fresh = await openReadyPage(browser(), page.url());
    try {
      const again = await fresh.evaluate(() => window.cartPendulum.teaching.compare());
      assert.deepEqual(again.overrides, b.overrides);
      assert.deepEqual(again.config, b.config);
      assert.equal(await fresh.locator('#permalink-note').isHidden(), true);
      assert.deepEqual(fresh.consoleErrors, []);
    } finally {
      await fresh.close();
    }
    // "CSV of run B" appears in compare mode and holds B's rows.
    assert.equal(await page.locator('#export-csv-b').isVisible(), true);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv-b')]);
    assert.equal(download.suggestedFilename(), 'cart-pendulum-B.csv');
    const { readFile } = await import('node:fs/promises');
    const [comment, ...lines] = (await readFile(await download.path(), 'utf8')).trimEnd().split('\n');
    // The first line names B's config: it differs from A's in B's overrides.
    for (const [field, value] of Object.entries(b.overrides)) assert.ok(comment.includes(`${field} = ${value}`), `${comment} names ${field}`);
    const rowsB = await page.evaluate(() => Array.from(window.cartPendulum.teaching.rowsB()));
    assert.equal(lines.length - 1, rowsB.length / 5);
    for (const i of [0, 1, 777, lines.length - 2]) {
      const cells = lines[i + 1].split(',').map(Number);
      assert.deepEqual(cells.slice(0, 5), rowsB.slice(i * 5, i * 5 + 5), `row ${i}`);
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});
