/**
 * Chapter "Keyframe animation in 3D": a teapot keyed in position and
 * orientation (three Euler angles), the six channel graphs over time with the
 * keys as dots (the lecture's figure), the track sampled N times as teapots
 * (its seven teapots), linear or higher-order (Catmull–Rom) interpolation
 * changing both, and the pose at t with the numbers of its segment.
 */
import { defineChapter } from '../../app/chapter';
import { keyframes3dCode } from './code';
import { createKeyTimeline, trackMarks } from '../../ui/timeline';
import { keyframes3dModel, params, play, publishKeyframes3d } from './model';
import { createKeyframes3dScene } from './scene';
import { formulaSection, graphsSection, keysSection, orderSection, samplingSection, timeSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['keyframes-3d.intro1', 'keyframes-3d.intro2'],
  prose: ['keyframes-3d.prose1', 'keyframes-3d.prose2', 'keyframes-3d.prose3'],
  views: [
    {
      id: 'scene',
      label: (t, state) => t('keyframes-3d.view.scene', { samples: state.samples }),
      regions: ['scene', 'timeline'],
    },
    { id: 'graphs', label: (t) => t('keyframes-3d.view.graphs') },
  ],
  model: keyframes3dModel,
  code: keyframes3dCode,
  // The segment and its u from keys, times and t; its form from interp; the rotation in `order`.
  // `samples`: a t on a sample is read at the sample's own time.
  codeReads: ['keys', 'times', 'interp', 'order', 't', 'samples'],
  publish: publishKeyframes3d,
  mount(kit) {
    const { t } = kit;
    kit.scene(
      () => createKeyframes3dScene(t),
      (scene, model, state) =>
        scene.update({
          curves: model.curves,
          keys: model.keyPositions,
          chosen: model.chosen,
          now: model.now,
          caption: t('keyframes-3d.scene.caption', {
            samples: state.samples,
            interp: t(`keyframes-3d.interp.${state.interp}`),
            order: state.order,
          }),
        }),
      // The path and the samples from the track (keys, times, interp, order, samples), the chosen key (`key`), the
      // teapot at t.
      { reads: ['keys', 'times', 'interp', 'order', 'samples', 'key', 't'] },
    );
    // Embedded, the graphs are a view in the stage (each graph shows t as a line; the timeline goes with the teapots).
    graphsSection(kit);
    const timeline = createKeyTimeline(kit, t('keyframes-3d.timeline.label'));
    kit.view(
      { element: timeline.element, regions: { timeline: timeline.element }, dispose: () => timeline.dispose() },
      (model, state) => timeline.update(trackMarks(model, state.t, { samples: model.curves.sampleTimes })),
      // The key times (keys, times), the segment at t, the chosen key (keys, key) and the sampled times (`samples`).
      ['keys', 'times', 'key', 't', 'samples'],
    );
    timeSection(kit);
    samplingSection(kit);
    keysSection(kit);
    orderSection(kit);
    formulaSection(kit);
  },
  play,
});
