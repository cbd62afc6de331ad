/**
 * A labelled range slider paired with a number field, generated from data.
 * Keyboard and touch work through the native controls. A value typed into
 * the field that is not a number, or is out of range, gets a message next to
 * the field and the last good value stays. A field that takes negative
 * values has a ± button: a phone's decimal keypad (iOS) has no minus key.
 */
import type { Translate } from '../i18n';
import { parseTyped } from '../app/exact';
import { EULER_ANGLE_RANGE } from '../app/params';
import { el, nextId, numberField } from './dom';
import { fmt } from './format';
import './slider.css';

/**
 * The arrow-key step of every t slider (t from 0 to 1): a hundredth of the way, so that a key press moves what is
 * shown. PageUp and PageDown are the deck's, not the slider's; a finer t is typed in the field.
 */
export const T_SLIDER_STEP = 0.01;

export interface SliderSpec<K extends string = string> {
  readonly key: K;
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Shown after the number, e.g. "°". */
  readonly unit?: string;
  /** Decimals shown in the number field. */
  readonly decimals?: number;
}

export interface SliderField {
  readonly element: HTMLElement;
  /** Sets the shown value without calling onChange. */
  set(value: number): void;
  readonly value: number;
}

export function createSlider(
  spec: SliderSpec,
  initial: number,
  onChange: (value: number) => void,
  t: Translate,
): SliderField {
  const id = nextId(`field-${spec.key}`);
  const decimals = spec.decimals ?? (spec.step >= 1 ? 0 : Math.max(0, Math.ceil(-Math.log10(spec.step))));
  let value = initial;

  const range = el('input', {
    type: 'range',
    id: `${id}-range`,
    min: spec.min,
    max: spec.max,
    step: spec.step,
    value: String(initial),
    'aria-label': spec.label,
    'data-key': spec.key,
  });
  const number = numberField(id, { value: fmt(initial, decimals), 'data-key': spec.key });
  const error = el('span', { className: 'field-error', id: `${id}-error`, 'aria-live': 'polite' });
  number.setAttribute('aria-describedby', error.id);
  const label = el('label', { for: id, text: spec.label });

  // Never rewrite the control that has focus: a value typed key by key would lose its digits
  // (typing "45" showed "4.00" after the first key). It is shown again when the field loses focus.
  const show = (v: number, except?: HTMLInputElement) => {
    if (except !== range && document.activeElement !== range) range.value = String(v);
    if (except !== number && document.activeElement !== number) number.value = fmt(v, decimals);
  };
  const setError = (message: string | null) => {
    error.textContent = message ?? '';
    number.toggleAttribute('aria-invalid', message !== null);
    if (message === null) number.removeAttribute('aria-invalid');
  };
  const accept = (v: number, except?: HTMLInputElement) => {
    value = v;
    setError(null);
    show(v, except);
    onChange(v);
  };
  range.addEventListener('input', () => accept(Number(range.value), range));
  // What the field held when the student started typing: a rejected entry goes back to it as a whole,
  // even though its good beginnings ("5", "50" of "500") were shown live on the way.
  let beforeTyping = value;
  number.addEventListener('focus', () => (beforeTyping = value));
  const reject = (message: string) => {
    if (value !== beforeTyping) accept(beforeTyping, number);
    setError(`${message} ${t('field.keptValue', { value: fmt(value, decimals) })}`);
  };
  const fromField = (commit: boolean) => {
    const typed = parseTyped(number.value);
    if ('error' in typed) {
      if (commit) reject(t(typed.error === 'pi' ? 'field.piDegrees' : 'field.invalidNumber'));
      return;
    }
    const parsed = typed.value;
    if (parsed < spec.min || parsed > spec.max) {
      if (commit) reject(t('field.outOfRange', { min: spec.min, max: spec.max }));
      return;
    }
    accept(parsed, commit ? undefined : number);
    if (commit) beforeTyping = parsed;
  };
  // Live while typing when the text is already a good value; the message waits for Enter or leaving the field.
  number.addEventListener('input', () => fromField(false));
  // Enter or leaving the field commits it: a good value is then written the usual way, a bad one gets its message.
  const showCommitted = () => {
    if (!number.hasAttribute('aria-invalid')) number.value = fmt(value, decimals);
  };
  number.addEventListener('change', () => {
    fromField(true);
    showCommitted();
  });
  number.addEventListener('blur', showCommitted);

  // ± is one more key typed: live while the field is being typed in, else committed as Enter would.
  const flip =
    spec.min < 0
      ? createSignFlip(number, t, () => {
          if (document.activeElement === number) fromField(false);
          else {
            beforeTyping = value;
            fromField(true);
            showCommitted();
          }
        })
      : '';

  const element = el(
    'div',
    { className: 'slider-field', 'data-field': spec.key },
    label,
    el(
      'div',
      { className: 'slider-row' },
      range,
      el(
        'span',
        { className: 'number-wrap' },
        number,
        spec.unit ? el('span', { className: 'unit', text: spec.unit }) : '',
        flip,
      ),
    ),
    error,
  );
  return {
    element,
    set(v) {
      // Called on every redraw: only a new value replaces what is shown (and clears a message).
      if (v === value) return;
      value = v;
      if (document.activeElement !== number) beforeTyping = v;
      setError(null);
      show(v);
    },
    get value() {
      return value;
    },
  };
}

