// Drag to set: the bob sets θ₀, the cart sets x₀ (Pointer Events: mouse, pen and touch),
// and the arrow keys on the focused scene do the same. Every change re-runs through the
// page's normal control path, so the plots follow while dragging.

const DEG = 180 / Math.PI;
const NUDGE_DEG = 1;
const NUDGE_M = 0.05;
// Touch needs a target bigger than the drawn bob.
const MIN_HIT_PX = 22;

/**
 * `ctx`: `canvas`; `figure()` → `{ x, theta, l, x0, theta0 }` of the run the controls
 * edit, at the drawn time; `scene()` → the Scene the canvas is drawn with; `begin()` pauses,
 * goes to t = 0 and freezes the framing; `end()` unfreezes it; `set(field, value)` commits.
 */
export function wireDrag(ctx) {
  const { canvas } = ctx;
  canvas.tabIndex = 0;
  canvas.setAttribute(
    'aria-label',
    `${canvas.getAttribute('aria-label')}. Drag the bob to set the initial angle θ₀ and the cart to set x₀; with the scene focused, Left and Right change θ₀ by ${NUDGE_DEG}°, Shift + Left and Right move x₀ by ${NUDGE_M} m.`,
  );
  canvas.style.touchAction = 'none';

  let drag = null; // { kind: 'bob' | 'cart', pointerId, startPx, startX0 }

  function size() {
    return [canvas.clientWidth, canvas.clientHeight];
  }

  /** What is under CSS pixel (px, py): 'bob', 'cart' or null. */
  function hit(px, py) {
    const scene = ctx.scene();
    const f = ctx.figure();
    if (!scene || !f) return null;
    const [w, h] = size();
    const s = scene.pixelsPerMetre(w, h);
    const d = f.l / 8;
    const pivotY = d + f.l / 8; // d + H/2 with H = l/4
    const bob = scene.toPixel(w, h, f.x + f.l * Math.sin(f.theta), pivotY - f.l * Math.cos(f.theta));
    const r = Math.max(MIN_HIT_PX, 0.15 * (f.l / 4) * s * 2);
    if (Math.hypot(px - bob[0], py - bob[1]) <= r) return 'bob';
    const c = scene.toPixel(w, h, f.x, pivotY);
    const halfW = ((2.5 * f.l) / 8) * s + 6;
    const halfH = Math.max(MIN_HIT_PX / 2, (f.l / 8) * s + 6);
    if (Math.abs(px - c[0]) <= halfW && Math.abs(py - c[1]) <= halfH + d * s) return 'cart';
    return null;
  }

  function local(event) {
    const r = canvas.getBoundingClientRect();
    return [event.clientX - r.left, event.clientY - r.top];
  }

  function move(event) {
    const [px, py] = local(event);
    const scene = ctx.scene();
    const f = ctx.figure();
    if (!scene || !f) return;
    const [w, h] = size();
    if (drag.kind === 'bob') {
      // The angle of the pointer about the hinge at x₀: θ = 0 straight down, > 0 to the right.
      const pivot = scene.toPixel(w, h, f.x0, f.l / 4);
      const theta = Math.atan2(px - pivot[0], py - pivot[1]);
      const deg = Math.round(theta * DEG);
      ctx.set('theta0', deg / DEG);
    } else {
      const s = scene.pixelsPerMetre(w, h);
      const x0 = drag.startX0 + (px - drag.startPx) / s;
      ctx.set('x0', Math.max(-100, Math.min(100, Math.round(x0 * 100) / 100)));
    }
  }

  canvas.addEventListener('pointermove', (event) => {
    if (drag && event.pointerId === drag.pointerId) {
      move(event);
      return;
    }
    const kind = hit(...local(event));
    canvas.style.cursor = kind ? 'grab' : '';
  });
  canvas.addEventListener('pointerdown', (event) => {
    if (drag || (event.pointerType === 'mouse' && event.button !== 0)) return;
    const [px] = local(event);
    const kind = hit(...local(event));
    if (!kind) return;
    event.preventDefault();
    canvas.focus({ preventScroll: true });
    ctx.begin();
    drag = { kind, pointerId: event.pointerId, startPx: px, startX0: ctx.figure().x0 };
    canvas.setPointerCapture(event.pointerId);
    canvas.style.cursor = 'grabbing';
    canvas.dataset.dragging = kind;
  });
  const stop = (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    drag = null;
    canvas.style.cursor = '';
    delete canvas.dataset.dragging;
    ctx.end();
  };
  canvas.addEventListener('pointerup', stop);
  canvas.addEventListener('pointercancel', stop);

  canvas.addEventListener('keydown', (event) => {
    if (event.key !== 'ArrowLeft' && event.key !== 'ArrowRight') return;
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    event.preventDefault();
    const f = ctx.figure();
    if (!f) return;
    const sign = event.key === 'ArrowRight' ? 1 : -1;
    if (event.shiftKey) {
      ctx.set('x0', Math.round((f.x0 + sign * NUDGE_M) * 100) / 100);
    } else {
      const deg = Math.round(f.theta0 * DEG) + sign * NUDGE_DEG;
      ctx.set('theta0', Math.max(-360, Math.min(360, deg)) / DEG);
    }
  });
}
