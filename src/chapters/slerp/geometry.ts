/**
 * The slerp chapter's geometry of S³: the poles, where a unit quaternion lands in the stereographic picture (or
 * that it runs off to infinity), great-circle arcs and their 2D coordinates, and the path from p to q the short or
 * the long way. Pure.
 */
import { angleBetween, dot, negate, norm, normalize, slerpDetails, type Quat, type Vec3 } from '../../math/quaternion';
import { choosePole, greatCircleBasis, stereographicProject } from '../../math/sphere';
import { lengthVec3, scaleVec3 } from '../../math/vector';

/**
 * The poles the student can pick, named by the quaternion they are: −1 (the
 * classic pole, w = −1, which puts the identity at the centre), 1, ±i, ±j, ±k.
 * `auto` picks one away from ±p and ±q (choosePole). (Names avoid "+", which a
 * URL query reads as a space.)
 */
export const POLES = ['auto', '-1', '1', 'i', '-i', 'j', '-j', 'k', '-k'] as const;
export type PoleName = (typeof POLES)[number];

export const NAMED_POLES: Readonly<Record<Exclude<PoleName, 'auto'>, Quat>> = {
  '-1': { x: 0, y: 0, z: 0, w: -1 },
  '1': { x: 0, y: 0, z: 0, w: 1 },
  i: { x: 1, y: 0, z: 0, w: 0 },
  '-i': { x: -1, y: 0, z: 0, w: 0 },
  j: { x: 0, y: 1, z: 0, w: 0 },
  '-j': { x: 0, y: -1, z: 0, w: 0 },
  k: { x: 0, y: 0, z: 1, w: 0 },
  '-k': { x: 0, y: 0, z: -1, w: 0 },
};

/**
 * Farthest a point is drawn from the centre of the projection (scene units).
 * A point whose image lies farther out (within about 37° of the pole on S³)
 * is drawn as an arrow pointing off to infinity instead.
 */
export const FAR_RADIUS = 3;

/** Equal steps of t at which slerp's and nlerp's tick marks are drawn. */
export const TICK_STEPS = 10;
/** Samples along a great circle (a full turn) for the 3D picture. */
export const CIRCLE_SAMPLES = 480;
/** Samples of t for the speed plots. */
export const SPEED_SAMPLES = 100;

/** The pole in use: a named one, or for `auto` the candidate farthest from ±p and ±q. */
export function resolvePole(name: PoleName, p: Quat, q: Quat): Quat {
  return name === 'auto' ? choosePole([p, q]) : NAMED_POLES[name];
}

/** The named pole equal to `pole`, if there is one (to say which one `auto` picked). */
export function poleName(pole: Quat): Exclude<PoleName, 'auto'> | null {
  for (const [name, n] of Object.entries(NAMED_POLES) as [Exclude<PoleName, 'auto'>, Quat][]) {
    if (n.x === pole.x && n.y === pole.y && n.z === pole.z && n.w === pole.w) return name;
  }
  return null;
}

/** A name as the page writes it: the minus sign, not the URL's hyphen. */
export const shownName = (name: string): string => name.replace('-', '−');

/** Where a point of S³ appears in the 3D picture. */
export type Placed =
  | { readonly kind: 'finite'; readonly position: Vec3; readonly distance: number }
  /** Beyond FAR_RADIUS: drawn as an arrow in `direction`, off to infinity. */
  | { readonly kind: 'far'; readonly direction: Vec3; readonly distance: number }
  /** The pole itself: its image is the point at infinity, in no particular direction. */
  | { readonly kind: 'pole' };

/** Projects u from the pole and decides how to draw it: a point, an arrow to infinity, or "at the pole". */
export function placePoint(u: Quat, pole: Quat): Placed {
  const v = stereographicProject(u, pole);
  if (v === null) return { kind: 'pole' };
  const distance = lengthVec3(v);
  if (distance <= FAR_RADIUS) return { kind: 'finite', position: v, distance };
  return { kind: 'far', direction: scaleVec3(v, 1 / distance), distance };
}

/** A point of the great circle cos α·e1 + sin α·e2. */
export function onCircle(e1: Quat, e2: Quat, alpha: number): Quat {
  const c = Math.cos(alpha),
    s = Math.sin(alpha);
  return { x: c * e1.x + s * e2.x, y: c * e1.y + s * e2.y, z: c * e1.z + s * e2.z, w: c * e1.w + s * e2.w };
}

