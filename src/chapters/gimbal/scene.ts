/**
 * The gimbal chapter's two 3D views, drawn by one renderer: the rig (three
 * nested rings in the order's sequence, the teapot in the innermost, and in
 * lock the one line the outer and inner axes now share and the blocked axis
 * no ring turns about), and the same teapot driven by a quaternion, which the
 * student can drag, with the inner ring's axis, the two lock directions it
 * must not point along, and its trace along the slerp path (a legend in the
 * view says what those are). Labels run outward, clear of the rings.
 */
import { Group, Vector3 } from 'three';
import type { Translate } from '../../i18n';
import { factorAxes, type Axis, type EulerOrder } from '../../math/euler';
import type { Quat } from '../../math/quaternion';
import { scaleVec3, type Vec3 } from '../../math/vector';
import { createGimbal, createRing, createRod, type Gimbal } from '../../scene/gimbal';
import {
  createArrow,
  createAxes,
  createLabel,
  createPolyline,
  createTeapot,
  pointAlong,
  setPolylinePoints,
  setQuaternion,
} from '../../scene/objects';
import { anchorLabelsOutward, anchorOutward } from '../../scene/labels';
import { scenePalette } from '../../scene/palette';
import { disposeTree } from '../../scene/renderer';
import { createViewport } from '../../scene/viewport';
import { el, listen } from '../../ui/dom';
import { QUAT_CAMERA, RIG_CAMERA } from './camera';
import { GREEK, unit } from './model';
import type { GimbalKey } from './text.en';

const TRACE_RADIUS = 1.25;
/** The rings' tube: thick enough to read as a ring when one turns nearly edge-on. */
const RING_TUBE = 0.045;
/** Long labels in the rig start beyond this radius on screen: outside the outermost ring (1.6) and its tube. */
const RIG_CLEAR = 1.72;
/** Below these width/height ratios a view widens its field, so that the rig's sides (and their labels) stay in view. */
const MIN_ASPECT = { rig: 1.15, quat: 0.85 } as const;

export interface GimbalSceneState {
  readonly order: EulerOrder;
  /** Ring angles, radians, outermost first. */
  readonly rings: readonly [number, number, number];
  /** The pose of the quaternion view's teapot (the rig's pose). */
  readonly quat: Quat;
  readonly locked: boolean;
  /** World direction of the line the outer and inner axes share (in lock). */
  readonly lostAxis: Vec3;
  /** World direction no ring turns about. */
  readonly blockedAxis: Vec3;
  /** Inner ring axis directions along the slerp path (unit vectors). */
  readonly trace: readonly Vec3[];
  readonly rigCaption: string;
  readonly quatCaption: string;
}

