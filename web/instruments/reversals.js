// Cart direction reversals (sign changes of ẋ, from the binding): counted in the x plot's
// caption and marked on it, filled discs for run A, rings for run B.
const $ = (id) => document.getElementById(id);

/** Flat `[t, x, t, x, …]` at each reversal time of `run`. */
function markerPoints(run) {
  const out = [];
  for (const t of run.reversals()) out.push(t, run.x(run.indexAt(t)));
  return out;
}

/** The reversal markers on the time plots `ctx.plots` (the caption's counts are in index.html). */
export function create(container, ctx) {
  return {
    /** New runs: their markers and counts. */
    update(a, b) {
      ctx.plots.setMarkers(markerPoints(a), b ? markerPoints(b) : []);
      $('reversals-a').textContent = String(a.reversals().length);
      $('reversals-b').textContent = b ? String(b.reversals().length) : '0';
      $('reversals-b-box').hidden = !b;
    },
    /** Markers do not move with playback. */
    drawAt() {},
  };
}
