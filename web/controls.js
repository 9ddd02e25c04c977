// The config controls, built at start from the binding's field table into the form's
// `[data-group]` containers: a slider + number box for a field with a slider range, a number
// box alone for a typed-only one, radios for a short choice, a menu for a longer one. Each
// has an error line that names the field and its allowed range when the core refuses a value.
import { fieldTable, labelText, tidy, toDisplay, toSi, displayRangeHint } from './fields.js';
import { wireNumberBox } from './number-input.js';

// A choice with this many options or fewer is a row of radios; more become a menu.
const MAX_RADIOS = 3;

function make(tag, attributes = {}, text = '') {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  if (text) el.textContent = text;
  return el;
}

function errorLine(name) {
  return make('p', { id: `${name}-error`, class: 'error', 'aria-live': 'polite' });
}

function numberBox(field, id, labelled) {
  // A text box, not type="number": the page must see exactly what was typed ("1,5", "0x10")
  // to read it under the one number grammar (number-input.js) and say what is wrong.
  const box = make('input', { id, type: 'text', class: 'number-box', autocomplete: 'off', spellcheck: 'false', 'aria-describedby': `${field.name}-error` });
  if (labelled) box.setAttribute('aria-labelledby', `${field.name}-label`);
  return box;
}

function numericControl(field) {
  const div = make('div', { class: 'field' });
  div.append(make('label', { id: `${field.name}-label`, for: field.name }, labelText(field)));
  if (field.slider) {
    const pair = make('div', { class: 'pair' });
    const { min, max, step, log } = field.slider;
    const [lo, hi] = log ? [Math.log10(min), Math.log10(max)] : [min, max];
    pair.append(
      make('input', { id: field.name, type: 'range', min: String(lo), max: String(hi), step: String(step), 'aria-describedby': `${field.name}-error` }),
      numberBox(field, `${field.name}-number`, true),
    );
    div.append(pair);
  } else {
    div.append(numberBox(field, field.name, false));
  }
  div.append(errorLine(field.name));
  return div;
}

function choiceControl(field) {
  if (field.choices.length <= MAX_RADIOS) {
    const div = make('div', { class: 'field', role: 'radiogroup', 'aria-labelledby': `${field.name}-label` });
    div.append(make('span', { id: `${field.name}-label`, class: 'label' }, labelText(field)));
    const radios = make('div', { class: 'radios' });
    for (const choice of field.choices) {
      const label = make('label');
      label.append(make('input', { id: `${field.name}-${choice.name}`, type: 'radio', name: field.name, value: choice.name }), ` ${choice.label}`);
      radios.append(label);
    }
    div.append(radios, errorLine(field.name));
    return div;
  }
  const div = make('div', { class: 'field' });
  const select = make('select', { id: field.name, 'aria-describedby': `${field.name}-error` });
  for (const choice of field.choices) select.append(make('option', { value: choice.name }, choice.label));
  div.append(make('label', { id: `${field.name}-label`, for: field.name }, labelText(field)), select, errorLine(field.name));
  return div;
}

const $ = (id) => document.getElementById(id);

/** The display value a slider's position stands for (a log slider moves in decades). */
function sliderValue(field, position) {
  return field.slider.log ? Number((10 ** position).toPrecision(3)) : position;
}

/** The slider position for a display value (a log slider clamps 0 to its left end). */
function sliderPosition(field, shown) {
  if (!field.slider.log) return String(shown);
  return String(shown > 0 ? Math.log10(shown) : Math.log10(field.slider.min));
}

/**
 * Builds every field's control into `form`. `apply(name, value)` makes the run the controls
 * edit take `value` (SI) for field `name`, throwing the core's Error if it cannot;
 * `running(name)` is that run's current value of `name` (SI).
 */
export function createControls(form, { apply, running }) {
  const fields = fieldTable();
  for (const field of fields) {
    const group = form.querySelector(`[data-group="${field.group}"]`);
    group?.append(field.kind === 'choice' ? choiceControl(field) : numericControl(field));
  }

  function setError(name, message) {
    $(`${name}-error`).textContent = message;
    for (const el of form.querySelectorAll(`#${name}, #${name}-number, input[name="${name}"]`)) {
      if (message) el.setAttribute('aria-invalid', 'true');
      else el.removeAttribute('aria-invalid');
    }
  }

  /** Runs one field change: '' when it ran, else the core's message (with the box's unit). */
  function tryApply(field, value) {
    try {
      apply(field.name, value);
      return '';
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      return message + displayRangeHint(field);
    }
  }

  /** Tries one field change; on failure its error line says why. True when it ran. */
  function commit(field, value) {
    const refused = tryApply(field, value);
    setError(field.name, refused);
    return !refused;
  }

  // Each number box's pending typed value, dropped when the controls show another config.
  const typing = [];

  function wire(field) {
    if (field.kind === 'choice') {
      if (field.choices.length <= MAX_RADIOS) {
        for (const radio of form.querySelectorAll(`input[name="${field.name}"]`)) {
          radio.addEventListener('change', () => radio.checked && commit(field, radio.value));
        }
      } else {
        const select = $(field.name);
        select.addEventListener('change', () => commit(field, select.value));
      }
      return;
    }
    const slider = field.slider ? $(field.name) : null;
    const typed = slider ? $(`${field.name}-number`) : $(field.name);
    typing.push(
      wireNumberBox(typed, field, {
        running: () => running(field.name),
        commit: (si) => tryApply(field, si),
        setError: (message) => setError(field.name, message),
        committed(shown) {
          if (slider) slider.value = sliderPosition(field, shown);
        },
      }),
    );
    slider?.addEventListener('input', () => {
      const shown = sliderValue(field, Number(slider.value));
      typed.value = tidy(shown);
      commit(field, toSi(field, shown));
    });
  }
  for (const field of fields) wire(field);
  form.addEventListener('submit', (event) => event.preventDefault());

  return {
    /**
     * Shows `config` in every control (a field it lacks shows its default). Messages and
     * half-typed values belonged to what was shown before, so they go.
     */
    show(config) {
      for (const t of typing) t.cancel();
      for (const field of fields) setError(field.name, '');
      for (const field of fields) {
        const value = config[field.name] ?? field.default;
        if (field.kind === 'choice') {
          if (field.choices.length <= MAX_RADIOS) {
            const radio = $(`${field.name}-${value}`);
            if (radio) radio.checked = true;
          } else {
            $(field.name).value = value;
          }
          continue;
        }
        const shown = tidy(toDisplay(field, value));
        if (field.slider) {
          $(field.name).value = sliderPosition(field, Number(shown));
          $(`${field.name}-number`).value = shown;
        } else {
          $(field.name).value = shown;
        }
      }
    },
    /** Commits one field from outside the controls (drag-to-set); true when it ran. */
    set(name, value) {
      return commit(fields.find((f) => f.name === name), value);
    },
    /** Clears every error line. */
    clearErrors() {
      for (const field of fields) setError(field.name, '');
    },
  };
}
