// The GIF encoding job, shared by gif-worker.js (a module worker) and the single file's
// main-thread stand-in. Messages in: { type: 'start', width, height }, { type: 'frame',
// rgba: ArrayBuffer, delay } (delay in 1/100 s), { type: 'finish' }, { type: 'cancel' }.
// Messages out: { type: 'progress', frames }, { type: 'done', bytes: Uint8Array },
// { type: 'error', message }.

/**
 * `ready()` resolves once the encoder's wasm is loaded; `GifEncoder` is its class;
 * `post(message, transfer)` sends a message back. Returns the message handler.
 */
export function createGifJob(ready, GifEncoder, post) {
  let encoder = null;
  let queue = Promise.resolve();

  function drop() {
    encoder?.free();
    encoder = null;
  }

  function handle(message) {
    switch (message.type) {
      case 'start':
        drop();
        encoder = new GifEncoder(message.width, message.height);
        break;
      case 'frame':
        if (!encoder) return;
        encoder.addFrame(new Uint8Array(message.rgba), message.delay);
        post({ type: 'progress', frames: encoder.frameCount });
        break;
      case 'finish': {
        if (!encoder) return;
        const bytes = encoder.finish();
        drop();
        post({ type: 'done', bytes }, [bytes.buffer]);
        break;
      }
      case 'cancel':
        drop();
        break;
      default:
        break;
    }
  }

  // In order, each after the wasm has loaded; an error ends the job with a message.
  return (message) => {
    queue = queue
      .then(ready)
      .then(() => handle(message))
      .catch((error) => {
        drop();
        post({ type: 'error', message: error?.message ?? String(error) });
      });
  };
}
