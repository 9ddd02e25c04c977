// Permalinks: the whole state in the page's URL query, kept up to date as the user changes
// it, restored when a link is opened. Field names are the config's (m1, m2, …, integrator),
// numbers in SI units and radians at full precision (String(x) round-trips every double).
// A bad field in a link falls back to its default with a visible note naming it and why;
// URL text only ever reaches the page as textContent. The keys are the field table's
// names, in its order.
import { Simulator } from './pkg/cart_pendulum_wasm.js';
import { fieldTable, fieldNamed, tidy, toDisplay } from './fields.js';
import { parseNumber, rangeProblem, nameOf } from './number-input.js';

// A link longer than this is refused whole: no state needs more, and its notes would not fit.
export const MAX_LINK_CHARS = 8192;
// The note lists this many problems, then says how many more there were.
const MAX_NOTES = 5;

/** The config fields a link carries, in the order the URL lists them. */
const linkFields = () => fieldTable().map((f) => f.name);

// Other modules' state (compare mode's run B, …) joins the link through these parts:
// { owns(key): bool, write(): { key: string }, read(values: { key: string }, note(text)) }.
// read() gets every key of the link that owns() claims, after run A has been restored.
const parts = [];

/** Adds another module's state to the link (see `parts` above). */
export function registerPermalinkPart(part) {
  parts.push(part);
}

const $ = (id) => document.getElementById(id);

/** A URL value shown in a note: quoted and cut short, never as HTML. */
function shown(value) {
  const text = value.length > 40 ? `${value.slice(0, 40)}…` : value;
  return `“${text}”`;
}

function messageOf(error) {
  return error instanceof Error ? error.message : String(error);
}

/** The query string for `config` plus every registered part, fields in table order. */
function encodeState(config) {
  const params = new URLSearchParams();
  for (const field of linkFields()) {
    if (config[field] !== undefined && config[field] !== null) params.set(field, String(config[field]));
  }
  for (const part of parts) {
    for (const [key, value] of Object.entries(part.write() ?? {})) params.set(key, String(value));
  }
  return params.toString();
}

/**
 * Reads a query string. Returns `{ config, notes, present, partValues }`: `config` holds only
 * the fields that passed (the Simulator's own checks, so the core's messages), `notes` one
 * line per ignored field, `present` whether the link carried any state at all.
 */
function decodeState(search) {
  const config = {};
  const notes = [];
  const partValues = parts.map(() => ({}));
  let present = false;
  if (search.length > MAX_LINK_CHARS) {
    notes.push(`this link is ${search.length} characters long, more than the ${MAX_LINK_CHARS} a link may have, so none of it was used.`);
    return { config, notes, present, partValues };
  }
  const params = new URLSearchParams(search);

  const check = (candidate) => {
    const sim = new Simulator(candidate);
    sim.free();
  };

  for (const key of new Set(params.keys())) {
    const values = params.getAll(key);
    present = true;
    const owner = parts.findIndex((p) => p.owns(key));
    if (fieldNamed(key)) {
      // A repeated key: the first value that passes is used, and the repetition is told.
      const parsed = values.map((raw) => parseField(key, key, raw));
      const good = parsed.find((p) => !('note' in p));
      if (values.length > 1) {
        const used = good ? `the first valid value, ${shown(String(values[parsed.indexOf(good)]))}, is used` : 'none of them is valid, so the default is used';
        notes.push(`${key} appears ${values.length} times in this link; ${used}.`);
      } else if (!good) notes.push(parsed[0].note);
      if (good) config[key] = good.value;
    } else if (owner >= 0) {
      if (values.length > 1) notes.push(`${key} appears ${values.length} times in this link; the first, ${shown(values[0])}, is used.`);
      partValues[owner][key] = values[0];
    } else {
      notes.push(`unknown field ${shown(key)} ignored.`);
    }
  }

  // Fields fine alone can still clash (duration / dt asks for too many samples): drop the
  // field the core names, one at a time, until the whole config passes.
  for (let tries = 0; tries < fieldTable().length; tries++) {
    try {
      check(config);
      break;
    } catch (error) {
      const field = error?.field;
      if (!(field in config)) {
        notes.push(`this link's settings were ignored: ${messageOf(error)}.`);
        for (const k of Object.keys(config)) delete config[k];
        break;
      }
      notes.push(`${field}: ${shown(String(config[field]))} was ignored: ${messageOf(error)}. The default is used.`);
      delete config[field];
    }
  }
  return { config, notes, present, partValues };
}

/**
 * One config field's link text: `{ value }` if the Simulator takes it, else `{ note }` saying
 * why not (the core's message). `label` is how the note names it (`m2`, `B.m2`).
 */
function parseField(label, field, raw) {
  let value = raw;
  const f = fieldNamed(field);
  if (f.kind === 'number') {
    // The page's number grammar (number-input.js): 0x10 or 1,5 are no numbers here either.
    value = parseNumber(raw);
    if (value === null) return { note: `${label}: ${shown(raw)} is not a number (a link writes decimals such as 0.3 or 1e-4), so the default is used.` };
    const problem = rangeProblem(f, value);
    if (problem) {
      // Degrees as the page shows them, beside the link's radians.
      const converted = (f.display?.scale ?? 1) !== 1 && Number.isFinite(value) ? ` (${tidy(toDisplay(f, value))}${f.display.unit === '°' ? '°' : ` ${f.display.unit}`})` : '';
      return { note: `${label}: ${shown(raw)}${converted} was ignored: ${nameOf(f)} ${problem}. The default is used.` };
    }
  }
  try {
    new Simulator({ [field]: value }).free();
    return { value };
  } catch (error) {
    return { note: `${label}: ${shown(raw)} was ignored: ${messageOf(error)}. The default is used.` };
  }
}

