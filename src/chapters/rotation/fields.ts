/**
 * Three number fields bound to a vector of the state (the axis u, p, the
 * axis u_r), generated from a spec as the kit's sliders are, under the field
 * rule (ui/typedGroup.ts): a value is taken live while it is typed, whenever
 * all three fields read as a vector the spec accepts; Enter or leaving the
 * three fields commits it. A vector that is not good yet (text, empty, NaN, a
 * zero axis half way through typing 0, 0, 1, a component out of range) gets
 * its message and stays in the fields as typed, while the last good vector
 * stays in use. A field with focus is never rewritten.
 */
import { typedNumber } from '../../app/exact';
import type { Vec3 } from '../../math/quaternion';
import { el, nextId, numberField } from '../../ui/dom';
import { fmt, fmtVec } from '../../ui/format';
import { createSignFlip } from '../../ui/slider';
import { typedGroup } from '../../ui/typedGroup';
import type { RotationKit, VectorKey } from './model';

const COMPONENTS = ['x', 'y', 'z'] as const;

export interface VectorFieldsSpec {
  readonly key: VectorKey;
  /** The group's name for assistive technology (the section's heading says it on screen). */
  readonly legend: string;
  /** Why a vector cannot be used (its message), or null when it can. */
  readonly refuse: (v: Vec3) => string | null;
}

export function vectorFields(kit: RotationKit, container: HTMLElement, spec: VectorFieldsSpec): HTMLElement {
  const { t } = kit;
  const id = nextId(`vector-${spec.key}`);
  const error = el('p', {
    className: 'field-error vector-error',
    id: `${id}-error`,
    'aria-live': 'polite',
    'data-error': spec.key,
  });
  const inputs = COMPONENTS.map((c) =>
    numberField(`${id}-${c}`, { 'data-vector': spec.key, 'data-component': c, 'aria-describedby': error.id }),
  );
  const fieldset = el(
    'fieldset',
    { className: 'vector-fields', 'data-vector': spec.key },
    el('legend', { className: 'visually-hidden', text: spec.legend }),
    el(
      'div',
      { className: 'vector-row' },
      ...inputs.map((input, i) =>
        el(
          'span',
          { className: 'vector-field', 'data-field': COMPONENTS[i]! },
          el('label', { for: input.id, text: t(`rotation.field.${COMPONENTS[i]!}`) }),
          input,
          // A phone's decimal keypad has no minus key: the sign, flipped as if typed.
          createSignFlip(input, t, () => {
            input.dispatchEvent(new Event('input'));
            input.dispatchEvent(new Event('change'));
          }),
        ),
      ),
    ),
    error,
  );
  container.append(fieldset);

  const current = () => kit.state[spec.key];
  const show = (v: Vec3, all = false) => {
    inputs.forEach((input, i) => {
      if (all || document.activeElement !== input) input.value = fmt(v[COMPONENTS[i]!]);
    });
  };
  // Fields typed in since the last commit; the others stand for the state's own numbers, not their 4 shown decimals.
  const typed = new Set<number>();
  inputs.forEach((input, i) => input.addEventListener('input', () => typed.add(i)));
  // The last vector these fields put in the state: a redraw showing it is not news from elsewhere.
  let sent: Vec3 | null = null;
  const group = typedGroup<Vec3>({
    root: fieldset,
    inputs,
    t,
    live: true,
    message: error,
    read: () => {
      const now = current();
      const [x, y, z] = inputs.map((input, i) => (typed.has(i) ? typedNumber(input.value) : now[COMPONENTS[i]!]));
      if (x == null || y == null || z == null) return { problem: t('rotation.error.number') };
      const vector = { x, y, z };
      const problem = spec.refuse(vector);
      return problem === null ? { value: vector } : { problem };
    },
    apply: (vector, committed) => {
      sent = vector;
      kit.input({ [spec.key]: vector });
      if (!committed) return;
      typed.clear();
      show(vector, true);
    },
    kept: () => t('rotation.error.kept', { value: fmtVec(current()) }),
    invalid: (problem) => inputs.forEach((input) => input.toggleAttribute('aria-invalid', problem)),
  });

  let drawn: Vec3 | null = null;
  kit.draw(
    (_model, state) => {
      const v = state[spec.key];
      if (v === drawn) return;
      // A vector from elsewhere (a drag, a preset, a link, an undo) is shown, and a message about an older entry goes.
      if (v !== sent) {
        error.textContent = '';
        typed.clear();
        group.settle();
      }
      show(v);
      drawn = v;
    },
    // The vector alone: the draw does nothing unless it changed (`drawn`), so focus, `sent` and `typed` need no key.
    [spec.key],
  );
  return fieldset;
}
