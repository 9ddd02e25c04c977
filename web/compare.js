// Compare mode: a second run B beside the page's run A. B is A's config plus the fields
// changed while the controls edit B ("overrides"), so B follows every other change to A.
import { Simulator, integrators } from './pkg/cart_pendulum_wasm.js';

const DEG = 180 / Math.PI;
const $ = (id) => document.getElementById(id);

// How the "B differs in" line names each field: symbol, unit, and whether it shows degrees.
const NAMES = {
  m1: ['m₁', 'kg'],
  m2: ['m₂', 'kg'],
  l: ['l', 'm'],
  g: ['g', 'm/s²'],
  b_cart: ['b_cart', 'N·s/m'],
  b_pivot: ['b_pivot', 'N·m·s/rad'],
  amplitude: ['A', 'N'],
  frequency: ['ν', 'Hz'],
  phase: ['φ', '°', true],
  waveform: ['waveform', ''],
  x0: ['x₀', 'm'],
  theta0: ['θ₀', '°', true],
  xdot0: ['ẋ₀', 'm/s'],
  thetadot0: ['θ̇₀', '°/s', true],
  dt: ['Δt', 's'],
  duration: ['duration', 's'],
  integrator: ['integrator', ''],
};

function describe(field, value) {
  const [name, unit, degrees] = NAMES[field] ?? [field, ''];
  if (field === 'integrator') {
    return `${name}: ${integrators().find((i) => i.name === value)?.label ?? value}`;
  }
  const shown = typeof value === 'number' ? String(Number((degrees ? value * DEG : value).toPrecision(6))) : value;
  return `${name} = ${shown}${unit ? (unit === '°' ? '°' : ` ${unit}`) : ''}`;
}

/** Runs `config` into a run object `{ sim, config, rows, forces, samples }`; throws the core's Error. */
export function runConfig(config) {
  const sim = new Simulator(config);
  let rows;
  try {
    rows = sim.run();
  } catch (error) {
    sim.free();
    throw error;
  }
  return { sim, config: sim.config(), rows, forces: sim.forces(), samples: sim.sampleCount() };
}

/**
 * Compare mode's state and its panel (#compare-panel). `ctx` gives the page's
 * `app` (for A's config and presets), `loadConfig(candidate)` (makes A that config),
 * `showConfig(config)` (shows a config in the controls) and `changed()` (B changed: redraw).
 */
export function createCompare(ctx) {
  const state = { on: false, editing: 'A', overrides: {}, run: null };

  const configB = () => ({ ...ctx.app.config, ...state.overrides });

  function setRun(run) {
    state.run?.sim.free();
    state.run = run;
  }

  function showPanel() {
    $('compare-toggle').setAttribute('aria-pressed', String(state.on));
    $('compare-toggle').textContent = state.on ? 'Stop comparing (remove run B)' : 'Compare with a run B';
    $('edit-b').disabled = !state.on;
    $(state.editing === 'B' ? 'edit-b' : 'edit-a').checked = true;
    $('controls').dataset.editing = state.editing;
    const diffs = Object.entries(state.overrides).map(([k, v]) => describe(k, v));
    let text;
    if (!state.on) text = 'One run. “Compare” adds a run B that starts as a copy of A and differs in whatever you change while the controls edit B.';
    else if (diffs.length === 0) text = 'Run B is a copy of A: set the controls to edit run B and change something.';
    else text = `Run B (dashed) differs from A in: ${diffs.join('; ')}.`;
    $('compare-diff').textContent = text;
  }

  function setEditing(which) {
    state.editing = state.on ? which : 'A';
    ctx.showConfig(state.editing === 'B' ? configB() : ctx.app.config);
    showPanel();
  }

  /** Re-runs B after A changed (B follows A except in its overrides). */
  function rerun() {
    $('compare-error').textContent = '';
    if (!state.on) {
      setRun(null);
      return;
    }
    try {
      setRun(runConfig(configB()));
    } catch (error) {
      setRun(null);
      $('compare-error').textContent = `Run B cannot run: ${error?.message ?? error}`;
    }
  }

  function setOn(on) {
    state.on = on;
    if (!on) state.overrides = {};
    rerun();
    ctx.changed();
    // A new run B is a copy of A; the next change the user makes is B's.
    setEditing(on ? 'B' : 'A');
  }

  /** One click: A becomes `configA`, B differs from it in `overrides`. */
  function quick(configA, overrides) {
    state.on = true;
    state.overrides = { ...overrides };
    state.editing = 'A';
    ctx.loadConfig(configA); // runs A, and through the page's hook re-runs B
    showPanel();
  }

  const presetConfig = (n) => ctx.app.presets.find((p) => p.number === n)?.config;
  const integrator = () => ctx.app.config?.integrator ?? 'rk4';

  $('compare-toggle').addEventListener('click', () => setOn(!state.on));
  for (const radio of document.querySelectorAll('input[name="edit-target"]')) {
    radio.addEventListener('change', () => {
      if (radio.checked) setEditing(radio.value);
    });
  }
  $('compare-sin-cos').addEventListener('click', () =>
    quick({ ...presetConfig(2), integrator: integrator() }, { waveform: 'cos' }),
  );
  $('compare-euler-rk4').addEventListener('click', () =>
    quick({ ...ctx.app.config, integrator: 'seed-euler' }, { integrator: 'rk4' }),
  );
  $('compare-m2').addEventListener('click', () =>
    quick({ ...presetConfig(4), m2: 0.3, integrator: integrator() }, { m2: 1 }),
  );
  // A preset loads into A; the controls then show A, so they edit A.
  $('preset').addEventListener('change', () => {
    if (state.editing === 'B') setEditing('A');
  });
  showPanel();

  return {
    state,
    configB,
    rerun,
    /** For permalinks (permalink.js): B's state, and B restored from a link. */
    link: {
      read: () => ({ on: state.on, overrides: { ...state.overrides } }),
      /** Run B's Simulator, or null (export.js: "CSV of run B"). */
      simulator: () => state.run?.sim ?? null,
      /** Turns compare mode on with B = A's config plus `overrides`; throws the core's Error. */
      restore(overrides) {
        const run = runConfig({ ...ctx.app.config, ...overrides });
        state.on = true;
        state.overrides = {};
        for (const [k, v] of Object.entries(run.config)) {
          if (v !== ctx.app.config[k]) state.overrides[k] = v;
        }
        setRun(run);
        state.editing = 'A';
        showPanel();
        ctx.changed();
      },
    },
    editingB: () => state.on && state.editing === 'B',
    /** Makes `candidate` run B (throws the core's Error, keeping B as it was). */
    setB(candidate) {
      const run = runConfig(candidate);
      const overrides = {};
      for (const [k, v] of Object.entries(run.config)) {
        if (v !== ctx.app.config[k]) overrides[k] = v;
      }
      state.overrides = overrides;
      setRun(run);
      $('compare-error').textContent = '';
      showPanel();
      ctx.changed();
    },
  };
}
