// The teaching instruments wired into the page: compare mode's run B (plots, ghost in the
// scene, readouts), reversal markers, the energy/error/phase/equation-(25) instruments and
// drag-to-set. app.js calls `afterRun()` after each run of A, `render(index)` after each
// frame, and `drawScene(...)` to paint the canvas.
import { Scene } from './pkg/cart_pendulum_wasm.js';
import { createInstruments, analyse } from './instruments.js';
import { createCompare } from './compare.js';
import { wireDrag } from './drag.js';
import { B_STROKE } from './plots.js';

const DEG = 180 / Math.PI;
const $ = (id) => document.getElementById(id);

/** Flat `[t, x, t, x, …]` at each reversal time of `run`, for the x plot's markers. */
function markerPoints(run) {
  const out = [];
  const dt = run.config.dt;
  for (const t of run.reversals) {
    const i = Math.min(run.samples - 1, Math.round(t / dt));
    out.push(t, run.rows[i * 5 + 1]);
  }
  return out;
}

function rowAt(run, i) {
  const b = i * 5;
  return { t: run.rows[b], x: run.rows[b + 1], theta: run.rows[b + 2], xdot: run.rows[b + 3], thetadot: run.rows[b + 4], f: run.forces[i] };
}

/** The sample times of a run not yet analysed. */
function times(run) {
  return Float64Array.from({ length: run.samples }, (_, i) => run.rows[i * 5]);
}

function indexAt(run, t) {
  return Math.min(run.samples - 1, Math.max(0, Math.round(t / run.config.dt)));
}

/** The range of cart positions a run needs framed, widened so a longer rod of B fits too. */
function xRange(run, lFrame) {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < run.samples; i++) {
    const x = run.rows[i * 5 + 1];
    if (x < lo) lo = x;
    if (x > hi) hi = x;
  }
  const extra = Math.max(0, run.config.l - lFrame);
  return [lo - extra, hi + extra];
}

function maxForce(run) {
  let m = 0;
  for (let i = 0; i < run.samples; i++) m = Math.max(m, Math.abs(run.forces[i]));
  return m;
}

/**
 * `ctx`: the page's `app`, and its `loadConfig(candidate)`, `showConfig(config)`,
 * `set(field, value)` (commit one field of the edited run and show it), `seek(t)`,
 * `pause()` and `render()`.
 */
