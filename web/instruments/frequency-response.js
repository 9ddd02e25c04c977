// The frequency response: the steady-state amplitudes of x and θ against the forcing
// frequency, from a 1-D sweep of the current set-up, with the linearised system's
// prediction and natural frequencies (both from the binding) drawn over them.
import uPlot from '../vendor/uPlot.esm.js';
import { linearResponse, naturalFrequencies } from '../pkg-lab/cart_pendulum_lab.js';
import { panel, element, fmt, axes, line, boxSize } from './kit.js';
import { startSweep, measures } from '../sweeps/session.js';
import { sweepCsv, download, progressBar } from '../sweeps/export.js';

/** The band and resolution the issue asks for (Hz, points). */
const FROM_HZ = 0.05;
const TO_HZ = 3;
const POINTS = 200;
/** The "add damping" preset: enough to settle in a 20 s run's last quarter. */
const DAMPING = { b_cart: 0.5, b_pivot: 0.02 };

/** The frequency-response panel. */
export function create(container, ctx) {
  const root = panel(container, 'response', 'Frequency response: where does the pendulum resonate?');
  const note = element(root, 'p', 'response-note', 'note');
  const row = element(root, 'div', '', 'sweep-controls');
  const damping = element(row, 'button', 'response-damping', '', 'Add damping (b_cart = 0.5, b_pivot = 0.02)');
  const compute = element(row, 'button', 'response-compute', '', 'Compute response');
  const csv = element(row, 'button', 'response-csv', '', 'Response as CSV');
  damping.type = compute.type = csv.type = 'button';
  const status = element(root, 'p', 'response-status', 'note');
  status.setAttribute('aria-live', 'polite');
  const progress = progressBar(root, 'Frequency response progress', () => cancel());
  const box = element(root, 'div', 'response-plot', 'plot-box');
  box.setAttribute('role', 'img');
  box.setAttribute('aria-label', 'Steady-state amplitudes of x and θ against forcing frequency, with the linear prediction');

  const nu = Float64Array.from({ length: POINTS }, (_, i) => FROM_HZ + ((TO_HZ - FROM_HZ) * i) / (POINTS - 1));
  const empty = () => new Float64Array(POINTS).fill(NaN);
  let data = [nu, empty(), empty(), empty(), empty()];
  let marks = { natural: [], current: NaN };
  let runA = null;
  let session = null;
  let baseKey = '';

  const plot = new uPlot(
    {
      ...boxSize(box, 260),
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false }, y: { distr: 3 } },
      series: [
        { label: 'ν (Hz)' },
        line('x amplitude (m)', '#1864ab', { width: 3 }),
        line('x, linear (m)', '#1864ab', { dash: [4, 4] }),
        line('θ amplitude (rad)', '#d9480f', { width: 3 }),
        line('θ, linear (rad)', '#d9480f', { dash: [4, 4] }),
      ],
      axes: axes('Forcing frequency ν (Hz)', 'Amplitude (m, rad; log)'),
      hooks: { draw: [(u) => drawMarks(u)] },
    },
    data,
    box,
  );
  new ResizeObserver(() => plot.setSize(boxSize(box, 260))).observe(box);

  /** Vertical lines: the natural frequencies (dashed) and the current ν (solid). */
  function drawMarks(u) {
    const g = u.ctx;
    const { top, height } = u.bbox;
    const at = (v, colour, dash) => {
      const x = u.valToPos(v, 'x', true);
      if (!Number.isFinite(x)) return;
      g.save();
      g.strokeStyle = colour;
      g.setLineDash(dash);
      g.lineWidth = 2 * (window.devicePixelRatio || 1);
      g.beginPath();
      g.moveTo(x, top);
      g.lineTo(x, top + height);
      g.stroke();
      g.restore();
    };
    for (const v of marks.natural) if (v > 0) at(v, '#2b8a3e', [6, 6]);
    at(marks.current, '#16202b', []);
  }

  plot.over.addEventListener('click', (event) => {
    const v = plot.posToVal(event.offsetX, 'x');
    if (Number.isFinite(v) && v >= 0 && v <= 100) ctx.edit({ frequency: v });
  });

  const keyOf = (config) => JSON.stringify(Object.entries(config).filter(([k]) => k !== 'frequency'));

  function showStatus() {
    const stale = session && runA && keyOf(runA.config) !== baseKey;
    root.classList.toggle('stale', Boolean(stale));
    compute.textContent = stale ? 'Recompute' : 'Compute response';
    if (!session) status.textContent = 'Not computed yet.';
    else status.textContent = `${session.done} of ${session.total} frequencies${session.running ? ', computing' : ''}.${stale ? ' Stale: the set-up changed since; press Recompute.' : ''}`;
  }

  function start() {
    cancel();
    const config = runA.config;
    const xCol = 1 + measures().indexOf('x_amplitude');
    const thetaCol = 1 + measures().indexOf('theta_amplitude');
    data = [nu, empty(), data[2], empty(), data[4]];
    try {
      session = startSweep(config, [{ field: 'frequency', start: FROM_HZ, stop: TO_HZ, count: POINTS }], (done, total) => {
        progress.set(done, total);
        // Coarse to fine: each point shows its own value or the coarse one standing for it.
        for (let k = 0; k < POINTS; k++) {
          data[1][k] = session.value(k, xCol - 1);
          data[3][k] = session.value(k, thetaCol - 1);
        }
        plot.setData(data);
        showStatus();
      }, (error) => {
        progress.set(0, 0);
        if (error) status.textContent = `The response could not be computed: ${error.message}`;
        else showStatus();
      });
    } catch (error) {
      session = null;
      status.textContent = `The response could not be computed: ${error.message}`;
      return;
    }
    baseKey = keyOf(config);
    progress.set(0, session.total);
    showStatus();
  }

  function cancel() {
    if (!session?.running) return;
    session.cancel();
    progress.set(0, 0);
    showStatus();
    status.textContent += ' Cancelled.';
  }

  compute.addEventListener('click', start);
  damping.addEventListener('click', () => ctx.edit(DAMPING));
  csv.addEventListener('click', () => {
    if (!session) return;
    const header = ['frequency', ...measures()];
    download(new Blob([sweepCsv(header, session.rows, session.stride, session.have)], { type: 'text/csv' }), 'frequency-response.csv');
  });
  showStatus();

  return {
    /** New runs: the linear prediction and marks follow run A; the sweep goes stale. */
    update(a) {
      runA = a;
      const c = a.config;
      const linear = linearResponse(c, nu);
      data[2] = Float64Array.from({ length: POINTS }, (_, i) => linear[2 * i]);
      data[4] = Float64Array.from({ length: POINTS }, (_, i) => linear[2 * i + 1]);
      marks = { natural: Array.from(naturalFrequencies(c)), current: c.frequency };
      const undamped = c.b_cart === 0 && c.b_pivot === 0;
      note.textContent = `${undamped ? 'With no damping the motion never settles, so the measured amplitudes are not a steady state: add damping first. ' : ''}Amplitudes are half the peak-to-peak over the run's last quarter; dashed: the linear prediction at θ = 0. Natural frequencies: ${marks.natural.filter((v) => v > 0).map((v) => `${fmt(v)} Hz`).join(', ') || 'none'}. Click the plot to set ν.`;
      plot.setData(data);
      showStatus();
    },
    drawAt() {},
    plots: () => ({ response: plot }),
  };
}
