/**
 * A quaternion editor: set a unit quaternion by Euler angles (order xyz, the
 * lecture's reading), by axis and angle, or by typing its four components.
 * The typed panes follow the field rule (typedGroup.ts): they apply on Enter,
 * Apply or leaving the pane, and say so while they wait. Typed components are
 * normalized with a note saying so; a zero or non-finite quaternion, or a zero
 * axis, gets a message, the fields keep what was typed, and the last good
 * value stays in use. Used wherever the student chooses an orientation.
 */
import type { Translate } from '../i18n';
import { typedNumber } from '../app/exact';
import { anglesToDegrees, anglesToRadians, eulerToQuat, quatToEuler } from '../math/euler';
import { degToRad, radToDeg } from '../math/vector';
import { fromAxisAngle, norm, quat, toAxisAngle, type Quat } from '../math/quaternion';
import { el, nextId, numberField } from './dom';
import { fmt } from './format';
import { createSegmented } from './segmented';
import { createSignFlip, createSliders, eulerAngleSliderSpecs } from './slider';
import { typedGroup } from './typedGroup';

export type QuatEditMode = 'euler' | 'axis' | 'components';
/** Components typed within this of unit length are taken as they are (the 4 shown decimals). */
const UNIT_NOTE_TOLERANCE = 5e-5;

export interface QuatEditorOptions {
  /** Short name shown in the legend, e.g. "p". */
  readonly name: string;
  readonly value: Quat;
  readonly onChange: (q: Quat) => void;
  readonly t: Translate;
  readonly mode?: QuatEditMode;
  readonly onMode?: (mode: QuatEditMode) => void;
}

export interface QuatEditor {
  readonly element: HTMLElement;
  /** Shows a new value (from elsewhere) without calling onChange. */
  set(q: Quat): void;
  /** Shows a way of editing chosen elsewhere (an undo, R) without calling onMode. */
  setMode(mode: QuatEditMode): void;
}

