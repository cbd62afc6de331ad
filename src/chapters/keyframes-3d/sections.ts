/**
 * The 3D keyframe chapter's sections: each builds its elements once and
 * returns how it redraws from the model. Beside the view: t, play and the
 * steps (by key and by sample), a key in or out; in the panel: the
 * interpolation and the number of samples, the chosen key's six numbers and
 * time, and the Euler order; with the formulas: the six graphs and the pose at t.
 */
import { EULER_ORDERS } from '../../math/euler';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { createKeyEditor } from '../../ui/keyEditor';
import { createStepper } from '../../ui/stepper';
import { keySpacing, keyTrackControls } from '../../ui/timeline';
import { keyTimePatch, keyValuePatch, subscripted } from '../../app/track';
import { segmentTex } from '../../ui/trackTex';
import { createChannelGraphs } from './graphs';
import { CHANNELS, INTERPOLATIONS, keysSpec, params, type Keyframes3dKit } from './model';
import { rotationTex, segmentPoseTex, weightsTex } from './tex';
import { T_SLIDER_STEP } from '../../ui/slider';

/** Beside the view: t, Play, the steps by key and by sample, a key in at t or the chosen one out, and the pose at t. */
export function timeSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('keyframes-3d.time'),
    (root) => {
      kit.sliders(root, [{ key: 't', label: t('keyframes-3d.t'), step: T_SLIDER_STEP }]);
      const controls = keyTrackControls(kit, t as (key: string) => string, {
        ns: 'keyframes-3d',
        step: 'Sample',
        spec: keysSpec,
        current: () => kit.model.now.values,
      });
      const where = el('p', { className: 'kf3d-readout', 'data-readout': 'segment' });
      const sample = el('p', { className: 'kf3d-readout', 'data-readout': 'sample' });
      const position = el('output', { 'data-readout': 'position' });
      const angles = el('output', { 'data-readout': 'angles' });
      root.append(
        controls.element,
        where,
        sample,
        el('p', { className: 'kf3d-readout' }, el('span', { text: 'p(t) = ' }), position),
        el('p', { className: 'kf3d-readout' }, el('span', { text: t('keyframes-3d.angles') }), ' ', angles),
      );
      return (model, state) => {
        const { segment } = model;
        controls.update(model, state, model.curves.sampleTimes);
        where.textContent = t('keyframes-3d.where', {
          from: subscripted('k', segment.index),
          to: subscripted('k', segment.index + 1),
          u: fmt(segment.u),
        });
        sample.textContent = t(model.onSample ? 'keyframes-3d.onSample' : 'keyframes-3d.betweenSamples', {
          n: model.sample + 1,
          next: model.sample + 2,
          count: state.samples,
        });
        const v = model.now.values;
        position.textContent = `(${fmt(v[0]!)}, ${fmt(v[1]!)}, ${fmt(v[2]!)})`;
        angles.textContent = `(${fmtDeg(v[3]!)}, ${fmtDeg(v[4]!)}, ${fmtDeg(v[5]!)})`;
      };
    },
    // The steps from the key times (keys, times) and the sampled times (`samples`); the chosen key's name (keys, key);
    // the pose's six channel values at t from the track (interp; `order` only turns them, and is not shown here).
    { reads: ['keys', 'times', 't', 'key', 'samples', 'interp'] },
  );
}

/** Linear or higher-order interpolation, and how many times the track is sampled (first in the panel). */
export function samplingSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('keyframes-3d.sampling'),
    (root) => {
      kit.choice(
        root,
        'interp',
        t('keyframes-3d.interp'),
        INTERPOLATIONS.map((value) => ({
          value,
          label: t(`keyframes-3d.interp.${value}`),
          title: t(`keyframes-3d.interp.${value}.long`),
        })),
      );
      const samples = params.find((p) => p.key === 'samples')!;
      const stepper = createStepper(
        {
          key: 'samples',
          label: t('keyframes-3d.samples'),
          min: samples.min,
          max: samples.max,
          less: t('keyframes-3d.samples.less'),
          more: t('keyframes-3d.samples.more'),
          wholeNumber: t('keyframes-3d.samples.whole'),
        },
        kit.state.samples,
        (value) => kit.input({ samples: value }),
        t,
      );
      // The lecture's seven teapots.
      const lecture = kit.presets([{ id: 'lecture-samples', patch: { samples: 7 } }], {
        label: () => t('keyframes-3d.samples.lecture'),
        attribute: 'action',
      })[0]!;
      root.append(
        el('div', { className: 'panel-row kf3d-samples' }, stepper.element, lecture),
        el('p', { className: 'hint', text: t('keyframes-3d.samples.hint') }),
      );
      return (_model, state) => {
        stepper.set(state.samples);
        lecture.disabled = state.samples === 7;
      };
    },
    { reads: ['samples'] },
  );
}

