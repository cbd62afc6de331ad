/**
 * Chapter "Gimbal lock": a physical gimbal of three nested rings in any of
 * the 12 orders (the outermost ring is the leftmost matrix factor), the
 * matrix with live numbers, and — when the middle angle reaches ±90° — a lock
 * badge, the one axis the outer and inner rings now share, the axis no ring
 * turns about, the jump in Euler angles a small turn about it would take,
 * and the matrix in its collapsed form, which depends only on the sum or the
 * difference of the outer two angles (the lecture's derivation). A quaternion
 * drives the same teapot smoothly through the lock, for contrast.
 */
import { defineChapter } from '../../app/chapter';
import { gimbalCode } from './code';
import { exact } from '../../app/publish';
import { POSE_KEYS, dragTurn, gimbalModel, params, publish } from './model';
import { autoplay } from './play';
import { createGimbalScene } from './scene';
import {
  angleSection,
  chartSection,
  collapsedSection,
  lockBadge,
  lockSection,
  matrixSection,
  rigSection,
  sceneDraw,
  slerpSection,
} from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['gimbal.intro1', 'gimbal.intro2'],
  proseHeading: 'gimbal.prose.heading',
  prose: ['gimbal.prose1', 'gimbal.prose2', 'gimbal.prose3', 'gimbal.prose4'],
  views: [
    { id: 'both', label: (t) => t('gimbal.view.both'), regions: ['rig', 'quat'] },
    { id: 'rig', label: (t) => t('gimbal.view.rig') },
    { id: 'quat', label: (t) => t('gimbal.view.quat') },
  ],
  model: gimbalModel,
  code: gimbalCode,
  // order, drive and t directly; x, y, z (and order) through model.path; all six through model.shown.
  codeReads: POSE_KEYS,
  // quatExact: the pose's quaternion unrounded, so that `npm run soak` can hold its unit norm to 1e-12 while it plays.
  publish: (model) => ({ ...publish(model), quatExact: exact(model.quat) }),
  mount(kit) {
    // Dragging the quaternion view turns the pose shown; the Euler angles read back from it then drive.
    const badge = lockBadge(kit);
    kit.scene(
      () => {
        const scene = createGimbalScene(kit.t, (axis, angle) => {
          const turned = dragTurn(kit.model.quat, axis, angle, kit.state.order);
          if (turned) kit.input({ ...turned.anglesDeg, drive: 'euler' });
        });
        scene.regions.rig.append(badge);
        return scene;
      },
      sceneDraw(kit),
      // order and drive directly; the rings, quat, lock, ring axes and trace from the pose shown.
      { reads: POSE_KEYS },
    );
    lockSection(kit);
    slerpSection(kit);
    rigSection(kit);
    angleSection(kit);
    matrixSection(kit);
    collapsedSection(kit);
    chartSection(kit);
  },
  autoplay,
});
