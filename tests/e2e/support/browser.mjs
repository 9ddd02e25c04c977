// Shared by the e2e tests: one way to start Debian's Chromium and open a page
// of the site, so every test sees the same flags and collects the same errors.
import { before, after } from 'node:test';
import { launch } from './chromium.mjs';

/** Where `cargo xtask test` serves dist/; set by it, or by hand for a server you started. */
export const BASE_URL = (() => {
  const url = process.env.CART_PENDULUM_URL;
  if (!url) {
    throw new Error(
      'CART_PENDULUM_URL is not set: run the e2e tests with `cargo xtask test`, ' +
        'or start `cargo xtask serve` and set CART_PENDULUM_URL=http://127.0.0.1:8000/',
    );
  }
  return url;
})();

export { launch };

// Chromium asks for /favicon.ico by itself, and logs its 404; the site need not have one.
function isFavicon(url) {
  return url.endsWith('/favicon.ico');
}

/**
 * Opens `path` (relative to BASE_URL, or an absolute URL such as a file:// page) in a new
 * page of `target` (a browser or a context; `pageOptions` go to its `newPage`) and returns
 * the page, with `page.consoleErrors` (console errors, uncaught exceptions, failed requests
 * and HTTP error responses, as strings), `page.requestedUrls` (every request URL, in
 * order) and `page.mainResponse` (the navigation's response, for status and headers).
 */
export async function openPage(target, path = '', pageOptions = undefined) {
  const page = await target.newPage(pageOptions);
  page.consoleErrors = [];
  page.requestedUrls = [];
  // Listeners go on before navigation so errors during load are not missed.
  page.on('console', (msg) => {
    if (msg.type() !== 'error') return;
    const where = msg.location()?.url ?? '';
    if (isFavicon(where)) return;
    page.consoleErrors.push(`console: ${msg.text()}${where ? ` (${where})` : ''}`);
  });
  page.on('pageerror', (err) => page.consoleErrors.push(`pageerror: ${err.message}`));
  page.on('request', (req) => page.requestedUrls.push(req.url()));
  page.on('requestfailed', (req) =>
    page.consoleErrors.push(`requestfailed: ${req.url()} (${req.failure()?.errorText})`),
  );
  page.on('response', (res) => {
    if (res.status() >= 400 && !isFavicon(res.url())) {
      page.consoleErrors.push(`http ${res.status()}: ${res.url()}`);
    }
  });
  // A load is ~2 s here; once, on a CI machine whose two cores were busy with builds, the
  // first load of a run took over playwright's 30 s default. Waiting longer costs nothing
  // when all is well.
  page.setDefaultNavigationTimeout(90_000);
  page.mainResponse = await page.goto(new URL(path, BASE_URL).href);
  return page;
}

/**
 * One Chromium for the calling test file: started before its first test and closed after
 * its last. Returns a getter, since the browser exists only once `before` has run.
 */
export function sharedBrowser() {
  let browser;
  before(async () => {
    browser = await launch();
  });
  after(async () => {
    await browser?.close();
  });
  return () => browser;
}

/** `openPage`, then waits until the page's app has started (its test hook is ready). */
export async function openReadyPage(target, path = '', pageOptions = undefined) {
  const page = await openPage(target, path, pageOptions);
  await page.waitForFunction(() => window.cartPendulum?.ready === true);
  return page;
}
