/**
 * Everything the gimbal-lock chapter shows, derived in one place from its
 * state: which ring is which for the order, whether the rig is in (or near)
 * gimbal lock, the collapsed matrix that depends on one combination of the
 * outer angles, the lost axis (the outer and inner ring axes, now one line),
 * the blocked axis no ring can turn about and the jump in Euler angles a small
 * turn about it would take, and the quaternion path (slerp) that crosses the pose
 * smoothly while the Euler angles read back from it swing or jump.
 *
 * Angles here are in degrees, as in the URL and the UI; the math module works
 * in radians. Names: α is always the angle about x, β about y, γ about z (the
 * lecture's XYZ case, R = Rx(α)·Ry(β)·Rz(γ)); in another order the middle
 * factor's angle is the one that locks (in YXZ that is α, about x).
 */
import {
  GIMBAL_LOCK_THRESHOLD,
  collapsedAngle,
  eulerToMatrix,
  eulerToQuat,
  lockInfo,
  quatToEuler,
  type Axis,
  type EulerAngles,
  type EulerOrder,
  type LockCombination,
} from '../../math/euler';
import { applyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../math/matrix';
import { angleBetween, fromAxisAngle, multiply, normalize, rotateVector, slerp, type Quat, type Vec3 } from '../../math/quaternion';

export type { Axis, LockCombination };

const DEG = Math.PI / 180;
const ROTATIONS: Record<Axis, (angle: number) => Mat3> = { x: rotationX, y: rotationY, z: rotationZ };
const UNIT: Record<Axis, Vec3> = { x: { x: 1, y: 0, z: 0 }, y: { x: 0, y: 1, z: 0 }, z: { x: 0, y: 0, z: 1 } };

/** The lecture's letters: α about x, β about y, γ about z, whatever the order. */
export const GREEK: Record<Axis, string> = { x: 'α', y: 'β', z: 'γ' };
/** The same letters as TeX. */
export const GREEK_TEX: Record<Axis, string> = { x: '\\alpha', y: '\\beta', z: '\\gamma' };

/**
 * Within this many degrees of ±90° (but not yet in lock) the middle angle
 * gets a "near lock" warning: there the outer and inner ring axes are already
 * close to one line, and a turn of the teapot about the blocked axis needs
 * the outer angles to swing about 1/sin(distance) times as fast (≈ 11.5× at
 * 5°, ≈ 57× at 1°).
 */
export const NEAR_LOCK_DEGREES = 5;

/**
 * Half the turn of the quaternion path: the slerp runs from this many degrees
 * before the current pose to as many past it, about the blocked axis.
 */
export const SLERP_SPAN_DEGREES = 45;

/** The small turn about the blocked axis whose cost in Euler angles is shown in lock. */
export const PROBE_DEGREES = 1;

export const toRadians = (a: EulerAngles): EulerAngles => ({ x: a.x * DEG, y: a.y * DEG, z: a.z * DEG });
export const toDegrees = (a: EulerAngles): EulerAngles => ({ x: a.x / DEG, y: a.y / DEG, z: a.z / DEG });

/** An angle in degrees wrapped to [−180, 180) — the range of the sliders. */
export function wrapDegrees(a: number): number {
  const w = ((((a + 180) % 360) + 360) % 360) - 180;
  return Object.is(w, -0) ? 0 : w;
}

/** Signed difference b − a in degrees, wrapped to [−180, 180). */
export const angleChange = (a: number, b: number): number => wrapDegrees(b - a);

/** Rounds to the URL's 2 decimals (so state, URL and screen agree). */
export const round2 = (v: number): number => {
  const r = Math.round(v * 100) / 100;
  return Object.is(r, -0) ? 0 : r;
};

/**
 * The rig of an order, outermost ring first: the axes of the matrix factors
 * left to right (the outermost ring is the leftmost factor, the innermost
 * the rightmost). A lowercase (extrinsic) order is built as its uppercase
 * twin, which is the same matrix: `xyz` ≡ `ZYX` gives rings z, y, x.
 */
export function rigAxes(order: EulerOrder): [Axis, Axis, Axis] {
  const info = lockInfo(order);
  return [info.outer[0], info.middle, info.outer[1]];
}

/** The three ring angles (degrees), outermost first. */
export function ringAngles(anglesDeg: EulerAngles, order: EulerOrder): [number, number, number] {
  const [a, b, c] = rigAxes(order);
  return [anglesDeg[a], anglesDeg[b], anglesDeg[c]];
}

export type LockState = 'locked' | 'near' | 'free';

export interface LockStatus {
  readonly state: LockState;
  /** The axis whose angle locks (the middle factor's). */
  readonly middle: Axis;
  /** The middle angle, degrees. */
  readonly middleDegrees: number;
  /** How far the middle angle is from the nearer of ±90°, degrees. */
  readonly distance: number;
  /** +1 when sin(middle) ≥ 0 (towards +90°), −1 otherwise. */
  readonly sign: 1 | -1;
}

/**
 * Is the rig in gimbal lock? "locked" exactly when the math module says so:
 * |sin(middle)| ≥ GIMBAL_LOCK_THRESHOLD (three.js's test), which is the
 * middle angle within about 0.026° of ±90° — so with the URL's and the
 * fields' 0.01° steps, 89.98° counts as locked and 89.97° does not. "near"
 * within NEAR_LOCK_DEGREES of ±90° (inclusive) but not locked; else "free".
 */
export function lockStatus(anglesDeg: EulerAngles, order: EulerOrder): LockStatus {
  const { middle } = lockInfo(order);
  const m = anglesDeg[middle];
  const sinMiddle = Math.sin(m * DEG);
  const distance = Math.min(Math.abs(wrapDegrees(m - 90)), Math.abs(wrapDegrees(m + 90)));
  const locked = Math.abs(sinMiddle) >= GIMBAL_LOCK_THRESHOLD;
  const state: LockState = locked ? 'locked' : distance <= NEAR_LOCK_DEGREES + 1e-9 ? 'near' : 'free';
  return { state, middle, middleDegrees: m, distance, sign: sinMiddle < 0 ? -1 : 1 };
}

/** The angles object with `left` on the left factor's axis, `middle` on the middle one and `right` on the right one. */
export function anglesFor(order: EulerOrder, left: number, middle: number, right: number): EulerAngles {
  const [l, m, r] = rigAxes(order);
  const v = { x: 0, y: 0, z: 0 };
  v[l] = left;
  v[m] = middle;
  v[r] = right;
  return v;
}

/**
 * The collapsed matrix of an order in lock, as a function of the one
 * surviving angle φ (radians): with the middle angle at sign·90°,
 * R_l(a)·R_m(±90°)·R_r(c) = R_l(φ)·R_m(±90°), φ = a + c or a − c as
 * lockInfo says. For XYZ at +90° this is the lecture's
 * [[0, 0, 1], [sin φ, cos φ, 0], [−cos φ, sin φ, 0]] with φ = α + γ.
 */
export function collapsedMatrix(phi: number, order: EulerOrder, sign: 1 | -1): Mat3 {
  return eulerToMatrix(anglesFor(order, phi, (sign * Math.PI) / 2, 0), order);
}

/** One entry of the collapsed matrix: coef · (1, sin φ or cos φ), coef ∈ {−1, 0, 1}. */
export interface SymbolicEntry {
  readonly coef: -1 | 0 | 1;
  readonly term: 'one' | 'sin' | 'cos';
}

/**
 * The collapsed matrix written out: every entry is 0, ±1, ±sin φ or ±cos φ.
 * Read off collapsedMatrix itself (entry = A cos φ + B sin φ + C, from φ = 0,
 * 90°, 180°), so the symbols can never disagree with the numbers.
 */
export function symbolicCollapsed(order: EulerOrder, sign: 1 | -1): SymbolicEntry[] {
  const at0 = collapsedMatrix(0, order, sign);
  const at90 = collapsedMatrix(Math.PI / 2, order, sign);
  const at180 = collapsedMatrix(Math.PI, order, sign);
  return at0.map((f0, index) => {
    const f90 = at90[index]!;
    const f180 = at180[index]!;
    const c = Math.round((f0 + f180) / 2);
    const a = Math.round((f0 - f180) / 2);
    const b = Math.round(f90 - (f0 + f180) / 2);
    if (c !== 0) return { coef: c as -1 | 1, term: 'one' };
    if (a !== 0) return { coef: a as -1 | 1, term: 'cos' };
    if (b !== 0) return { coef: b as -1 | 1, term: 'sin' };
    return { coef: 0, term: 'one' };
  });
}

/** Evaluates a symbolic collapsed matrix at φ (radians). */
export function evaluateSymbolic(entries: readonly SymbolicEntry[], phi: number): Mat3 {
  return entries.map(({ coef, term }) => coef * (term === 'one' ? 1 : term === 'sin' ? Math.sin(phi) : Math.cos(phi)));
}

export interface CollapsedForm {
  readonly sign: 1 | -1;
  readonly combination: LockCombination;
  /** The outer axes: left (outermost ring) and right (innermost ring) factors. */
  readonly left: Axis;
  readonly right: Axis;
  readonly middle: Axis;
  /** The surviving combination, degrees, not wrapped (e.g. α + γ = 50°). */
  readonly degrees: number;
  readonly sin: number;
  readonly cos: number;
  readonly symbolic: readonly SymbolicEntry[];
  /** The collapsed matrix with the live value of the combination. */
  readonly matrix: Mat3;
}

/** The matrix in its collapsed form, or null when the rig is not in lock. */
export function collapsedForm(anglesDeg: EulerAngles, order: EulerOrder): CollapsedForm | null {
  const phi = collapsedAngle(toRadians(anglesDeg), order);
  if (phi === null) return null;
  const info = lockInfo(order);
  const sign: 1 | -1 = Math.sin(anglesDeg[info.middle] * DEG) < 0 ? -1 : 1;
  const [left, right] = info.outer;
  // The combination in degrees straight from the state, so "30° + 20° = 50°" is exact.
  const combination = sign === 1 ? info.atPlus90 : info.atMinus90;
  const degrees = combination === 'sum' ? anglesDeg[left] + anglesDeg[right] : anglesDeg[left] - anglesDeg[right];
  const symbolic = symbolicCollapsed(order, sign);
  return { sign, combination, left, right, middle: info.middle, degrees, sin: Math.sin(phi), cos: Math.cos(phi), symbolic, matrix: collapsedMatrix(phi, order, sign) };
}

/** The concatenated matrix of the current angles. */
export const orientation = (anglesDeg: EulerAngles, order: EulerOrder): Mat3 => eulerToMatrix(toRadians(anglesDeg), order);
export const orientationQuat = (anglesDeg: EulerAngles, order: EulerOrder): Quat => eulerToQuat(toRadians(anglesDeg), order);

export interface RingAxes {
  /** World directions of the three rings' axes, outermost first. */
  readonly outer: Vec3;
  readonly middle: Vec3;
  readonly inner: Vec3;
  /**
   * The blocked axis, the direction no ring can turn about in lock: perpendicular to the outer
   * and middle axes, R_l(a)·e_r (where the inner axis would point at a
   * middle angle of 0). Out of lock the inner ring does have a share of it.
   */
  readonly blocked: Vec3;
}

/** Where the three ring axes point in the world, and the blocked axis. */
export function ringAxes(anglesDeg: EulerAngles, order: EulerOrder): RingAxes {
  const [l, m, r] = rigAxes(order);
  const outerRot = ROTATIONS[l](anglesDeg[l] * DEG);
  const middleRot = ROTATIONS[m](anglesDeg[m] * DEG);
  const inner = applyMat3(outerRot, applyMat3(middleRot, UNIT[r]));
  return { outer: UNIT[l], middle: applyMat3(outerRot, UNIT[m]), inner, blocked: applyMat3(outerRot, UNIT[r]) };
}

export interface Jump {
  /** The blocked axis the probe turns about (world). */
  readonly axis: Vec3;
  readonly degrees: number;
  /** The Euler angles read back (quatToEuler) after the small turn, degrees. */
  readonly after: EulerAngles;
  /** The change of each angle, wrapped to [−180, 180), degrees. */
  readonly change: EulerAngles;
  /**
   * The smallest largest change over both Euler solutions of the turned pose
   * (the read-back one and its twin (a + 180°, 180° − b, c + 180°)): what the
   * rig must do at least, however it chooses.
   */
  readonly leastOuterChange: number;
}

/**
 * What a small turn (PROBE_DEGREES) of the teapot about the blocked axis would
 * cost the rig: the Euler angles of the turned pose. In lock the outer two
 * must jump by about 90° for a 1° turn, because no ring turns about that axis.
 */
export function jumpForTurn(anglesDeg: EulerAngles, order: EulerOrder, degrees = PROBE_DEGREES): Jump {
  const axis = ringAxes(anglesDeg, order).blocked;
  const turned = multiply(fromAxisAngle(axis, degrees * DEG), orientationQuat(anglesDeg, order));
  const after = toDegrees(quatToEuler(turned, order).angles);
  const change = { x: angleChange(anglesDeg.x, after.x), y: angleChange(anglesDeg.y, after.y), z: angleChange(anglesDeg.z, after.z) };
  const [l, m, r] = rigAxes(order);
  const twin = anglesFor(order, after[l] + 180, 180 - after[m], after[r] + 180);
  const largest = (a: EulerAngles) => Math.max(Math.abs(angleChange(anglesDeg[l], a[l])), Math.abs(angleChange(anglesDeg[r], a[r])));
  return { axis, degrees, after, change, leastOuterChange: Math.min(largest(after), largest(twin)) };
}

/** The quaternion path: a slerp from `from` to `to` that passes the current pose at t = 0.5. */
export interface SlerpPath {
  readonly from: Quat;
  readonly to: Quat;
  /** The axis it turns about (the blocked axis of the current pose). */
  readonly axis: Vec3;
  /** The closest it comes to the lock: the middle angle's distance from ±90° at t = 0.5, degrees. */
  readonly closest: number;
}

/**
 * A slerp through the current pose C about its blocked axis u: from
 * rot(u, −SPAN)·C to rot(u, +SPAN)·C. The teapot turns at a constant rate
 * about one axis; at t = 0.5 it is at C. When C is in lock, the path goes
 * straight through the lock; when C is near it, it passes that close.
 */
export function slerpPath(anglesDeg: EulerAngles, order: EulerOrder): SlerpPath {
  const axis = ringAxes(anglesDeg, order).blocked;
  const center = orientationQuat(anglesDeg, order);
  const span = SLERP_SPAN_DEGREES * DEG;
  return {
    from: multiply(fromAxisAngle(axis, -span), center),
    to: multiply(fromAxisAngle(axis, span), center),
    axis,
    closest: lockStatus(anglesDeg, order).distance,
  };
}

/** The quaternion at t along the path. */
export const pathAt = (path: SlerpPath, t: number): Quat => slerp(path.from, path.to, t);

/** The Euler angles (degrees) read back from a quaternion, as quatToEuler gives them (middle in [−90°, 90°]). */
export function readBack(q: Quat, order: EulerOrder): { angles: EulerAngles; gimbalLock: boolean } {
  const r = quatToEuler(q, order);
  return { angles: toDegrees(r.angles), gimbalLock: r.gimbalLock };
}

export interface PathSample {
  readonly t: number;
  readonly q: Quat;
  /** Euler angles read back, degrees. */
  readonly euler: EulerAngles;
}

/** `count` samples of the path from t = 0 to 1, for the chart and the tests. */
export function samplePath(path: SlerpPath, order: EulerOrder, count: number): PathSample[] {
  return Array.from({ length: count }, (_, i) => {
    const t = i / (count - 1);
    const q = pathAt(path, t);
    return { t, q, euler: readBack(q, order).angles };
  });
}

/** The largest change of one outer angle between neighbouring samples (degrees), and the quaternion's (constant) step. */
export function largestStep(samples: readonly PathSample[], order: EulerOrder): { euler: number; quaternion: number } {
  const [l, , r] = rigAxes(order);
  let euler = 0;
  let quaternion = 0;
  for (let i = 1; i < samples.length; i++) {
    const a = samples[i - 1]!;
    const b = samples[i]!;
    euler = Math.max(euler, Math.abs(angleChange(a.euler[l], b.euler[l])), Math.abs(angleChange(a.euler[r], b.euler[r])));
    quaternion = Math.max(quaternion, angleBetween(a.q, b.q) / DEG);
  }
  return { euler, quaternion };
}

/**
 * Turns a pose by `angle` (radians) about a world axis — a drag on the
 * quaternion view — and reads the Euler angles back, rounded to the URL's
 * 0.01°. Returns null for a zero axis or angle (nothing to do).
 */
export function dragTurn(q: Quat, axis: Vec3, angle: number, order: EulerOrder): { q: Quat; angles: EulerAngles } | null {
  if (!(Math.hypot(axis.x, axis.y, axis.z) > 1e-12) || !(Math.abs(angle) > 1e-12)) return null;
  const turned = normalize(multiply(fromAxisAngle(axis, angle), q));
  const a = readBack(turned, order).angles;
  return { q: turned, angles: { x: round2(a.x), y: round2(a.y), z: round2(a.z) } };
}

/** The world direction of the inner ring's axis for a pose q (its body axis), for the trace in the quaternion view. */
export function innerAxisOf(q: Quat, order: EulerOrder): Vec3 {
  return rotateVector(q, UNIT[rigAxes(order)[2]]);
}

/** The unit vector of an axis. */
export const unit = (axis: Axis): Vec3 => UNIT[axis];
