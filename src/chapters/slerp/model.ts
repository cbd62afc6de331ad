/**
 * Everything the slerp chapter shows, derived in one place from its state
 * (p, q, t, the pole, the long way, the framing, the warm-up): the great
 * circle of the lecture's Fig. 11.11 (b) in its own 2D coordinates, the
 * parallelogram s = l1·p + l2·q and the heights h1, h2 of the proof, the
 * stereographic picture of S³ (with points near the pole turned into arrows
 * to infinity, ±1, ±i, ±j, ±k where they land, and what the camera frames),
 * the speed curves of slerp, nlerp and lerp with how far nlerp falls behind,
 * and the warm-up's projections of a circle, a sphere and S³. `slerpModel`
 * gathers them for one state (the chapter's URL parameters are declared here
 * too). Pure: no DOM, no three.js.
 */
import { lastOf } from '../../app/memo';
import type { KitOf } from '../../app/chapter';
import { playParam } from '../../app/play';
import { boolParam, enumParam, listParam, numberParam, quatParam, type StateOf } from '../../app/params';
import {
  IDENTITY,
  angleBetween,
  dot,
  lerp,
  negate,
  nlerpOrNull,
  norm,
  normalize,
  slerpDetails,
  type Quat,
  type Vec3,
} from '../../math/quaternion';
import { choosePole, greatCircleBasis, stereographicProject } from '../../math/sphere';
import { crossVec3, degToRad, lengthVec3, radToDeg, scaleVec3, subVec3 } from '../../math/vector';
import type { QuatEditMode } from '../../ui/quatEditor';
import type { SlerpKey } from './text.en';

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
const CIRCLE_SAMPLES = 480;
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
  return { kind: 'far', direction: { x: v.x / distance, y: v.y / distance, z: v.z / distance }, distance };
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

/** The lecture's formula done naively, as a textbook would code it: φ = acos(p·q), l = sin(…)/sin φ. */
export interface NaiveSlerp {
  readonly phi: number;
  readonly sinPhi: number;
  readonly l1: number;
  readonly l2: number;
}

export function naiveCoefficients(path: SlerpPath, t: number): NaiveSlerp {
  const phi = Math.acos(Math.min(1, Math.max(-1, dot(path.p, path.target))));
  const sinPhi = Math.sin(phi);
  return { phi, sinPhi, l1: Math.sin(phi * (1 - t)) / sinPhi, l2: Math.sin(phi * t) / sinPhi };
}

/** What depends on t as well: s and every quantity of the proof, and the comparisons. */
export interface SlerpPoint {
  readonly t: number;
  readonly s: Quat;
  readonly l1: number;
  readonly l2: number;
  readonly linearFallback: boolean;
  /** q = −p on the long way: l1, l2 are the coefficients of p and e2 (see slerpDetails). */
  readonly antipodal: boolean;
  /** The second side of the parallelogram: the target, or e2 when antipodal. */
  readonly side2: Quat;
  /** h1 = sin(φ(1 − t)) = l1 sin φ: the height of s over the line of the target. */
  readonly h1: number;
  /** h2 = sin(φt) = l2 sin φ: the height of s over the line of p. */
  readonly h2: number;
  readonly sinPhi: number;
  /** The 2D picture: p at (1, 0), the target at (cos φ, sin φ). */
  readonly circle: {
    readonly p: Point2;
    readonly target: Point2;
    readonly other: Point2;
    readonly negP: Point2;
    readonly s: Point2;
    readonly side2: Point2;
    /** The corners l1·p and l2·target of the parallelogram. */
    readonly l1p: Point2;
    readonly l2q: Point2;
    /** Feet of the heights: h2 drops onto the line of p, h1 onto the line of the target. */
    readonly foot2: Point2;
    readonly foot1: Point2;
  };
  /** nlerp at t (null when the chord passes through 0: q = −p the long way, t = ½). */
  readonly nlerp: Quat | null;
  /** lerp at t, not normalized, and its length. */
  readonly lerp: Quat;
  readonly lerpNorm: number;
  /** Rotation turned from p so far, along the path. */
  readonly turnSlerp: number;
  readonly turnNlerp: number | null;
  /** Angular speed d(turn)/dt now (radians per unit of t). */
  readonly speedSlerp: number;
  readonly speedNlerp: number | null;
  readonly naive: NaiveSlerp;
}

