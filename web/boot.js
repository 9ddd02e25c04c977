// Starts fetching and compiling the wasm as soon as this module runs: app.js imports it
// first, so the compile overlaps the evaluation of the page's other modules instead of
// waiting for all of them.
import init from './pkg/cart_pendulum_wasm.js';
import initLab from './pkg-lab/cart_pendulum_lab.js';

/** Both modules instantiated: the simulator's, and the lab's (theory lab and sweeps). */
export const wasmReady = Promise.all([init(), initLab()]).then(([wasm]) => wasm);
