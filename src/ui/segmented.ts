/** A segmented control: a radio group with a visible legend, one choice at a time. */
import { el, nextId } from './dom';

export interface Choice<V extends string> {
  readonly value: V;
  readonly label: string;
  /** Longer description for assistive technology and the tooltip. */
  readonly title?: string;
}

export interface Segmented<V extends string> {
  readonly element: HTMLElement;
  set(value: V): void;
}

export function createSegmented<V extends string>(legend: string, choices: readonly Choice<V>[], initial: V, onChange: (value: V) => void, name = nextId('choice')): Segmented<V> {
  const fieldset = el('fieldset', { className: 'segmented', 'data-control': name });
  fieldset.append(el('legend', { text: legend }));
  const inputs = new Map<V, HTMLInputElement>();
  const row = el('div', { className: 'segmented-row' });
  for (const choice of choices) {
    const input = el('input', { type: 'radio', name, value: choice.value, checked: choice.value === initial });
    input.addEventListener('change', () => {
      if (input.checked) onChange(choice.value);
    });
    inputs.set(choice.value, input);
    const label = el('label', { className: 'segment', title: choice.title }, input, el('span', { text: choice.label }));
    row.append(label);
  }
  fieldset.append(row);
  return {
    element: fieldset,
    set(value) {
      const input = inputs.get(value);
      if (input) input.checked = true;
    },
  };
}
