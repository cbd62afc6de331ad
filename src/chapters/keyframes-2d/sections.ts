/**
 * The 2D keyframe chapter's sections: each builds its elements once and
 * returns how it redraws from the model. Beside the view: t, play and the
 * steps, a key in or out; in the panel: the chosen key's numbers and the
 * in-between frames; with the formulas: the in-between at t, live.
 */
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { createKeyEditor } from '../../ui/keyEditor';
import { keySpacing, keyTrackControls } from '../../ui/timeline';
import { keyTimePatch, keyValuePatch, subscripted } from '../../app/track';
import { degrees, lerpTex, plain, segmentTex } from '../../ui/trackTex';
import { EXTENT, keysSpec, type Keyframes2dKit } from './model';
import { T_SLIDER_STEP } from '../../ui/slider';

/** Beside the view: t, Play, the steps by key and by frame, a key in at t or the chosen one out, and where t is. */
export function timeSection(kit: Keyframes2dKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('keyframes-2d.time'),
    (root) => {
      kit.sliders(root, [{ key: 't', label: t('keyframes-2d.t'), step: T_SLIDER_STEP }]);
      const controls = keyTrackControls(kit, t as (key: string) => string, {
        ns: 'keyframes-2d',
        step: 'Frame',
        spec: keysSpec,
        current: () => [kit.model.now.x, kit.model.now.y, kit.model.now.angleDeg],
      });
      const where = el('p', { className: 'kf2d-readout', 'data-readout': 'segment' });
      const frame = el('p', { className: 'kf2d-readout', 'data-readout': 'frame' });
      const now = el(
        'p',
        { className: 'kf2d-readout kf2d-now-line' },
        el('span', { text: 'p(t) = ' }),
        el('output', { 'data-readout': 'p' }),
        el('span', { text: ' · θ(t) = ' }),
        el('output', { 'data-readout': 'theta' }),
      );
      root.append(controls.element, where, frame, now);
      return (model, state) => {
        const { segment } = model;
        controls.update(model, state, model.frames.times);
        where.textContent = t('keyframes-2d.where', {
          from: subscripted('k', segment.index),
          to: subscripted('k', segment.index + 1),
          u: fmt(segment.u),
        });
        const vars = {
          frame: model.frame,
          next: model.frame + 1,
          last: model.frames.times.length - 1,
          seconds: fmt(model.seconds, 2),
        };
        frame.textContent = t(model.onFrame ? 'keyframes-2d.onFrame' : 'keyframes-2d.betweenFrames', vars);
        now.querySelector('[data-readout="p"]')!.textContent = `(${fmt(model.now.x)}, ${fmt(model.now.y)})`;
        now.querySelector('[data-readout="theta"]')!.textContent = fmtDeg(model.now.angleDeg);
      };
    },
    // The track's buttons (t, the key times, addBlock, the keys and the chosen one), the segment and p(t), θ(t) at t;
    // the frames and the seconds from fps and duration.
    { reads: ['keys', 'times', 't', 'fps', 'duration', 'key'] },
  );
}

/** The chosen key: its centre and angle (sliders with fields), its time, and the spacing of the keys. */
export function keysSection(kit: Keyframes2dKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('keyframes-2d.keys'),
    (root) => {
      const [xRange, yRange, angleRange] = keysSpec.components;
      const editor = createKeyEditor({
        t,
        name: 'keyframes-2d-key',
        labels: {
          choose: t('keyframes-2d.choose'),
          time: (key) => t('keyframes-2d.keyTime', { key }),
          firstTime: t('keyframes-2d.firstTime'),
          lastTime: t('keyframes-2d.lastTime'),
        },
        fields: [
          { key: 'key-x', label: t('keyframes-2d.key.x'), min: xRange!.min, max: xRange!.max, step: 0.1, decimals: 2 },
          { key: 'key-y', label: t('keyframes-2d.key.y'), min: yRange!.min, max: yRange!.max, step: 0.1, decimals: 2 },
          {
            key: 'key-angle',
            label: t('keyframes-2d.key.angle'),
            min: angleRange!.min,
            max: angleRange!.max,
            step: 1,
            unit: '°',
            decimals: 2,
          },
        ],
        onChoose: (key) => kit.input({ key }),
        onValue: (index, component, value) => kit.input(keyValuePatch(kit.state, index, component, value, keysSpec)),
        onTime: (index, time) => kit.input(keyTimePatch(kit.state, index, time)),
      });
      const spacing = keySpacing(kit, t as (key: string) => string, 'keyframes-2d');
      root.append(
        editor.element,
        el('p', { className: 'hint', text: t('keyframes-2d.dragHint', { extent: EXTENT }) }),
        spacing.element,
      );
      return (model, state) => {
        editor.update({ keys: state.keys, times: model.times, chosen: model.chosen });
        spacing.update(model.times, !model.evenTimes);
      };
    },
    { reads: ['keys', 'times', 'key'] },
  );
}

/** The frame rate and the length of the animation, how many in-betweens that makes, and the onion skin. */
export function framesSection(kit: Keyframes2dKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('keyframes-2d.frames'),
    (root) => {
      kit.sliders(root, [
        { key: 'fps', label: t('keyframes-2d.fps'), step: 1 },
        { key: 'duration', label: t('keyframes-2d.duration'), step: 0.5, unit: 's' },
      ]);
      const count = el('p', { className: 'kf2d-readout', 'data-readout': 'count' });
      root.append(count);
      kit.checkbox(root, 'onion', t('keyframes-2d.onion'));
      const thin = el('p', { className: 'hint' });
      root.append(thin);
      return (model, state) => {
        const frames = model.frames.times.length;
        count.textContent = t('keyframes-2d.count', {
          frames,
          keys: state.keys.length,
          between: frames - state.keys.length,
          fps: fmt(state.fps, 2),
          duration: fmt(state.duration, 2),
        });
        thin.textContent =
          state.onion && model.frames.stride > 1 ? t('keyframes-2d.onionThin', { stride: model.frames.stride }) : '';
        thin.hidden = thin.textContent === '';
      };
    },
    // The frames (and their stride) from fps and duration, the number of keys, and the onion skins' note.
    { reads: ['keys', 'fps', 'duration', 'onion'] },
  );
}

/** The lecture's two formulas for the current segment, with its numbers. */
export function formulaSection(kit: Keyframes2dKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('keyframes-2d.formula'),
    (root) => {
      const u = el('div', { className: 'formula', 'data-formula': 'u' });
      const p = el('div', { className: 'formula', 'data-formula': 'p' });
      const theta = el('div', { className: 'formula', 'data-formula': 'theta' });
      root.append(
        el('p', { className: 'hint', text: t('keyframes-2d.formula.lead') }),
        u,
        p,
        theta,
        el('p', { className: 'hint', text: t('keyframes-2d.formula.hint') }),
      );
      return (model, state) => {
        const { segment, from, to, now } = model;
        const i = segment.index;
        renderTex(u, segmentTex(state.t, i, model.times[i]!, model.times[i + 1]!, segment.u));
        renderTex(p, lerpTex('p', i, segment.u, [from.x, from.y], [to.x, to.y], [now.x, now.y], plain('p-entry')));
        renderTex(theta, lerpTex('\\theta', i, segment.u, [from.angleDeg], [to.angleDeg], [now.angleDeg], degrees));
      };
    },
    // The segment at t and its keys.
    { reads: ['keys', 'times', 't'] },
  );
}
