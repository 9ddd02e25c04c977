// The script of dist/cart-pendulum.html: the page's ES modules bundled by esbuild into one
// classic script (an IIFE), since module scripts and fetch() cannot load from file://.
// Run by `cargo xtask dist` (single_file.rs), which inlines the result into the HTML:
//
//   node crates/xtask/single-file/bundle.mjs SITE ENTRY OUTFILE
//
// SITE is the built site (web/ plus pkg/, pkg-gif/, vendor/), ENTRY the page's module
// script relative to it (index.html's <script type="module" src>). What differs from the
// served page, and why:
// - the wasm-bindgen glues (pkg/, pkg-gif/, pkg-lab/) get a default export that instantiates the
//   wasm from bytes inlined by esbuild's binary loader, since fetch() cannot read a file;
// - the GIF encoder runs on the main thread (gif-on-main-thread.js), since a worker cannot
//   load from file:// either.
import { readFile } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const [site, entry, outfile] = process.argv.slice(2);
if (!outfile) {
  console.error('usage: node bundle.mjs SITE ENTRY OUTFILE');
  process.exit(2);
}
const siteDir = resolve(site);
const gifOnMainThread = fileURLToPath(new URL('gif-on-main-thread.js', import.meta.url));

// wasm-bindgen's `--target web` glue, by its file name; its wasm is `<name>_bg.wasm`.
const GLUE = /[/\\]cart_pendulum_(wasm|gif|lab)\.js$/;
const INLINED = 'inlined-wasm';

const singleFile = {
  name: 'single-file',
  setup(build) {
    // The page's imports of a glue go to a wrapper; the wrapper's own imports (from the
    // INLINED namespace) fall through to the real files.
    build.onResolve({ filter: GLUE }, (args) => {
      if (args.namespace === INLINED) return undefined;
      return { path: resolve(args.resolveDir, args.path), namespace: INLINED };
    });
    build.onLoad({ filter: /.*/, namespace: INLINED }, (args) => {
      const glue = JSON.stringify(args.path);
      const wasm = JSON.stringify(args.path.replace(/\.js$/, '_bg.wasm'));
      return {
        contents: [
          `import init from ${glue};`,
          `import bytes from ${wasm};`,
          `export * from ${glue};`,
          'export default () => init({ module_or_path: bytes });',
        ].join('\n'),
        resolveDir: dirname(args.path),
        loader: 'js',
      };
    });
    // The stand-in lives with the build, but imports the site's modules by their site paths.
    build.onLoad({ filter: /gif-on-main-thread\.js$/ }, async (args) => ({
      contents: await readFile(args.path, 'utf8'),
      resolveDir: siteDir,
      loader: 'js',
    }));
  },
};

await esbuild.build({
  stdin: {
    contents: [gifOnMainThread, join(siteDir, entry)]
      .map((path) => `import ${JSON.stringify(path)};`)
      .join('\n'),
    resolveDir: siteDir,
    sourcefile: 'single-file-entry.js',
  },
  bundle: true,
  format: 'iife',
  outfile,
  plugins: [singleFile],
  loader: { '.wasm': 'binary' },
  // The glues name their wasm relative to import.meta.url, which a classic script lacks;
  // that path is never taken here (init gets the bytes), so the page's address will do.
  define: { 'import.meta.url': 'document.baseURI' },
  // Module code is strict; the classic script that replaces it is made so too.
  banner: { js: "'use strict';" },
  // θ, ω, … stay readable in the file rather than becoming \u escapes.
  charset: 'utf8',
  // The served page is the readable one; minified, this file is 253 KB instead of 401 KB
  // (110 KB gzipped instead of 130 KB), and licence comments are kept at its end.
  minify: true,
  logLevel: 'warning',
});
