/**
 * Everything the rotation chapter shows, derived in one place from its state
 * (the axis u and angle θ of q, the vector p, and the optional second
 * rotation r with the order of the product): q = (sin(θ/2)·u, cos(θ/2)) and
 * its half angle, the product q p q* step by step, the circle p sweeps about
 * u, the composition r(q p q*)r* = (rq) p (rq)* and the swapped product qr,
 * and the double cover: (u, θ) and (−u, −θ) give one q, q and −q one rotation,
 * and θ + 360° gives −q. Angles are in degrees here, as in the URL and the UI;
 * the math module works in radians. Pure: no DOM, no three.js.
 */
import type { KitOf } from '../../app/chapter';
import { enumParam, numberParam, vec3Param, type StateOf } from '../../app/params';
import {
  angleBetween,
  conjugate,
  fromAxisAngle,
  multiply,
  negate,
  rotateVector,
  toAxisAngle,
  type Quat,
} from '../../math/quaternion';
import { sweepCircle, type SweepCircle } from '../../math/sweep';
import { degToRad, dotVec3, lengthVec3, radToDeg, scaleVec3, type Vec3 } from '../../math/vector';
import type { RotationKey } from './text.en';
import { type Picture, picture } from './picture';
export * from './picture';

/** Which product is the combined rotation: the lecture's rq (q first, then r) or the swapped qr. */
export const ORDERS = ['rq', 'qr'] as const;
export type Order = (typeof ORDERS)[number];

/** A rotation angle in the URL and the UI: degrees in [−720, 720] (the double cover needs two turns), 2 decimals. */
export const ROTATION_ANGLE_RANGE = { min: -720, max: 720, decimals: 2 } as const;
/** Each component of p, so that the picture stays a picture. */
export const P_RANGE = { min: -5, max: 5 } as const;

export const params = [
  vec3Param('axis', { x: 1, y: 1, z: 0 }, { nonZero: true }),
  numberParam('angle', { default: 90, ...ROTATION_ANGLE_RANGE }),
  // A zero p does not move under any rotation and sweeps no circle: refused like a zero axis.
  vec3Param('p', { x: 1, y: 0, z: 0 }, { nonZero: true, range: P_RANGE }),
  // About z, not x: r about x would leave the default p = x̂ where it is, and p″ would fall on p′.
  vec3Param('raxis', { x: 0, y: 0, z: 1 }, { nonZero: true }),
  /** Absent: no second rotation. Once there is one it is always written, even at 0. */
  numberParam('rangle', { default: null, ...ROTATION_ANGLE_RANGE }),
  enumParam('order', ORDERS, 'rq'),
] as const;

export type RotationState = StateOf<typeof params>;
export type RotationKit = KitOf<typeof params, RotationModel, RotationKey>;
/** The state keys that hold a vector the student types or drags. */
export type VectorKey = 'axis' | 'p' | 'raxis';

/** The angle a new second rotation starts with. */
export const DEFAULT_R_ANGLE = 90;
/** An axis typed within this of unit length counts as unit (the 4 decimals shown): no note. */
export const UNIT_TOLERANCE = 5e-5;
/** rq and qr closer than this (degrees) are one rotation: the products' rounding is far below it. */
const SAME_ROTATION_DEGREES = 1e-7;
/** A dragged axis within this many degrees of ±x, ±y or ±z lands exactly on it. */
export const SNAP_DEGREES = 4;

/** The brief's first example: 90° about z turns (1, 0, 0) into (0, 1, 0). */
export const EXAMPLE = { axis: { x: 0, y: 0, z: 1 }, angle: 90, p: { x: 1, y: 0, z: 0 } } as const;

const pure = (v: Vec3): Quat => ({ x: v.x, y: v.y, z: v.z, w: 0 });
const imaginary = (q: Quat): Vec3 => ({ x: q.x, y: q.y, z: q.z });

/** An axis as typed or dragged, and the unit vector the lecture makes of it. */
export interface AxisInfo {
  readonly raw: Vec3;
  readonly length: number;
  readonly unit: Vec3;
  /** |axis| is 1 to the 4 decimals shown: nothing to normalize, no note. */
  readonly wasUnit: boolean;
}

export function axisInfo(raw: Vec3): AxisInfo {
  const n = lengthVec3(raw);
  return {
    raw,
    length: n,
    // Divided, not scaled by 1/n: the page shows u_i = a_i/|a| to the last digit.
    unit: { x: raw.x / n, y: raw.y / n, z: raw.z / n },
    wasUnit: Math.abs(n - 1) <= UNIT_TOLERANCE,
  };
}

/** One rotation (u, θ) as the lecture builds it: the half angle, its sine and cosine, and q. */
export interface AxisAngleRotation {
  readonly axis: AxisInfo;
  /** θ in degrees. */
  readonly angleDeg: number;
  /** θ/2 in degrees. */
  readonly halfDeg: number;
  readonly sinHalf: number;
  readonly cosHalf: number;
  /** (sin(θ/2)·u, cos(θ/2)). */
  readonly q: Quat;
}

