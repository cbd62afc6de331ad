/**
 * The Euler-interpolation chapter's controls and readouts: each section
 * builds its elements once and returns how it redraws from the model. Beside
 * the view: t, Play, the pairs that show the problem, and every method's
 * numbers at t; in the panel: the order and the two keys, and which methods
 * are shown. The plots and formulas are figures.ts.
 */
import { EULER_ORDERS, type EulerAngles } from '../../math/euler';
import { dot } from '../../math/quaternion';
import { radToDeg } from '../../math/vector';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat, fmtVec } from '../../ui/format';
import { T_SLIDER_STEP, createSlider, eulerAngleSliderSpecs } from '../../ui/slider';
import {
  METHODS,
  PRESETS,
  PRESET_T,
  presetOf,
  type BlendShape,
  type EulerInterpolationKit,
  type Method,
} from './model';

const orderChoices = EULER_ORDERS.map((o) => ({ value: o, label: o }));
/** "—" where a method has no number (the matrix blend collapsed). */
export const NONE = '—';
const degOrNone = (radians: number | null) => (radians === null ? NONE : fmtDeg(radToDeg(radians)));

/** Beside the view (kept short, so that it stays in sight with the view): t, Play, and the pairs of keys that make the problem plain. */
export function tSection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  // The slider's label names t: no title above it.
  kit.section(
    'primary',
    null,
    (root) => {
      kit.sliders(root, [{ key: 't', label: t('euler-interpolation.t.label'), step: T_SLIDER_STEP }]);
      const play = kit.playButton({
        play: t('euler-interpolation.play'),
        pause: t('euler-interpolation.pause'),
        step: t('euler-interpolation.step'),
      });
      const presets = el('div', {
        className: 'panel-row ei-presets',
        role: 'group',
        'aria-label': t('euler-interpolation.presets'),
      });
      presets.append(
        ...kit.presets(
          PRESETS.map((preset) => ({
            id: preset.id,
            patch: { order: preset.order, from: preset.from, to: preset.to, t: PRESET_T },
          })),
          {
            label: (preset) => t(`euler-interpolation.preset.${preset.id}`),
            pressed: (preset, state) => presetOf(state) === preset.id,
            reads: ['order', 'from', 'to'],
          },
        ),
      );
      const presetHint = el('p', { className: 'hint', 'data-readout': 'preset' });
      root.append(el('div', { className: 'panel-row ei-play' }, play, presets), presetHint);
      // Play steps instead of animating: say so, since the button then does something else than its name.
      if (kit.reducedMotion)
        root.append(el('p', { className: 'hint', text: t('euler-interpolation.play.reducedHint') }));
      return (model) => {
        presetHint.textContent = t(
          model.preset ? `euler-interpolation.preset.${model.preset}.hint` : 'euler-interpolation.preset.none',
        );
      };
    },
    // model.preset is presetOf(order, from, to).
    { reads: ['order', 'from', 'to'] },
  );
}

/** Beside the view: each method's quaternion at t, its angle from slerp's pose and its angular speed. */
export function readoutSection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  // The table's caption (At t = …) is its title.
  kit.section(
    'primary',
    null,
    (root) => {
      const caption = el('caption', {});
      const head = el(
        'tr',
        {},
        ...(['method', 'quat', 'off', 'speed'] as const).map((c) =>
          el('th', { scope: 'col', text: t(`euler-interpolation.readout.${c}`) }),
        ),
      );
      const rows = METHODS.map((method) => {
        const cells = { quat: el('td', { className: 'ei-quat' }), off: el('td', {}), speed: el('td', {}) };
        const row = el(
          'tr',
          { 'data-method': method },
          el('th', { scope: 'row', text: t(`euler-interpolation.short.${method}`) }),
          cells.quat,
          cells.off,
          cells.speed,
        );
        return { method, row, cells };
      });
      const table = el(
        'table',
        { className: 'ei-table', 'data-table': 'methods' },
        caption,
        el('thead', {}, head),
        el('tbody', {}, ...rows.map((r) => r.row)),
      );
      const matrixNote = el('p', { className: 'hint', 'data-readout': 'matrix-note' });
      const shapeNote = el('p', { className: 'hint', 'data-readout': 'matrix-shape' });
      root.append(el('div', { className: 'ei-table-wrap' }, table), matrixNote, shapeNote);
      return (model, state) => {
        caption.textContent = t('euler-interpolation.readout.caption', { t: fmt(state.t) });
        for (const { method, row, cells } of rows) {
          const at = model[method];
          row.hidden = !model.shown[method];
          cells.quat.textContent = at.pose.quat ? fmtQuat(at.pose.quat) : NONE;
          cells.off.textContent = degOrNone(at.offSlerp);
          cells.speed.textContent = degOrNone(at.speed);
        }
        const { det, quat } = model.matrix.pose;
        matrixNote.hidden = !model.shown.matrix;
        matrixNote.textContent = t(
          quat ? 'euler-interpolation.readout.nearest' : 'euler-interpolation.readout.collapsed',
          { det: fmt(det) },
        );
        shapeNote.hidden = !model.shown.matrix || model.shape.kind === 'collapsed';
        shapeNote.dataset.shape = model.shape.kind;
        shapeNote.textContent = shapeText(model.shape, t);
      };
    },
    // Each method at t from the keys (order, from, to); the rows and notes shown with `show` (model.shown).
    { reads: ['order', 'from', 'to', 't', 'show'] },
  );
}