export function slerpPoint(path: SlerpPath, t: number): SlerpPoint {
  const opts = { shortest: !path.long };
  const d = slerpDetails(path.p, path.q, t, opts);
  const { e1, e2 } = path;
  const c2 = (u: Quat) => coords2d(u, e1, e2);
  const side2 = d.antipodal ? e2 : path.target;
  const sideV = c2(side2);
  const s2 = c2(d.result);
  const sinPhi = Math.sin(d.phi);
  const dotAlong = s2[0] * sideV[0] + s2[1] * sideV[1];
  const nl = nlerpOrNull(path.p, path.q, t, opts);
  const lp = lerp(path.p, path.q, t, opts);
  const lerpNorm = norm(lp);
  return {
    t,
    s: d.result,
    l1: d.l1,
    l2: d.l2,
    linearFallback: d.linearFallback,
    antipodal: d.antipodal,
    side2,
    h1: Math.sin(d.phi * (1 - t)),
    h2: Math.sin(d.phi * t),
    sinPhi,
    circle: {
      p: c2(path.p),
      target: c2(path.target),
      other: c2(path.other),
      negP: c2(negate(path.p)),
      s: s2,
      side2: sideV,
      l1p: [d.l1, 0],
      l2q: [d.l2 * sideV[0], d.l2 * sideV[1]],
      foot2: [s2[0], 0],
      foot1: [dotAlong * sideV[0], dotAlong * sideV[1]],
    },
    nlerp: nl,
    lerp: lp,
    lerpNorm,
    turnSlerp: turnAlongPath(path.p, d.result),
    turnNlerp: nl ? turnAlongPath(path.p, nl) : null,
    speedSlerp: 2 * path.phi,
    // nlerp's point in the plane is L(t) = (1 − t)·(1, 0) + t·(cos φ, sin φ); its angle α has dα/dt = sin φ / |L|².
    speedNlerp: lerpNorm > 0 ? (2 * Math.sin(path.phi)) / (lerpNorm * lerpNorm) : null,
    naive: naiveCoefficients(path, t),
  };
}

/** The speed plots: at equal steps of t, the turn from p along slerp and nlerp, and the length of lerp. */
export interface SpeedCurves {
  readonly t: readonly number[];
  readonly slerp: readonly number[];
  readonly nlerp: readonly (number | null)[];
  readonly lerpNorm: readonly number[];
}

export function speedCurves(path: SlerpPath, samples = SPEED_SAMPLES): SpeedCurves {
  const opts = { shortest: !path.long };
  const ts = Array.from({ length: samples + 1 }, (_, i) => i / samples);
  return {
    t: ts,
    slerp: ts.map((t) => turnAlongPath(path.p, slerpDetails(path.p, path.q, t, opts).result)),
    nlerp: ts.map((t) => {
      const point = nlerpOrNull(path.p, path.q, t, opts);
      return point && turnAlongPath(path.p, point);
    }),
    lerpNorm: ts.map((t) => norm(lerp(path.p, path.q, t, opts))),
  };
}

/**
 * How far nlerp falls behind slerp: the largest lead of slerp's turn over nlerp's on the first
 * half of the path (the second half mirrors it), in radians, and the t where it is.
 */
export interface NlerpGap {
  readonly turn: number;
  readonly t: number;
  /** The lead as a share of the whole turn 2φ: how plainly the plot shows the bend. */
  readonly share: number;
}

export function nlerpGap(curves: SpeedCurves, turn: number): NlerpGap {
  let best = { turn: 0, t: 0 };
  curves.t.forEach((t, i) => {
    const nl = curves.nlerp[i];
    if (t > 0.5 || nl === null || nl === undefined) return;
    const lead = curves.slerp[i]! - nl;
    if (lead > best.turn) best = { turn: lead, t };
  });
  return { ...best, share: turn > 0 ? best.turn / turn : 0 };
}

/** A bend of at least this share of the whole turn is plain on the plot (φ above about 75°). */
export const PLAIN_GAP = 0.03;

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
  const d = { x: b.x - a.position.x, y: b.y - a.position.y, z: b.z - a.position.z };
  const len = lengthVec3(d) || 1;
  return { t, position: a.position, tangent: { x: d.x / len, y: d.y / len, z: d.z / len } };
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

// --- The warm-up: the same pole idea, one dimension at a time.

/** Its steps: a circle onto a line, a sphere onto a plane, S³ into space. */
export const WARM_STEPS = ['1', '2', '3'] as const;
export type WarmStep = (typeof WARM_STEPS)[number];
/** The warm-up's marks stand every this many degrees from the top. */
export const WARM_MARK_DEG = 30;

