// Module worker for "Export GIF": encodes the frames the page sends (see gif-job.js) with
// the GIF crate's wasm, loaded only here and only when the user exports.
import init, { GifEncoder } from './pkg-gif/cart_pendulum_gif.js';
import { createGifJob } from './gif-job.js';

let loading = null;
const handle = createGifJob(
  () => (loading ??= init()),
  GifEncoder,
  (message, transfer) => self.postMessage(message, transfer ?? []),
);
self.onmessage = (event) => handle(event.data);
