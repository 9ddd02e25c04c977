// The field table drives the page: every field of the binding's `fields()` has a control,
// a key in the permalink, and a value set through a link is the value the page runs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

/** A value of `field` other than its default that the core accepts, exact in SI units. */
function otherValue(field) {
  if (field.kind === 'choice') return field.choices.find((c) => c.name !== field.default).name;
  const scale = field.display.scale;
  // A point 37 % of the way along the slider (display units), else twice the default.
  const shown = field.slider ? field.slider.min + 0.37 * (field.slider.max - field.slider.min) : 2 * field.default || field.max / 2;
  let si = Number((shown / scale).toPrecision(6));
  if (si === field.default) si = Number(((shown + 1) / scale).toPrecision(6));
  return Math.min(field.max, Math.max(si, field.min));
}

test('every field of fields() has a labelled control on the page and a key in the permalink', async () => {
  const page = await openReadyPage(browser());
  try {
    const fields = await page.evaluate(() => window.cartPendulum.fields());
    assert.ok(fields.length >= 17, `${fields.length} fields`);
    for (const field of fields) {
      const control = await page.evaluate((name) => {
        const el = document.getElementById(name);
        const radios = document.querySelectorAll(`input[type="radio"][name="${name}"]`);
        const label = document.getElementById(`${name}-label`);
        return {
          kind: el ? `${el.tagName.toLowerCase()}:${el.type}` : radios.length ? `radios:${radios.length}` : null,
          label: label?.textContent ?? null,
          error: document.getElementById(`${name}-error`) !== null,
          groupOf: (el ?? radios[0])?.closest('[data-group]')?.dataset.group ?? null,
        };
      }, field.name);
      assert.ok(control.kind, `${field.name} has a control`);
      assert.ok(control.label?.startsWith(field.label), `${field.name}'s label "${control.label}" starts with "${field.label}"`);
      if (field.kind === 'number') assert.ok(control.label.includes(`(${field.display.unit})`), `${field.name}'s label names its unit`);
      assert.ok(control.error, `${field.name} has an error line`);
      assert.equal(control.groupOf, field.group, `${field.name} is in its group`);
      if (field.kind === 'choice') {
        const options = await page.evaluate(
          (name) => [...document.querySelectorAll(`#${name} option, input[name="${name}"]`)].map((o) => o.value),
          field.name,
        );
        assert.deepEqual(options, field.choices.map((c) => c.name), `${field.name}'s choices`);
      }
    }
    // The URL follows the running state shortly after start, with every field as a key.
    const names = fields.map((f) => f.name);
    await page.waitForFunction((want) => want.every((n) => new URL(location.href).searchParams.has(n)), names);
    const keys = await page.evaluate(() => [...new URL(location.href).searchParams.keys()]);
    assert.deepEqual(keys, names, 'the link lists the fields in table order');
    assert.deepEqual(page.consoleErrors, []);
  } finally {
    await page.close();
  }
});

test('a link setting any one field to a non-default value opens a page that runs that value', async () => {
  const first = await openReadyPage(browser());
  const fields = await first.evaluate(() => window.cartPendulum.fields());
  await first.close();
  for (const field of fields) {
    const value = otherValue(field);
    assert.notEqual(value, field.default, `${field.name}: a value other than the default`);
    const page = await openReadyPage(browser(), `?${new URLSearchParams({ [field.name]: String(value) })}`);
    try {
      const config = await page.evaluate(() => window.cartPendulum.config());
      assert.equal(config[field.name], value, `${field.name} from the link`);
      assert.equal(await page.locator('#permalink-note').isHidden(), true, `${field.name}: no note`);
      // And it goes back out: the page's own link carries the same value.
      await page.waitForFunction(
        ([name, want]) => new URL(location.href).searchParams.get(name) === want,
        [field.name, String(value)],
      );
      assert.deepEqual(page.consoleErrors, [], field.name);
    } finally {
      await page.close();
    }
  }
});
