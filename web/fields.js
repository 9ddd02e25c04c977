// The binding's field table (`fields()`) as the page uses it: display units, labels and the
// text that names a field's value. Every control, the permalink keys, compare mode's
// "differs in" line and the CSV's config comment come from this one table.
import { fields } from './pkg/cart_pendulum_wasm.js';

let table = null;

/** Every config field, in table order (read once, after the wasm is initialised). */
export function fieldTable() {
  table ??= fields();
  return table;
}

/** The field named `name`, or undefined. */
export function fieldNamed(name) {
  return fieldTable().find((f) => f.name === name);
}

/** A number as a short, stable string: no float noise such as 0.30000000000000004. */
export function tidy(v) {
  return String(Number(v.toPrecision(10)));
}

/** `si` (the config's SI value) in the unit the page shows for `field`. */
export function toDisplay(field, si) {
  return si * (field.display?.scale ?? 1);
}

/** A shown value of `field` back in SI units. */
export function toSi(field, shown) {
  return shown / (field.display?.scale ?? 1);
}

/** True when the page shows `field` in another unit than the config holds (degrees). */
function isConverted(field) {
  return (field.display?.scale ?? 1) !== 1;
}

/** "Cart mass m₁ (kg)": the label a control carries; no symbol that only repeats the label. */
export function labelText(field) {
  const symbol = field.symbol && field.symbol.toLowerCase() !== field.label.toLowerCase() ? ` ${field.symbol}` : '';
  const unit = field.kind === 'number' && field.display?.unit ? ` (${field.display.unit})` : '';
  return `${field.label}${symbol}${unit}`;
}

/** `value` with its unit as the page writes it: "0.3 kg", "−60°", "RK4". */
function valueText(field, value) {
  if (field.kind === 'choice') return field.choices.find((c) => c.name === value)?.label ?? String(value);
  const shown = String(Number(toDisplay(field, value).toPrecision(6)));
  const unit = field.display?.unit ?? field.unit;
  if (!unit) return shown;
  return unit === '°' ? `${shown}°` : `${shown} ${unit}`;
}

/** "m₂ = 0.3 kg", "integrator = RK4": one field's value as compare mode's "differs in" line names it. */
export function describeValue(field, value) {
  return `${field.symbol} = ${valueText(field, value)}`;
}

/** "m1 = 1 kg, …, integrator = rk4": a whole config by its config names, in SI units. */
export function configComment(config) {
  return fieldTable()
    .filter((f) => config[f.name] !== undefined)
    .map((f) => `${f.name} = ${config[f.name]}${f.unit ? ` ${f.unit}` : ''}`)
    .join(', ');
}

/** The hint a converted field's error adds: "(the box takes degrees: −360° to 360°)". */
export function displayRangeHint(field) {
  if (!isConverted(field)) return '';
  const unit = field.display.unit;
  const at = (si) => {
    const text = tidy(toDisplay(field, si)).replace('-', '−');
    return unit === '°' ? `${text}°` : `${text} ${unit}`;
  };
  const what = unit === '°' ? 'degrees' : unit;
  return ` (the box takes ${what}: ${at(field.min)} to ${at(field.max)})`;
}
