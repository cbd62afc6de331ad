/**
 * The rotation chapter's controls: beside the view, θ with the two
 * animations and the things to try; in the panel, the axis u, the vector p
 * and the second rotation r with the order of the product. Each section builds
 * its elements once and returns how it redraws from the model; the figures
 * (the formulas) are figures.ts, the animations play.ts.
 */
import { lengthVec3, scaleVec3, type Vec3 } from '../../math/vector';
import { el } from '../../ui/dom';
import { fmt, fmtPow10, fmtQuat, fmtVec } from '../../ui/format';
import { createSlider } from '../../ui/slider';
import { createToggles } from '../../ui/toggles';
import { vectorFields } from './fields';
import { DEFAULT_R_ANGLE, EXAMPLE, P_RANGE, ROTATION_ANGLE_RANGE, type AxisInfo, type RotationKit } from './model';
import type { DialView } from './dial';
import { playSweep, playTwoTurns } from './play';
import type { RotationScene } from './scene';

/** The URL's test for a zero vector (params.ts, nonZero): the fields refuse what a link would. */
const ZERO_LENGTH = 1e-12;
const isZero = (v: Vec3) => lengthVec3(v) < ZERO_LENGTH;

const button = (action: string, text = '', primary = false) =>
  el('button', { type: 'button', className: primary ? 'button primary' : 'button', 'data-action': action, text });

/** Beside the view: θ, the animations, and the things to try (the lecture's example, the double cover). */
export function turnSection(kit: RotationKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    null,
    (root) => {
      root.classList.add('rotation-turn');
      kit.sliders(root, [{ key: 'angle', label: t('rotation.turn.angle'), step: 1, unit: '°' }]);
      const sweep = button('sweep', '', true);
      const twice = button('twice');
      sweep.addEventListener('click', () => (kit.player.playing === 'sweep' ? kit.player.stop() : playSweep(kit)));
      twice.addEventListener('click', () => (kit.player.playing === 'twice' ? kit.player.stop() : playTwoTurns(kit)));
      const [example, flip, away] = kit.presets(
        [
          { id: 'example' as const, patch: { ...EXAMPLE } },
          // The same rotation written the other way: (−u, −θ).
          {
            id: 'flip' as const,
            patch: ({ axis, angle }) => ({ axis: scaleVec3(axis, -1), angle: -angle }),
          },
          // A whole turn away: the same pose, and −q.
          { id: 'away' as const, patch: (_state, model) => ({ angle: model.cover.away.angleDeg }) },
        ],
        { label: ({ id }) => (id === 'away' ? '' : t(`rotation.try.${id}`)), attribute: 'action' },
      ) as [HTMLButtonElement, HTMLButtonElement, HTMLButtonElement];
      const readout = el('p', { className: 'rotation-readout', 'data-readout': 'q' });
      const result = el('p', { className: 'rotation-readout', 'data-readout': 'result' });
      root.append(
        el('div', { className: 'panel-row' }, sweep, twice),
        readout,
        result,
        el(
          'div',
          { className: 'panel-row rotation-try', role: 'group', 'aria-label': t('rotation.try.heading') },
          example,
          flip,
          away,
        ),
        el('p', { className: 'hint', text: t('rotation.try.hint') }),
      );
      return (model, state) => {
        const playing = kit.player.playing;
        sweep.textContent = playing === 'sweep' ? t('rotation.turn.stop') : t('rotation.turn.sweep');
        twice.textContent = playing === 'twice' ? t('rotation.turn.stop') : t('rotation.turn.twice');
        away.textContent = t('rotation.try.away', { angle: `${fmt(model.cover.away.angleDeg, 2)}°` });
        readout.textContent = `q = ${fmtQuat(model.rotation.q)}`;
        const name = !model.second ? 'p′' : state.order === 'rq' ? 'p″ = (rq) p (rq)*' : 'p″ = (qr) p (qr)*';
        result.textContent = `${name} = ${fmtVec(model.result)}`;
      };
    },
    // `playing`: the buttons' Stop (kit.player.playing is what the state's `playing` says); q from axis and angle;
    // model.result is p turned by q, then by r (raxis, rangle) in the product `order`.
    { reads: ['playing', 'axis', 'angle', 'p', 'raxis', 'rangle', 'order'] },
  );
}

/** The 3D picture with the teapot, from the model (the scene's draw). */
export function stageScene(
  kit: RotationKit,
  scene: RotationScene,
  model: RotationKit['model'],
  state: RotationKit['state'],
): void {
  const name = !model.second ? 'q' : state.order;
  scene.update({ picture: model.picture, caption: kit.t('rotation.caption', { name, q: fmtQuat(model.pose) }) });
}

