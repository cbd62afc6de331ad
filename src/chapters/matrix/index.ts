/**
 * Chapter "Quaternion and Matrix": the lecture's 4×4 matrix of q with each
 * entry's formula and number, the teapot turned by it; the lecture's way back
 * from a matrix to q, step by step, and where it breaks (near 180°); the
 * robust way with the branch it takes; a sweep towards 180° that plots both
 * ways back on a rounded matrix; and the derivation q p q* = (M_{q*} N_q) p
 * of eq. (11.29) filled in. q is set by Euler angles, axis and angle,
 * components, or a typed 3×3 matrix (made its nearest rotation first).
 */
import { exact } from '../../app/publish';
import { defineChapter } from '../../app/chapter';
import { matrixCode } from './code';
import { derivationFigure, lectureFigure, quatToMatrixFigure, robustFigure } from './figures';
import { linkPatch, matrixLocal, matrixModel, params } from './model';
import { createMatrixScene } from './scene';
import { examplesSection, linkNotice, rotationSection, typedMatrixSection } from './sections';
import { sweepFigure } from './sweep';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['matrix.intro1', 'matrix.intro2'],
  prose: ['matrix.prose1', 'matrix.prose2', 'matrix.prose3'],
  local: matrixLocal,
  views: [
    { id: 'teapot', label: (t) => t('matrix.view.teapot') },
    { id: 'matrix', label: (t) => t('matrix.view.matrix') },
    { id: 'steps', label: (t) => t('matrix.view.steps') },
    { id: 'robust', label: (t) => t('matrix.view.robust') },
    { id: 'sweep', label: (t) => t('matrix.view.sweep') },
    { id: 'derivation', label: (t) => t('matrix.view.derivation') },
  ],
  model: matrixModel,
  code: matrixCode,
  // A typed matrix in use (m) is shown as its rotation; else q is.
  codeReads: ['q', 'm'],
  // ← / →: the sweep towards (or away from) the half turn, 5° at a time.
  step: (kit, direction) => kit.nudge('sweep', 5 * direction),
  // The model reads the URL's keys only: what is typed in the matrix's fields (local) is not published.
  publishReads: [],
  publish: (model) => ({
    matrix: model.matrix,
    typed: model.typed,
    correction: model.correction && {
      size: exact(model.correction.correction),
      largest: exact(model.correction.largestChange),
    },
    branch: model.robust.branch,
    lecture: {
      status: model.lecture.status,
      failure: model.lecture.failure,
      sum: model.lecture.sum,
      w: model.lecture.w,
      result: model.lecture.result,
      norm: model.lecture.norm,
      error: model.lecture.error,
    },
    robust: model.robust.result,
    sweep: { lecture: exact(model.sweep.at.lecture), robust: exact(model.sweep.at.robust) },
  }),
  mount(kit) {
    // A typed matrix in the link defines the rotation when it is one; otherwise q stays and the link is rewritten.
    const fromLink = linkPatch(kit.state.link);
    if (fromLink) kit.update(fromLink);
    linkNotice(kit);
    kit.scene(
      () => createMatrixScene(kit.t),
      (scene, model) => scene.update(model),
      // The rotation, its axis and angle: all of q.
      { reads: ['q'] },
    );
    examplesSection(kit);
    rotationSection(kit);
    typedMatrixSection(kit);
    quatToMatrixFigure(kit);
    lectureFigure(kit);
    robustFigure(kit);
    sweepFigure(kit);
    derivationFigure(kit);
  },
});
