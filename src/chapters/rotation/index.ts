/**
 * Chapter "3D rotation through quaternions": the axis u (typed, or dragged by
 * its tip) and the angle θ make q = (sin(θ/2)·u, cos(θ/2)), with the half
 * angle on a dial beside the view; p is turned by q p q*, drawn with the
 * circle it sweeps and multiplied out with p′ marked in (p′, 0); a second
 * rotation r composes to rq, r(q p q*)r* = (rq) p (rq)*, and the swapped qr
 * is shown to be another rotation; and the double cover: (u, θ) and (−u, −θ)
 * give one q, q and −q one rotation, and θ past 360° takes q to −q while the
 * teapot comes back.
 */
import { defineChapter } from '../../app/chapter';
import { rotationCode } from './code';
import { el } from '../../ui/dom';
import { createDial } from './dial';
import { figures } from './figures';
import { draggedAxis, params, publishRotation, rotationModel } from './model';
import { playSweep } from './play';
import { createRotationScene } from './scene';
import { axisSection, dialDraw, secondSection, stageScene, turnSection, vectorSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['rotation.intro1', 'rotation.intro2'],
  prose: ['rotation.prose1', 'rotation.prose2', 'rotation.prose3', 'rotation.prose4'],
  views: [
    { id: 'rotation', label: (t) => t('rotation.view.rotation'), regions: ['scene', 'dial'] },
    { id: 'product', label: () => 'q p q*', regions: ['qdef', 'product'] },
    {
      id: 'compose',
      label: (t, state) =>
        t(state.rangle !== null && state.order === 'qr' ? 'rotation.view.composeSwapped' : 'rotation.view.compose'),
    },
    { id: 'cover', label: (t) => t('rotation.view.cover') },
  ],
  model: rotationModel,
  code: rotationCode,
  // u and θ make q, p is turned, and r (raxis, rangle) with the order makes the second part.
  codeReads: ['axis', 'angle', 'p', 'raxis', 'rangle', 'order'],
  publish: publishRotation,
  mount(kit) {
    // Dragging the tip of u turns the axis; it lands exactly on ±x, ±y, ±z when close to one.
    const dial = createDial(kit.t);
    const views = el('div', { className: 'rotation-views' }, dial.element);
    kit.view({ element: views, regions: { dial: dial.element } });
    const scene = () =>
      createRotationScene(kit.t, (tip) => {
        const axis = draggedAxis(tip);
        if (axis) kit.input({ axis });
      });
    kit.scene(scene, (s, model, state) => stageScene(kit, s, model, state), {
      // The picture and its caption: q (axis, angle) turning p, then r (raxis, rangle) in the product `order`.
      reads: ['axis', 'angle', 'p', 'raxis', 'rangle', 'order'],
      place: (element) => views.prepend(element),
    });
    dialDraw(kit, dial);
    turnSection(kit);
    axisSection(kit);
    vectorSection(kit);
    secondSection(kit);
    figures(kit);
  },
  // ← / →: the angle by 15°, the lecture's figures' step.
  step: (kit, direction) => kit.nudge('angle', 15 * direction),
  autoplay: playSweep,
});
