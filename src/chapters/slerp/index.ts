/**
 * Chapter "slerp on the 4D unit sphere": three linked views of the same p, q
 * and t — the great circle of the lecture's proof (Fig. 11.11 b) with the
 * parallelogram s = l1·p + l2·q, the unit quaternions as S³ in stereographic
 * projection (framed on the p–q arc, or the whole picture), and a teapot
 * turned by s — with a warm-up that flattens a circle, a sphere and S³ from a
 * pole, the shortest-path rule, the speed of slerp against nlerp and lerp,
 * and what slerp does when p ≈ q.
 */
import { defineChapter } from '../../app/chapter';
import { slerpCode } from './code';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat, roundShown } from '../../ui/format';
import { createCircleView } from './circle';
import { nearSection, proofSection, speedSection } from './figures';
import { params, play, publishSlerp, slerpLocal, slerpModel } from './model';
import { createSlerpScene } from './scene';
import { keySection, projectionSection, shortSection, tSection } from './sections';
import { warmupSection } from './warmup';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['slerp.intro1', 'slerp.intro2'],
  prose: ['slerp.prose1', 'slerp.prose2', 'slerp.prose3', 'slerp.prose4'],
  views: [
    { id: 'all', label: (t) => t('slerp.view.all'), regions: ['circle', 'sphere', 'teapot'] },
    { id: 'circle', label: (t) => t('slerp.view.circle') },
    { id: 'sphere', label: (t) => t('slerp.view.sphere') },
    { id: 'teapot', label: (t) => t('slerp.view.teapot') },
    { id: 'warmup', label: (t) => t('slerp.view.warmup') },
  ],
  local: slerpLocal,
  model: slerpModel,
  code: slerpCode,
  // state.p, state.q, state.t, and `long` through model.path (its long way, p·q, e₂) and model.point.
  codeReads: ['p', 'q', 't', 'long'],
  publish: publishSlerp,
  // Nothing of the camera's framing (`reframe`) is published.
  publishReads: [],
  mount(kit) {
    // The views: the SVG great circle beside one 3D viewport (sphere above teapot). Dragging on the circle scrubs t.
    const circle = createCircleView(kit.t, (t) => kit.input({ t: roundShown(t) }));
    const views = el('div', { className: 'slerp-views' }, circle.element);
    kit.view({ element: views, regions: { circle: circle.element }, dispose: () => circle.dispose() });
    kit.draw(
      (model, state) =>
        circle.update({
          path: model.path,
          point: model.point,
          ticks: model.ticks,
          showNlerp: model.showNlerp,
          showLerp: model.showLerp,
          legend: [
            `φ = ${fmtDeg(model.phiDeg)}   t = ${fmt(state.t)}`,
            `l₁ = ${fmt(model.point.l1)}   l₂ = ${fmt(model.point.l2)}`,
          ],
        }),
      // p, q and `long` through model.path, .ticks and .point (with t); `show` through showNlerp and showLerp.
      ['p', 'q', 'long', 't', 'show'],
    );
    kit.scene(
      () => createSlerpScene(kit.t),
      (scene, model, state) =>
        scene.update({
          grid: model.grid,
          picture: model.picture,
          sPlaced: model.sPlaced,
          teapot: model.teapot,
          p: model.path.p,
          q: model.path.q,
          showNlerp: model.showNlerp,
          sphereCaption: kit.t('slerp.sphere.caption', { pole: model.poleText }),
          frame: state.frame,
          reframe: state.reframe,
          legend: {
            other: model.path.farSide ? (model.path.flipped ? 'q' : '−q') : null,
            pole: model.centreText
              ? kit.t('slerp.legend.pole', { pole: model.poleText, centre: model.centreText })
              : kit.t('slerp.legend.poleValue', { value: fmtQuat(model.pole, 1) }),
          },
        }),
      {
        // p, q and `long` through the path and picture; `pole` through the pole, grid and picture (p and q too, for
        // `auto`); t through sPlaced and teapot; `show` through showNlerp. The camera is aimed from measured sizes, but
        // only when the picture, frame or reframe changes: the same keys.
        reads: ['p', 'q', 'long', 't', 'pole', 'show', 'frame', 'reframe'],
        place: (element) => views.append(element),
      },
    );
    tSection(kit);
    keySection(kit);
    shortSection(kit);
    projectionSection(kit);
    warmupSection(kit);
    proofSection(kit);
    speedSection(kit);
    nearSection(kit);
  },
  play,
});
