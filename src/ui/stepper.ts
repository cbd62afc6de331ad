/**
 * A whole number in a range: a labelled number field with − and + buttons
 * (e.g. how many times a track is sampled). The arrow keys step it, as in
 * any number field; a typed value is taken on Enter or on leaving the field.
 * Text, a fraction or a value out of range gets a message, and the last good
 * value stays.
 */
import type { Translate } from '../i18n';
import { typedNumber } from '../app/exact';
import { el, nextId } from './dom';
import './stepper.css';

export interface StepperSpec {
  /** Names the field (data-key), e.g. for tests. */
  readonly key: string;
  readonly label: string;
  readonly min: number;
  readonly max: number;
  /** The buttons' accessible names. */
  readonly less: string;
  readonly more: string;
  /** The message for a number that is not whole. */
  readonly wholeNumber: string;
}

export interface Stepper {
  readonly element: HTMLElement;
  /** Shows a new value (from elsewhere) without calling onChange. */
  set(value: number): void;
}

export function createStepper(
  spec: StepperSpec,
  initial: number,
  onChange: (value: number) => void,
  t: Translate,
): Stepper {
  const id = nextId(`stepper-${spec.key}`);
  let value = initial;
  const input = el('input', {
    type: 'number',
    id,
    className: 'number-field stepper-field',
    min: spec.min,
    max: spec.max,
    step: 1,
    value: String(initial),
    'data-key': spec.key,
    inputMode: 'numeric',
  });
  const error = el('span', { className: 'field-error', id: `${id}-error`, 'aria-live': 'polite' });
  input.setAttribute('aria-describedby', error.id);
  const less = el('button', {
    type: 'button',
    className: 'button stepper-button',
    text: '−',
    'aria-label': spec.less,
    'data-action': `${spec.key}-less`,
  });
  const more = el('button', {
    type: 'button',
    className: 'button stepper-button',
    text: '+',
    'aria-label': spec.more,
    'data-action': `${spec.key}-more`,
  });

  const show = () => {
    if (document.activeElement !== input) input.value = String(value);
    less.disabled = value <= spec.min;
    more.disabled = value >= spec.max;
  };
  const setError = (message: string | null) => {
    error.textContent = message ?? '';
    if (message === null) input.removeAttribute('aria-invalid');
    else input.setAttribute('aria-invalid', 'true');
  };
  const accept = (v: number) => {
    setError(null);
    if (v === value) return show();
    value = v;
    show();
    onChange(v);
  };
  input.addEventListener('change', () => {
    const parsed = typedNumber(input.value);
    const kept = t('field.keptValue', { value });
    if (parsed === null) setError(`${t('field.invalidNumber')} ${kept}`);
    else if (!Number.isInteger(parsed)) setError(`${spec.wholeNumber} ${kept}`);
    else if (parsed < spec.min || parsed > spec.max)
      setError(`${t('field.outOfRange', { min: spec.min, max: spec.max })} ${kept}`);
    else return accept(parsed);
    input.value = String(value);
  });
  input.addEventListener('blur', show);
  less.addEventListener('click', () => accept(Math.max(spec.min, value - 1)));
  more.addEventListener('click', () => accept(Math.min(spec.max, value + 1)));
  show();

  const element = el(
    'div',
    { className: 'stepper', 'data-field': spec.key },
    el('label', { for: id, text: spec.label }),
    el('div', { className: 'stepper-row' }, less, input, more),
    error,
  );
  return {
    element,
    set(v) {
      if (v === value) return;
      value = v;
      setError(null);
      show();
    },
  };
}
