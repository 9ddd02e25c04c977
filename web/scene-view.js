// The scene canvas: which framing it shows (the whole run, or "Follow the cart"), drawing
// run A with compare mode's run B as a ghost in that one framing, and mapping pointer
// pixels back onto the figure for drag-to-set. The drawing itself is the binding's Scene.
import { Scene } from './pkg/cart_pendulum_wasm.js';

// Touch needs a target bigger than the drawn bob.
const MIN_HIT_PX = 22;

/** The hinge height above the track (m) for rod length `l`: d + H/2 of the report's drawing. */
const pivotHeight = (l) => l / 4;

/** True when `run` has a wall spring to draw (`k_spring` is absent before the core had one). */
const hasSpring = (run) => (run.config.k_spring ?? 0) > 0;

/** The cart positions a run needs framed, widened so a rod longer than `lFrame` fits too. */
function xRange(run, lFrame) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < run.samples; i++) {
    const x = run.x(i);
    if (x < lo) lo = x;
    if (x > hi) hi = x;
  }
  const extra = Math.max(0, run.config.l - lFrame);
  return [lo - extra, hi + extra];
}

function maxForce(run) {
  let m = 0;
  for (let i = 0; i < run.samples; i++) m = Math.max(m, Math.abs(run.f(i)));
  return m;
}

/**
 * Draws sample `i` of `run` into `ctx2d` in `scene`'s framing at `w × h` CSS px: the frame,
 * the wall spring if the run has one, and `ghost` (`{ run, i }`, compare mode's B) over it.
 * The GIF export draws its frames with this too.
 */
export function drawRun(ctx2d, scene, w, h, ratio, run, i, ghost = null) {
  const a = run.stateAtIndex(i);
  scene.draw(ctx2d, w, h, ratio, a.x, a.theta, a.f, hasSpring(run));
  if (!ghost) return;
  const b = ghost.run.stateAtIndex(ghost.i);
  scene.drawGhost(ctx2d, w, h, ratio, b.x, b.theta, ghost.run.config.l, hasSpring(ghost.run));
}

/** Ticks on the track every "nice" fraction of the rod length, labelled in metres, so that
 * motion shows in a view that moves with the cart. */
function drawTrackScale(ctx2d, view, w, h, l) {
  const raw = l / 2;
  const pow = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((k) => k * pow).find((v) => v >= raw);
  const left = view.xMin - 2 * l;
  const right = view.xMax + 2 * l;
  ctx2d.save();
  ctx2d.strokeStyle = '#495057';
  ctx2d.fillStyle = '#495057';
  ctx2d.lineWidth = 1;
  ctx2d.font = '12px system-ui, sans-serif';
  ctx2d.textAlign = 'center';
  ctx2d.textBaseline = 'top';
  for (let k = Math.ceil(left / step); k * step <= right; k++) {
    const [px, py] = view.toPixel(w, h, k * step, 0);
    if (px < 0 || px > w) continue;
    ctx2d.beginPath();
    ctx2d.moveTo(px, py);
    ctx2d.lineTo(px, py + (k % 2 === 0 ? 10 : 6));
    ctx2d.stroke();
    // Labels too close to an edge would be cut in half.
    if (k % 2 === 0 && px > 24 && px < w - 24) {
      ctx2d.fillText(`${Number((k * step).toPrecision(6))} m`, px, py + 12);
    }
  }
  ctx2d.restore();
}

/**
 * The scene on `canvas`; `followToggle` is the "Follow the cart" checkbox. Call `setRuns`
 * after every run of A or B, `drawAt(t)` every frame.
 */