export function axisAngleRotation(raw: Vec3, angleDeg: number): AxisAngleRotation {
  const axis = axisInfo(raw);
  const halfDeg = angleDeg / 2;
  return {
    axis,
    angleDeg,
    halfDeg,
    sinHalf: Math.sin(degToRad(halfDeg)),
    cosHalf: Math.cos(degToRad(halfDeg)),
    q: fromAxisAngle(raw, degToRad(angleDeg)),
  };
}

/** The lecture's q p q*, one product at a time. */
export interface Sandwich {
  /** p as the pure quaternion (p, 0). */
  readonly p: Quat;
  readonly qp: Quat;
  readonly qConj: Quat;
  /** (q p) q* = (p′, 0): its real part is 0 for a unit q. */
  readonly result: Quat;
  /** The imaginary part of the result: the rotated vector. */
  readonly rotated: Vec3;
}

export function sandwich(q: Quat, p: Vec3): Sandwich {
  const pq = pure(p);
  const qp = multiply(q, pq);
  const qConj = conjugate(q);
  const result = multiply(qp, qConj);
  return { p: pq, qp, qConj, result, rotated: imaginary(result) };
}

/** Where θ stands against full turns: what the double cover says about q now. */
export type TurnState = 'zero' | 'less' | 'full' | 'past' | 'double';

export function turnState(angleDeg: number): TurnState {
  const a = Math.abs(angleDeg);
  if (a === 0) return 'zero';
  if (a < 360) return 'less';
  if (a === 360) return 'full';
  return a < 720 ? 'past' : 'double';
}

/**
 * θ moved by a full turn, the angle whose q is −q (and whose pose is the
 * same): one turn more within the first turn (0° gives 360°), one turn back
 * towards 0° beyond it, so that it stays in [−720°, 720°].
 */
export function fullTurnAway(angleDeg: number): number {
  const sign = angleDeg < 0 ? -1 : 1;
  return Math.abs(angleDeg) < 360 ? angleDeg + sign * 360 : angleDeg - sign * 360;
}

/** The double cover, for the rotation (u, θ) and the vector p. */
export interface Cover {
  /** (−u, −θ): sin(−θ/2)·(−u) = sin(θ/2)·u and cos(−θ/2) = cos(θ/2) — the same q. */
  readonly flipped: AxisAngleRotation;
  readonly negQ: Quat;
  /** (−q) p (−q)*: the signs cancel, so it is p′ again. */
  readonly negRotated: Vec3;
  /** q read back as an axis and an angle in [0°, 360°] (toAxisAngle). */
  readonly readBack: { readonly axis: Vec3; readonly angleDeg: number };
  readonly turn: TurnState;
  /** A full turn away from θ: fromAxisAngle gives −q there. */
  readonly away: AxisAngleRotation;
}

export function cover(rotation: AxisAngleRotation, p: Vec3): Cover {
  const { raw } = rotation.axis;
  const negQ = negate(rotation.q);
  const back = toAxisAngle(rotation.q);
  return {
    flipped: axisAngleRotation(scaleVec3(raw, -1), -rotation.angleDeg),
    negQ,
    negRotated: rotateVector(negQ, p),
    readBack: { axis: back.axis, angleDeg: radToDeg(back.angle) },
    turn: turnState(rotation.angleDeg),
    away: axisAngleRotation(raw, fullTurnAway(rotation.angleDeg)),
  };
}

/** A second rotation r after q: the lecture's composition, and the swapped product for contrast. */
export interface Composition {
  readonly r: AxisAngleRotation;
  readonly rConj: Quat;
  readonly rq: Quat;
  readonly qr: Quat;
  /** q* r*, which is (rq)* (the lecture: (pq)* = q* p*). */
  readonly qConjRConj: Quat;
  /** The lecture's three lines, each multiplied out as written: r(q p q*)r*, (rq) p (q* r*), (rq) p (rq)*. */
  readonly steps: readonly [Quat, Quat, Quat];
  /** r p′ r* = (rq) p (rq)*: p turned by q, then by r. */
  readonly rqRotated: Vec3;
  /** r p r*: p turned by r alone (the first step of qr). */
  readonly rFirst: Vec3;
  /** (qr) p (qr)*: r first, then q. */
  readonly qrRotated: Vec3;
  /** rq and qr are the same rotation (rq = ±qr): e.g. one axis, or half turns about perpendicular axes. */
  readonly commute: boolean;
  /** The angle of the rotation from one result pose to the other, degrees. */
  readonly apart: number;
}

