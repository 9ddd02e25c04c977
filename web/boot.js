// Starts fetching and compiling the wasm as soon as this module runs: app.js imports it
// first, so the compile overlaps the evaluation of the page's other modules instead of
// waiting for all of them.
import init from './pkg/cart_pendulum_wasm.js';

export const wasmReady = init();
