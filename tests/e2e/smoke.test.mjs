// The server and page exist at all: the rest of the e2e suite builds on this.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sharedBrowser, openPage, BASE_URL } from './support/browser.mjs';

const browser = sharedBrowser();

test('the page is served with status 200 and the production headers', async () => {
  const page = await openPage(browser());
  try {
    const res = page.mainResponse;
    assert.ok(res, `no response for ${BASE_URL}`);
    assert.equal(res.status(), 200);
    const headers = await res.allHeaders();
    assert.equal(
      headers['content-security-policy'],
      "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'",
    );
    assert.equal(headers['x-content-type-options'], 'nosniff');
  } finally {
    await page.close();
  }
});
