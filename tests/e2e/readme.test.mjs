// The README's JavaScript API block runs, as written, in the served page: the README cannot
// drift from the binding. Its import line becomes a dynamic import of the same module.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { sharedBrowser, openReadyPage } from './support/browser.mjs';

const browser = sharedBrowser();

/** The first ```js block of README.md, with its static import made a dynamic one. */
function readmeSnippet() {
  const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
  const block = readme.match(/```js\n([\s\S]*?)```/);
  assert.ok(block, 'README.md has a ```js block');
  const importLine = /import init, \{([^}]*)\}\s*from "\.\/pkg\/cart_pendulum_wasm\.js";/;
  assert.match(block[1], importLine, 'the block imports from ./pkg/cart_pendulum_wasm.js');
  return block[1].replace(
    importLine,
    (_, names) => `const { default: init, ${names.trim()} } = await import("./pkg/cart_pendulum_wasm.js");`,
  );
}

test('the README JavaScript block runs in the page without an error and returns its values', async () => {
  const page = await openReadyPage(browser());
  const body = `${readmeSnippet()}\nreturn { samples: rows.length / 5, fields: fields().length };`;
  // An async function made from the README's text; the page's own module graph is reused.
  const result = await page.evaluate(`(async () => { ${body} })()`);
  assert.equal(result.samples, 20001);
  assert.ok(result.fields >= 18, `fields(): ${result.fields}`);
  assert.deepEqual(page.consoleErrors, []);
  await page.close();
});
