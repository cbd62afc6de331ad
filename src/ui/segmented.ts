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
  /** Renames the choices (in their order), e.g. when a label follows the state. */
  relabel(labels: readonly string[]): void;
}

export function createSegmented<V extends string>(
  legend: string,
  choices: readonly Choice<V>[],
  initial: V,
  onChange: (value: V) => void,
  name = nextId('choice'),
): Segmented<V> {
  const fieldset = el('fieldset', { className: 'segmented', 'data-control': name });
  fieldset.append(el('legend', { text: legend }));
  const inputs = new Map<V, HTMLInputElement>();
  const row = el('div', { className: 'segmented-row' });
  const texts: HTMLSpanElement[] = [];
  for (const choice of choices) {
    const input = el('input', { type: 'radio', name, value: choice.value, checked: choice.value === initial });
    input.addEventListener('change', () => {
      if (input.checked) onChange(choice.value);
    });
    inputs.set(choice.value, input);
    const text = el('span', { text: choice.label });
    texts.push(text);
    const label = el('label', { className: 'segment', title: choice.title }, input, text);
    row.append(label);
  }
  fieldset.append(row);
  return {
    element: fieldset,
    set(value) {
      const input = inputs.get(value);
      if (input) input.checked = true;
    },
    relabel(labels) {
      labels.forEach((label, i) => {
        const text = texts[i];
        if (text && text.textContent !== label) text.textContent = label;
      });
    },
  };
}
