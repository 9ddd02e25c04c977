// The Control panel: the lesson's three set-ups, a Kick at the playback time, the LQR gain
// K and the closed-loop eigenvalues of the running set-up (live from the binding's `lqr()`,
// with an honest word when they say the controller cannot hold this pendulum), and the
// controller's force u(t) plotted beside the total force f(t) + u on the cart.
import { lqr } from '../pkg/cart_pendulum_wasm.js';
import { fmt, panel, element, timePlot, line, overTime } from './kit.js';

const DEG = Math.PI / 180;

/** The lesson's set-ups: each is a whole config (the rest of the fields default). */
export const CONTROL_PRESETS = [
  {
    id: 'balance',
    label: 'Balance (LQR) from 10° off upright',
    config: { controller: 'lqr', theta0: Math.PI - 10 * DEG, amplitude: 0, duration: 10 },
  },
  {
    id: 'swing-up',
    label: 'Swing up and balance from hanging',
    config: { controller: 'swing-up', theta0: 0.1, amplitude: 0, force_limit: 10, duration: 20 },
  },
  {
    id: 'robust',
    label: 'Robustness: designed for m₂ = 0.3 kg, plant m₂ = 0.6 kg',
    config: { controller: 'lqr', m2: 0.6, design_m2: 0.3, theta0: Math.PI - 10 * DEG, amplitude: 0, duration: 10 },
  },
];

/** The impulse a Kick gives when the config's own `kick_impulse` is 0 (N·s). */
const DEFAULT_KICK_N_S = 0.5;

const K_UNITS = ['N/m', 'N/rad', 'N·s/m', 'N·s/rad'];

/** `−5.495 ± 1.568i` for a conjugate pair, `−2.1` for a real eigenvalue. */
function eigenText([re, im]) {
  if (im === 0) return fmt(re);
  return `${fmt(re)} ${im < 0 ? '−' : '+'} ${fmt(Math.abs(im))}i`;
}

function build(box, ctx, kick) {
  const presets = element(box, 'div', 'control-presets', 'export-buttons');
  presets.setAttribute('role', 'group');
  presets.setAttribute('aria-label', 'Control set-ups');
  for (const p of CONTROL_PRESETS) {
    const button = element(presets, 'button', `control-preset-${p.id}`, '', p.label);
    button.type = 'button';
    button.addEventListener('click', () => ctx.load({ ...p.config }));
  }
  const kickButton = element(presets, 'button', 'control-kick', '', 'Kick');
  kickButton.type = 'button';
  kickButton.title = 'An impulse on the bob (or cart: "Kick" in Control) at the playback time; the run is recomputed from there';
  kickButton.addEventListener('click', kick);
  element(box, 'p', 'control-status', 'note').setAttribute('role', 'status');

  const design = element(box, 'div', 'control-design', '');
  const kLine = element(design, 'p', '', '');
  kLine.append('K = [ ');
  K_UNITS.forEach((unit, i) => {
    element(kLine, 'output', `control-k-${i}`, '');
    kLine.append(` ${unit}${i < 3 ? ', ' : ' ]'}`);
  });
  const eigLine = element(design, 'p', '', '');
  eigLine.append('Closed-loop eigenvalues (1/s), this plant under K: ');
  element(eigLine, 'output', 'control-eigenvalues', '');
  element(box, 'p', 'control-unstable', 'error').hidden = true;
  element(
    box,
    'p',
    '',
    'note',
    'u = −K (x, θ − π, ẋ, θ̇), saturated at the force limit, from the Riccati equation of the upright linearisation with the weights in Control. K is designed for design m₂ (0: the plant’s m₂); the eigenvalues are the actual plant’s.',
  );
  const figure = element(box, 'figure', '', 'plot');
  const plotBox = element(figure, 'div', 'control-plot', 'plot-box');
  element(figure, 'figcaption', '', '', 'Controller force u(t) beside the total force on the cart f(t) + u');
  return timePlot(
    plotBox,
    [line('u, controller', '#c0392b'), line('f + u, total', '#1f77b4')],
    'Force (N)',
    'Controller force u and total force over time',
    (t) => ctx.seek(t),
  );
}

/** The Control panel; `ctx.load(config)` starts a set-up, `ctx.edit(config)` changes the running one in place. */
export function create(container, ctx) {
  const box = panel(container, 'control', 'Control: balance it upside down');
  let run = null;
  let time = 0;
  const status = () => document.getElementById('control-status');

  function kick() {
    if (!run) return;
    const impulse = run.config.kick_impulse !== 0 ? run.config.kick_impulse : DEFAULT_KICK_N_S;
    try {
      ctx.edit({ ...run.config, kick_time: time, kick_impulse: impulse });
      status().textContent = `Kicked: ${fmt(impulse)} N·s on the ${run.config.kick_at} at t = ${time.toFixed(3)} s; the run is recomputed from there.`;
    } catch (error) {
      status().textContent = error.message;
    }
  }

  const { plot, moveHead } = build(box, ctx, kick);

  function showDesign(config) {
    const unstable = document.getElementById('control-unstable');
    let design;
    try {
      design = lqr(config);
    } catch (error) {
      for (let i = 0; i < 4; i++) document.getElementById(`control-k-${i}`).textContent = '—';
      document.getElementById('control-eigenvalues').textContent = '—';
      unstable.hidden = false;
      unstable.textContent = error.message;
      return;
    }
    design.k.forEach((k, i) => {
      document.getElementById(`control-k-${i}`).textContent = fmt(k);
    });
    document.getElementById('control-eigenvalues').textContent = design.closedLoopEigenvalues.map(eigenText).join(', ');
    const rate = design.unstableRate;
    unstable.hidden = rate === null;
    unstable.textContent =
      rate === null
        ? ''
        : `Unstable closed loop: an eigenvalue has real part ${fmt(rate)} 1/s > 0. This gain, designed for m₂ = ${fmt(config.design_m2 || config.m2)} kg, cannot hold this pendulum (m₂ = ${fmt(config.m2)} kg) up.`;
  }

  return {
    /** New runs: the design for A's config and A's force columns. */
    update(a) {
      run = a;
      showDesign(a.config);
      const none = a.config.controller === 'none';
      status().textContent = none ? 'No controller runs: choose one in Control, or a set-up above. K shows what LQR would use.' : '';
      const u = a.sim.controlForces();
      const data = overTime(a, [u, a.column('f')], null, [], plot.width);
      plot.setData(data);
      moveHead(time);
    },
    /** The playhead follows playback; a Kick acts at this time. */
    drawAt(t) {
      time = t;
      moveHead(t);
    },
    plots: () => ({ control: plot }),
  };
}
