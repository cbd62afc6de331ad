/**
 * Chapter "Quaternion — summary": the lecture's recipe as one working tool.
 * Key orientations are set by Euler angles, axis and angle, components or a
 * rotation gizmo, and kept as quaternions; the in-between quaternion at t is
 * slerped (or squad), turned into the lecture's rotation matrix, and the
 * teapot plays. The three steps show at once with their numbers, with a note
 * where a key is negated for the short way, and what blending the key
 * matrices instead would do.
 */
import { defineChapter } from '../../app/chapter';
import { pipelineCode } from './code';
import { fmt } from '../../ui/format';
import { createKeyTimeline, trackMarks } from '../../ui/timeline';
import { keyPatch, subscripted } from '../../app/track';
import { keysSpec, params, pipelineModel, play, publishPipeline } from './model';
import { createPipelineScene } from './scene';
import { compareSection, interpolationSection, keyValues, keysSection, stepsSection, timeSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['pipeline.intro1', 'pipeline.intro2'],
  prose: ['pipeline.prose1', 'pipeline.prose2', 'pipeline.prose3'],
  views: [
    { id: 'teapot', label: (t) => t('pipeline.view.teapot'), regions: ['teapot', 'timeline'] },
    { id: 'steps', label: (t) => t('pipeline.view.steps') },
  ],
  model: pipelineModel,
  code: pipelineCode,
  // The current segment's keys (keys, times, t), as slerp or squad (interp).
  codeReads: ['keys', 'times', 't', 'interp'],
  publish: publishPipeline,
  mount(kit) {
    const { t } = kit;
    // The gizmo turns the chosen key.
    // One region for both 3D views (the played teapot and the chosen key): they go together.
    kit.scene(
      () => createPipelineScene(t, (q) => kit.input(keyPatch(kit.state, kit.model.chosen, keyValues(q), keysSpec))),
      (scene, model, state) =>
        scene.update({
          matrix: model.matrix,
          lerped: state.mlerp ? model.lerped : null,
          key: model.rows[model.chosen]!.given,
          caption: `t = ${fmt(state.t)}`,
          keyCaption: t('pipeline.key.caption', { key: subscripted('k', model.chosen) }),
        }),
      // q(t)'s matrix from keys, times, interp and t (the blend of the key matrices from all but interp); the chosen
      // key from keys and key.
      { reads: ['keys', 'times', 'interp', 't', 'key', 'mlerp'] },
    );
    const timeline = createKeyTimeline(kit, t('pipeline.timeline.label'));
    kit.view(
      { element: timeline.element, regions: { timeline: timeline.element }, dispose: () => timeline.dispose() },
      (model, state) => timeline.update(trackMarks(model, state.t, { frames: model.frames })),
      // The key times (keys, times), the segment at t, the chosen key (keys, key); the frames are fixed.
      ['keys', 'times', 't', 'key'],
    );
    timeSection(kit);
    interpolationSection(kit);
    keysSection(kit);
    compareSection(kit);
    stepsSection(kit);
  },
  play,
});
