/**
 * The slerp chapter's two 3D views, drawn by one renderer: the unit
 * quaternions as the 3-sphere S³ seen by stereographic projection (p, q, −p,
 * −q, the slerp arc with tick marks at equal steps of t, the current s, and a
 * faint reference grid), and a teapot turned by s with faint copies at p and q.
 * Each view's element is a region of the chapter (the embed shows one alone).
 */
import { Group, type Object3D } from 'three';
import type { Translate } from '../../i18n';
import type { Quat, Vec3 } from '../../math/quaternion';
import { frameView } from '../../scene/framing';
import { createDot, createRing, createTube } from '../../scene/markers';
import { AXIS_COLORS, ROLE_COLORS, createArrow, createAxes, createLabel, createPolyline, createTeapot, setPosition, setQuaternion } from '../../scene/objects';
import { createViewport, disposeTree } from '../../scene/viewport';
import { el } from '../../ui/dom';
import { fmt } from '../../ui/format';
import { FAR_RADIUS, type Placed, type ReferenceGrid, type SpherePicture } from './model';
import type { SlerpKey } from './text.en';

export interface SlerpSceneState {
  readonly grid: ReferenceGrid;
  readonly picture: SpherePicture;
  /** Where s lands in the picture. */
  readonly sPlaced: Placed;
  /** The orientations of the teapot (s) and of its faint copies (p and q). */
  readonly teapot: Quat;
  readonly p: Quat;
  readonly q: Quat;
  readonly showNlerp: boolean;
  /** Text of the caption of the sphere view (the pole in use). */
  readonly sphereCaption: string;
}

const GHOST_OPACITY = 0.45;
const GHOST_SIZE = 0.36;
/** How far beside the teapot at s the copies at p and q stand. */
const GHOST_OFFSET = 1.45;
const ARC_RADIUS = 0.022;
const OTHER_ARC_RADIUS = 0.012;
const TICK_RADIUS = 0.036;
const RING_RADIUS = 0.075;
const POINT_RADIUS = 0.065;
const S_RADIUS = 0.085;
const ARROW_LENGTH = 0.6;
const OTHER_ARC_COLOR = 0xb3261e;
const NLERP_COLOR = 0x39404d;