/**
 * Stereographic projection of a point u of the unit n-sphere (n + 1 coordinates, u assumed unit)
 * from the pole at the bottom, N = (0, …, 0, −1), onto the flat space through the centre:
 * u ↦ (u₁, …, uₙ) / (1 + uₙ₊₁). The top goes to 0, the equator stays, N has no image (null).
 * For a quaternion (x, y, z, w) it is the S³ view's projection from the pole −1 (stereographicProject).
 */
export function projectFromBottom(u: readonly number[]): number[] | null {
  const head = u.slice(0, -1);
  const last = u[u.length - 1] ?? 0;
  // 1 + uₙ₊₁ = |u − N|²/2 for unit u: the sum keeps its digits next to the pole.
  const denom = (head.reduce((sum, c) => sum + c * c, 0) + (last + 1) ** 2) / 2;
  return denom === 0 ? null : head.map((c) => c / denom);
}

/** A point of the warm-up's sphere and where it lands. */
export interface WarmPoint {
  /** Its angle from the top (radians); ±π is the pole. */
  readonly alpha: number;
  /** (sin α, 0, …, 0, cos α): in step 3 the quaternion (sin α, 0, 0, cos α), a turn by 2α about x. */
  readonly point: readonly number[];
  /** Where it lands, tan(α/2) along the first axis; null at the pole. */
  readonly image: readonly number[] | null;
}

export interface Warmup {
  readonly step: WarmStep;
  /** The dimension of the sphere: 1 (circle), 2 (sphere), 3 (S³). */
  readonly dimension: 1 | 2 | 3;
  readonly current: WarmPoint;
  /** Marks every WARM_MARK_DEG from the top, on both sides (the pole left out). */
  readonly marks: readonly WarmPoint[];
}

/** sin and cos of an angle in degrees, exact at multiples of 90°: at 180° u is the pole itself, not 10⁻¹⁶ beside it. */
function sinCosDeg(deg: number): [number, number] {
  const quarter = ((deg % 360) + 360) % 360;
  const exact: Record<number, [number, number]> = { 0: [0, 1], 90: [1, 0], 180: [0, -1], 270: [-1, 0] };
  if (quarter in exact) return exact[quarter]!;
  const a = degToRad(deg);
  return [Math.sin(a), Math.cos(a)];
}

/** The warm-up's point at `alphaDeg` (degrees) from the top of the sphere of `dimension`, and where it lands. */
export function warmPoint(dimension: number, alphaDeg: number): WarmPoint {
  const [sin, cos] = sinCosDeg(alphaDeg);
  const point = [sin, ...Array.from({ length: dimension - 1 }, () => 0), cos];
  return { alpha: degToRad(alphaDeg), point, image: projectFromBottom(point) };
}

export function warmup(step: WarmStep, alphaDeg: number): Warmup {
  const dimension = Number(step) as 1 | 2 | 3;
  const count = 180 / WARM_MARK_DEG - 1;
  const marks = Array.from({ length: 2 * count + 1 }, (_, i) => warmPoint(dimension, (i - count) * WARM_MARK_DEG));
  return { step, dimension, current: warmPoint(dimension, alphaDeg), marks };
}

// --- The chapter's state and its model.

/** What the comparisons can add to slerp. */
export const COMPARISONS = ['nlerp', 'lerp'] as const;
/** How the quaternion editors set p and q. */
export const EDIT_MODES = ['euler', 'axis', 'components'] as const satisfies readonly QuatEditMode[];
/** The default q: a 120° turn about the oblique axis (1, 1, 1), which carries x to y, y to z and z to x. */
export const DEFAULT_Q: Quat = { x: 0.5, y: 0.5, z: 0.5, w: 0.5 };

export const params = [
  quatParam('p', IDENTITY),
  quatParam('q', DEFAULT_Q),
  numberParam('t', { default: 0.3, min: 0, max: 1, decimals: 4 }),
  enumParam('pole', POLES, 'auto'),
  boolParam('long', false),
  listParam('show', COMPARISONS, ['nlerp']),
  enumParam('pmode', EDIT_MODES, 'euler'),
  enumParam('qmode', EDIT_MODES, 'euler'),
  enumParam('frame', FRAMES, 'arc'),
  enumParam('warm', WARM_STEPS, '1'),
  numberParam('warmangle', { default: 60, min: -180, max: 180, decimals: 2 }),
] as const;

