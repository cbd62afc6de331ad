/**
 * Chapter "A Problem of Euler Angles": two key orientations p and q given as
 * Euler angles, and three teapots side by side going from one to the other —
 * by lerping the angles, by slerping the quaternions, by blending the rotation
 * matrices entry by entry — with each one's quaternion, its angle from slerp's
 * pose and the path of its spout tip, the angular speed of each over t (only
 * slerp's is constant), and the blend's determinant falling below 1 as its
 * teapot is squashed. Pairs that wrap, cross gimbal lock, take a detour or
 * lie half a turn apart make the problem plain.
 */
import { defineChapter } from '../../app/chapter';
import { eulerInterpolationCode } from './code';
import { exact } from '../../app/publish';
import { fmt, fmtDeg } from '../../ui/format';
import { radToDeg } from '../../math/vector';
import { formulasSection, plotsSection } from './figures';
import { METHODS, eulerInterpolationModel, params, play, type EulerInterpolationModel, type Method } from './model';
import { createEulerInterpolationScene, type MethodView } from './scene';
import { keySection, methodSection, readoutSection, tSection } from './sections';
import './style.css';

/** What `data-state` carries beside the state: every number the page shows for each method (rounded as shown). */
function publish(model: EulerInterpolationModel) {
  const q4 = (q: { x: number; y: number; z: number; w: number } | null) => (q ? [q.x, q.y, q.z, q.w] : null);
  const deg = (radians: number | null) => (radians === null ? null : radToDeg(radians));
  const degs = (values: readonly (number | null)[]) => values.map(deg);
  const method = (m: Method) => ({
    q: q4(model[m].pose.quat),
    off: deg(model[m].offSlerp),
    speed: deg(model[m].speed),
  });
  return {
    keys: { p: q4(model.keys.p), q: q4(model.keys.q), flipped: model.keys.flipped, theta: deg(model.keys.theta) },
    euler: { ...method('euler'), angles: model.euler.pose.angles },
    slerp: method('slerp'),
    matrix: { ...method('matrix'), det: model.matrix.pose.det, correction: model.matrix.pose.correction },
    // The plotted speeds, degrees per unit of t; slerp's unrounded, so that its constancy can be held to 1e-6.
    speeds: {
      euler: degs(model.tracks.euler.speeds),
      slerp: exact(degs(model.tracks.slerp.speeds)),
      matrix: degs(model.tracks.matrix.speeds),
    },
    preset: model.preset,
  };
}

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['euler-interpolation.intro1', 'euler-interpolation.intro2'],
  prose: [
    'euler-interpolation.prose1',
    'euler-interpolation.prose2',
    'euler-interpolation.prose3',
    'euler-interpolation.prose4',
  ],
  views: [
    { id: 'teapots', label: (t) => t('euler-interpolation.view.teapots'), regions: [...METHODS] },
    { id: 'plots', label: (t) => t('euler-interpolation.view.plots') },
  ],
  model: eulerInterpolationModel,
  code: eulerInterpolationCode,
  codeReads: ['order', 'from', 'to', 't'],
  publish,
  mount(kit) {
    const { t } = kit;
    kit.scene(
      () => createEulerInterpolationScene(t),
      (scene, model) => {
        const view = (m: Method, detail: string): MethodView => ({
          matrix: model[m].pose.matrix,
          tip: model[m].pose.tip,
          name: t(`euler-interpolation.method.${m}`),
          short: t(`euler-interpolation.short.${m}`),
          detail,
        });
        const off = model.euler.offSlerp;
        const { det, quat } = model.matrix.pose;
        scene.update({
          tracks: model.tracks,
          shown: model.shown,
          methods: {
            euler: view(
              'euler',
              t('euler-interpolation.caption.off', { angle: off === null ? '—' : fmtDeg(radToDeg(off)) }),
            ),
            slerp: view('slerp', t('euler-interpolation.caption.speed', { speed: fmtDeg(radToDeg(model.keys.theta)) })),
            // det M = … is notation, the same in every language.
            matrix: view(
              'matrix',
              quat ? `det M = ${fmt(det)}` : t('euler-interpolation.caption.collapsed', { det: fmt(det) }),
            ),
          },
          emptyText: t('euler-interpolation.empty'),
        });
      },
      // The keys and the paths from order, from and to; the poses at t; which teapots are shown (`show`).
      { reads: ['order', 'from', 'to', 't', 'show'] },
    );
    tSection(kit);
    readoutSection(kit);
    keySection(kit);
    methodSection(kit);
    plotsSection(kit);
    formulasSection(kit);
  },
  play,
});
