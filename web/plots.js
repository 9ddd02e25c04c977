// The three time plots (the report's Figures 5–8 style), with a playhead that follows playback.
import uPlot from './vendor/uPlot.esm.js';

const SPECS = [
  { id: 'plot-x', label: 'Cart position x (m)', short: 'x (m)', stroke: '#1864ab' },
  { id: 'plot-theta', label: 'Angle θ (°)', short: 'θ (°)', stroke: '#c92a2a' },
  { id: 'plot-f', label: 'Force f (N)', short: 'f (N)', stroke: '#2b8a3e' },
];

const AXIS_FONT = '14px system-ui, sans-serif';
const LABEL_FONT = 'bold 14px system-ui, sans-serif';

function options(spec, width, height) {
  return {
    width,
    height,
    legend: { show: false },
    // One sync key: hovering one plot shows the same time on the other two.
    cursor: { sync: { key: 'cart-pendulum' }, drag: { x: false, y: false } },
    scales: { x: { time: false } },
    series: [
      { label: 'Time t (s)' },
      { label: spec.short, stroke: spec.stroke, width: 2, points: { show: false } },
    ],
    axes: [
      { label: 'Time t (s)', font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 44 },
      { label: spec.label, font: AXIS_FONT, labelFont: LABEL_FONT, labelSize: 26, size: 64 },
    ],
  };
}

function boxSize(box) {
  const r = box.getBoundingClientRect();
  return { width: Math.max(200, Math.floor(r.width)), height: Math.max(120, Math.floor(r.height)) };
}

/**
 * Builds the plots inside #plot-x, #plot-theta and #plot-f. `onSeek(t)` is called when a plot
 * is clicked, so a click on a curve moves playback there.
 */
export function createPlots(onSeek) {
  const empty = [new Float64Array(0), new Float64Array(0)];
  const plots = SPECS.map((spec) => {
    const box = document.getElementById(spec.id);
    // uPlot paints its axis labels on canvas; this names the plot for screen readers.
    box.setAttribute('role', 'img');
    box.setAttribute('aria-label', `${spec.label} against Time t (s)`);
    const { width, height } = boxSize(box);
    const plot = new uPlot(options(spec, width, height), empty, box);
    const head = document.createElement('div');
    head.className = 'playhead';
    plot.over.appendChild(head);
    plot.over.addEventListener('click', (event) => {
      const t = plot.posToVal(event.offsetX, 'x');
      if (Number.isFinite(t)) onSeek(t);
    });
    return { box, plot, head };
  });

  let time = 0;
  let data = { t: empty[0], x: empty[1], theta: empty[1], f: empty[1] };

  function placeHeads() {
    for (const { plot, head } of plots) {
      const left = plot.valToPos(time, 'x');
      // Hidden until there is data: valToPos is NaN on an empty scale.
      head.hidden = !Number.isFinite(left);
      if (Number.isFinite(left)) head.style.transform = `translateX(${left}px)`;
    }
  }

  const resize = new ResizeObserver(() => {
    for (const { box, plot } of plots) plot.setSize(boxSize(box));
    placeHeads();
  });
  for (const { box } of plots) resize.observe(box);

  return {
    /** Replaces every curve; arrays are plotted as given (the e2e tests read them back). */
    setData(t, x, thetaDeg, f) {
      data = { t, x, theta: thetaDeg, f };
      plots[0].plot.setData([t, x]);
      plots[1].plot.setData([t, thetaDeg]);
      plots[2].plot.setData([t, f]);
      placeHeads();
    },
    /** Moves the playhead (vertical line) to time `t` (s). */
    setTime(t) {
      time = t;
      placeHeads();
    },
    data() {
      return data;
    },
    /** The live plots' axis labels, `[[x label, y label], …]`, as uPlot draws them. */
    axisLabels() {
      return plots.map(({ plot }) => plot.axes.map((axis) => axis.label));
    },
  };
}