/** Not in the URL: bumped to aim the S³ camera again when the framing asked for is the one in use. */
export interface SlerpLocal {
  readonly reframe: number;
}
export const slerpLocal = (): SlerpLocal => ({ reframe: 0 });

/** Play: t to 1 at the pace of 0 → 1 in 4 seconds; with reduced motion a press steps t by 0.1. */
export const play = playParam('t', { seconds: 4, reducedStep: 0.1 });

export type SlerpState = StateOf<typeof params> & SlerpLocal;
export type SlerpKit = KitOf<typeof params, SlerpModel, SlerpKey, SlerpLocal>;

/** A starting point: p, q, t and the way. */
export interface Preset {
  readonly id: 'default' | 'half' | 'far' | 'near' | 'wide';
  readonly p: Quat;
  readonly q: Quat;
  readonly t: number;
  readonly long?: boolean;
}

/** Starting points worth a look, declared as data. */
export const PRESETS: readonly Preset[] = [
  { id: 'default', p: IDENTITY, q: DEFAULT_Q, t: 0.3 },
  // The example of the issue: 90° about y, halfway: s = (0, sin 22.5°, 0, cos 22.5°).
  { id: 'half', p: IDENTITY, q: { x: 0, y: 0.7071068, z: 0, w: 0.7071068 }, t: 0.5 },
  // 240° about z: p·q = −½, so slerp takes −q, the 120° turn the other way.
  { id: 'far', p: IDENTITY, q: { x: 0, y: 0, z: 0.866025, w: -0.5 }, t: 0.5 },
  // 2·10⁻⁶ rad about z: p·q > 1 − 10⁻¹², inside slerp's fallback.
  { id: 'near', p: IDENTITY, q: { x: 0, y: 0, z: 0.000001, w: 1 }, t: 0.5 },
  // 300° about z the long way: φ = 150°, where nlerp's curve bends plainly away from slerp's line.
  { id: 'wide', p: IDENTITY, q: { x: 0, y: 0, z: 0.5, w: -0.8660254 }, t: 0.25, long: true },
];

/** What choosing a preset changes: p, q, t and the way (the short one unless it says otherwise). */
export const presetPatch = (preset: Preset): Partial<SlerpState> => ({
  p: preset.p,
  q: preset.q,
  t: preset.t,
  long: preset.long ?? false,
});

/** The preset where nlerp's bend is plain, named where the speed plot shows too little of it. */
export const WIDE_PRESET = PRESETS.find((preset) => preset.id === 'wide')!;

/** The naive acos(p·q) is worth pointing out once it has lost this much of φ (relative). */
export const NAIVE_VISIBLE_ERROR = 1e-12;
/** Below this sin φ the p ≈ q figure says that φ is tiny but still exact. */
const TINY_SIN = 1e-3;

/** What the p ≈ q figure says: slerp's fallback, a tiny but exact φ, or nothing special. */
export type NearCase = 'fallback' | 'accurate' | 'normal';
/** What the naive acos version gets: NaN (0/0), fewer digits of φ, or the same coefficients. */
export type NaiveCase = 'nan' | 'digits' | 'same';
/** The note under the proof: slerp's fallback, q = −p the long way, a plane picked among many, or none. */
export type ProofCase = 'fallback' | 'antipodal' | 'arbitrary' | null;

export interface SlerpModel {
  readonly path: SlerpPath;
  readonly point: SlerpPoint;
  readonly curves: SpeedCurves;
  readonly ticks: CircleTicks;
  /** The pole in use, its name as written (−1, i, …; '' when it has none), and the picture of S³ from it. */
  readonly pole: Quat;
  readonly poleText: string;
  readonly picture: SpherePicture;
  readonly grid: ReferenceGrid;
  /** Where s lands in the picture. */
  readonly sPlaced: Placed;
  /** The orientation the teapot shows: s as a unit quaternion. */
  readonly teapot: Quat;
  readonly showNlerp: boolean;
  readonly showLerp: boolean;
  /** φ and θ in degrees. */
  readonly phiDeg: number;
  readonly thetaDeg: number;
  /** The points (p, q, −p, −q, s) drawn as arrows off to infinity, and those at the pole itself. */
  readonly farNames: readonly string[];
  readonly poleNames: readonly string[];
  /** The speed readouts in degrees: turned from p so far, and the angular speed per unit of t (null: nlerp undefined). */
  readonly speed: {
    readonly slerp: number;
    readonly nlerp: number | null;
    readonly rate: number;
    readonly nlerpRate: number | null;
  };
  /** lerp's shortest length, at t = ½: cos(φ/2). */
  readonly lerpMin: number;
  readonly near: NearCase;
  readonly naive: NaiveCase;
  /** How much of φ the naive acos version loses (relative). */
  readonly naiveError: number;
  readonly proof: ProofCase;
  /** How far nlerp lags behind slerp on this path. */
  readonly gap: NlerpGap;
  /** The name of the point opposite the pole, which lands at the centre ('' when it has none). */
  readonly centreText: string;
  readonly warmup: Warmup;
}