export function composition(q: Quat, p: Vec3, pPrime: Vec3, r: AxisAngleRotation): Composition {
  const rConj = conjugate(r.q);
  const qConj = conjugate(q);
  const rq = multiply(r.q, q);
  const qr = multiply(q, r.q);
  const qConjRConj = multiply(qConj, rConj);
  const pp = pure(p);
  const steps = [
    multiply(multiply(r.q, pure(pPrime)), rConj),
    multiply(multiply(rq, pp), qConjRConj),
    multiply(multiply(rq, pp), conjugate(rq)),
  ] as const;
  const apart = radToDeg(angleBetween(rq, qr));
  return {
    r,
    rConj,
    rq,
    qr,
    qConjRConj,
    steps,
    rqRotated: imaginary(steps[2]),
    rFirst: rotateVector(r.q, p),
    qrRotated: rotateVector(qr, p),
    commute: apart < SAME_ROTATION_DEGREES,
    apart,
  };
}

// --- Dragging the axis --------------------------------------------------------

const PRINCIPAL: readonly Vec3[] = [
  { x: 1, y: 0, z: 0 },
  { x: -1, y: 0, z: 0 },
  { x: 0, y: 1, z: 0 },
  { x: 0, y: -1, z: 0 },
  { x: 0, y: 0, z: 1 },
  { x: 0, y: 0, z: -1 },
];

/**
 * The axis a drag points to: the unit direction, put exactly on ±x, ±y or ±z
 * when within SNAP_DEGREES of one (so a drag can bring back (0, 0, 1)); null
 * for a zero direction.
 */
export function draggedAxis(direction: Vec3): Vec3 | null {
  const n = lengthVec3(direction);
  if (!(n > 0) || !Number.isFinite(n)) return null;
  const unit = scaleVec3(direction, 1 / n);
  const cosSnap = Math.cos(degToRad(SNAP_DEGREES));
  return PRINCIPAL.find((a) => dotVec3(a, unit) >= cosSnap) ?? unit;
}

// --- The dial of the half angle --------------------------------------------------

/** The half-angle dial: q = cos(θ/2)·1 + sin(θ/2)·u lies on the unit circle through 1 and u, at θ/2. */
export interface Dial {
  /** θ and θ/2 in radians. */
  readonly theta: number;
  readonly half: number;
  /** (cos(θ/2), sin(θ/2)): q's place on the circle, w across and the part along u up. */
  readonly point: readonly [number, number];
}

export function dial(rotation: AxisAngleRotation): Dial {
  return {
    theta: degToRad(rotation.angleDeg),
    half: degToRad(rotation.halfDeg),
    point: [rotation.cosHalf, rotation.sinHalf],
  };
}

// --- The model ----------------------------------------------------------------

export interface RotationModel {
  readonly rotation: AxisAngleRotation;
  readonly p: Vec3;
  readonly product: Sandwich;
  /** p′ = q p q*, from the math module's rotateVector (it agrees with product.rotated). */
  readonly pPrime: Vec3;
  /** The circle p sweeps about u. */
  readonly sweep: SweepCircle;
  readonly cover: Cover;
  readonly second: Composition | null;
  readonly order: Order;
  /** The combined rotation the teapot shows, and where it takes p. */
  readonly pose: Quat;
  readonly result: Vec3;
  readonly dial: Dial;
  readonly picture: Picture;
}

export function rotationModel(state: RotationState): RotationModel {
  const rotation = axisAngleRotation(state.axis, state.angle);
  const p = state.p;
  const product = sandwich(rotation.q, p);
  const pPrime = rotateVector(rotation.q, p);
  const second =
    state.rangle === null ? null : composition(rotation.q, p, pPrime, axisAngleRotation(state.raxis, state.rangle));
  const shown = picture(rotation, p, pPrime, second, state.order);
  const result = !second ? pPrime : state.order === 'rq' ? second.rqRotated : second.qrRotated;
  return {
    rotation,
    p,
    product,
    pPrime,
    sweep: sweepCircle(rotation.axis.raw, p),
    cover: cover(rotation, p),
    second,
    order: state.order,
    pose: shown.pose,
    result,
    dial: dial(rotation),
    picture: shown,
  };
}

const vec = (v: Vec3) => [v.x, v.y, v.z];
const quat4 = (q: Quat) => [q.x, q.y, q.z, q.w];

/** What data-state carries beside the state: the numbers the page shows, rounded as shown. */
export function publishRotation(model: RotationModel): Readonly<Record<string, unknown>> {
  const { rotation, cover: c, second } = model;
  return {
    u: vec(rotation.axis.unit),
    axisLength: rotation.axis.length,
    q: quat4(rotation.q),
    pPrime: vec(model.pPrime),
    productW: model.product.result.w,
    flippedQ: quat4(c.flipped.q),
    negQ: quat4(c.negQ),
    negRotated: vec(c.negRotated),
    readBack: { axis: vec(c.readBack.axis), angle: c.readBack.angleDeg },
    turn: c.turn,
    pose: quat4(model.pose),
    result: vec(model.result),
    second: second && {
      r: quat4(second.r.q),
      rq: quat4(second.rq),
      qr: quat4(second.qr),
      rqRotated: vec(second.rqRotated),
      qrRotated: vec(second.qrRotated),
      commute: second.commute,
    },
  };
}
