// Phase portraits: θ̇ against θ and ẋ against x over the whole run, with a dot at the
// playback time.
import uPlot from '../vendor/uPlot.esm.js';
import { B_STROKE, B_DASH, thinPath } from '../plots.js';
import { panel, element, axes, boxSize } from './kit.js';

const DEG = 180 / Math.PI;
const MIN_HEIGHT = 220;

// Each portrait: its box, the columns it plots (and their scale to display units), labels.
const PORTRAITS = [
  { id: 'plot-phase-theta', x: 'theta', y: 'thetadot', scale: DEG, xLabel: 'Angle θ (°)', yLabel: 'Angular velocity θ̇ (°/s)', stroke: '#c92a2a' },
  { id: 'plot-phase-x', x: 'x', y: 'xdot', scale: 1, xLabel: 'Cart position x (m)', yLabel: 'Cart velocity ẋ (m/s)', stroke: '#1864ab' },
];

// A polyline through (x, y) pairs in order: uPlot's own line builder assumes sorted x and
// decimates on that assumption, which would scramble a phase portrait.
function xyPath(u, seriesIdx) {
  const [xs, ys] = u.data[seriesIdx];
  const path = new Path2D();
  for (let i = 0; i < xs.length; i++) {
    const px = u.valToPos(xs[i], 'x', true);
    const py = u.valToPos(ys[i], 'y', true);
    if (i === 0) path.moveTo(px, py);
    else path.lineTo(px, py);
  }
  return { stroke: path, fill: null, clip: null, band: null, gaps: null, flags: 0 };
}

function portrait(box, spec) {
  box.setAttribute('role', 'img');
  box.setAttribute('aria-label', `Phase portrait: ${spec.yLabel} against ${spec.xLabel}`);
  const empty = [new Float64Array(1), new Float64Array(1)];
  const plot = new uPlot(
    {
      mode: 2,
      ...boxSize(box, MIN_HEIGHT),
      legend: { show: false },
      cursor: { show: false },
      scales: { x: { time: false } },
      series: [
        {},
        { label: 'run A', stroke: spec.stroke, width: 1.5, paths: xyPath, points: { show: false } },
        { label: 'run B', stroke: B_STROKE, dash: B_DASH, width: 1.5, paths: xyPath, points: { show: false }, show: false },
      ],
      axes: axes(spec.xLabel, spec.yLabel),
    },
    [null, empty, empty],
    box,
  );
  const dots = ['phase-dot', 'phase-dot phase-dot-b'].map((cls) => element(plot.over, 'div', '', cls));
  return { box, plot, dots, spec };
}

const path = (run, spec) => thinPath([run.column(spec.x, spec.scale), run.column(spec.y, spec.scale)]);

/** The phase-portrait instrument in `container`. */
export function create(container) {
  const section = panel(container, 'phase', 'Phase portraits');
  const pair = element(section, 'div', '', 'phase-pair');
  const portraits = PORTRAITS.map((spec) => portrait(element(pair, 'div', spec.id, 'plot-box phase-box'), spec));
  element(section, 'p', '', 'note', 'Each curve is the whole run; the dot is the playback time.');
  let runs = [null, null];
  let time = 0;

  function placeDots() {
    for (const { plot, dots, spec } of portraits) {
      runs.forEach((run, k) => {
        const dot = dots[k];
        if (!run) {
          dot.hidden = true;
          return;
        }
        const i = run.indexAt(time);
        const px = plot.valToPos(run[spec.x](i) * spec.scale, 'x');
        const py = plot.valToPos(run[spec.y](i) * spec.scale, 'y');
        const ok = Number.isFinite(px) && Number.isFinite(py);
        dot.hidden = !ok;
        if (ok) dot.style.transform = `translate(${px}px, ${py}px)`;
      });
    }
  }

  new ResizeObserver(() => {
    for (const p of portraits) p.plot.setSize(boxSize(p.box, MIN_HEIGHT));
    placeDots();
  }).observe(pair);

  return {
    /** New runs: each whole curve, B's dashed beside A's. */
    update(a, b) {
      runs = [a, b];
      for (const { plot, spec } of portraits) {
        const pa = path(a, spec);
        if (plot.series[2].show !== Boolean(b)) plot.setSeries(2, { show: Boolean(b) });
        plot.setData([null, pa, b ? path(b, spec) : pa]);
      }
    },
    /** The dots at time `t_s`. */
    drawAt(t_s) {
      time = t_s;
      placeDots();
    },
    /** For tests: the live plots. */
    plots: () => ({ phaseTheta: portraits[0].plot, phaseX: portraits[1].plot }),
  };
}