/**
 * The projected images of points of S³ as polylines, broken where the curve
 * runs out past FAR_RADIUS (towards the pole), so that a circle through the
 * pole comes out as a line segment and nothing is drawn at huge distances.
 */
export function clippedPolylines(points: readonly Quat[], pole: Quat, radius = FAR_RADIUS): Vec3[][] {
  const pieces: Vec3[][] = [];
  let current: Vec3[] = [];
  for (const u of points) {
    const v = stereographicProject(u, pole);
    if (v !== null && lengthVec3(v) <= radius) current.push(v);
    else {
      if (current.length > 1) pieces.push(current);
      current = [];
    }
  }
  if (current.length > 1) pieces.push(current);
  return pieces;
}

/** Samples the arc of the great circle (e1, e2) from angle `from` to `to` (radians; either direction). */
export function arcPoints(e1: Quat, e2: Quat, from: number, to: number, fullTurnSamples = CIRCLE_SAMPLES): Quat[] {
  const n = Math.max(2, Math.ceil((Math.abs(to - from) / (2 * Math.PI)) * fullTurnSamples));
  return Array.from({ length: n + 1 }, (_, i) => onCircle(e1, e2, from + ((to - from) * i) / n));
}

/**
 * The rotation from p to u counted along the path, in [0, 2π): angleBetween
 * while u is on p's side of S³ (p·u ≥ 0), and 2π − angleBetween past it, where
 * the long way has turned more than half a turn.
 */
export function turnAlongPath(p: Quat, u: Quat): number {
  const a = angleBetween(p, u);
  return dot(p, u) >= 0 ? a : 2 * Math.PI - a;
}

/** A point in the great-circle picture: (u·e1, u·e2). */
export type Point2 = readonly [number, number];

export function coords2d(u: Quat, e1: Quat, e2: Quat): Point2 {
  return [dot(u, e1), dot(u, e2)];
}

/** What depends on p, q and the way (short or long), not on t. */
export interface SlerpPath {
  /** p and q as unit quaternions. */
  readonly p: Quat;
  readonly q: Quat;
  /** The student asked for the long way (slerp with shortest: false). */
  readonly long: boolean;
  /** p·q as given. */
  readonly dot: number;
  /** p·q < 0: q is more than 90° away on S³, so the short way goes to −q. */
  readonly farSide: boolean;
  /** −q was used (short way and p·q < 0). */
  readonly flipped: boolean;
  /** The quaternion the path ends at: −q when flipped, else q. */
  readonly target: Quat;
  /** The other representative of q's orientation (−target). */
  readonly other: Quat;
  /** The angle from p to the target on S³, cos φ = p·target, in [0, π]. */
  readonly phi: number;
  /** The rotation angle between the orientations p and q (angleBetween), in [0, π]. */
  readonly theta: number;
  /** How far the teapot turns along this path: 2φ (θ on the short way, 360° − θ on the long way). */
  readonly turn: number;
  /** The plane of the great circle: e1 = p, e2 ⟂ p on the target's side. */
  readonly e1: Quat;
  readonly e2: Quat;
  /** q = ±p: the plane is not determined, and the picture uses e2 = perpendicular(p). */
  readonly planeArbitrary: boolean;
}

export function slerpPath(pIn: Quat, qIn: Quat, long: boolean): SlerpPath {
  const p = normalize(pIn);
  const q = normalize(qIn);
  const c = dot(p, q);
  const farSide = c < 0;
  const flipped = farSide && !long;
  const target = flipped ? negate(q) : q;
  const { e1, e2 } = greatCircleBasis(p, target);
  const phi = slerpDetails(p, q, 1, { shortest: !long }).phi;
  const theta = angleBetween(p, q);
  // q − (p·q)p vanishes when q = ±p: then the circle is one of many.
  const rest = { x: q.x - c * p.x, y: q.y - c * p.y, z: q.z - c * p.z, w: q.w - c * p.w };
  return {
    p,
    q,
    long,
    dot: c,
    farSide,
    flipped,
    target,
    other: negate(target),
    phi,
    theta,
    turn: 2 * phi,
    e1,
    e2,
    planeArbitrary: norm(rest) < 1e-12,
  };
}
