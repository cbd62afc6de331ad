/**
 * Chapter "Euler transforms": a teapot turned by three angles in any of the 12
 * orders, the concatenated matrix as the product of its factors, a step-by-step
 * replay of the three rotations in either reading, and a second teapot with the
 * same angles in another order; both with their own axes (and, if asked, each
 * matrix column at its axis's tip), their two views orbiting together.
 */
import { defineChapter } from '../../app/chapter';
import { eulerCode } from './code';
import { eulerLocal, eulerModel, params } from './model';
import { createEulerScene } from './scene';
import { angleSection, compareSection, matrixSection, orderSection, stepSection, viewSection } from './sections';
import { goToStep, playSteps } from './steps';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['euler.intro1', 'euler.intro2'],
  prose: ['euler.prose1', 'euler.prose2', 'euler.prose3'],
  local: eulerLocal,
  views: [
    { id: 'both', label: (t) => t('euler.view.both'), regions: ['main', 'compare'] },
    { id: 'main', label: (_t, state) => state.order },
    { id: 'compare', label: (_t, state) => state.compare },
  ],
  model: eulerModel,
  code: eulerCode,
  // The angles and both orders.
  codeReads: ['x', 'y', 'z', 'order', 'compare'],
  publish: (model) => ({ pose: model.pose, matrix: model.matrix, compareMatrix: model.compareMatrix }),
  // The pose follows a step animation's progress.
  publishReads: ['progress'],
  mount(kit) {
    kit.scene(
      () => createEulerScene(kit.t, kit.state.link),
      (scene, model, state) =>
        scene.update({
          pose: model.pose,
          ghosts: model.ghosts,
          compare: model.compareMatrix,
          order: state.order,
          compareOrder: state.compare,
          columns: state.columns,
          linked: state.link,
        }),
      // The pose through the angles, the order, the step and the animation's progress; the faint copies through the
      // trail too; the comparison teapot through the angles and its order.
      { reads: ['x', 'y', 'z', 'order', 'step', 'progress', 'trail', 'compare', 'columns', 'link'] },
    );
    stepSection(kit);
    viewSection(kit);
    angleSection(kit);
    orderSection(kit);
    matrixSection(kit);
    compareSection(kit);
  },
  // ← / →: one rotation of the three back or forward, as the Previous and Next buttons (the pose follows the step).
  step: (kit, direction) => goToStep(kit, kit.state.step + direction),
  autoplay: (kit) => playSteps(kit, kit.state.step === 3 ? 0 : kit.state.step),
});