export function createSlerpScene(t: Translate<SlerpKey>) {
  const viewport = createViewport(
    [
      { id: 'sphere', label: t('slerp.sphere.label'), cameraPosition: [3.3, 2.4, 4.5], fov: 40 },
      // The copies at p and q stand beside the teapot: the row needs a wide frame (a drawer opened beside it, a phone).
      { id: 'teapot', label: t('slerp.teapot.label'), cameraPosition: [0.9, 1.5, 4.1], fov: 40, minAspect: 1.4 },
    ],
    t,
  );
  const sphere = viewport.view('sphere');
  const teapotView = viewport.view('teapot');

  const gridGroup = new Group();
  const pathGroup = new Group();
  const pointGroup = new Group();
  const sGroup = new Group();
  sphere.scene.add(gridGroup, pathGroup, pointGroup, sGroup);

  const teapot = createTeapot({ size: 0.6 });
  // The key orientations stand beside the moving teapot, p on the left and q on the right, so that
  // s is seen going from one to the other (copies in the same place would tint it).
  const ghostP = createTeapot({ size: GHOST_SIZE, color: ROLE_COLORS.p, opacity: GHOST_OPACITY });
  const ghostQ = createTeapot({ size: GHOST_SIZE, color: ROLE_COLORS.q, opacity: GHOST_OPACITY });
  ghostP.position.set(-GHOST_OFFSET, 0, 0);
  ghostQ.position.set(GHOST_OFFSET, 0, 0);
  const labelP = createLabel('p', 'slerp-label slerp-label-p');
  const labelQ = createLabel('q', 'slerp-label slerp-label-q');
  labelP.position.set(-GHOST_OFFSET, -0.62, 0);
  labelQ.position.set(GHOST_OFFSET, -0.62, 0);
  const labelS = createLabel('s', 'slerp-label slerp-label-s');
  labelS.position.set(0, -0.95, 0);
  teapotView.scene.add(createAxes({ length: 0.95 }), teapot, ghostP, ghostQ, labelP, labelQ, labelS);

  const sphereCaption = el('p', { className: 'view-caption' });
  const teapotCaption = el('p', { className: 'view-caption bottom', text: t('slerp.teapot.caption') });
  sphere.element.append(sphereCaption);
  teapotView.element.append(teapotCaption);

  let lastGrid: ReferenceGrid | null = null;
  let lastPicture: SpherePicture | null = null;
  let lastNlerp: boolean | null = null;

  function rebuildGrid(grid: ReferenceGrid) {
    disposeTree(gridGroup);
    for (const { axis, lines } of grid.axes) for (const line of lines) gridGroup.add(createPolyline(line, AXIS_COLORS[axis], 0.5));
    for (const line of grid.halfTurns) gridGroup.add(createPolyline(line, ROLE_COLORS.neutral, 0.35));
  }

  function rebuildPath(picture: SpherePicture, showNlerp: boolean) {
    disposeTree(pathGroup);
    for (const line of picture.rest) pathGroup.add(createPolyline(line, ROLE_COLORS.neutral, 0.8));
    for (const line of picture.otherArc) pathGroup.add(createTube(line, OTHER_ARC_RADIUS, OTHER_ARC_COLOR, 0.75));
    for (const line of picture.arc) pathGroup.add(createTube(line, ARC_RADIUS, ROLE_COLORS.s));
    for (const tick of picture.slerpTicks) {
      const dot = createDot(TICK_RADIUS, ROLE_COLORS.s);
      setPosition(dot, tick.position);
      pathGroup.add(dot);
    }
    if (showNlerp) {
      for (const tick of picture.nlerpTicks) {
        const ring = createRing(RING_RADIUS, 0.012, NLERP_COLOR, tick.tangent);
        setPosition(ring, tick.position);
        pathGroup.add(ring);
      }
    }
    // p, q, −p, −q.
    disposeTree(pointGroup);
    const { p, q, negP, negQ } = picture.points;
    addPoint(pointGroup, p, 'p', ROLE_COLORS.p, 1);
    addPoint(pointGroup, q, 'q', ROLE_COLORS.q, 1);
    addPoint(pointGroup, negP, '−p', ROLE_COLORS.p, 0.45);
    addPoint(pointGroup, negQ, '−q', ROLE_COLORS.q, 0.45);
  }

  /** Draws a point as a dot with its name, or as an arrow off to infinity when its image is too far out. */
  function addPoint(group: Group, placed: Placed, name: string, color: number, opacity: number, radius = POINT_RADIUS): Object3D | null {
    const role = name.replace('−', 'neg-');
    if (placed.kind === 'finite') {
      const dot = createDot(radius, color, opacity);
      setPosition(dot, placed.position);
      const label = createLabel(name, `slerp-label slerp-label-${role}${opacity < 1 ? ' faint' : ''}`);
      label.position.set(placed.position.x, placed.position.y + radius + 0.13, placed.position.z);
      group.add(dot, label);
      return dot;
    }
    if (placed.kind === 'far') {
      const d = placed.direction;
      const arrow = createArrow(d, ARROW_LENGTH, color, 0.02);
      const start = FAR_RADIUS - ARROW_LENGTH;
      arrow.position.set(d.x * start, d.y * start, d.z * start);
      const label = createLabel(`${name} → ∞`, `slerp-label slerp-label-${role} far`);
      label.position.set(d.x * (FAR_RADIUS + 0.25), d.y * (FAR_RADIUS + 0.25), d.z * (FAR_RADIUS + 0.25));
      group.add(arrow, label);
      return null;
    }
    return null;
  }

  return {
    element: viewport.element,
    regions: { sphere: sphere.element, teapot: teapotView.element },
    /** Redraws both views; what they show is read back from the three.js objects into data attributes (for the tests). */
    update(s: SlerpSceneState): void {
      if (s.grid !== lastGrid) rebuildGrid(s.grid);
      if (s.picture !== lastPicture || s.showNlerp !== lastNlerp) rebuildPath(s.picture, s.showNlerp);
      // A new path or pole: fit ±p, ±q and the arc into the view (the orbit direction stays).
      if (s.picture !== lastPicture) frameView(sphere, framePoints(s.picture), 0.35, 1);
      lastGrid = s.grid;
      lastPicture = s.picture;
      lastNlerp = s.showNlerp;

      disposeTree(sGroup);
      const sDot = addPoint(sGroup, s.sPlaced, 's', ROLE_COLORS.s, 1, S_RADIUS);
      const sPosition = sDot ? { x: sDot.position.x, y: sDot.position.y, z: sDot.position.z } : null;
      sphere.element.dataset.sPosition = sPosition ? JSON.stringify([sPosition.x, sPosition.y, sPosition.z]) : s.sPlaced.kind;

      setQuaternion(teapot, s.teapot);
      setQuaternion(ghostP, s.p);
      setQuaternion(ghostQ, s.q);
      const o = teapot.quaternion;
      teapotView.element.dataset.teapotQuat = [o.x, o.y, o.z, o.w].map((c) => fmt(c)).join(',');

      sphereCaption.textContent = s.sphereCaption;
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}

/** What the sphere view frames: the points shown as dots and the slerp arc. */
function framePoints(picture: SpherePicture): Vec3[] {
  const points: Vec3[] = picture.arc.flat();
  for (const placed of Object.values(picture.points)) if (placed.kind === 'finite') points.push(placed.position);
  return points;
}
