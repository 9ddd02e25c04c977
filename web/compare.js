// Compare mode: a second run B beside the page's run A. B is A's config plus the fields
// changed while the controls edit B ("overrides"), so B follows every other change to A.
import { runOf } from './run.js';
import { startRun } from './long-run.js';
import { fieldTable, describeValue } from './fields.js';

const $ = (id) => document.getElementById(id);

/** The fields of `config` that differ from `base`, in table order. */
function differences(config, base) {
  const out = {};
  for (const f of fieldTable()) {
    if (config[f.name] !== undefined && config[f.name] !== base[f.name]) out[f.name] = config[f.name];
  }
  return out;
}

/**
 * Compare mode's state and its panel (#compare-panel). `ctx`: `runA()` (the page's run A),
 * `presets` (the binding's), `loadConfig(config)` (makes A that config, which re-runs B
 * through `rerun`), `showConfig(config)` (shows a config in the controls) and `changed()`
 * (run B changed: redraw).
 */
export function createCompare(ctx) {
  // `restoreIntegrator`: A's integrator before "Report's Euler vs RK4" put A on the report's
  // Euler, given back when that comparison ends.
  const state = { on: false, editing: 'A', overrides: {}, run: null, restoreIntegrator: null };
  const configA = () => ctx.runA().config;
  const configB = () => ({ ...configA(), ...state.overrides });

  // B's long run in flight (long-run.js): its first seconds show while the rest is stepped.
  let job = null;

  function setRun(run) {
    job?.cancel();
    job = null;
    ctx.computing?.(null);
    state.run?.free();
    state.run = run;
  }

  /** Makes a run of `config` run B: at once, or its first seconds and the rest later. */
  function startB(config) {
    const started = startRun(config, {
      done(run) {
        job = null;
        ctx.computing?.(null);
        state.run?.free();
        state.run = run;
        ctx.changed();
      },
      progress: (fraction) => ctx.computing?.(fraction),
    });
    setRun(started.run);
    job = started.job ?? null;
    if (job) ctx.computing?.(0);
    return started.run;
  }

  function showPanel() {
    $('compare-toggle').setAttribute('aria-pressed', String(state.on));
    $('compare-toggle').textContent = state.on ? 'Stop comparing (remove run B)' : 'Compare with a run B';
    $('edit-b').disabled = !state.on;
    $(state.editing === 'B' ? 'edit-b' : 'edit-a').checked = true;
    $('controls').dataset.editing = state.editing;
    const diffs = fieldTable()
      .filter((f) => f.name in state.overrides)
      .map((f) => describeValue(f, state.overrides[f.name]));
    let text;
    if (!state.on) text = 'One run. “Compare” adds a run B that starts as a copy of A and differs in whatever you change while the controls edit B.';
    else if (diffs.length === 0) text = 'Run B is a copy of A: set the controls to edit run B and change something.';
    else text = `Run B (dashed) differs from A in: ${diffs.join('; ')}.`;
    $('compare-diff').textContent = text;
  }

  function setEditing(which) {
    state.editing = state.on ? which : 'A';
    ctx.showConfig(state.editing === 'B' ? configB() : configA());
    showPanel();
  }

  function setOn(on) {
    state.on = on;
    if (!on) state.overrides = {};
    const restore = state.restoreIntegrator;
    state.restoreIntegrator = null;
    // Only if A is still where the comparison put it: a later choice of the user's stays.
    if (!on && restore && configA().integrator === 'seed-euler') ctx.loadConfig({ ...configA(), integrator: restore });
    compare.rerun();
    ctx.changed();
    // A new run B is a copy of A; the next change the user makes is B's.
    setEditing(on ? 'B' : 'A');
  }

  /** One click: A becomes `config`, B differs from it in `overrides`. */
  function quick(config, overrides) {
    state.on = true;
    state.overrides = { ...overrides };
    state.editing = 'A';
    state.restoreIntegrator = null;
    ctx.loadConfig(config);
    showPanel();
  }

  const presetConfig = (n) => ctx.presets.find((p) => p.number === n)?.config;
  const integrator = () => configA().integrator;

  $('compare-toggle').addEventListener('click', () => setOn(!state.on));
  for (const radio of document.querySelectorAll('input[name="edit-target"]')) {
    radio.addEventListener('change', () => radio.checked && setEditing(radio.value));
  }
  $('compare-sin-cos').addEventListener('click', () => quick({ ...presetConfig(2), integrator: integrator() }, { waveform: 'cos' }));
  $('compare-euler-rk4').addEventListener('click', () => {
    const before = integrator();
    quick({ ...configA(), integrator: 'seed-euler' }, { integrator: 'rk4' });
    state.restoreIntegrator = before;
  });
  $('compare-m2').addEventListener('click', () => quick({ ...presetConfig(4), m2: 0.3, integrator: integrator() }, { m2: 1 }));
  // A preset loads into A; the controls then show A, so they edit A.
  $('preset').addEventListener('change', () => state.editing === 'B' && setEditing('A'));
  showPanel();

  const compare = {
    /** Run B, or null outside compare mode (or when B's config cannot run). */
    runB: () => state.run,
    /** True when the controls edit run B. */
    editingB: () => state.on && state.editing === 'B',
    /** The config of the run the controls edit. */
    editedConfig: () => (compare.editingB() ? configB() : configA()),
    /** Re-runs B after A changed (B follows A except in its overrides). */
    rerun() {
      $('compare-error').textContent = '';
      if (!state.on) {
        setRun(null);
        return;
      }
      try {
        startB(configB());
      } catch (error) {
        setRun(null);
        $('compare-error').textContent = `Run B cannot run: ${error?.message ?? error}`;
      }
    },
    /** Makes `candidate` run B (throws the core's Error, keeping B as it was). */
    setB(candidate) {
      // startRun throws before anything changes, so a refused B keeps B as it was.
      const run = startB(candidate);
      state.overrides = differences(run.config, configA());
      $('compare-error').textContent = '';
      showPanel();
      ctx.changed();
    },
    /** Compare mode in a permalink: `{ on, overrides }`. */
    linkState: () => ({ on: state.on, overrides: { ...state.overrides } }),
    /** Turns compare mode on with B = A's config plus `overrides`; throws the core's Error. */
    restore(overrides) {
      const run = runOf({ ...configA(), ...overrides });
      state.on = true;
      state.overrides = differences(run.config, configA());
      setRun(run);
      state.editing = 'A';
      showPanel();
      ctx.changed();
    },
    /** For the test hook: the mode, the edited run and B's overrides. */
    snapshot: () => ({ on: state.on, editing: state.editing, overrides: { ...state.overrides }, config: state.run ? { ...state.run.config } : null }),
  };
  return compare;
}
