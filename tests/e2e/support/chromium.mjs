// How every test and benchmark starts Debian's Chromium. Kept apart from browser.mjs,
// which needs CART_PENDULUM_URL at import, so the benchmark can use it too.
import { chromium } from 'playwright-core';

// As root, without a display, on a network that refuses Google's hosts.
const ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/** Starts headless Chromium (Debian's, never a downloaded build). */
export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ARGS,
  });
}
