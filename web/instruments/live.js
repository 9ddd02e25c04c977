// "Balance it yourself": a live mode. The simulation steps frame by frame (each animation
// frame runs the core for the wall time since the last one, from the state it left) while
// ← / → or the press-and-hold buttons push the cart with ±force_limit, starting 3° off
// upright. A timer counts how long the pendulum stays within 30° of upright; the best time
// is kept. The plot scrolls with the live run.
//
// Each frame is an ordinary run of the core: the push is a constant force, spelt as the
// forcing A sin(2π·0·t ± π/2) = ±A, so live stepping needs nothing the binding does not have.
import { Simulator, Scene } from '../pkg/cart_pendulum_wasm.js';
import { panel, element, timePlot, line } from './kit.js';

const DEG = Math.PI / 180;
/** The start: this far off upright (rad), at rest. */
const START_OFFSET_RAD = 3 * DEG;
/** The attempt ends when the angle strays this far from upright (rad). */
const FALLEN_RAD = 30 * DEG;
/** Wall time one frame may advance (s): a tab coming back must not jump ahead. */
const MAX_FRAME_S = 0.1;
/** The plot shows this much of the recent run (s). */
const WINDOW_S = 10;

/** θ − π wrapped to (−π, π]. */
function offUpright(theta) {
  return Math.atan2(Math.sin(theta - Math.PI), Math.cos(theta - Math.PI));
}

function pushButton(parent, id, text, label) {
  const button = element(parent, 'button', id, 'live-push', text);
  button.type = 'button';
  button.setAttribute('aria-label', label);
  return button;
}

