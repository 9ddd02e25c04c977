// The convergence lab: for run A's set-up, each fixed-step integrator's error at the end of
// the run against Dormand–Prince at rtol 1e-12, over Δt = 0.1 … 1e-4 s on a log–log plot, with
// the fitted slope (the observed order) per integrator and the wall time per run. Every number
// is the binding's `convergence()`. It takes a few hundred ms, so it runs on request.
import uPlot from '../vendor/uPlot.esm.js';
import { convergence } from '../pkg-lab/cart_pendulum_lab.js';
import { fmt, panel, element, axes, boxSize } from './kit.js';

/** The plot's size: its box's width and a fixed height (the legend below would otherwise
 * grow the box, and the plot with it, on every resize). */
const size = (box) => ({ width: boxSize(box).width, height: 260 });

const INTEGRATORS = ['seed-euler', 'semi-implicit-euler', 'rk4'];
const STROKES = ['#e03131', '#1971c2', '#2f9e44'];

function buildPlot(box) {
  return new uPlot(
    {
      ...size(box),
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
      series: [
        { label: 'Δt (s)' },
        ...INTEGRATORS.map((name, k) => ({ label: name, stroke: STROKES[k], width: 2, points: { show: true, size: 7 }, spanGaps: false })),
      ],
      axes: axes('Time step Δt (s)', 'End error (SI, largest of x, θ, ẋ, θ̇)'),
    },
    [[], [], [], []],
    box,
  );
}

function show(result, plot, slopes, notes, timing) {
  const dts = [...new Set(result.rows.map((r) => r.dt))].sort((p, q) => p - q);
  const series = INTEGRATORS.map((name) =>
    dts.map((dt) => result.rows.find((r) => r.integrator === name && r.dt === dt)?.error_state ?? null),
  );
  plot.setData([dts, ...series]);
  slopes.replaceChildren();
  for (const s of result.slopes) {
    const li = element(slopes, 'li', '', '');
    li.dataset.integrator = s.integrator;
    li.dataset.slope = String(s.slope);
    li.dataset.energySlope = String(s.energy_slope);
    li.textContent =
      `${s.integrator}: slope ${s.slope === null ? '— (fewer than 3 points in the asymptotic range)' : fmt(s.slope)}` +
      `, energy error slope ${s.energy_slope === null ? '—' : fmt(s.energy_slope)}`;
  }
  const diverged = result.rows.filter((r) => r.diverged_at !== null);
  notes.textContent = diverged.length
    ? `Diverged (not plotted): ${diverged.map((r) => `${r.integrator} at Δt = ${r.dt} s (t = ${fmt(r.diverged_at)} s)`).join('; ')}.`
    : 'No run diverged.';
  notes.dataset.diverged = String(diverged.length);
  const ms = result.rows.reduce((sum, r) => sum + r.ms, 0);
  timing.textContent = `Wall time: ${fmt(ms)} ms for ${result.rows.length} runs (the slowest run ${fmt(Math.max(...result.rows.map((r) => r.ms)))} ms).`;
  timing.dataset.value = String(ms);
}

/** The convergence-lab instrument in `container` (run A's set-up only). */
export function create(container) {
  const section = panel(container, 'convergence', 'Convergence lab, run A’s set-up');
  const button = element(section, 'button', 'convergence-run', '', 'Run the convergence lab');
  button.type = 'button';
  const status = element(section, 'p', 'convergence-status', 'stat', 'Not run yet for this set-up.');
  const plotBox = element(section, 'div', 'plot-convergence', 'plot-box instrument-plot');
  plotBox.setAttribute('role', 'img');
  plotBox.setAttribute('aria-label', 'End-of-run error of each integrator against the time step, log–log');
  const plot = buildPlot(plotBox);
  const slopes = element(section, 'ul', 'convergence-slopes', '');
  const notes = element(section, 'p', 'convergence-diverged', 'stat');
  const timing = element(section, 'p', 'convergence-timing', 'stat');
  element(
    section,
    'p',
    '',
    'note',
    'A slope of p means the error shrinks like Δtᵖ: ≈ 1 for both Euler schemes, ≈ 4 for RK4. Points at the reference’s own accuracy (~1e-10) and errors the size of the motion are left out of the fit. Run B is not measured.',
  );
  let config = null;
  button.addEventListener('click', () => {
    if (!config) return;
    const wanted = config;
    status.textContent = 'Running…';
    button.disabled = true;
    // One frame for the "Running…" text to show before the lab holds the thread (~0.3 s).
    requestAnimationFrame(() =>
      setTimeout(() => {
        try {
          show(convergence(wanted), plot, slopes, notes, timing);
          status.textContent = 'Up to date with run A’s set-up.';
          status.dataset.state = 'done';
        } catch (error) {
          status.textContent = error.message;
          status.dataset.state = 'error';
        } finally {
          button.disabled = false;
        }
      }),
    );
  });
  new ResizeObserver(() => plot.setSize(size(plotBox))).observe(plotBox);
  return {
    /** New runs: the lab's last result no longer matches, until run again. */
    update(a) {
      const changed = JSON.stringify(a.config) !== JSON.stringify(config);
      config = a.config;
      if (changed && status.dataset.state === 'done') {
        status.textContent = 'Set-up changed: run the lab again.';
        status.dataset.state = 'stale';
      }
    },
    drawAt() {},
    /** For tests: the live plot. */
    plots: () => ({ convergence: plot }),
  };
}
