/**
 * An editor for a general quaternion: any four numbers in a range, not
 * normalized, the zero quaternion included (it is a number, only no
 * rotation). Four labelled fields under the field rule (typedGroup.ts): they
 * apply together on Enter, Apply or leaving the four (Tab moves on to the next
 * component without applying), and say so while they wait. A field that is
 * empty, not a number or out of range is named in a message and marked
 * invalid, keeps what was typed, and the last good value stays in use. For a
 * unit quaternion (a rotation) use quatEditor.ts.
 */
import type { Translate } from '../i18n';
import { typedNumber } from '../app/exact';
import { formatUrlNumber, type Range } from '../app/params';
import { QUAT_COMPONENTS } from '../math/algebra';
import type { Quat } from '../math/quaternion';
import { el, nextId, numberField } from './dom';
import { fmtQuat } from './format';
import { createSignFlip } from './slider';
import { typedGroup } from './typedGroup';

/** Longest typed text echoed back in a message. */
const MAX_ECHO = 20;

export interface GeneralQuatEditorOptions {
  /** The quaternion's name, e.g. "p": the legend says "Quaternion p", the fields p_x … p_w. */
  readonly name: string;
  readonly value: Quat;
  readonly range: Range;
  /** Decimals a typed component keeps: what a link writes, so that a reload shows the same. */
  readonly decimals: number;
  readonly t: Translate;
  readonly onChange: (q: Quat) => void;
}

export interface GeneralQuatEditor {
  readonly element: HTMLElement;
  /** Shows a value set elsewhere (without calling onChange); a field with focus is rewritten when it is left. */
  set(q: Quat): void;
}

export function createGeneralQuatEditor({
  name,
  value,
  range,
  decimals,
  t,
  onChange,
}: GeneralQuatEditorOptions): GeneralQuatEditor {
  let current = value;
  const id = nextId(`gquat-${name}`);
  const root = el('fieldset', { className: 'quat-editor general-quat', 'data-quat': name });
  root.append(el('legend', { text: t('quat.legend', { name }) }));
  const message = el('p', {
    className: 'quat-message general-quat-message',
    id: `${id}-message`,
    'aria-live': 'polite',
  });

  const fields = QUAT_COMPONENTS.map((component) => {
    const input = numberField(`${id}-${component}`, { 'data-component': component, 'aria-describedby': message.id });
    const label = `${name}_${component}`;
    // ± counts as typing in the field: the four apply together, as typed ones do.
    const flip =
      range.min < 0 ? createSignFlip(input, t, () => input.dispatchEvent(new Event('input', { bubbles: true }))) : '';
    const wrap = el(
      'span',
      { className: 'quat-field' },
      el('label', { for: input.id, text: label }),
      el('span', { className: 'sign-row' }, input, flip),
    );
    return { component, input, label, wrap };
  });
  const apply = el('button', {
    type: 'button',
    className: 'button',
    text: t('quat.apply'),
    'data-action': `apply-${name}`,
  });
  root.append(
    el('div', { className: 'quat-fields' }, ...fields.map((f) => f.wrap)),
    el('div', { className: 'panel-row' }, apply),
    message,
  );

  const written = (v: number) => formatUrlNumber(v, decimals);
  const markInvalid = (field: (typeof fields)[number], invalid: boolean) => {
    if (invalid) field.input.setAttribute('aria-invalid', 'true');
    else field.input.removeAttribute('aria-invalid');
  };
  let pendingShow = false;
  function show() {
    for (const f of fields) {
      markInvalid(f, false);
      if (document.activeElement === f.input) pendingShow = true;
      else f.input.value = written(current[f.component]);
    }
  }

  /** What is wrong with one field's text, or its number (rounded to `decimals`). */
  function read(field: (typeof fields)[number]): { value: number } | { problem: string } {
    const text = field.input.value;
    if (text.trim() === '') return { problem: t('gquat.empty', { field: field.label }) };
    const parsed = typedNumber(text);
    if (parsed === null) {
      const echo = text.length > MAX_ECHO ? `${text.slice(0, MAX_ECHO)}…` : text;
      return { problem: t('gquat.notNumber', { field: field.label, text: echo }) };
    }
    if (parsed < range.min || parsed > range.max)
      return {
        problem: t('gquat.outOfRange', { field: field.label, value: text.trim(), min: range.min, max: range.max }),
      };
    return { value: Number(written(parsed)) };
  }

  // The fields apply only when typed in (typedGroup's `edited`), so that a field merely showing the value (to
  // `decimals`) never replaces the exact value it shows.
  const group = typedGroup<Quat>({
    root,
    inputs: fields.map((f) => f.input),
    t,
    message,
    read: () => {
      const read4 = fields.map((f) => ({ f, result: read(f) }));
      const problems = read4.flatMap(({ f, result }) => {
        markInvalid(f, 'problem' in result);
        return 'problem' in result ? [result.problem] : [];
      });
      if (problems.length > 0) return { problem: problems.join(' ') };
      const [x, y, z, w] = read4.map(({ result }) => (result as { value: number }).value) as [
        number,
        number,
        number,
        number,
      ];
      return { value: { x, y, z, w } };
    },
    apply: (q) => {
      current = q;
      show();
      onChange(current);
    },
    kept: () => t('gquat.kept', { name, value: fmtQuat(current) }),
  });
  apply.addEventListener('click', () => group.commit());
  for (const f of fields)
    f.input.addEventListener('blur', () => {
      if (!pendingShow || group.edited) return;
      pendingShow = false;
      show();
    });
  show();

  return {
    element: root,
    set(q) {
      current = q;
      group.settle();
      message.textContent = '';
      show();
    },
  };
}
