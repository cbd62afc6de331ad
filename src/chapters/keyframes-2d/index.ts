/**
 * Chapter "Keyframe animation in 2D": an arrow-nosed shape between keys that
 * the student drags (centre p, angle θ), the in-between frames the computer
 * fills in at the frame rate, a timeline with the keys, the frames and t,
 * and the lecture's p(t) = (1 − t)p₀ + t·p₁ and θ(t) = (1 − t)θ₀ + t·θ₁ for
 * the current segment with its live numbers (its t is the segment's own u).
 */
import { defineChapter } from '../../app/chapter';
import { keyframes2dCode } from './code';
import { el } from '../../ui/dom';
import { createKeyTimeline, trackMarks } from '../../ui/timeline';
import { keyPatch } from '../../app/track';
import { keyframes2dModel, keysSpec, params, play, publishKeyframes2d } from './model';
import { createPlaneFigure } from './plane';
import { formulaSection, framesSection, keysSection, timeSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['keyframes-2d.intro1', 'keyframes-2d.intro2'],
  prose: ['keyframes-2d.prose1', 'keyframes-2d.prose2', 'keyframes-2d.prose3'],
  views: [{ id: 'plane', label: (t) => t('keyframes-2d.view.plane') }],
  model: keyframes2dModel,
  code: keyframes2dCode,
  // The current segment's keys and its u (keys, times, t), and t.
  codeReads: ['keys', 'times', 't'],
  publish: publishKeyframes2d,
  mount(kit) {
    const { t } = kit;
    const figure = createPlaneFigure(t, {
      onChoose: (key) => kit.input({ key }),
      onMove: (index, x, y) => kit.input(keyPatch(kit.state, index, [x, y, kit.state.keys[index]![2]!], keysSpec)),
      onTurn: (index, angleDeg) =>
        kit.input(keyPatch(kit.state, index, [...kit.state.keys[index]!.slice(0, 2), angleDeg], keysSpec)),
    });
    const timeline = createKeyTimeline(kit, t('keyframes-2d.timeline.label'));
    const view = el('div', { className: 'kf2d-view' }, figure.element, timeline.element);
    const dispose = () => {
      figure.dispose();
      timeline.dispose();
    };
    kit.view(
      { element: view, regions: { plane: view }, dispose },
      (model, state) => {
        figure.update(model, state.onion);
        timeline.update(trackMarks(model, state.t, { frames: model.frames.times }));
      },
      // Every key of the state: the keys and the segment at t (keys, times, t), the in-between frames (and fps,
      // duration), the onion skins and the chosen key.
      ['keys', 'times', 't', 'fps', 'duration', 'onion', 'key'],
    );
    timeSection(kit);
    keysSection(kit);
    framesSection(kit);
    formulaSection(kit);
  },
  play,
});
