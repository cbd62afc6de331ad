/**
 * Chapter "2D rotation through complex numbers": the point p = x + yi and the
 * turn q = cos θ + sin θ i dragged in the complex plane, their product pq
 * beside the 2×2 rotation matrix's result (the same numbers), the similar
 * triangles (0, 1, q) and (0, p, pq) that show why multiplying by q turns by θ
 * and scales by |q| (animated on request), q let off the unit circle, and the
 * bridge to 3D: the same turn as a quaternion about z.
 */
import { defineChapter } from '../../app/chapter';
import { complexCode } from './code';
import { bridgeFigure, computeFigure, trianglesFigure } from './figures';
import { complexLocal, complexModel, params, play, pointFromDrag, publishComplex, qFromDrag } from './model';
import { createPlane } from './plane';
import { constructionSection, pointSection, turnSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['complex.intro1', 'complex.intro2'],
  prose: ['complex.prose1', 'complex.prose2', 'complex.prose3'],
  local: complexLocal,
  views: [
    { id: 'plane', label: (t) => t('complex.view.plane') },
    { id: 'compute', label: (t) => t('complex.view.compute') },
  ],
  model: complexModel,
  code: complexCode,
  codeReads: ['p', 'angle', 'r'],
  publish: publishComplex,
  // The plane's extent is held while a handle is dragged.
  publishReads: ['hold'],
  mount(kit) {
    // Dragging p or q: the plane keeps its size while a handle is held, and fits what it shows once it is let go.
    const plane = createPlane(kit.t, {
      start: () => kit.update({ hold: kit.model.extent }),
      moveP: (at) => kit.input({ p: pointFromDrag(at, kit.model.extent) }),
      moveQ: (at) => kit.input(qFromDrag(at, kit.state, kit.model.extent)),
      end: () => kit.update({ hold: null }),
    });
    kit.view(
      { element: plane.element, regions: { plane: plane.element }, dispose: () => plane.dispose() },
      (model) => plane.update(model),
      // `t` through model.between (the construction's triangle), `hold` through model.extent (the plane's size).
      ['p', 'angle', 'r', 't', 'hold'],
    );
    constructionSection(kit);
    pointSection(kit);
    turnSection(kit);
    computeFigure(kit);
    trianglesFigure(kit);
    bridgeFigure(kit);
  },
  play,
});