/** What the blend does to the teapot's own axes: still a rotation, squashed but square, or out of square. */
function shapeText(shape: BlendShape, t: EulerInterpolationKit['t']): string {
  switch (shape.kind) {
    case 'collapsed':
      return '';
    case 'rotation':
      return t('euler-interpolation.shape.rotation');
    case 'perpendicular':
    case 'oblique': {
      const common = { lengths: shape.columnLengths.map((v) => fmt(v)).join(', '), shrink: fmt(shape.shrink) };
      return shape.kind === 'perpendicular'
        ? t('euler-interpolation.shape.perpendicular', { ...common, axis: shape.axis })
        : t('euler-interpolation.shape.oblique', {
            ...common,
            axis: fmtVec(shape.axis),
            a: shape.pair[0],
            b: shape.pair[1],
            angle: fmtDeg(radToDeg(shape.pairAngle)),
          });
    }
  }
}

/** The two keys, each a row of three angle sliders, with the key's quaternion. */
const KEY_FIELDS = [
  { key: 'from', name: 'p' },
  { key: 'to', name: 'q' },
] as const;

/** The order and the keys p and q (Euler angles), their quaternions, and the sign slerp uses for q. */
export function keySection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('euler-interpolation.keys.section'),
    (root) => {
      kit.choice(root, 'order', t('euler-interpolation.order'), orderChoices);
      root.append(el('p', { className: 'hint', text: t('euler-interpolation.order.hint') }));
      const keys = KEY_FIELDS.map(({ key, name }) => {
        const fieldset = el(
          'fieldset',
          { className: 'ei-key', 'data-keyframe': key },
          el('legend', { text: t(`euler-interpolation.key.${name}`) }),
        );
        // A vector parameter's three angles, generated from the same specs as every Euler-angle slider.
        const sliders = eulerAngleSliderSpecs((axis) => t(`euler-interpolation.angle.${axis}`)).map((spec) => {
          const slider = createSlider(
            spec,
            kit.state[key][spec.key],
            (value) => kit.input({ [key]: { ...kit.state[key], [spec.key]: value } }),
            t,
          );
          fieldset.append(slider.element);
          return { axis: spec.key, slider };
        });
        const quat = el('p', { className: 'ei-key-quat', 'data-readout': `key-${name}` });
        fieldset.append(quat);
        root.append(fieldset);
        return { key, name, sliders, quat };
      });
      const apart = el('p', { 'data-readout': 'apart' });
      const sign = el('p', { className: 'ei-sign', 'data-readout': 'sign' });
      root.append(apart, sign, el('p', { className: 'hint', text: t('euler-interpolation.keys.signs') }));
      return (model, state) => {
        for (const { key, name, sliders, quat } of keys) {
          const angles: EulerAngles = state[key];
          for (const { axis, slider } of sliders) slider.set(angles[axis]);
          quat.textContent = `${name} = ${fmtQuat(name === 'p' ? model.keys.p : model.keys.q)}`;
        }
        const { keys: k } = model;
        apart.textContent = t('euler-interpolation.keys.apart', { theta: fmtDeg(radToDeg(k.theta)) });
        sign.dataset.flipped = String(k.flipped);
        sign.textContent = t(k.flipped ? 'euler-interpolation.keys.flipped' : 'euler-interpolation.keys.kept', {
          dot: fmt(dot(k.p, k.q)),
          q: fmtQuat(k.qAligned),
        });
      };
    },
    // `order` through model.keys (the keys' quaternions).
    { reads: ['order', 'from', 'to'] },
  );
}

/** Which of the three methods the views, the table and the plots show. */
export function methodSection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  kit.section('panel', t('euler-interpolation.methods.section'), (root) => {
    kit.toggles(
      root,
      'show',
      t('euler-interpolation.methods.legend'),
      METHODS.map((value: Method) => ({
        value,
        label: t(`euler-interpolation.method.${value}`),
        hint: t(`euler-interpolation.method.${value}.hint`),
      })),
    );
  });
}
