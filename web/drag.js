// Drag to set: the bob sets θ₀, the cart sets x₀ (Pointer Events: mouse, pen and touch),
// and the arrow keys on the focused scene do the same. Every change re-runs through the
// page's normal control path, so the plots follow while dragging.

const DEG = 180 / Math.PI;
const NUDGE_DEG = 1;
const NUDGE_M = 0.05;

/**
 * `ctx`: `canvas`; `view`, the scene view (scene-view.js) the canvas is drawn with;
 * `editedRun()`, the run the controls edit; `begin()` pauses, goes to t = 0 and freezes
 * the framing; `end()` unfreezes it; `set(field, value)` commits one field.
 */
export function wireDrag(ctx) {
  const { canvas, view } = ctx;
  canvas.tabIndex = 0;
  canvas.setAttribute(
    'aria-label',
    `${canvas.getAttribute('aria-label')}. Drag the bob to set the initial angle θ₀ and the cart to set x₀; with the scene focused, Left and Right change θ₀ by ${NUDGE_DEG}°, Shift + Left and Right move x₀ by ${NUDGE_M} m.`,
  );
  canvas.style.touchAction = 'none';

  let drag = null; // { kind: 'bob' | 'cart', pointerId, startPx, startX0 }

  const hit = (px, py) => view.hitTest(ctx.editedRun(), px, py);

  function local(event) {
    const r = canvas.getBoundingClientRect();
    return [event.clientX - r.left, event.clientY - r.top];
  }

  function move(event) {
    const [px, py] = local(event);
    const run = ctx.editedRun();
    if (!run) return;
    if (drag.kind === 'bob') {
      const deg = Math.round(view.angleAboutStart(run, px, py) * DEG);
      ctx.set('theta0', deg / DEG);
    } else {
      const x0 = drag.startX0 + (px - drag.startPx) / view.pixelsPerMetre();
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
    drag = { kind, pointerId: event.pointerId, startPx: px, startX0: ctx.editedRun().config.x0 };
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
    const config = ctx.editedRun()?.config;
    if (!config) return;
    const sign = event.key === 'ArrowRight' ? 1 : -1;
    if (event.shiftKey) {
      ctx.set('x0', Math.round((config.x0 + sign * NUDGE_M) * 100) / 100);
    } else {
      const deg = Math.round(config.theta0 * DEG) + sign * NUDGE_DEG;
      ctx.set('theta0', Math.max(-360, Math.min(360, deg)) / DEG);
    }
  });
}
