// The config controls, built at start from the binding's field table into the form's
// `[data-group]` containers: a slider + number box for a field with a slider range, a number
// box alone for a typed-only one, radios for a short choice, a menu for a longer one. Each
// has an error line that names the field and its allowed range when the core refuses a value.
import { fieldTable, labelText, tidy, toDisplay, toSi, displayRangeHint } from './fields.js';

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
  const box = make('input', { id, type: 'number', step: 'any', inputmode: 'decimal', 'aria-describedby': `${field.name}-error` });
  if (labelled) box.setAttribute('aria-labelledby', `${field.name}-label`);
  // The allowed range, in the unit the box takes (an exclusive bound is left to the core's message).
  box.min = tidy(toDisplay(field, field.min));
  box.max = tidy(toDisplay(field, field.max));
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
 * edit take `value` (SI) for field `name`, throwing the core's Error if it cannot.
 */
export function createControls(form, { apply }) {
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

  /** Tries one field change; on failure its error line says why. True when it ran. */
  function commit(field, value) {
    try {
      apply(field.name, value);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      setError(field.name, message + displayRangeHint(field));
      return false;
    }
    setError(field.name, '');
    return true;
  }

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
    typed.addEventListener('input', () => {
      // An empty or half-typed box is NaN, which the core refuses with the field's range.
      // Leaving a box that holds a refused value keeps the message and the run as it was.
      const shown = typed.valueAsNumber;
      if (commit(field, toSi(field, shown)) && slider) slider.value = sliderPosition(field, shown);
    });
    slider?.addEventListener('input', () => {
      const shown = sliderValue(field, Number(slider.value));
      typed.value = tidy(shown);
      commit(field, toSi(field, shown));
    });
  }
  for (const field of fields) wire(field);
  form.addEventListener('submit', (event) => event.preventDefault());

  return {
    /** Shows `config` in every control (a field it lacks shows its default). */
    show(config) {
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