/** Builds a group of sliders from their specs; `onChange` receives the key and the new value. */
export function createSliders<K extends string>(
  container: HTMLElement,
  specs: readonly SliderSpec<K>[],
  values: Readonly<Record<K, number>>,
  onChange: (key: K, value: number) => void,
  t: Translate,
): { set(values: Partial<Record<K, number>>): void } {
  const fields = new Map<K, SliderField>();
  for (const spec of specs) {
    const field = createSlider(spec, values[spec.key], (v) => onChange(spec.key, v), t);
    fields.set(spec.key, field);
    container.append(field.element);
  }
  return {
    set(next) {
      for (const [key, v] of Object.entries(next) as [K, number | undefined][])
        if (v !== undefined) fields.get(key)?.set(v);
    },
  };
}

/** Sliders for Euler angles about x, y and z, in degrees over EULER_ANGLE_RANGE, 1° per step. */
export function eulerAngleSliderSpecs(label: (axis: 'x' | 'y' | 'z') => string): SliderSpec<'x' | 'y' | 'z'>[] {
  const { min, max, decimals } = EULER_ANGLE_RANGE;
  return (['x', 'y', 'z'] as const).map((key) => ({ key, label: label(key), min, max, step: 1, unit: '°', decimals }));
}

/** The text with its sign changed as a student would: a leading minus (or U+2212) taken off, else one put on. */
export function flipSign(text: string): string {
  const trimmed = text.trim();
  if (/^[-\u2212]/.test(trimmed)) return trimmed.slice(1);
  if (trimmed.startsWith('+')) return `-${trimmed.slice(1)}`;
  return `-${trimmed}`;
}

/**
 * A ± button for a number field that takes negative values (labelled "Change sign"): it changes the sign of the
 * field's text and then calls `flipped`, which handles it as typing would. A press keeps the focus where it was,
 * so a phone's keyboard stays open on the field being typed in.
 */
export function createSignFlip(input: HTMLInputElement, t: Translate, flipped: () => void): HTMLButtonElement {
  const button = el(
    'button',
    { type: 'button', className: 'sign-flip', 'data-action': 'flip-sign', 'aria-controls': input.id },
    el('span', { 'aria-hidden': 'true', text: '±' }),
    el('span', { className: 'visually-hidden', text: t('field.flipSign') }),
  );
  button.addEventListener('pointerdown', (event) => event.preventDefault());
  button.addEventListener('click', () => {
    input.value = flipSign(input.value);
    flipped();
  });
  return button;
}
