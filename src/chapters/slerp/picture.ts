/**
 * The stereographic picture of S³ for a path and a pole: the arc and its ticks, ±1, ±i, ±j, ±k where they land, the
 * reference circles, what the S³ camera frames, and the tick marks of the great circle. Pure.
 */
import { lerp, negate, nlerpOrNull, slerpDetails, type Quat, type Vec3 } from '../../math/quaternion';
import { stereographicProject } from '../../math/sphere';
import { crossVec3, lengthVec3, scaleVec3, subVec3 } from '../../math/vector';
import {
  NAMED_POLES,
  TICK_STEPS,
  CIRCLE_SAMPLES,
  shownName,
  type Placed,
  placePoint,
  onCircle,
  clippedPolylines,
  arcPoints,
  type Point2,
  coords2d,
  type SlerpPath,
} from './geometry';

/** A tick mark on the 3D arc: where, and the arc's direction there (to thread a ring on it). */
export interface Tick {
  readonly t: number;
  readonly position: Vec3;
  readonly tangent: Vec3;
}

/** The 3D picture of S³ for one path and pole. */
export interface SpherePicture {
  readonly pole: Quat;
  /** The slerp path from p to the target. */
  readonly arc: Vec3[][];
  /** The rest of the great circle. */
  readonly rest: Vec3[][];
  /** The way not taken, from p to the other representative of q (shown when p·q < 0). */
  readonly otherArc: Vec3[][];
  /** The arc ends at −q (the short way when p·q < 0). */
  readonly flipped: boolean;
  readonly slerpTicks: readonly Tick[];
  readonly nlerpTicks: readonly Tick[];
  readonly points: { readonly p: Placed; readonly q: Placed; readonly negP: Placed; readonly negQ: Placed };
  /** What the camera frames: the p–q arc by default, or the whole picture. */
  readonly framing: SphereFraming;
}

/** The two framings of the S³ view. */
export const FRAMES = ['arc', 'all'] as const;
export type FrameName = (typeof FRAMES)[number];

export interface SphereFraming {
  /** The slerp arc with p and the target: the camera's default subject. */
  readonly arc: readonly Vec3[];
  /** Everything with a name: the arc, ±p, ±q and ±1, ±i, ±j, ±k where they land finitely. */
  readonly all: readonly Vec3[];
  /** The radius of the ball around each set's box (scene units): how big it comes out framed, so markers can keep their size on screen. */
  readonly arcRadius: number;
  readonly allRadius: number;
  /**
   * The unit normal of the plane the arc's image lies in (a great circle projects to a circle),
   * so that the camera can face it; null when the image is a straight line (the circle passes
   * through the pole) and any direction across the line will do.
   */
  readonly normal: Vec3 | null;
}

/** Three image points of the great circle closer to collinear than this (relative) make a line, not a circle. */
const COLLINEAR = 1e-9;

/**
 * The normal of the plane of the great circle's image, from three of its points 60° apart around
 * the arc's middle (a circle in space lies in one plane). null for a line.
 */
export function arcNormal(path: SlerpPath, pole: Quat): Vec3 | null {
  const middle = path.phi / 2;
  const images = [-Math.PI / 3, 0, Math.PI / 3].map((d) =>
    stereographicProject(onCircle(path.e1, path.e2, middle + d), pole),
  );
  const [a, b, c] = images;
  if (!a || !b || !c) return null;
  const u = subVec3(b, a);
  const v = subVec3(c, a);
  const n = crossVec3(u, v);
  const size = lengthVec3(n);
  if (size <= COLLINEAR * lengthVec3(u) * lengthVec3(v)) return null;
  return scaleVec3(n, 1 / size);
}

/** The eight quaternions ±1, ±i, ±j, ±k and where they land from `pole` (the pole itself, at infinity, included). */
export interface BasisPoint {
  readonly name: string;
  readonly placed: Placed;
}

export function basisPoints(pole: Quat): readonly BasisPoint[] {
  return Object.entries<Quat>(NAMED_POLES).map(([name, u]) => ({
    name: shownName(name),
    placed: placePoint(u, pole),
  }));
}

const finitePositions = (placed: readonly Placed[]): Vec3[] =>
  placed.flatMap((x) => (x.kind === 'finite' ? [x.position] : []));

/** The farthest of `points` from the centre of their bounding box (0 for none). */
export function ballRadius(points: readonly Vec3[]): number {
  if (points.length === 0) return 0;
  const mid = (axis: 'x' | 'y' | 'z') => {
    const values = points.map((p) => p[axis]);
    return (Math.min(...values) + Math.max(...values)) / 2;
  };
  const c = { x: mid('x'), y: mid('y'), z: mid('z') };
  return Math.max(...points.map((p) => Math.hypot(p.x - c.x, p.y - c.y, p.z - c.z)));
}

function tickAt(u: Quat, next: Quat, pole: Quat, t: number): Tick | null {
  const a = placePoint(u, pole);
  const b = stereographicProject(next, pole);
  if (a.kind !== 'finite' || b === null) return null;
  const d = subVec3(b, a.position);
  const len = lengthVec3(d) || 1;
  return { t, position: a.position, tangent: scaleVec3(d, 1 / len) };
}