export function createQuatEditor({ name, value, onChange, t, mode = 'euler', onMode }: QuatEditorOptions): QuatEditor {
  let current = value;
  let eulerShown = eulerDegrees(current);
  const id = nextId(`quat-${name}`);
  const root = el('fieldset', { className: 'quat-editor', 'data-quat': name });
  root.append(el('legend', { text: t('quat.legend', { name }) }));
  const message = el('p', { className: 'quat-message', 'aria-live': 'polite' });

  const modes = createSegmented<QuatEditMode>(
    t('quat.mode'),
    [
      { value: 'euler', label: t('quat.mode.euler') },
      { value: 'axis', label: t('quat.mode.axis') },
      { value: 'components', label: t('quat.mode.components') },
    ],
    mode,
    (m) => {
      showMode(m);
      onMode?.(m);
    },
    `${id}-mode`,
  );

  const commit = (q: Quat, note: string | null = null) => {
    current = q;
    message.textContent = note ?? '';
    onChange(q);
    refresh('none');
  };

  // Euler angles (degrees), applied in the lecture's order xyz.
  const eulerPane = el('div', { className: 'quat-pane', 'data-pane': 'euler' });
  const eulerSliders = createSliders(
    eulerPane,
    eulerAngleSliderSpecs((key) => t(`quat.euler.${key}`)),
    eulerDegrees(current),
    (key, degrees) => {
      eulerShown = { ...eulerShown, [key]: degrees };
      commit(eulerToQuat(anglesToRadians(eulerShown), 'xyz'));
    },
    t,
  );
  eulerPane.append(el('p', { className: 'hint', text: t('quat.euler.note') }));

  // Axis and angle.
  const axisPane = el('div', { className: 'quat-pane', 'data-pane': 'axis' });
  const axisFields = (['x', 'y', 'z'] as const).map((c) => numberInput(`${id}-axis-${c}`, t(`quat.axis.${c}`), t));
  const angleField = numberInput(`${id}-angle`, t('quat.angle'), t);
  const applyAxis = el('button', {
    type: 'button',
    className: 'button',
    text: t('quat.apply'),
    'data-action': 'apply-axis',
  });
  axisPane.append(
    el('div', { className: 'quat-fields' }, ...axisFields.map((f) => f.wrap), angleField.wrap),
    applyAxis,
  );
  // Typed fields apply together (typedGroup): Tab moves on to the next field without rewriting the others,
  // and fields merely showing the current value (rounded to 4 decimals) are not applied again, or the note and
  // the exact value would be lost.
  const axisGroup = typedGroup<Quat>({
    root: axisPane,
    inputs: [...axisFields, angleField].map((f) => f.input),
    t,
    message,
    read: () => {
      const [ax, ay, az] = axisFields.map((f) => typedNumber(f.input.value));
      const angleDeg = typedNumber(angleField.input.value);
      if (ax == null || ay == null || az == null || angleDeg == null) return { problem: t('quat.notNumbers') };
      if (Math.hypot(ax, ay, az) < 1e-12) return { problem: t('quat.zeroAxis') };
      if (Math.abs(angleDeg) > 720) return { problem: t('quat.angleRange') };
      return { value: fromAxisAngle({ x: ax, y: ay, z: az }, degToRad(angleDeg)) };
    },
    apply: (q) => commit(q),
  });
  applyAxis.addEventListener('click', () => axisGroup.commit());

  // Components, normalized with a note.
  const componentPane = el('div', { className: 'quat-pane', 'data-pane': 'components' });
  const componentFields = (['x', 'y', 'z', 'w'] as const).map((c) =>
    numberInput(`${id}-${c}`, `${name}${c === 'w' ? '_w' : `_${c}`}`, t, c),
  );
  const applyComponents = el('button', {
    type: 'button',
    className: 'button',
    text: t('quat.apply'),
    'data-action': 'apply-components',
  });
  componentPane.append(el('div', { className: 'quat-fields' }, ...componentFields.map((f) => f.wrap)), applyComponents);
  const componentGroup = typedGroup<{ readonly unit: Quat; readonly norm: number }>({
    root: componentPane,
    inputs: componentFields.map((f) => f.input),
    t,
    message,
    read: () => {
      const c = componentFields.map((f) => typedNumber(f.input.value));
      if (c.some((v) => v === null)) return { problem: t('quat.notNumbers') };
      const q = quat(c[0]!, c[1]!, c[2]!, c[3]!);
      const n = norm(q);
      if (!(n > 1e-12) || !Number.isFinite(n)) return { problem: t('quat.zero') };
      return { value: { unit: quat(q.x / n, q.y / n, q.z / n, q.w / n), norm: n } };
    },
    apply: ({ unit, norm: n }) =>
      commit(unit, Math.abs(n - 1) > UNIT_NOTE_TOLERANCE ? t('quat.normalized', { norm: fmt(n) }) : null),
  });
  applyComponents.addEventListener('click', () => componentGroup.commit());

  root.append(modes.element, eulerPane, axisPane, componentPane, message);

  function showMode(m: QuatEditMode) {
    eulerPane.hidden = m !== 'euler';
    axisPane.hidden = m !== 'axis';
    componentPane.hidden = m !== 'components';
  }

  /** Shows `current` in every pane; `except` keeps the pane being dragged as the student left it. */
  function refresh(except: 'euler' | 'none') {
    if (except !== 'euler') {
      // Keep the slider angles the student chose when they still give this rotation.
      const again = eulerToQuat(anglesToRadians(eulerShown), 'xyz');
      const same =
        Math.abs(Math.abs(again.x * current.x + again.y * current.y + again.z * current.z + again.w * current.w) - 1) <
        1e-9;
      if (!same) {
        eulerShown = eulerDegrees(current);
        eulerSliders.set(eulerShown);
      }
    }
    const { axis, angle } = toAxisAngle(current);
    axisFields.forEach((f, i) => (f.input.value = fmt([axis.x, axis.y, axis.z][i]!)));
    angleField.input.value = fmt(radToDeg(angle), 2);
    componentFields.forEach((f, i) => (f.input.value = fmt([current.x, current.y, current.z, current.w][i]!)));
  }

  showMode(mode);
  refresh('none');
  return {
    element: root,
    set(q) {
      current = q;
      message.textContent = '';
      axisGroup.settle();
      componentGroup.settle();
      refresh('none');
    },
    setMode(m) {
      modes.set(m);
      showMode(m);
    },
  };
}

function eulerDegrees(q: Quat) {
  const { angles } = quatToEuler(q, 'xyz');
  return anglesToDegrees(angles);
}

/** A labelled field for any real number, with its ± (the fields apply together, so ± counts as typing in it). */
function numberInput(id: string, label: string, t: Translate, key?: string) {
  const input = numberField(id, { 'data-component': key ?? '' });
  const flip = createSignFlip(input, t, () => input.dispatchEvent(new Event('input', { bubbles: true })));
  const wrap = el(
    'span',
    { className: 'quat-field' },
    el('label', { for: id, text: label }),
    el('span', { className: 'sign-row' }, input, flip),
  );
  return { input, wrap };
}