/**
 * Compare mode in the link: `compare=1` and run B's differences from A as `B.<field>`.
 * `compare` is compare.js's `{ linkState(), restore(overrides) }`.
 */
export function registerComparePart(compare) {
  const PREFIX = 'B.';
  registerPermalinkPart({
    owns: (key) => key === 'compare' || key.startsWith(PREFIX),
    write() {
      const { on, overrides } = compare.linkState();
      if (!on) return {};
      const out = { compare: '1' };
      for (const field of linkFields()) {
        if (field in overrides) out[PREFIX + field] = String(overrides[field]);
      }
      return out;
    },
    read(values, note) {
      const overrides = {};
      for (const [key, raw] of Object.entries(values)) {
        if (key === 'compare') continue;
        const field = key.slice(PREFIX.length);
        if (!fieldNamed(field)) {
          note(`unknown field ${shown(key)} ignored.`);
          continue;
        }
        const parsed = parseField(key, field, raw);
        if ('note' in parsed) note(parsed.note.replace('the default is used', 'run B keeps A’s value').replace('The default is used', 'Run B keeps A’s value'));
        else overrides[field] = parsed.value;
      }
      if (values.compare === undefined) {
        if (Object.keys(overrides).length > 0) note('B.… fields without compare=1 ignored.');
        return;
      }
      if (values.compare !== '1') {
        note(`compare: ${shown(values.compare)} is not 1, so there is no run B.`);
        return;
      }
      for (let tries = 0; tries <= fieldTable().length; tries++) {
        try {
          compare.restore(overrides);
          return;
        } catch (error) {
          const field = error?.field;
          if (!(field in overrides)) {
            note(`run B could not be made: ${messageOf(error)}.`);
            return;
          }
          note(`B.${field}: ${shown(String(overrides[field]))} was ignored: ${messageOf(error)}. Run B keeps A’s value.`);
          delete overrides[field];
        }
      }
    },
  });
}

function showNotes(notes) {
  const box = $('permalink-note');
  const list = $('permalink-note-list');
  if (!box || !list) return;
  const item = (text) => {
    const li = document.createElement('li');
    li.textContent = text;
    return li;
  };
  const items = notes.slice(0, MAX_NOTES).map(item);
  const more = notes.length - MAX_NOTES;
  if (more > 0) items.push(item(`… and ${more} more problem${more === 1 ? '' : 's'} with this link.`));
  list.replaceChildren(...items);
  box.hidden = notes.length === 0;
}

let writeTimer = 0;

/** The link that opens the current state. */
function currentLink(config) {
  const url = new URL(location.href);
  url.search = encodeState(config);
  return url.href;
}

function writeUrl(config) {
  if (!config) return;
  const url = currentLink(config);
  if (url === location.href) return;
  try {
    history.replaceState(history.state, '', url);
  } catch {
    // A browser that refuses (some file:// setups) still has "Copy link".
  }
}

async function copyLink(getConfig) {
  const status = $('copy-link-status');
  const box = $('permalink-url');
  const link = currentLink(getConfig());
  try {
    if (!navigator.clipboard?.writeText) throw new Error('no clipboard');
    await navigator.clipboard.writeText(link);
    box.hidden = true;
    status.textContent = 'Link copied';
  } catch {
    // No clipboard (file://, an old browser, a refused permission): select the link instead.
    box.value = link;
    box.hidden = false;
    box.focus();
    box.select();
    let copied = false;
    try {
      copied = document.execCommand('copy');
    } catch {
      copied = false;
    }
    status.textContent = copied ? 'Link copied' : 'Press Ctrl+C (⌘C) to copy the selected link';
  }
}

/**
 * Wires permalinks into the page. `apply(config)` makes a
 * (partial, already checked) config the running one; `runA()` returns the page's run (or null).
 * Call after the page can run; returns true when the page's state came from the link, false
 * when there was none (the caller then shows its usual start). Call `changed()` whenever the
 * state changes; the URL follows shortly after.
 */
export function initPermalink({ apply, runA }) {
  const current = () => runA()?.config;
  const { config, notes, present, partValues } = decodeState(location.search);
  let restored = false;
  if (present) {
    try {
      apply(config);
      restored = true;
    } catch (error) {
      notes.push(`this link could not be opened: ${messageOf(error)}.`);
    }
    parts.forEach((part, i) => {
      try {
        part.read(partValues[i], (text) => notes.push(text));
      } catch (error) {
        notes.push(`part of this link could not be restored: ${messageOf(error)}`);
      }
    });
  }
  showNotes(notes);
  $('permalink-note-dismiss')?.addEventListener('click', () => showNotes([]));
  $('copy-link')?.addEventListener('click', () => copyLink(current));

  const changed = () => {
    clearTimeout(writeTimer);
    writeTimer = setTimeout(() => writeUrl(current()), 100);
  };
  changed();
  return { restored, changed, notes };
}
