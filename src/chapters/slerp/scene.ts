/**
 * The slerp chapter's two 3D views, drawn by one renderer: the unit
 * quaternions as the 3-sphere S³ seen by stereographic projection (p, q, −p,
 * −q, the slerp arc with tick marks at equal steps of t, the current s, a
 * faint reference grid with ±1, ±i, ±j, ±k named where they land, and a
 * legend), framed on the p–q arc or on the whole picture; and a teapot turned
 * by s with faint copies at p and q. Each view's element is a region of the
 * chapter (the embed shows one alone).
 */
import { Group, type Object3D } from 'three';
import type { Translate } from '../../i18n';
import type { Quat } from '../../math/quaternion';
import { addVec3, lengthVec3, scaleVec3, subVec3, type Vec3 } from '../../math/vector';
import { anchorLabelsOutward } from '../../scene/labels';
import { frameView, frameViewFacing } from '../../scene/framing';
import { createDot, createDots, createRings, createTube } from '../../scene/markers';
import {
  createArrow,
  createAxes,
  createLabel,
  createPolylines,
  createTeapot,
  setPosition,
  setQuaternion,
} from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { disposeTree } from '../../scene/renderer';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import { fmt } from '../../ui/format';
import { FAR_RADIUS, type FrameName, type Placed, type ReferenceGrid, type SpherePicture } from './model';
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
  /** What the camera frames; a new `reframe` aims it again. */
  readonly frame: FrameName;
  readonly reframe: number;
  /** The legend's variable lines: the name of the other way's end (when p·q < 0), and where the pole and its opposite land. */
  readonly legend: { readonly other: string | null; readonly pole: string };
}

/** The legend's lines, in the order shown; each has a swatch of what it names. */
type LegendKey = 'arc' | 'rings' | 'other' | 'axes' | 'half' | 'pole';

const GHOST_SIZE = 0.36;
/** How far beside the teapot at s the copies at p and q stand. */
const GHOST_OFFSET = 1.45;
/**
 * Marker sizes (scene units) for a picture whose framed ball is MARKER_REFERENCE_RADIUS across the
 * view; framed closer or farther they scale with it, so that they keep their size on screen.
 */
const MARKERS = {
  arc: 0.022,
  otherArc: 0.012,
  tick: 0.036,
  ring: 0.075,
  ringThickness: 0.012,
  point: 0.065,
  s: 0.085,
  basis: 0.03,
  /** How far a point's name stands from its dot, away from its partner at the other end of the arc. */
  labelOffset: 0.21,
} as const;
const MARKER_REFERENCE_RADIUS = 2;
const ARROW_LENGTH = 0.6;
/** The camera faces the arc's circle, tilted this far up (radians) so that the picture keeps its depth. */
const TILT = 0.4;
/**
 * What the view reaches from its centre, for a framed ball of radius r: r (at least the minimum)
 * times the room that the names around the arc need, in scene units. The arc is framed however
 * small it is (p and q 10° apart still part), the whole picture at least the unit sphere.
 */
const FIT = { arc: { min: 0.1, room: 1.55 }, all: { min: 1, room: 1.2 } } as const;
/** The most of the view's height the legend may take from the framed picture (a small view hides lines instead). */
const MAX_LEGEND_SHARE = 0.4;

/** How far the view reaches from its centre once `frame` is framed (before the legend takes its share). */
function framedRadius(picture: SpherePicture, frame: FrameName): number {
  const { arcRadius, allRadius } = picture.framing;
  const fit = FIT[frame];
  return Math.max(fit.min, frame === 'arc' ? arcRadius : allRadius) * fit.room;
}