const CHANNEL_FIELDS = CHANNELS.map((name, c) => ({ name, c, angle: c >= 3 }));

/** The chosen key: its position and three angles (sliders with fields), its time, and the spacing of the keys. */
export function keysSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('keyframes-3d.keys'),
    (root) => {
      const editor = createKeyEditor({
        t,
        name: 'keyframes-3d-key',
        labels: {
          choose: t('keyframes-3d.choose'),
          time: (key) => t('keyframes-3d.keyTime', { key }),
          firstTime: t('keyframes-3d.firstTime'),
          lastTime: t('keyframes-3d.lastTime'),
        },
        fields: CHANNEL_FIELDS.map(({ name, c, angle }) => {
          const range = keysSpec.components[c]!;
          return {
            key: `key-${name}`,
            label: t(`keyframes-3d.key.${name}`),
            min: range.min,
            max: range.max,
            step: angle ? 1 : 0.1,
            decimals: 2,
            ...(angle ? { unit: '°' } : {}),
          };
        }),
        onChoose: (key) => kit.input({ key }),
        onValue: (index, component, value) => kit.input(keyValuePatch(kit.state, index, component, value, keysSpec)),
        onTime: (index, time) => kit.input(keyTimePatch(kit.state, index, time)),
      });
      const spacing = keySpacing(kit, t as (key: string) => string, 'keyframes-3d');
      root.append(editor.element, el('p', { className: 'hint', text: t('keyframes-3d.dragHint') }), spacing.element);
      return (model, state) => {
        editor.update({ keys: state.keys, times: model.times, chosen: model.chosen });
        spacing.update(model.times, state.times !== null);
      };
    },
    { reads: ['keys', 'times', 'key'] },
  );
}

/** The order the three angles are combined in. */
export function orderSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section('panel', t('keyframes-3d.order'), (root) => {
    kit.choice(
      root,
      'order',
      t('keyframes-3d.order'),
      EULER_ORDERS.map((o) => ({ value: o, label: o })),
      { legendHidden: true },
    );
    root.append(el('p', { className: 'hint', text: t('keyframes-3d.orderHint') }));
  });
}

/** The lecture's figure: the six graphs, a view of its own. */
export function graphsSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('keyframes-3d.graphs'),
    (root) => {
      const graphs = createChannelGraphs(t, {
        onChoose: (key) => kit.input({ key }),
        onValue: (index, channel, value) => kit.input(keyValuePatch(kit.state, index, channel, value, keysSpec)),
      });
      root.append(graphs.element, el('p', { className: 'hint', text: t('keyframes-3d.graphs.hint') }));
      return (model, state) => graphs.update(model, state.keys, state.t);
    },
    // The curves and samples from the track (keys, times, interp, samples), the chosen key (keys, key), t as a line.
    // Not `order`: the graphs draw the channels' values, which the order does not change.
    { view: 'graphs', className: 'kf3d-graphs-section', reads: ['keys', 'times', 'interp', 'samples', 'key', 't'] },
  );
}

/** The pose at t, with the numbers of the current segment. */
export function formulaSection(kit: Keyframes3dKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('keyframes-3d.formula'),
    (root) => {
      const lead = el('p', { className: 'hint' });
      const u = el('div', { className: 'formula', 'data-formula': 'u' });
      const weights = el('div', { className: 'formula', 'data-formula': 'weights' });
      const position = el('div', { className: 'formula', 'data-formula': 'position' });
      const angles = el('div', { className: 'formula', 'data-formula': 'angles' });
      const rotation = el('div', { className: 'formula', 'data-formula': 'rotation' });
      root.append(
        lead,
        u,
        weights,
        position,
        angles,
        el('p', { className: 'hint', text: t('keyframes-3d.formula.euler') }),
        el('p', { className: 'hint', text: t('keyframes-3d.formula.rotation') }),
        rotation,
      );
      return (model, state) => {
        const i = model.segment.index;
        lead.textContent = t(`keyframes-3d.formula.${state.interp}`);
        renderTex(u, segmentTex(state.t, i, model.times[i]!, model.times[i + 1]!, model.segment.u));
        const w = weightsTex(model);
        weights.hidden = w === null;
        if (w !== null) renderTex(weights, w);
        const [p, a] = segmentPoseTex(model);
        renderTex(position, p!);
        renderTex(angles, a!);
        renderTex(rotation, rotationTex(model));
      };
    },
    // The segment and its form at t from the track (keys, times, interp; a t on a sample is read at the sample's own
    // time, so `samples` too); the rotation's factors in `order`.
    { reads: ['keys', 'times', 'interp', 'order', 't', 'samples'] },
  );
}
