// The single file's stand-in for gif-worker.js: the same job (gif-job.js), run on the
// main thread one message per task, because a worker cannot be loaded from file://.
// export.js asks for it through globalThis.cartPendulumGifWorker when it is defined.
// bundle.mjs resolves these imports as if this file sat in the site, and the GIF glue's
// init() loads the wasm inlined in the bundle instead of fetching it.
import initGif, { GifEncoder } from './pkg-gif/cart_pendulum_gif.js';
import { createGifJob } from './gif-job.js';

let loading = null;
const ready = () => (loading ??= initGif());

globalThis.cartPendulumGifWorker = () => {
  let dead = false;
  const worker = {
    onmessage: null,
    onerror: null,
    postMessage(message) {
      // One task per message, like a worker's queue, so the page repaints between frames.
      setTimeout(() => {
        if (!dead) handle(message);
      }, 0);
    },
    terminate() {
      dead = true;
      handle({ type: 'cancel' });
    },
  };
  const handle = createGifJob(ready, GifEncoder, (data) => {
    setTimeout(() => {
      if (!dead) worker.onmessage?.({ data });
    }, 0);
  });
  return worker;
};
