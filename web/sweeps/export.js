// The sweeps' exports: CSV with the CLI's columns and number format, and downloads.

/**
 * The CSV `cart-pendulum sweep` writes for the same grid: a header of the swept fields then
 * the measures, and one line per computed cell in cell order, numbers as `String(x)` (the
 * CLI writes them the same way). `rows` holds `stride` numbers per cell, `have[k]` says
 * whether cell k is computed.
 */
export function sweepCsv(header, rows, stride, have) {
  const lines = [header.join(',')];
  for (let k = 0; k < have.length; k++) {
    if (have[k]) lines.push(Array.from(rows.subarray(k * stride, (k + 1) * stride), String).join(','));
  }
  return `${lines.join('\n')}\n`;
}

/** Saves `blob` as a download named `name` (a blob: URL, so no request leaves the page). */
export function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** A progress bar (`role="progressbar"`, cells done of total) with a Cancel button, in `parent`. */
export function progressBar(parent, label, onCancel) {
  const box = document.createElement('div');
  box.className = 'sweep-progress';
  box.hidden = true;
  const bar = document.createElement('div');
  bar.setAttribute('role', 'progressbar');
  bar.setAttribute('aria-label', label);
  bar.setAttribute('aria-valuemin', '0');
  const fill = document.createElement('div');
  fill.className = 'sweep-progress-fill';
  bar.append(fill);
  const cancel = document.createElement('button');
  cancel.type = 'button';
  cancel.textContent = 'Cancel';
  cancel.addEventListener('click', onCancel);
  box.append(bar, cancel);
  parent.append(box);
  return {
    cancel,
    /** Shows `done` of `total`; hides the bar when `total` is 0. */
    set(done, total) {
      box.hidden = total === 0;
      bar.setAttribute('aria-valuemax', String(total));
      bar.setAttribute('aria-valuenow', String(done));
      fill.style.width = total ? `${(100 * done) / total}%` : '0';
    },
  };
}
