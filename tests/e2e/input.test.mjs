// Typed input: half-typed text never becomes the run, messages describe what was typed in
// the unit the box shows, one number grammar for boxes and links, messages that belong to a
// field and a run, bounded link notes, and readouts without "-0.000".
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

const config = (page) => page.evaluate(() => window.cartPendulum.config());
const errorText = (page, name) => page.locator(`#${name}-error`).textContent();

/** Replaces the box's text key by key, as a person types, without pressing Enter. */
async function typeKeys(page, id, text) {
  const box = page.locator(`#${id}`);
  await box.click();
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type(text);
}

/** Types `text` and presses Enter, which settles the box at once. */
async function enter(page, id, text) {
  await page.locator(`#${id}`).fill(text);
  await page.locator(`#${id}`).press('Enter');
}

async function waitForError(page, name) {
  await page.waitForFunction((n) => document.getElementById(`${n}-error`).textContent !== '', name);
  return errorText(page, name);
}

test('partial typing never becomes the run; Esc restores the running value', async () => {
  const page = await openReadyPage(browser());
  try {
    await enter(page, 'm1-number', '150');
    assert.equal((await config(page)).m1, 150, 'Enter runs a complete value at once');
    await page.waitForFunction(() => new URL(location.href).searchParams.get('m1') === '150');

    // "1", "15", "150" are valid on the way to "1500", but none of them may run.
    await typeKeys(page, 'm1-number', '1500');
    const message = await waitForError(page, 'm1');
    assert.equal(message, 'm₁ (cart mass): must be at most 1000 kg; the run still uses m₁ = 150 kg');
    assert.equal((await config(page)).m1, 150);
    assert.equal(new URL(page.url()).searchParams.get('m1'), '150');
    assert.equal(await page.locator('#m1-number').getAttribute('aria-invalid'), 'true');

    await page.locator('#m1-number').press('Escape');
    assert.equal(await page.locator('#m1-number').inputValue(), '150');
    assert.equal(await errorText(page, 'm1'), '');
    assert.equal(await page.locator('#m1-number').getAttribute('aria-invalid'), null);

    // "1e3" is on the way to "1e309".
    await typeKeys(page, 'm1-number', '1e309');
    assert.match(await waitForError(page, 'm1'), /must be at most 1000 kg; the run still uses m₁ = 150 kg$/);
    assert.equal((await config(page)).m1, 150);

    // "600" is on the way to "6000".
    await typeKeys(page, 'duration', '6000');
    assert.match(await waitForError(page, 'duration'), /^T \(run length\): must be at most 600 s; the run still uses T = 20 s$/);
    assert.equal((await config(page)).duration, 20);

    // A complete value runs after a pause in typing, and when the box loses focus.
    await typeKeys(page, 'm1-number', '2.5');
    await page.waitForFunction(() => window.cartPendulum.config().m1 === 2.5);
    assert.equal(await errorText(page, 'm1'), '');
    await page.locator('#m1-number').fill('3');
    await page.locator('#m1-number').blur();
    assert.equal((await config(page)).m1, 3, 'leaving the box runs its value at once');
    assert.equal(await page.locator('#m1').inputValue(), '3', 'the slider follows the box');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('messages describe the typed text in the box’s unit; 1,5 and 0x10 are refused', async () => {
  const page = await openReadyPage(browser());
  try {
    const still = '; the run still uses m₁ = 1 kg';
    const cases = [
      ['', 'm₁ (cart mass): enter a number in kg'],
      ['abc', 'm₁ (cart mass): enter a number in kg'],
      ['NaN', 'm₁ (cart mass): enter a number in kg'],
      ['Infinity', 'm₁ (cart mass): enter a number in kg'],
      ['0x10', 'm₁ (cart mass): enter a number in kg'],
      // Too long with the meaning for two lines at 390 px: the symbol alone names the field.
      ['1,5', 'm₁: write decimals with a point: 1.5'],
      ['1e309', 'm₁ (cart mass): must be at most 1000 kg'],
      ['9'.repeat(10_000), 'm₁ (cart mass): must be at most 1000 kg'],
      ['0', 'm₁ (cart mass): must be more than 0 kg'],
    ];
    for (const [typed, expected] of cases) {
      await enter(page, 'm1-number', typed);
      assert.equal(await errorText(page, 'm1'), expected + still, `m1 = "${typed.slice(0, 20)}"`);
      assert.equal((await config(page)).m1, 1);
    }
    await enter(page, 'phase-number', '400');
    assert.equal(await errorText(page, 'phase'), 'φ (force phase): must be at most 360°; the run still uses φ = 0°');
    await enter(page, 'amplitude-number', '-1');
    assert.equal(await errorText(page, 'amplitude'), 'A (force amplitude): must be at least 0 N; the run still uses A = 2 N');

    // At 390 px every number field's messages fit in two lines.
    await page.setViewportSize({ width: 390, height: 844 });
    const numeric = await page.evaluate(() =>
      window.cartPendulum.fields().filter((f) => f.kind === 'number').map((f) => [f.name, f.slider ? `${f.name}-number` : f.name]),
    );
    for (const [name, id] of numeric) {
      for (const typed of ['1e309', '-1e309', 'abc', '1,5']) {
        await enter(page, id, typed);
        const { height, line, text } = await page.evaluate((n) => {
          const el = document.getElementById(`${n}-error`);
          return { height: el.getBoundingClientRect().height, line: parseFloat(getComputedStyle(el).lineHeight), text: el.textContent };
        }, name);
        assert.ok(text.includes('the run still uses'), text);
        assert.ok(height <= 2 * line + 1, `${name} = "${typed}": ${height} px high, lines of ${line} px: ${text}`);
      }
      await page.locator(`#${id}`).press('Escape');
    }
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('a box reads the shared number-grammar cases as the CLI does', async () => {
  // tests/reference/number-grammar.txt is also the CLI's test (crates/cart-pendulum-cli/src/number.rs).
  const cases = readFileSync(new URL('../reference/number-grammar.txt', import.meta.url), 'utf8')
    .split('\n')
    .filter((line) => line && !line.startsWith('#'))
    .map((line) => [line.slice(0, line.indexOf(' ')), line.slice(line.indexOf(' ') + 1)]);
  assert.ok(cases.length > 20);
  const page = await openReadyPage(browser());
  try {
    for (const [verdict, text] of cases) {
      await enter(page, 'm1-number', text);
      const message = await errorText(page, 'm1');
      const notANumber = /enter a number|write decimals/.test(message);
      assert.equal(notANumber, verdict === 'refuse', `"${text}": ${message}`);
      await page.locator('#m1-number').press('Escape');
    }
  } finally {
    await page.close();
  }
});

test('links read numbers by the same grammar, speak degrees, and use a repeated key’s first valid value', async () => {
  const page = await openReadyPage(browser(), '?m1=0x10&phase=7&m2=1&m2=2&m2=abc&l=abc&l=0.8');
  try {
    const text = (await page.locator('#permalink-note-list li').allTextContents()).join('\n');
    assert.match(text, /^m1: “0x10” is not a number/m);
    assert.match(text, /^phase: “7” \(401\.07\d*°\) was ignored: φ \(force phase\) must be at most 360°/m);
    assert.match(text, /^m2 appears 3 times in this link; the first valid value, “1”, is used/m);
    assert.match(text, /^l appears 2 times in this link; the first valid value, “0\.8”, is used/m);
    const c = await config(page);
    assert.equal(c.m1, 1, '0x10 is refused, not read as 16');
    assert.equal(c.phase, 0);
    assert.equal(c.m2, 1);
    assert.equal(c.l, 0.8);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('an error belongs to its field and its run: switching runs or ending the comparison clears it', async () => {
  const page = await openReadyPage(browser());
  try {
    await page.locator('#compare-toggle').click();
    await page.waitForFunction(() => window.cartPendulum.teaching.compare().editing === 'B');
    await enter(page, 'm1-number', '0');
    assert.match(await errorText(page, 'm1'), /must be more than 0 kg/);
    await page.locator('#edit-a').check();
    assert.equal(await errorText(page, 'm1'), '');
    assert.equal(await page.locator('#m1-number').getAttribute('aria-invalid'), null);
    assert.equal(await page.locator('#m1-number').inputValue(), '1');

    await page.locator('#edit-b').check();
    await enter(page, 'm1-number', '0');
    assert.match(await errorText(page, 'm1'), /must be more than 0 kg/);
    await page.locator('#compare-toggle').click();
    assert.equal(await errorText(page, 'm1'), '');
    assert.equal(await page.locator('#m1-number').getAttribute('aria-invalid'), null);
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('link notes are bounded: a few problems and how many more; an over-long link is refused', async () => {
  const many = Array.from({ length: 40 }, (_, i) => `k${i}=1`).join('&');
  const page = await openReadyPage(browser(), `?${many}&m2=0.5`);
  try {
    const items = await page.locator('#permalink-note-list li').allTextContents();
    assert.equal(items.length, 6);
    assert.equal(items[5], '… and 35 more problems with this link.');
    assert.equal((await config(page)).m2, 0.5);
    assert.equal(await page.locator('#permalink-note-dismiss').isVisible(), true);
  } finally {
    await page.close();
  }
  const huge = Array.from({ length: 3000 }, (_, i) => `key${i}=1`).join('&');
  const long = await openReadyPage(browser(), `?m2=0.5&${huge}`);
  try {
    const items = await long.locator('#permalink-note-list li').allTextContents();
    assert.equal(items.length, 1);
    assert.match(items[0], /^this link is \d+ characters long, more than the 8192 a link may have, so none of it was used\.$/);
    assert.equal((await config(long)).m2, 0.3, 'nothing of the refused link is used');
    const box = await long.locator('#permalink-note').boundingBox();
    assert.ok(box.height < 300, `the note is ${box.height} px high`);
    await long.locator('#permalink-note-dismiss').click();
    assert.equal(await long.locator('#permalink-note').isHidden(), true);
    assert.deepEqual(long.consoleErrors, []);
  } finally {
    await long.close();
  }
});

test('readouts print a tiny negative as 0.000, not -0.000', async () => {
  const page = await openReadyPage(browser());
  try {
    await enter(page, 'x0-number', '-0.0001');
    assert.equal((await config(page)).x0, -0.0001);
    assert.equal(await page.locator('#readout-x').textContent(), '0.000');
  } finally {
    await page.close();
  }
});
