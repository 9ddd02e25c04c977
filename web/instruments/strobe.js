// The stroboscopic (Poincaré) section: run A's states at multiples of the forcing period
// 1/ν, as dots in the (θ, θ̇) plane. From the binding's `stroboscope(config)`; this file only
// scales the dots to the canvas.
import { stroboscope } from '../pkg-lab/cart_pendulum_lab.js';
import { fmt, panel, element } from './kit.js';

const DEG = 180 / Math.PI;
const ROW = 5; // t, x, θ, ẋ, θ̇

function draw(canvas, points) {
  const ratio = window.devicePixelRatio || 1;
  const width = canvas.clientWidth || 320;
  const height = canvas.clientHeight || 240;
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, width, height);
  const n = points.length / ROW;
  if (n === 0) return;
  let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
  for (let k = 0; k < n; k++) {
    const x = points[k * ROW + 2] * DEG;
    const y = points[k * ROW + 4] * DEG;
    [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x), Math.min(y0, y), Math.max(y1, y)];
  }
  const pad = 12;
  const sx = (width - 2 * pad) / (x1 - x0 || 1);
  const sy = (height - 2 * pad) / (y1 - y0 || 1);
  ctx.fillStyle = '#1971c2';
  for (let k = 0; k < n; k++) {
    const px = pad + (points[k * ROW + 2] * DEG - x0) * sx;
    const py = height - pad - (points[k * ROW + 4] * DEG - y0) * sy;
    ctx.beginPath();
    ctx.arc(px, py, 2.5, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.fillStyle = '#495057';
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillText(`θ ${fmt(x0)}° … ${fmt(x1)}°  ·  θ̇ ${fmt(y0)} … ${fmt(y1)} °/s`, pad, 12);
}

/** The stroboscopic-section instrument in `container` (run A). */
export function create(container) {
  const section = panel(container, 'strobe', 'Stroboscopic section (θ, θ̇ at t = k/ν), run A');
  const canvas = element(section, 'canvas', 'strobe-canvas', 'strobe');
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Pendulum angle and angular velocity at multiples of the forcing period');
  canvas.style.width = '100%';
  canvas.style.height = '240px';
  const stat = element(section, 'p', 'strobe-count', 'stat');
  element(
    section,
    'p',
    '',
    'note',
    'One dot per forcing period. A response locked to the forcing settles onto one dot (a few for a subharmonic), a quasi-periodic one draws a closed curve, a chaotic one a cloud. The first dots are the transient.',
  );
  let points = new Float64Array(0);
  new ResizeObserver(() => draw(canvas, points)).observe(canvas);
  return {
    /** New runs: A's section. */
    update(a) {
      points = stroboscope(a.config);
      const n = points.length / ROW;
      stat.textContent =
        a.config.frequency > 0
          ? `${n} states, one every 1/ν = ${fmt(1 / a.config.frequency)} s.`
          : 'No forcing frequency (ν = 0): no period to strobe at.';
      stat.dataset.value = String(n);
      draw(canvas, points);
    },
    drawAt() {},
  };
}