export function createTeaching(ctx) {
  const { app } = ctx;
  const instruments = createInstruments((t) => ctx.seek(t));
  let runA = null;
  let scene = null; // what the canvas is drawn with: framed to A and B
  let frozen = null; // the framing kept while dragging, so the figure follows the pointer
  let follow = null; // "Follow the cart": a framing around the cart, rebuilt every frame
  let shown = null; // the framing the canvas shows now: what drag-to-set and tests map with

  function runB() {
    return compare.state.run;
  }

  let pending = 0; // the animation frame that will bring the instruments up to date, or 0

  /** What must follow a run at once: B's curves on the time plots and the scene's framing. */
  function refresh() {
    if (!runA) return;
    const b = runB();
    app.plots.setRunB(
      b && {
        t: b.t ?? times(b),
        x: Float64Array.from({ length: b.samples }, (_, i) => b.rows[i * 5 + 1]),
        theta: Float64Array.from({ length: b.samples }, (_, i) => b.rows[i * 5 + 2] * DEG),
        f: b.forces.slice(0, b.samples),
      },
    );
    $('compare-legend').hidden = !b;
    $('readouts-b').hidden = !b;
    // One framing for both runs, on A's rod length.
    const l = runA.config.l;
    let [lo, hi] = xRange(runA, l);
    let f = maxForce(runA);
    if (b) {
      const [bl, bh] = xRange(b, l);
      lo = Math.min(lo, bl);
      hi = Math.max(hi, bh);
      f = Math.max(f, maxForce(b));
    }
    if (scene && scene !== frozen) scene.free();
    scene = new Scene(l, lo, hi, f);
    shown = null; // until the next frame is drawn, map with the new framing
    // The instruments' analysis and plots wait for the next frame, and a slider dragged
    // faster than frames come computes them once per frame, not once per event.
    if (!pending) pending = requestAnimationFrame(refreshInstruments);
  }

  /** Energies, reversals and deviation of both runs, then every instrument and marker. */
  function refreshInstruments() {
    pending = 0;
    if (!runA) return;
    if (!runA.energies) analyse(runA);
    const b = runB();
    if (b && !b.energies) analyse(b);
    app.plots.setMarkers(markerPoints(runA), b ? markerPoints(b) : []);
    $('reversals-a').textContent = String(runA.reversals.length);
    $('reversals-b').textContent = b ? String(b.reversals.length) : '0';
    $('reversals-b-box').hidden = !b;
    instruments.setRuns(runA, b);
    ctx.render();
  }

  /** Brings the instruments up to date now (the test hook reads them without waiting). */
  function flush() {
    if (!pending) return;
    cancelAnimationFrame(pending);
    refreshInstruments();
  }

  const compare = createCompare({
    app,
    loadConfig: (c) => ctx.loadConfig(c),
    showConfig: (c) => ctx.showConfig(c),
    changed: () => {
      refresh();
      // Re-plot A with (or without) B beside it.
      const d = app.plotData;
      if (d) app.plots.setData(d.t, d.x, d.theta, d.f);
      ctx.render();
      // Run B changed: the permalink and "CSV of run B" follow (app.js listens).
      document.dispatchEvent(new CustomEvent('cartpendulum:run'));
    },
  });

  /** The run the controls edit, at the time on screen: what drag-to-set moves. */
  function figure() {
    const run = compare.editingB() ? runB() : runA;
    if (!run) return null;
    const r = rowAt(run, indexAt(run, app.time));
    return { x: r.x, theta: r.theta, l: run.config.l, x0: run.config.x0, theta0: run.config.theta0 };
  }

  wireDrag({
    canvas: $('scene'),
    figure,
    scene: () => frozen ?? shown ?? scene,
    begin() {
      ctx.pause();
      ctx.seek(0);
      frozen = shown ?? scene;
    },
    end() {
      if (frozen !== scene && frozen !== follow) frozen?.free();
      frozen = null;
      ctx.render();
    },
    set: (field, value) => ctx.set(field, value),
  });

  const followCart = $('follow-cart');
  followCart.addEventListener('change', () => ctx.render());

  /** The report's framing for a cart standing at `x`, at the run's force scale. */
  function followView(x) {
    if (follow && follow !== frozen) follow.free();
    follow = new Scene(scene.l, x, x, scene.forceMax);
    return follow;
  }

  /** Ticks on the track every "nice" fraction of the rod length, labelled in metres, so
   * that motion shows in a view that moves with the cart. */
  function drawTrackScale(ctx2d, view, w, h, l) {
    const raw = l / 2;
    const pow = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 5, 10].map((k) => k * pow).find((v) => v >= raw);
    const left = view.xMin - 2 * l;
    const right = view.xMax + 2 * l;
    ctx2d.save();
    ctx2d.strokeStyle = '#495057';
    ctx2d.fillStyle = '#495057';
    ctx2d.lineWidth = 1;
    ctx2d.font = '12px system-ui, sans-serif';
    ctx2d.textAlign = 'center';
    ctx2d.textBaseline = 'top';
    for (let k = Math.ceil(left / step); k * step <= right; k++) {
      const [px, py] = view.toPixel(w, h, k * step, 0);
      if (px < 0 || px > w) continue;
      ctx2d.beginPath();
      ctx2d.moveTo(px, py);
      ctx2d.lineTo(px, py + (k % 2 === 0 ? 10 : 6));
      ctx2d.stroke();
      // Labels too close to an edge would be cut in half.
      if (k % 2 === 0 && px > 24 && px < w - 24) {
        ctx2d.fillText(`${Number((k * step).toPrecision(6))} m`, px, py + 12);
      }
    }
    ctx2d.restore();
  }

  function drawGhost(ctx2d, view, w, h, r) {
    const { l } = r;
    const s = view.pixelsPerMetre(w, h);
    const d = l / 8;
    const H = l / 4;
    const W = (2.5 * l) / 4;
    const pivotY = d + H / 2;
    const p = (wx, wy) => view.toPixel(w, h, wx, wy);
    ctx2d.save();
    ctx2d.strokeStyle = B_STROKE;
    ctx2d.fillStyle = B_STROKE;
    ctx2d.lineWidth = 3;
    ctx2d.setLineDash([8, 6]);
    ctx2d.globalAlpha = 0.85;
    const tl = p(r.x - W / 2, d + H);
    ctx2d.strokeRect(tl[0], tl[1], W * s, H * s);
    const pivot = p(r.x, pivotY);
    const bob = p(r.x + l * Math.sin(r.theta), pivotY - l * Math.cos(r.theta));
    ctx2d.beginPath();
    ctx2d.moveTo(pivot[0], pivot[1]);
    ctx2d.lineTo(bob[0], bob[1]);
    ctx2d.stroke();
    ctx2d.setLineDash([]);
    ctx2d.beginPath();
    ctx2d.arc(bob[0], bob[1], Math.max(5, 0.15 * (l / 4) * s), 0, 2 * Math.PI);
    ctx2d.lineWidth = 3;
    ctx2d.stroke();
    ctx2d.globalAlpha = 1;
    ctx2d.font = 'bold 16px system-ui, sans-serif';
    ctx2d.fillText('B', tl[0] + W * s + 4, tl[1] - 2);
    ctx2d.restore();
  }

  return {
    /** After each run of A: re-run B (it follows A), reframe now, analyse in the next frame. */
    afterRun() {
      // Analysed in the next frame (refreshInstruments); drawing needs only the rows.
      runA = { sim: app.simulator, config: app.config, rows: app.rows, forces: app.forces, samples: app.samples };
      compare.rerun();
      refresh();
    },

    /** Paints A at sample `i`, and B's ghost at the same time, framed to both. */
    drawScene(ctx2d, i, w, h, ratio) {
      if (!runA || !scene) return;
      const a = rowAt(runA, i);
      const view = frozen ?? (followCart.checked ? followView(a.x) : scene);
      shown = view;
      view.draw(ctx2d, w, h, ratio, a.x, a.theta, a.f);
      if (view !== scene) drawTrackScale(ctx2d, view, w, h, runA.config.l);
      const b = runB();
      if (b) drawGhost(ctx2d, view, w, h, { ...rowAt(b, indexAt(b, a.t)), l: b.config.l });
    },

    /** After each frame: B's readouts and every instrument's playback marker. */
    render(i) {
      const b = runB();
      const t = runA ? runA.rows[i * 5] : 0;
      let ib = 0;
      if (b) {
        ib = indexAt(b, t);
        const r = rowAt(b, ib);
        $('readout-b-t').textContent = r.t.toFixed(3);
        $('readout-b-x').textContent = r.x.toFixed(3);
        $('readout-b-theta').textContent = (r.theta * DEG).toFixed(1);
        $('readout-b-xdot').textContent = r.xdot.toFixed(3);
        $('readout-b-thetadot').textContent = (r.thetadot * DEG).toFixed(1);
        $('readout-b-f').textContent = r.f.toFixed(3);
      }
      // While an update is pending the instruments still hold the previous runs.
      if (runA && !pending) instruments.render(t, i, ib);
    },

    editingB: () => compare.editingB(),
    configB: () => compare.configB(),
    setB: (candidate) => compare.setB(candidate),
    /** Compare mode's state for permalinks: `{ read(), restore(overrides) }`. */
    compareLink: compare.link,

    /** Read-only view for the e2e tests. */
    testHook: Object.freeze({
      compare: () => ({
        on: compare.state.on,
        editing: compare.state.editing,
        overrides: { ...compare.state.overrides },
        config: compare.state.run ? { ...compare.state.run.config } : null,
      }),
      get simulatorB() {
        return runB()?.sim ?? null;
      },
      rowsB: () => runB()?.rows.slice() ?? null,
      reversals: () => (flush(), { a: Array.from(runA?.reversals ?? []), b: runB() ? Array.from(runB().reversals) : null }),
      markers: () => (flush(), app.plots.markers()),
      plotSeries: () =>
        app.plots.instances().map((u) => ({
          shown: u.series.map((s) => s.show),
          lengths: u.data.map((d) => d.length),
          t: Array.from(u.data[0] ?? []),
          b: Array.from(u.data[2] ?? []),
          a: Array.from(u.data[1] ?? []),
        })),
      instrumentPlots: () => (flush(), instruments.plots()),
      /** CSS pixels of run A's bob and hinge as drawn now: `{ bob: [px, py], pivot: [px, py] }`. */
      figurePixels: () => {
        const view = frozen ?? shown ?? scene;
        const c = $('scene');
        const r = rowAt(runA, indexAt(runA, app.time));
        const l = runA.config.l;
        return {
          bob: Array.from(view.bobPixel(c.clientWidth, c.clientHeight, r.x, r.theta)),
          pivot: Array.from(view.toPixel(c.clientWidth, c.clientHeight, r.x, l / 4)),
        };
      },
    }),
  };
}