export function createSlerpScene(t: Translate<SlerpKey>) {
  const palette = scenePalette();
  // nlerp's rings and the dots of ±1, ±i, ±j, ±k: dark marks on the light stage, light ones on the dark.
  const { ink, role } = palette;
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
  // s moves in every frame of Play: its dot and name are made once and moved (scaled with the markers); only the
  // arrow off to infinity, near the pole, is made when it is needed.
  const sDot = createDot(MARKERS.s, role.s);
  const sLabel = createLabel('s', 'slerp-label slerp-label-s beside');
  const sFar = new Group();
  sGroup.add(sDot, sLabel, sFar);
  function placeS(placed: Placed): Object3D | null {
    const finite = placed.kind === 'finite';
    sDot.visible = sLabel.visible = finite;
    if (sFar.children.length > 0) disposeTree(sFar);
    if (!finite) {
      addPoint(sFar, placed, 's', role.s, 1, MARKERS.s);
      return null;
    }
    sDot.scale.setScalar(size);
    setPosition(sDot, placed.position);
    setPosition(sLabel, placed.position);
    return sDot;
  }

  const teapot = createTeapot({ size: 0.6 });
  // The key orientations stand beside the moving teapot, p on the left and q on the right, so that
  // s is seen going from one to the other (copies in the same place would tint it).
  const ghostP = createTeapot({ size: GHOST_SIZE, ...palette.ghost.p });
  const ghostQ = createTeapot({ size: GHOST_SIZE, ...palette.ghost.q });
  ghostP.position.set(-GHOST_OFFSET, 0, 0);
  ghostQ.position.set(GHOST_OFFSET, 0, 0);
  const labelP = createLabel('p', 'slerp-label slerp-label-p');
  const labelQ = createLabel('q', 'slerp-label slerp-label-q');
  labelP.position.set(-GHOST_OFFSET, -0.62, 0);
  labelQ.position.set(GHOST_OFFSET, -0.62, 0);
  const labelS = createLabel('s', 'slerp-label slerp-label-s');
  labelS.position.set(0, -0.95, 0);
  teapotView.scene.add(
    anchorLabelsOutward(createAxes({ length: 0.95 })),
    teapot,
    ghostP,
    ghostQ,
    labelP,
    labelQ,
    labelS,
  );

  // The caption heads the legend, in one box at the bottom, so that the top of the view is the picture's.
  // The box lets orbiting through it: it is no control, only words (pointer-events: none in style.css).
  const sphereCaption = el('p', { className: 'view-caption slerp-legend-title' });
  const legendLines = el('ul');
  const legend = el('div', { className: 'slerp-legend', 'data-legend': 'sphere' }, sphereCaption, legendLines);
  const teapotCaption = el('p', { className: 'view-caption bottom', text: t('slerp.teapot.caption') });
  sphere.element.append(legend);
  teapotView.element.append(teapotCaption);

  // What the groups were last built from: each is rebuilt only when its inputs change (t alone moves s only).
  let built: {
    grid: ReferenceGrid;
    picture: SpherePicture;
    showNlerp: boolean;
    size: number;
    frame: FrameName;
    reframe: number;
  } | null = null;
  /** The marker scale in use: framedRadius / MARKER_REFERENCE_RADIUS. */
  let size = 1;
  /** The legend's lines as last written (they change with the comparisons and the way, not with t). */
  let legendKey = '';

  function rebuildGrid(grid: ReferenceGrid) {
    disposeTree(gridGroup);
    // The grid stays behind the picture: fine lines, in quieter shades of the axis colours and a quiet grey.
    // One object (one draw call) for each colour's lines.
    for (const { axis, lines } of grid.axes) gridGroup.add(createPolylines(lines, palette.grid[axis], 'fine'));
    gridGroup.add(createPolylines(grid.halfTurns, palette.other, 'fine'));
    // ±1, ±i, ±j, ±k where they land (the pole's own point is at infinity: the legend says so).
    const shown: Vec3[] = [];
    for (const { name, placed } of grid.basis) {
      if (placed.kind !== 'finite') continue;
      shown.push(placed.position);
      const label = createLabel(name, 'slerp-basis');
      setPosition(label, placed.position);
      gridGroup.add(label);
    }
    if (shown.length > 0) gridGroup.add(createDots(shown, MARKERS.basis * size, ink));
  }

  /**
   * Aims the sphere view face-on to the p–q arc's circle (when its image is a circle, not a line),
   * close around the arc or back far enough for every named point, above the legend.
   */
  function aim(picture: SpherePicture, frame: FrameName) {
    const points = frame === 'arc' ? picture.framing.arc : picture.framing.all;
    const ball = frame === 'arc' ? picture.framing.arcRadius : picture.framing.allRadius;
    // The legend covers part of the height: the picture is fitted into the rest.
    const height = sphere.element.clientHeight;
    const share = height > 0 ? Math.min(MAX_LEGEND_SHARE, legend.offsetHeight / height) : 0;
    // frameView adds its margin to the ball's radius: the margin that makes it reach framedRadius, over the share left.
    const margin = framedRadius(picture, frame) / (1 - share) - ball;
    const { normal } = picture.framing;
    if (normal) frameViewFacing(sphere, points, normal, TILT, margin, 0);
    else frameView(sphere, points, margin, 0);
    // Shown above the legend, or below it where it stands at the top (embedded alone, clear of the drawer's button).
    const legendAtTop = legend.offsetTop < height / 2;
    sphere.camera.setViewOffset(1, 1, 0, ((legendAtTop ? -1 : 1) * share) / 2, 1, 1);
  }

  function drawLegend(s: SlerpSceneState) {
    const lines: [LegendKey, string][] = [
      ['arc', t('slerp.legend.arc')],
      ...(s.showNlerp ? [['rings', t('slerp.legend.rings')] as [LegendKey, string]] : []),
      ...(s.legend.other ? [['other', t('slerp.legend.other', { name: s.legend.other })] as [LegendKey, string]] : []),
      ['axes', t('slerp.legend.axes')],
      ['half', t('slerp.legend.half')],
      ['pole', s.legend.pole],
    ];
    const key = JSON.stringify(lines);
    if (key === legendKey) return;
    legendKey = key;
    legendLines.replaceChildren(
      ...lines.map(([key, text]) =>
        el(
          'li',
          { 'data-key': key },
          el('span', { className: `swatch swatch-${key}`, 'aria-hidden': 'true' }),
          el('span', { text }),
        ),
      ),
    );
  }

  function rebuildPath(picture: SpherePicture, showNlerp: boolean) {
    disposeTree(pathGroup);
    pathGroup.add(createPolylines(picture.rest, palette.guide));
    for (const line of picture.otherArc) pathGroup.add(createTube(line, MARKERS.otherArc * size, palette.lock));
    for (const line of picture.arc) pathGroup.add(createTube(line, MARKERS.arc * size, role.s));
    // The ticks are one draw each kind (instanced): software WebGL pays per draw call in every frame of Play.
    const slerpTicks = picture.slerpTicks.map((tick) => tick.position);
    if (slerpTicks.length > 0) pathGroup.add(createDots(slerpTicks, MARKERS.tick * size, role.s));
    const nlerpTicks = picture.nlerpTicks.map((tick) => ({ position: tick.position, direction: tick.tangent }));
    if (showNlerp && nlerpTicks.length > 0)
      pathGroup.add(createRings(nlerpTicks, MARKERS.ring * size, MARKERS.ringThickness * size, ink));
    // p, q, −p, −q: each name stands beyond its dot, away from the point at the other end of its arc
    // (p from the target, −p from the other representative), so that names of close points part.
    disposeTree(pointGroup);
    const { p, q, negP, negQ } = picture.points;
    const flipped = picture.flipped;
    const [target, other] = flipped ? [negQ, q] : [q, negQ];
    const { faint } = palette;
    addPoint(pointGroup, p, 'p', role.p, 1, MARKERS.point, { partner: target, alone: UP });
    addPoint(pointGroup, q, 'q', role.q, 1, MARKERS.point, { partner: flipped ? negP : p, alone: DOWN });
    addPoint(pointGroup, negP, '−p', faint.p.color, faint.p.opacity, MARKERS.point, { partner: other, alone: UP });
    addPoint(pointGroup, negQ, '−q', faint.q.color, faint.q.opacity, MARKERS.point, {
      partner: flipped ? p : negP,
      alone: DOWN,
    });
  }

  /**
   * Draws a point as a dot of `radius` (before the marker scale) with its name, or as an arrow off to
   * infinity when its image is too far out. The name stands beyond the dot, away from its partner
   * (towards `alone` when the two coincide), or beside it without one (s, between p and q on the arc).
   */
  function addPoint(
    group: Group,
    placed: Placed,
    name: string,
    color: number,
    opacity: number,
    radius: number,
    away: { partner: Placed; alone: Vec3 } | null = null,
  ): Object3D | null {
    const role = name.replace('−', 'neg-');
    if (placed.kind === 'finite') {
      const dot = createDot(radius * size, color, opacity);
      setPosition(dot, placed.position);
      const label = createLabel(
        name,
        `slerp-label slerp-label-${role}${opacity < 1 ? ' faint' : ''}${away ? '' : ' beside'}`,
      );
      setPosition(
        label,
        away
          ? awayFrom(placed.position, away.partner, away.alone, (MARKERS.labelOffset + radius) * size)
          : placed.position,
      );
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
      size = framedRadius(s.picture, s.frame) / MARKER_REFERENCE_RADIUS;
      const resized = size !== built?.size;
      if (s.grid !== built?.grid || resized) rebuildGrid(s.grid);
      if (s.picture !== built?.picture || s.showNlerp !== built.showNlerp || resized)
        rebuildPath(s.picture, s.showNlerp);
      sphereCaption.textContent = s.sphereCaption;
      drawLegend(s);
      // A new path, pole or framing asked for: aim the camera again (moving t alone leaves an orbited camera be).
      if (s.picture !== built?.picture || s.frame !== built.frame || s.reframe !== built.reframe)
        aim(s.picture, s.frame);
      built = { grid: s.grid, picture: s.picture, showNlerp: s.showNlerp, size, frame: s.frame, reframe: s.reframe };
      sphere.element.dataset.frame = s.frame;

      const sShown = placeS(s.sPlaced);
      const sPosition = sShown ? { x: sShown.position.x, y: sShown.position.y, z: sShown.position.z } : null;
      sphere.element.dataset.sPosition = sPosition
        ? JSON.stringify([sPosition.x, sPosition.y, sPosition.z])
        : s.sPlaced.kind;

      setQuaternion(teapot, s.teapot);
      setQuaternion(ghostP, s.p);
      setQuaternion(ghostQ, s.q);
      const o = teapot.quaternion;
      teapotView.element.dataset.teapotQuat = [o.x, o.y, o.z, o.w].map((c) => fmt(c)).join(',');

      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}

const UP: Vec3 = { x: 0, y: 1, z: 0 };
const DOWN: Vec3 = { x: 0, y: -1, z: 0 };
/** Closer than this (scene units), two points count as one: their names go `alone` ways. */
const SAME_POINT = 1e-4;

/** `from` moved `distance` away from `partner` (along `alone` when they coincide or the partner is not a finite point). */
function awayFrom(from: Vec3, partner: Placed, alone: Vec3, distance: number): Vec3 {
  const d = partner.kind === 'finite' ? subVec3(from, partner.position) : { x: 0, y: 0, z: 0 };
  const size = lengthVec3(d);
  const u = size > SAME_POINT ? scaleVec3(d, 1 / size) : alone;
  return addVec3(from, scaleVec3(u, distance));
}