/** The half-angle dial, with where θ stands. */
export function dialDraw(kit: RotationKit, dial: DialView): void {
  kit.draw(
    (model, state) => {
      const away = `${fmt(model.cover.away.angleDeg, 2)}°`;
      dial.update(model.dial, state.angle, kit.t(`rotation.cover.${model.cover.turn}`, { away }));
    },
    // model.dial, model.cover.turn and cover.away.angleDeg are θ's alone (the half angle, the turns, a turn away).
    ['angle'],
  );
}

/** The note under a typed axis: unit already, or divided by its length. */
function axisNote(t: RotationKit['t'], axis: AxisInfo, which: 'axis' | 'r'): string {
  if (axis.wasUnit) return t(which === 'axis' ? 'rotation.axis.unit' : 'rotation.r.unit');
  return t(which === 'axis' ? 'rotation.axis.note' : 'rotation.r.note', {
    length: fmtPow10(axis.length),
    unit: fmtVec(axis.unit),
  });
}

/** The axis u, typed (or dragged in the view), and what the lecture makes of it. */
export function axisSection(kit: RotationKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('rotation.axis.heading'),
    (root) => {
      vectorFields(kit, root, {
        key: 'axis',
        legend: t('rotation.axis.legend'),
        refuse: (v) => (isZero(v) ? t('rotation.error.zeroAxis') : null),
      });
      const note = el('p', { className: 'hint rotation-note', 'data-note': 'axis' });
      root.append(note, el('p', { className: 'hint', text: t('rotation.axis.drag') }));
      return (model) => {
        note.textContent = axisNote(t, model.rotation.axis, 'axis');
        note.dataset.unit = String(model.rotation.axis.wasUnit);
      };
    },
    { reads: ['axis'] },
  );
}

/** The vector p. */
export function vectorSection(kit: RotationKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('rotation.p.heading'),
    (root) => {
      vectorFields(kit, root, {
        key: 'p',
        legend: t('rotation.p.legend'),
        refuse: (v) => {
          if ([v.x, v.y, v.z].some((c) => c < P_RANGE.min || c > P_RANGE.max))
            return t('rotation.error.range', { min: P_RANGE.min, max: P_RANGE.max });
          return isZero(v) ? t('rotation.error.zeroP') : null;
        },
      });
      const onAxis = el('p', { className: 'hint', 'data-note': 'onAxis', text: t('rotation.p.onAxis') });
      root.append(onAxis, el('p', { className: 'hint', text: t('rotation.p.hint') }));
      return (model) => {
        onAxis.hidden = model.sweep.radius > 1e-9 * Math.max(1, model.picture.extent);
      };
    },
    // The circle p sweeps about u (axis, p), and the picture's extent (from |p|).
    { reads: ['axis', 'p'] },
  );
}

/** The second rotation r: on or off, its axis and angle, and which product is the combined rotation. */
export function secondSection(kit: RotationKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('rotation.r.heading'),
    (root) => {
      // rangle is absent until there is a second rotation: the box turns it on (at the angle it had last) and off.
      let lastAngle = kit.state.rangle ?? DEFAULT_R_ANGLE;
      const toggle = createToggles(
        t('rotation.r.legend'),
        [{ value: 'on', label: t('rotation.r.toggle') }],
        kit.state.rangle === null ? [] : ['on'],
        (values) => kit.input({ rangle: values.includes('on') ? lastAngle : null }),
        'rotation-second',
      );
      toggle.element.querySelector('legend')?.classList.add('visually-hidden');
      const details = el('div', { className: 'rotation-second' });
      vectorFields(kit, details, {
        key: 'raxis',
        legend: t('rotation.r.axisLegend'),
        refuse: (v) => (isZero(v) ? t('rotation.error.zeroAxis') : null),
      });
      const note = el('p', { className: 'hint rotation-note', 'data-note': 'raxis' });
      // rangle may be null, which the kit's bound sliders do not take: the shared slider, bound here.
      const angle = createSlider(
        { key: 'rangle', label: t('rotation.r.angle'), step: 1, unit: '°', ...ROTATION_ANGLE_RANGE },
        lastAngle,
        (value) => kit.input({ rangle: value }),
        t,
      );
      details.append(note, angle.element);
      kit.choice(details, 'order', t('rotation.order.legend'), [
        { value: 'rq', label: t('rotation.order.rq') },
        { value: 'qr', label: t('rotation.order.qr') },
      ]);
      details.append(el('p', { className: 'hint', text: t('rotation.order.hint') }));
      root.append(toggle.element, details);
      return (model, state) => {
        toggle.set(state.rangle === null ? [] : ['on']);
        details.hidden = model.second === null;
        if (state.rangle !== null) {
          lastAngle = state.rangle;
          angle.set(state.rangle);
        }
        if (model.second) note.textContent = axisNote(t, model.second.r.axis, 'r');
      };
    },
    // model.second is there when rangle is; its r.axis is raxis's.
    { reads: ['rangle', 'raxis'] },
  );
}