export function createSceneView(canvas, followToggle) {
  let runs = { a: null, b: null };
  let whole = null; // framed to every position of A and B, on A's rod length
  let follow = null; // around the cart, rebuilt every frame
  let frozen = null; // kept while dragging, so the figure follows the pointer
  let shown = null; // what the canvas shows now: what pointer pixels map with
  let drawnT = 0;

  const size = () => [canvas.clientWidth, canvas.clientHeight];
  const view = () => frozen ?? shown ?? whole;
  const release = (scene) => {
    if (scene && scene !== whole && scene !== follow && scene !== frozen) scene.free();
  };

  function followView(x) {
    const old = follow;
    follow = new Scene(whole.l, x, x, whole.forceMax);
    release(old);
    return follow;
  }

  return {
    /** New runs (B null outside compare mode): one framing for both. */
    setRuns(a, b) {
      runs = { a, b };
      const l = a.config.l;
      let [lo, hi] = xRange(a, l);
      let f = maxForce(a);
      if (b) {
        const [bl, bh] = xRange(b, l);
        lo = Math.min(lo, bl);
        hi = Math.max(hi, bh);
        f = Math.max(f, maxForce(b));
      }
      const old = whole;
      whole = new Scene(l, lo, hi, f);
      release(old);
      shown = null; // until the next frame is drawn, map with the new framing
    },

    /** Paints A at the sample nearest `t_s`, and B's ghost at the same time. */
    drawAt(t_s) {
      const { a, b } = runs;
      if (!a || !whole) return;
      drawnT = t_s;
      const ratio = window.devicePixelRatio || 1;
      const [w, h] = size();
      // The backing store follows CSS size × devicePixelRatio so lines stay crisp.
      const bw = Math.max(1, Math.round(w * ratio));
      const bh = Math.max(1, Math.round(h * ratio));
      if (canvas.width !== bw || canvas.height !== bh) {
        canvas.width = bw;
        canvas.height = bh;
      }
      const ctx2d = canvas.getContext('2d');
      if (!ctx2d) return;
      const i = a.indexAt(t_s);
      const scene = frozen ?? (followToggle.checked ? followView(a.x(i)) : whole);
      shown = scene;
      drawRun(ctx2d, scene, w, h, ratio, a, i, b && { run: b, i: b.indexAt(a.t(i)) });
      if (scene !== whole) drawTrackScale(ctx2d, scene, w, h, a.config.l);
    },

    /** Keeps the framing on screen until `unfreeze` (a drag must not chase its own rescale). */
    freeze() {
      frozen = view();
    },

    /** Lets the framing follow the runs again. */
    unfreeze() {
      const old = frozen;
      frozen = null;
      release(old);
    },

    /** What of `run`'s figure, as drawn now, is under CSS pixel (px, py): 'bob', 'cart' or null. */
    hitTest(run, px, py) {
      const scene = view();
      if (!scene || !run) return null;
      const [w, h] = size();
      const s = scene.pixelsPerMetre(w, h);
      const { x, theta } = run.stateAt(drawnT);
      const l = run.config.l;
      const bob = scene.toPixel(w, h, x + l * Math.sin(theta), pivotHeight(l) - l * Math.cos(theta));
      const r = Math.max(MIN_HIT_PX, 0.15 * (l / 4) * s * 2);
      if (Math.hypot(px - bob[0], py - bob[1]) <= r) return 'bob';
      const c = scene.toPixel(w, h, x, pivotHeight(l));
      const halfW = ((2.5 * l) / 8) * s + 6;
      const halfH = Math.max(MIN_HIT_PX / 2, (l / 8) * s + 6);
      if (Math.abs(px - c[0]) <= halfW && Math.abs(py - c[1]) <= halfH + (l / 8) * s) return 'cart';
      return null;
    },

    /** The angle (rad) of CSS pixel (px, py) about `run`'s hinge at its x₀: 0 straight down, > 0 right. */
    angleAboutStart(run, px, py) {
      const [w, h] = size();
      const pivot = view().toPixel(w, h, run.config.x0, pivotHeight(run.config.l));
      return Math.atan2(px - pivot[0], py - pivot[1]);
    },

    /** CSS pixels per metre in the framing on screen. */
    pixelsPerMetre() {
      return view().pixelsPerMetre(...size());
    },

    /** CSS pixels of `run`'s bob and hinge as drawn now: `{ bob: [px, py], pivot: [px, py] }`. */
    figurePixels(run) {
      const [w, h] = size();
      const { x, theta } = run.stateAt(drawnT);
      return {
        bob: Array.from(view().bobPixel(w, h, x, theta)),
        pivot: Array.from(view().toPixel(w, h, x, pivotHeight(run.config.l))),
      };
    },
  };
}
