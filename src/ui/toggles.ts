/**
 * A group of labelled checkboxes generated from data, e.g. which comparisons
 * a view shows. `onChange` receives the values that are checked, in the order
 * of the specs.
 */
import { el, nextId } from './dom';

export interface ToggleSpec<V extends string> {
  readonly value: V;
  readonly label: string;
  /** A longer explanation under the label. */
  readonly hint?: string;
}

export interface Toggles<V extends string> {
  readonly element: HTMLElement;
  /** Shows a new selection without calling onChange. */
  set(values: readonly V[]): void;
}

export function createToggles<V extends string>(
  legend: string,
  specs: readonly ToggleSpec<V>[],
  initial: readonly V[],
  onChange: (values: V[]) => void,
  name = nextId('toggles'),
): Toggles<V> {
  const fieldset = el('fieldset', { className: 'toggles', 'data-control': name });
  fieldset.append(el('legend', { text: legend }));
  const inputs = new Map<V, HTMLInputElement>();
  for (const spec of specs) {
    const id = nextId(`${name}-${spec.value}`);
    const input = el('input', {
      type: 'checkbox',
      id,
      value: spec.value,
      checked: initial.includes(spec.value),
      'data-toggle': spec.value,
    });
    input.addEventListener('change', () =>
      onChange(specs.filter((s) => inputs.get(s.value)?.checked).map((s) => s.value)),
    );
    inputs.set(spec.value, input);
    const label = el('label', { for: id, text: spec.label });
    const row = el('div', { className: 'toggle' }, input, label);
    if (spec.hint) row.append(el('span', { className: 'hint toggle-hint', text: spec.hint }));
    fieldset.append(row);
  }
  return {
    element: fieldset,
    set(values) {
      for (const [value, input] of inputs) input.checked = values.includes(value);
    },
  };
}