/** The live panel. It steps only while started; the page's own run and playback are untouched. */
export function create(container) {
  const box = panel(container, 'live', 'Balance it yourself');
  element(box, 'p', '', 'note', 'Hold ← or → (or the buttons) to push the cart with ± the force limit. Keep the pendulum within 30° of upright as long as you can; it starts 3° off. The upright grows away at √(g (m₁ + m₂)/(m₁ l)) per second: a longer rod (l) gives you more time.');
  const bar = element(box, 'div', '', 'export-buttons');
  const start = element(bar, 'button', 'live-start', '', 'Start');
  start.type = 'button';
  const left = pushButton(bar, 'live-left', '◀ Push', 'Push the cart left');
  const right = pushButton(bar, 'live-right', 'Push ▶', 'Push the cart right');
  const readout = element(box, 'p', '', '');
  readout.append('Time up: ');
  const timer = element(readout, 'output', 'live-timer', '', '0.00');
  readout.append(' s · best: ');
  const best = element(readout, 'output', 'live-best', '', '—');
  readout.append(' s · θ − 180°: ');
  const angle = element(readout, 'output', 'live-angle', '', '0.0');
  readout.append('°');
  const status = element(box, 'p', 'live-status', 'note');
  status.setAttribute('role', 'status');
  const canvasBox = element(box, 'div', '', 'canvas-box');
  const canvas = element(canvasBox, 'canvas', 'live-scene', '');
  canvas.setAttribute('aria-label', 'The live cart-pendulum');
  const figure = element(box, 'figure', '', 'plot');
  const plotBox = element(figure, 'div', 'live-plot', 'plot-box');
  element(figure, 'figcaption', '', '', 'The live run, scrolling: angle from upright and your push');
  const { plot } = timePlot(plotBox, [line('θ − 180° (°)', '#1f77b4'), line('push (N)', '#c0392b')], '° / N', 'The live run', () => {});

  let base = null; // the page's config: the system the live run uses
  let live = null; // { state, t, up, pushes, frame, last, samples }
  let bestS = null;
  const held = { left: false, right: false };

  const force = () => (held.right ? 1 : 0) - (held.left ? 1 : 0);

  function draw() {
    const w = canvas.clientWidth || 400;
    const h = canvas.clientHeight || 200;
    const ratio = window.devicePixelRatio || 1;
    canvas.width = Math.round(w * ratio);
    canvas.height = Math.round(h * ratio);
    const [x, theta] = live.state;
    const scene = new Scene(base.l, x - 2 * base.l, x + 2 * base.l, base.force_limit);
    scene.draw(canvas.getContext('2d'), w, h, ratio, x, theta, force() * base.force_limit, false);
    scene.free();
    const { t, theta: th, push } = live.samples;
    const from = t.findIndex((v) => v >= live.t - WINDOW_S);
    plot.setData([t.slice(from), th.slice(from), push.slice(from)]);
  }

  /** Runs the core for `seconds` from the live state under the current push. */
  function advance(seconds) {
    const steps = Math.max(1, Math.round(seconds / base.dt));
    const push = force() * base.force_limit;
    const [x0, theta0, xdot0, thetadot0] = live.state;
    const sim = new Simulator({
      ...base,
      x0, theta0, xdot0, thetadot0,
      amplitude: Math.abs(push),
      frequency: 0,
      phase: push < 0 ? -Math.PI / 2 : Math.PI / 2,
      duration: steps * base.dt,
      controller: 'none',
      kick_impulse: 0,
    });
    try {
      const rows = sim.run();
      const n = rows.length / 5;
      const last = 5 * (n - 1);
      live.state = [rows[last + 1], rows[last + 2], rows[last + 3], rows[last + 4]];
      live.t += rows[last];
      live.samples.t.push(live.t);
      live.samples.theta.push(offUpright(live.state[1]) / DEG);
      live.samples.push.push(push);
      if (sim.divergedAt() !== undefined) return false;
    } finally {
      sim.free();
    }
    return true;
  }

  function finish(text) {
    live.running = false;
    if (bestS === null || live.t > bestS) bestS = live.t;
    best.textContent = bestS.toFixed(2);
    status.textContent = text;
    start.textContent = 'Try again';
  }

  function tick(now) {
    if (!live?.running) return;
    const wall = Math.min(Math.max(0, (now - live.last) / 1000), MAX_FRAME_S);
    live.last = now;
    const healthy = advance(wall);
    const off = offUpright(live.state[1]);
    timer.textContent = live.t.toFixed(2);
    angle.textContent = (off / DEG).toFixed(1);
    draw();
    if (!healthy) return finish('The run diverged.');
    if (Math.abs(off) > FALLEN_RAD) return finish(`Fell after ${live.t.toFixed(2)} s.`);
    requestAnimationFrame(tick);
  }

  start.addEventListener('click', () => {
    if (!base) return;
    live = {
      running: true,
      state: [0, Math.PI - START_OFFSET_RAD, 0, 0],
      t: 0,
      last: performance.now(),
      samples: { t: [0], theta: [-START_OFFSET_RAD / DEG], push: [0] },
    };
    timer.textContent = '0.00';
    angle.textContent = (-START_OFFSET_RAD / DEG).toFixed(1);
    status.textContent = 'Balancing: keep it within 30°.';
    start.textContent = 'Restart';
    draw();
    requestAnimationFrame(tick);
  });

  // Press and hold: pointer for mouse and touch, the arrow keys while a run is live.
  for (const [button, side] of [[left, 'left'], [right, 'right']]) {
    button.addEventListener('pointerdown', (event) => {
      held[side] = true;
      button.setPointerCapture?.(event.pointerId);
    });
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) {
      button.addEventListener(type, () => (held[side] = false));
    }
  }
  const KEYS = { ArrowLeft: 'left', ArrowRight: 'right' };
  document.addEventListener('keydown', (event) => {
    const side = KEYS[event.key];
    if (!side || !live?.running) return;
    // While live, the arrows push the cart instead of moving a focused slider.
    event.preventDefault();
    held[side] = true;
  });
  document.addEventListener('keyup', (event) => {
    const side = KEYS[event.key];
    if (side) held[side] = false;
  });

  return {
    /** The live run uses the page's system (masses, length, damping, spring), Δt and force limit. */
    update(a) {
      base = { ...a.config };
    },
    drawAt() {},
    plots: () => ({ live: plot }),
  };
}
