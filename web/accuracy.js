// The accuracy warning beside the scene: a run whose energy balance (E − W_f + W_d against
// E₀) drifts by more than ACCURACY_LIMIT_PERCENT shows energy that no force or damping put
// in or took out: the integrator's error, which for the report's Euler is the lesson itself.
// The CLI prints the same sentence on stderr (crates/cart-pendulum-cli/src/accuracy.rs).
import { runOf } from './run.js';

/** Above this energy balance error (% of E₀, or of the run's largest E) a run is flagged. */
export const ACCURACY_LIMIT_PERCENT = 5;

// How the sentence names each integrator.
const SPOKEN = { 'seed-euler': 'the report’s Euler', 'semi-implicit-euler': 'semi-implicit Euler', rk4: 'RK4', dopri5: 'Dormand–Prince' };

/** A percentage as the warning prints it: 98.6, or 1e-9 for tiny ones (as the CLI's {:.0e}). */
function percentText(v) {
  const a = Math.abs(v);
  if (a === 0) return '0';
  return a >= 0.1 ? a.toFixed(1) : a.toExponential(0);
}

/** A time to the microsecond, as the CLI prints it. */
const timeText = (t_s) => String(Math.round(t_s * 1e6) / 1e6);

/**
 * The warning for `run`, or '' when its energy balance stays within the limit (or it
 * diverged: the divergence note says more). `rk4Percent(config)` gives the largest balance
 * error of an RK4 run of the same set-up, or undefined when that one diverges too.
 */
export function accuracyWarning(run, rk4Percent) {
  // A preview's first seconds are not the run; the whole run is judged when it is there.
  if (run.partial || run.divergedAt() !== undefined || run.samples < 2) return '';
  const { max, atTime } = run.energyBalance();
  if (!(Math.abs(max) > ACCURACY_LIMIT_PERCENT)) return '';
  const integrator = run.config.integrator;
  const who = SPOKEN[integrator] ?? integrator;
  const verb = max > 0 ? 'added' : 'lost';
  let text = `${who} has ${verb} ${percentText(max)} % energy by t = ${timeText(atTime)} s that no force or damping accounts for: integrator error, not physics`;
  if (integrator === 'seed-euler') text += ' (the report’s lesson)';
  if (integrator === 'rk4' || integrator === 'dopri5') return `${text}; a smaller Δt reduces it`;
  const rk4 = rk4Percent(run.config);
  if (rk4 === undefined) return `${text}; RK4 at the same Δt diverges`;
  return `${text}; RK4 at the same Δt ${rk4 > 0 ? 'adds' : rk4 < 0 ? 'loses' : 'changes'} ${percentText(rk4)} %`;
}

/** The largest energy balance error (%) of an RK4 run of `config`, undefined if it diverges. */
function rk4PercentOf(config) {
  const run = runOf({ ...config, integrator: 'rk4' });
  try {
    return run.divergedAt() === undefined ? run.energyBalance().max : undefined;
  } finally {
    run.free();
  }
}

/** The warning line `box` (hidden when no run needs it); `update(a, b)` after new runs. */
export function createAccuracyNote(box) {
  return {
    /** Words the warning for run A and, in compare mode, run B. */
    update(a, b) {
      const lines = [];
      const textA = accuracyWarning(a, rk4PercentOf);
      if (textA) lines.push(b ? `Run A: ${textA}.` : `Accuracy: ${textA}.`);
      const textB = b && accuracyWarning(b, rk4PercentOf);
      if (textB) lines.push(`Run B: ${textB}.`);
      box.textContent = lines.join(' ');
      box.hidden = lines.length === 0;
    },
  };
}
