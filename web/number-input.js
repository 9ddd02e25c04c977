// Typed numbers: the one number grammar (the page's boxes, permalinks and the CLI read numbers
// the same way; README "Numbers"), messages that describe what was typed in the unit the box
// shows, and the typing rules of a number box: half-typed text never becomes the run.
import { tidy, toDisplay, toSi, describeValue } from './fields.js';

// Decimal only: an optional sign, digits with an optional point, an optional exponent.
// No hex (0x10), no thousands or decimal commas (1,5), no Infinity or NaN, no inner spaces.
const GRAMMAR = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

// How long a box waits after the last keystroke before its complete value becomes the run.
export const TYPING_PAUSE_MS = 350;

/**
 * Reads `text` under the number grammar (surrounding spaces ignored). Returns the number,
 * ±Infinity for a valid text too large for a double (1e309: then "too large", not "not a
 * number"), or null when the text is not a number at all.
 */
export function parseNumber(text) {
  const trimmed = String(text).trim();
  if (!GRAMMAR.test(trimmed)) return null;
  return Number(trimmed);
}

/** "m₁ (cart mass)": how a message names `field`. */
export function nameOf(field) {
  return `${field.symbol} (${field.meaning})`;
}

/** `shown` (display units) with the field's display unit: "1000 kg", "360°". */
function withUnit(field, shown) {
  const text = tidy(shown).replace('-', '−');
  const unit = field.display?.unit ?? field.unit;
  if (!unit) return text;
  return unit === '°' ? `${text}°` : `${text} ${unit}`;
}

/** The unit's name in "enter a number in …": "kg", "degrees". */
function unitWord(field) {
  const unit = field.display?.unit ?? field.unit;
  return unit === '°' ? 'degrees' : unit;
}

/**
 * Why SI value `si` is outside `field`'s range, in display units ("must be at most
 * 1000 kg", "must be at most 360°"), or '' when it is inside.
 */
export function rangeProblem(field, si) {
  if (si > field.max) return `must be at most ${withUnit(field, toDisplay(field, field.max))}`;
  if (field.minExclusive ? !(si > field.min) : !(si >= field.min)) {
    const bound = withUnit(field, toDisplay(field, field.min));
    return field.minExclusive ? `must be more than ${bound}` : `must be at least ${bound}`;
  }
  return '';
}

/**
 * Reads the text of a box that shows `field` in display units. Returns `{ si }` for a number
 * inside the field's range, else `{ problem }` describing the text: "enter a number in kg",
 * "must be at most 1000 kg", "write decimals with a point: 1.5".
 */
export function readShown(field, text) {
  const shown = parseNumber(text);
  if (shown === null) {
    const pointed = String(text).trim().replace(',', '.');
    if (/,/.test(text) && parseNumber(pointed) !== null) {
      return { problem: `write decimals with a point: ${pointed}` };
    }
    return { problem: `enter a number in ${unitWord(field)}` };
  }
  const si = toSi(field, shown);
  const problem = rangeProblem(field, si);
  return problem ? { problem } : { si };
}

// A box's message beyond this many characters would take a third line beside a 390 px
// screen's box, so it names the field by its symbol alone (its label is just above).
const MESSAGE_CHARS = 72;

/**
 * "m₁ (cart mass): must be at most 1000 kg; the run still uses m₁ = 150 kg": `problem`
 * with the field's name and the running value (SI `running`), shortened to fit two lines.
 */
export function boxMessage(field, problem, running) {
  const value = describeValue(field, running);
  const tries = [
    `${nameOf(field)}: ${problem}; the run still uses ${value}`,
    `${field.symbol}: ${problem}; the run still uses ${value}`,
    `${field.symbol}: ${problem}; the run still uses ${value.slice(value.indexOf('=') + 2)}`,
  ];
  return tries.find((text) => text.length <= MESSAGE_CHARS) ?? tries[tries.length - 1];
}

/**
 * Wires the typing rules onto a number box for `field`: a complete valid value runs after a
 * pause in typing, at once on Enter or when the box loses focus; an invalid text shows its
 * message and the value the run still uses; Esc puts the running value back.
 * `ctx`: `running()` (the edited run's SI value), `commit(si)` (runs it; returns '' or the
 * core's message), `setError(message)`, `committed(shown)` (after a run, e.g. to move a slider).
 * Returns `{ cancel() }`, which drops a pending value (the controls are being reset).
 */
export function wireNumberBox(box, field, ctx) {
  let timer = 0;

  const stillUses = () => `; the run still uses ${describeValue(field, ctx.running())}`;

  function settle() {
    clearTimeout(timer);
    timer = 0;
    const read = readShown(field, box.value);
    if ('problem' in read) {
      ctx.setError(boxMessage(field, read.problem, ctx.running()));
      return;
    }
    if (read.si === ctx.running()) {
      ctx.setError('');
      return;
    }
    const refused = ctx.commit(read.si);
    if (refused) ctx.setError(refused + stillUses());
    else {
      ctx.setError('');
      ctx.committed(toDisplay(field, read.si));
    }
  }

  box.addEventListener('input', () => {
    clearTimeout(timer);
    timer = setTimeout(settle, TYPING_PAUSE_MS);
  });
  box.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') {
      event.preventDefault();
      settle();
    } else if (event.key === 'Escape') {
      clearTimeout(timer);
      timer = 0;
      box.value = tidy(toDisplay(field, ctx.running()));
      ctx.setError('');
    }
  });
  box.addEventListener('blur', () => timer && settle());
  // A box left on invalid text is settled already; leaving it keeps the message.
  return {
    cancel() {
      clearTimeout(timer);
      timer = 0;
    },
  };
}