const pathOf = lastOf((p: Quat, q: Quat, long: boolean) => {
  const path = slerpPath(p, q, long);
  const curves = speedCurves(path);
  return { path, curves, ticks: circleTicks(path), gap: nlerpGap(curves, path.turn) };
});
// The path comes from pathOf, the same object while p, q and the way stay: compared at once.
const pictureOf = lastOf((path: SlerpPath, pole: Quat) => spherePicture(path, pole));
const gridOf = lastOf(referenceGrid);
const warmupOf = lastOf((step: WarmStep, alphaDeg: number) => warmup(step, alphaDeg));

const placedNames = (points: Readonly<Record<string, Placed>>, kind: Placed['kind']) =>
  Object.entries(points)
    .filter(([, placed]) => placed.kind === kind)
    .map(([name]) => name);

export function slerpModel(state: SlerpState): SlerpModel {
  const { path, curves, ticks, gap } = pathOf(state.p, state.q, state.long);
  const pole = resolvePole(state.pole, path.p, path.q);
  const picture = pictureOf(path, pole);
  const point = slerpPoint(path, state.t);
  const sPlaced = placePoint(point.s, pole);
  const points = {
    p: picture.points.p,
    q: picture.points.q,
    '−p': picture.points.negP,
    '−q': picture.points.negQ,
    s: sPlaced,
  };
  const naive = point.naive;
  const naiveError = path.phi > 0 ? Math.abs(naive.phi - path.phi) / path.phi : 0;
  return {
    path,
    point,
    curves,
    ticks,
    pole,
    poleText: shownName(poleName(pole) ?? ''),
    centreText: shownName(poleName(negate(pole)) ?? ''),
    picture,
    grid: gridOf(pole),
    sPlaced,
    teapot: normalize(point.s),
    showNlerp: state.show.includes('nlerp'),
    showLerp: state.show.includes('lerp'),
    phiDeg: radToDeg(path.phi),
    thetaDeg: radToDeg(path.theta),
    farNames: placedNames(points, 'far'),
    poleNames: placedNames(points, 'pole'),
    speed: {
      slerp: radToDeg(point.turnSlerp),
      nlerp: point.turnNlerp === null ? null : radToDeg(point.turnNlerp),
      rate: radToDeg(point.speedSlerp),
      nlerpRate: point.speedNlerp === null ? null : radToDeg(point.speedNlerp),
    },
    lerpMin: Math.cos(path.phi / 2),
    near: point.linearFallback ? 'fallback' : point.sinPhi < TINY_SIN ? 'accurate' : 'normal',
    naive: !(Number.isFinite(naive.l1) && Number.isFinite(naive.l2))
      ? 'nan'
      : naiveError > NAIVE_VISIBLE_ERROR
        ? 'digits'
        : 'same',
    naiveError,
    proof: point.linearFallback ? 'fallback' : point.antipodal ? 'antipodal' : path.planeArbitrary ? 'arbitrary' : null,
    gap,
    warmup: warmupOf(state.warm, state.warmangle),
  };
}

/** What `data-state` carries beside the state: the numbers the page shows (rounded to its 4 decimals by the runtime). */
export function publishSlerp(model: SlerpModel): Readonly<Record<string, unknown>> {
  const { s } = model.point;
  const q4 = (u: Quat) => [u.x, u.y, u.z, u.w];
  return {
    s: q4(s),
    dot: model.path.dot,
    phi: model.phiDeg,
    theta: model.thetaDeg,
    l1: model.point.l1,
    l2: model.point.l2,
    farSide: model.path.farSide,
    flipped: model.path.flipped,
    linearFallback: model.point.linearFallback,
    poleUsed: q4(model.pole),
    teapotQuat: q4(model.teapot),
    circleS: model.point.circle.s,
    gap: radToDeg(model.gap.turn),
    warmImage: model.warmup.current.image,
  };
}