export function createGimbalScene(t: Translate<GimbalKey>, onDrag: (axis: Vec3, angle: number) => void) {
  // The lock colour (--lock), and the blocked axis's grey: dark on the light stage, light on the presenter's dark one.
  const palette = scenePalette();
  const viewport = createViewport(
    [
      {
        id: 'rig',
        label: t('gimbal.view.rigLabel', { order: '' }),
        cameraPosition: RIG_CAMERA,
        fov: 40,
        minAspect: MIN_ASPECT.rig,
      },
      {
        id: 'quat',
        label: t('gimbal.view.quatLabel'),
        cameraPosition: QUAT_CAMERA,
        fov: 40,
        orbit: false,
        minAspect: MIN_ASPECT.quat,
      },
    ],
    t,
  );
  const rigView = viewport.view('rig');
  const quatView = viewport.view('quat');

  // Rig view: the gimbal is rebuilt when the order changes.
  const rigHolder = new Group();
  rigView.scene.add(rigHolder);
  let gimbal: Gimbal | null = null;
  let builtFor: EulerOrder | null = null;

  const lostGroup = new Group();
  // The shared line, drawn right through the rig; its label at the far end from the ring labels, which sit on the + side.
  // Two rods side by side in the colours of the two axes that now coincide (made in build, per order).
  const lostRods = new Group();
  lostGroup.add(lostRods);
  // Three short lines ("x · α ≡", "z · γ", "one axis"), so that it fits beside the rig in a narrow view.
  const lostLabel = createLabel('', 'axis-label gimbal-lost-label');
  const lostOuter = el('span');
  const lostInner = el('span');
  lostLabel.element.append(lostOuter, lostInner, el('span', { text: t('gimbal.scene.lostNote') }));
  // Just outside the outer ring, so that its point stays in a small view and the label is kept whole inside it.
  lostLabel.position.set(0, -1.75, 0);
  anchorOutward(lostLabel, { clear: RIG_CLEAR });
  lostGroup.add(lostLabel);
  const blockedGroup = new Group();
  blockedGroup.add(createArrow({ x: 0, y: 1, z: 0 }, 1.85, palette.blocked, 0.025));
  const turnMark = createRing({ radius: 0.2, tube: 0.014, color: palette.blocked, normal: { x: 0, y: 1, z: 0 } });
  turnMark.position.set(0, 1.45, 0);
  blockedGroup.add(turnMark);
  const blockedLabel = createLabel(t('gimbal.scene.blocked'), 'axis-label gimbal-blocked-label');
  blockedLabel.position.set(0, 1.9, 0);
  anchorOutward(blockedLabel, { clear: RIG_CLEAR });
  blockedGroup.add(blockedLabel);
  rigView.scene.add(lostGroup, blockedGroup);

  // Quaternion view.
  const quatTeapot = createTeapot({ size: 0.6 });
  const bodyArrows = new Map<Axis, Group>();
  for (const axis of ['x', 'y', 'z'] as const) {
    const arrow = createArrow(unit(axis), TRACE_RADIUS, palette.axis[axis], 0.02);
    // The teapot's own axis (upper case, as body axes are written); the arrow group points along its own +y.
    const label = createLabel(axis.toUpperCase(), `axis-label axis-${axis}`);
    label.position.set(0, TRACE_RADIUS + 0.06, 0);
    anchorOutward(label);
    arrow.add(label);
    bodyArrows.set(axis, arrow);
    quatTeapot.add(arrow);
  }
  const poles = [1, -1].map(() => {
    const group = new Group();
    const ring = createRing({ radius: 0.13, tube: 0.018, color: palette.lock, normal: { x: 0, y: 1, z: 0 } });
    ring.position.set(0, TRACE_RADIUS, 0);
    group.add(ring);
    return group;
  });
  const trace = createPolyline(
    [
      { x: 0, y: 0, z: 0 },
      { x: 0, y: 0, z: 0 },
    ],
    palette.role.s,
  );
  const worldAxes = createAxes({ length: 1.5, radius: 0.01 });
  anchorLabelsOutward(worldAxes);
  quatView.scene.add(worldAxes, quatTeapot, trace, ...poles);

  const rigCaption = el('p', { className: 'view-caption' });
  const quatCaption = el('p', { className: 'view-caption' });
  rigView.element.append(rigCaption);
  // What the red rings and the teal line of the quaternion view are: the rig locks when the inner axis reaches a ring.
  const lockKey = el('span', { className: 'gimbal-key gimbal-key-lock' });
  const traceKey = el('span', { className: 'gimbal-key gimbal-key-trace' });
  const legend = el('p', { className: 'gimbal-legend', 'data-text': 'legend' }, lockKey, traceKey);
  quatView.element.append(quatCaption, legend);

  // Drag to turn the quaternion view's teapot (a trackball about the camera's up and right axes).
  const region = quatView.element;
  region.classList.add('gimbal-drag');
  let last: { x: number; y: number; id: number } | null = null;
  const onDown = (e: PointerEvent) => {
    if (e.button !== 0) return;
    last = { x: e.clientX, y: e.clientY, id: e.pointerId };
    region.setPointerCapture?.(e.pointerId);
  };
  const onMove = (e: PointerEvent) => {
    if (!last || e.pointerId !== last.id) return;
    const dx = e.clientX - last.x;
    const dy = e.clientY - last.y;
    last = { ...last, x: e.clientX, y: e.clientY };
    const rect = region.getBoundingClientRect();
    const size = Math.max(120, Math.min(rect.width, rect.height));
    const camera = quatView.camera;
    camera.updateMatrixWorld();
    const right = new Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const up = new Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    const axis = up.multiplyScalar(dx).add(right.multiplyScalar(dy));
    onDrag({ x: axis.x, y: axis.y, z: axis.z }, (Math.hypot(dx, dy) / size) * Math.PI);
  };
  const onUp = (e: PointerEvent) => {
    if (last && e.pointerId === last.id) last = null;
  };
  const unlisten = listen(region, { pointerdown: onDown, pointermove: onMove, pointerup: onUp, pointercancel: onUp });

  function build(order: EulerOrder) {
    if (gimbal) disposeTree(rigHolder);
    const axes = factorAxes(order);
    gimbal = createGimbal({
      axes,
      tube: RING_TUBE,
      labels: [axes[0], axes[1], axes[2]].map((a) => `${a} · ${GREEK[a]}`) as [string, string, string],
    });
    // Each ring's letter runs outward from its pivot, off the ring it names.
    anchorLabelsOutward(gimbal.root);
    lockKey.textContent = t('gimbal.scene.legendLock', { inner: axes[2].toUpperCase(), outer: axes[0] });
    traceKey.textContent = t('gimbal.scene.legendTrace', { inner: axes[2].toUpperCase() });
    gimbal.payload.add(createTeapot({ size: 0.42 }));
    rigHolder.add(gimbal.root);
    builtFor = order;
    disposeTree(lostRods);
    [axes[0], axes[2]].forEach((axis, i) => {
      const rod = createRod({ x: 0, y: 1, z: 0 }, -2.0, 2.2, 0.022, palette.axis[axis]);
      rod.position.x = i === 0 ? -0.03 : 0.03;
      lostRods.add(rod);
    });
    const head = createArrow({ x: 0, y: 1, z: 0 }, 0.25, palette.lock, 0.03);
    head.position.y = 2.1;
    lostRods.add(head);
    poles.forEach((pole, i) => {
      const u = unit(axes[0]);
      const s = i === 0 ? 1 : -1;
      pointAlong(pole, scaleVec3(u, s));
    });
    for (const [axis, arrow] of bodyArrows) arrow.visible = axis === axes[2];
  }

  let tracedFor: readonly Vec3[] | null = null;

  return {
    element: viewport.element,
    /** The views' regions (the lock badge goes in the rig's). */
    regions: { rig: rigView.element, quat: quatView.element },
    update(s: GimbalSceneState) {
      if (builtFor !== s.order) build(s.order);
      gimbal!.setAngles(s.rings);
      lostGroup.visible = s.locked;
      blockedGroup.visible = s.locked;
      // In lock the outer and inner rings' labels would stand on one spot: the shared line's label names both.
      gimbal!.labels[0].visible = !s.locked;
      gimbal!.labels[2].visible = !s.locked;
      if (s.locked) {
        pointAlong(lostGroup, s.lostAxis);
        pointAlong(blockedGroup, s.blockedAxis);
        // Written here, not only when made: a view not drawn yet keeps its label off the page, where a language
        // switch in place would not find it.
        blockedLabel.element.textContent = t('gimbal.scene.blocked');
        const [outer, , inner] = factorAxes(s.order);
        lostOuter.textContent = `${outer} · ${GREEK[outer]} ≡`;
        lostInner.textContent = `${inner} · ${GREEK[inner]}`;
      }
      setQuaternion(quatTeapot, s.quat);
      // The trace changes with the path, not with t: not rebuilt on every frame of the slerp.
      if (s.trace !== tracedFor)
        setPolylinePoints(
          trace,
          s.trace.map((v) => ({ x: v.x * TRACE_RADIUS, y: v.y * TRACE_RADIUS, z: v.z * TRACE_RADIUS })),
        );
      tracedFor = s.trace;
      rigCaption.textContent = s.rigCaption;
      quatCaption.textContent = s.quatCaption;
      rigView.element.setAttribute('aria-label', t('gimbal.view.rigLabel', { order: s.order }));
      viewport.requestRender();
    },
    dispose() {
      unlisten();
      viewport.dispose();
    },
  };
}

export type GimbalScene = ReturnType<typeof createGimbalScene>;
