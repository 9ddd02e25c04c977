// How every test and benchmark starts Debian's Chromium. Kept apart from browser.mjs,
// which needs CART_PENDULUM_URL at import, so the benchmark can use it too.
import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';

// Shared with the wasm-bindgen tests, which `cargo xtask test` runs with the same flags.
const { args: ARGS } = JSON.parse(
  readFileSync(new URL('../../chromium-flags.json', import.meta.url), 'utf8'),
);

/** Starts headless Chromium (Debian's, never a downloaded build). */
export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ARGS,
  });
}