export function spherePicture(path: SlerpPath, pole: Quat): SpherePicture {
  const { e1, e2, phi, p, q } = path;
  const opts = { shortest: !path.long };
  const h = 1e-4;
  const slerpTicks: Tick[] = [];
  const nlerpTicks: Tick[] = [];
  for (let k = 0; k <= TICK_STEPS; k++) {
    const t = k / TICK_STEPS;
    const a = tickAt(slerpDetails(p, q, t, opts).result, slerpDetails(p, q, t + h, opts).result, pole, t);
    if (a) slerpTicks.push(a);
    // No nlerp point where the chord passes through 0.
    const [from, to] = [nlerpOrNull(p, q, t, opts), nlerpOrNull(p, q, t + h, opts)];
    const b = from && to && tickAt(from, to, pole, t);
    if (b) nlerpTicks.push(b);
  }
  const arc = clippedPolylines(arcPoints(e1, e2, 0, phi), pole);
  const points = {
    p: placePoint(p, pole),
    q: placePoint(q, pole),
    negP: placePoint(negate(p), pole),
    negQ: placePoint(negate(q), pole),
  };
  const ends = finitePositions([points.p, placePoint(path.target, pole)]);
  const framedArc = [...arc.flat(), ...ends];
  const all = [
    ...framedArc,
    ...finitePositions(Object.values(points)),
    ...finitePositions(basisPoints(pole).map((b) => b.placed)),
  ];
  return {
    pole,
    arc,
    rest: clippedPolylines(arcPoints(e1, e2, phi, 2 * Math.PI), pole),
    otherArc: path.farSide ? clippedPolylines(arcPoints(e1, e2, 0, phi - Math.PI), pole) : [],
    flipped: path.flipped,
    slerpTicks,
    nlerpTicks,
    points,
    framing: {
      arc: framedArc,
      all,
      arcRadius: ballRadius(framedArc),
      allRadius: ballRadius(all),
      normal: arcNormal(path, pole),
    },
  };
}

/** The faint reference grid for a pole: what gives the projected S³ its shape. */
export interface ReferenceGrid {
  /** The great circles cos α + sin α·i (rotations about x), ·j (about y), ·k (about z): through ±1. */
  readonly axes: { readonly axis: 'x' | 'y' | 'z'; readonly lines: Vec3[][] }[];
  /** The great sphere w = 0, every half turn, drawn as its three coordinate circles and two latitudes. */
  readonly halfTurns: Vec3[][];
  /** ±1, ±i, ±j, ±k, labelled where they land. */
  readonly basis: readonly BasisPoint[];
}

const E = {
  x: { x: 1, y: 0, z: 0, w: 0 },
  y: { x: 0, y: 1, z: 0, w: 0 },
  z: { x: 0, y: 0, z: 1, w: 0 },
  w: { x: 0, y: 0, z: 0, w: 1 },
} as const;

export function referenceGrid(pole: Quat): ReferenceGrid {
  const full = (a: Quat, b: Quat) => clippedPolylines(arcPoints(a, b, 0, 2 * Math.PI), pole);
  const halfTurns: Vec3[][] = [...full(E.x, E.y), ...full(E.y, E.z), ...full(E.z, E.x)];
  // Two latitudes of the w = 0 sphere (z = ±½): small circles of S³, still circles in the picture.
  for (const z of [-0.5, 0.5]) {
    const r = Math.sqrt(1 - z * z);
    const ring = Array.from({ length: CIRCLE_SAMPLES + 1 }, (_, i) => {
      const a = (2 * Math.PI * i) / CIRCLE_SAMPLES;
      return { x: r * Math.cos(a), y: r * Math.sin(a), z, w: 0 };
    });
    halfTurns.push(...clippedPolylines(ring, pole));
  }
  return {
    axes: (['x', 'y', 'z'] as const).map((axis) => ({ axis, lines: full(E.w, E[axis]) })),
    halfTurns,
    basis: basisPoints(pole),
  };
}

/** The great-circle picture's marks at equal steps of t: slerp's and nlerp's points, and lerp's on the chord. */
export interface CircleTicks {
  readonly slerp: readonly Point2[];
  readonly nlerp: readonly Point2[];
  readonly lerp: readonly Point2[];
}

export function circleTicks(path: SlerpPath, steps = TICK_STEPS): CircleTicks {
  const opts = { shortest: !path.long };
  const c2 = (u: Quat) => coords2d(u, path.e1, path.e2);
  const slerpMarks: Point2[] = [];
  const nlerpMarks: Point2[] = [];
  const lerpMarks: Point2[] = [];
  for (let k = 0; k <= steps; k++) {
    const t = k / steps;
    slerpMarks.push(c2(slerpDetails(path.p, path.q, t, opts).result));
    lerpMarks.push(c2(lerp(path.p, path.q, t, opts)));
    // Where the chord passes through 0 there is no direction to normalize: no mark.
    const mark = nlerpOrNull(path.p, path.q, t, opts);
    if (mark) nlerpMarks.push(c2(mark));
  }
  return { slerp: slerpMarks, nlerp: nlerpMarks, lerp: lerpMarks };
}
