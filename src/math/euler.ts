/**
 * Euler angles in all 12 Tait–Bryan orders (DESIGN, "Euler order convention").
 *
 * Angles are given per axis, `{ x, y, z }`, in radians. The order string says
 * how they combine:
 * - lowercase = extrinsic, about the fixed world axes in the sequence written:
 *   `xyz` is `M = Rz · Ry · Rx` (the lecture's Rz(−45°) Ry(60°) Rx(45°)).
 * - UPPERCASE = intrinsic, about the moving body axes: `XYZ` is
 *   `M = Rx · Ry · Rz`, three.js's `Euler` order `'XYZ'`.
 * So `xyz` ≡ `ZYX`: a lowercase order is its reversed uppercase twin.
 *
 * Every order is handled by one table-driven code path: an order is its three
 * matrix factors R_i R_j R_k (left to right) and the parity of (i, j, k),
 * +1 when it is a cyclic shift of (x, y, z), −1 otherwise.
 *
 * @module
 */

import type { Mat3, Mat4 } from './matrix';
import { matrixEntry, multiplyMat3, requireRotation, rotationX, rotationY, rotationZ } from './matrix';
import type { Quat } from './quaternion';
import { normalize, toMatrix4 } from './quaternion';
import { requireFiniteVec3 } from './validate';
import { degToRad, radToDeg } from './vector';

/** The 12 orders: lowercase extrinsic, UPPERCASE intrinsic; `xyz` ≡ `ZYX`. */
export type EulerOrder = 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx' | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';

/** All 12 orders, lowercase first. */
export const EULER_ORDERS: readonly EulerOrder[] = [
  'xyz',
  'xzy',
  'yxz',
  'yzx',
  'zxy',
  'zyx',
  'XYZ',
  'XZY',
  'YXZ',
  'YZX',
  'ZXY',
  'ZYX',
];

/** Euler angles in radians, one per axis whatever the order. */
export interface EulerAngles {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A coordinate axis. */
export type Axis = 'x' | 'y' | 'z';

/** Which combination of the two outer angles survives in gimbal lock. */
export type LockCombination = 'sum' | 'difference';

/**
 * Gimbal lock is declared when |sin(middle angle)| ≥ this value, as three.js
 * does (it tests the same matrix entry against 0.9999999): the middle angle
 * within about 0.026° (√(2·1e-7) rad) of ±90°. Closer than this, the two outer
 * angles can no longer be told apart reliably from the matrix.
 */
export const GIMBAL_LOCK_THRESHOLD = 0.9999999;

const AXES: readonly Axis[] = ['x', 'y', 'z'];

/** An order as data: the axes of its matrix factors, left to right, and their parity. */
interface OrderSpec {
  readonly order: EulerOrder;
  readonly i: number;
  readonly j: number;
  readonly k: number;
  /** +1 when (i, j, k) is a cyclic shift of (0, 1, 2) — then e_i × e_j = e_k — else −1. */
  readonly parity: 1 | -1;
}

function specOf(order: EulerOrder): OrderSpec {
  const upper = order.toUpperCase();
  // Extrinsic rotations about fixed axes compose right to left, so lowercase reverses.
  const letters = order === upper ? upper : [...upper].reverse().join('');
  const [i, j, k] = [...letters].map((c) => 'XYZ'.indexOf(c)) as [number, number, number];
  return { order, i, j, k, parity: (j - i + 3) % 3 === 1 ? 1 : -1 };
}

// Inherited names ('toString', '__proto__') are told apart by the spec's own order field.
const SPECS: Readonly<Record<string, OrderSpec>> = Object.fromEntries(EULER_ORDERS.map((o) => [o, specOf(o)]));

/** True when s is one of the 12 order strings (case matters: `xyz` ≠ `XYZ`). */
export function isEulerOrder(s: string): s is EulerOrder {
  return SPECS[s]?.order === s;
}

function spec(where: string, order: EulerOrder): OrderSpec {
  const s = SPECS[order];
  if (s?.order !== order) {
    throw new RangeError(
      `${where}: unknown Euler order ${JSON.stringify(order)}; expected one of ${EULER_ORDERS.join(', ')}`,
    );
  }
  return s;
}

function angleOf(angles: EulerAngles, axis: number): number {
  return axis === 0 ? angles.x : axis === 1 ? angles.y : angles.z;
}

/** The angles object with angle a on axis i, b on j, c on k. */
function anglesFrom(s: OrderSpec, a: number, b: number, c: number): EulerAngles {
  const v = [0, 0, 0];
  v[s.i] = a;
  v[s.j] = b;
  v[s.k] = c;
  return { x: v[0]!, y: v[1]!, z: v[2]! };
}

/**
 * The same rotation read the other way: `xyz` ↔ `ZYX`, `XZY` ↔ `yzx`, … .
 * Same per-axis angles, same matrix. Throws a RangeError on an unknown order.
 */
export function twinOrder(order: EulerOrder): EulerOrder {
  spec('twinOrder', order);
  const flipped = order === order.toUpperCase() ? order.toLowerCase() : order.toUpperCase();
  return [...flipped].reverse().join('') as EulerOrder;
}

/**
 * Lowercase orders are extrinsic (about the fixed world axes), UPPERCASE ones
 * intrinsic (about the body's own, moving axes).
 */
export function isExtrinsic(order: EulerOrder): boolean {
  return order === order.toLowerCase();
}

/**
 * The axes of the three matrix factors, left to right: `xyz` → z, y, x
 * (Rz·Ry·Rx, the lecture's example), `XYZ` → x, y, z (Rx·Ry·Rz). The middle
 * one is the axis whose angle locks at ±90°; on a physical gimbal the left
 * factor is the outermost ring.
 * @throws RangeError on an unknown order
 */
export function factorAxes(order: EulerOrder): readonly [Axis, Axis, Axis] {
  const s = spec('factorAxes', order);
  return [AXES[s.i]!, AXES[s.j]!, AXES[s.k]!];
}

/**
 * The axes in the sequence the three rotations are performed, which is the
 * order string read left to right: `xyz` turns about x first (a fixed axis),
 * `XYZ` about X first (the body's own axis, then Y′, then Z″).
 * @throws RangeError on an unknown order
 */
export function rotationSequence(order: EulerOrder): readonly [Axis, Axis, Axis] {
  spec('rotationSequence', order);
  return [...order.toLowerCase()] as [Axis, Axis, Axis];
}

/** One factor of eulerToMatrix: the rotation by `angle` radians about `axis`. */
export interface EulerFactor {
  readonly axis: Axis;
  readonly angle: number;
  readonly matrix: Mat3;
}

/**
 * The three factor matrices of eulerToMatrix, left to right as they multiply:
 * for `xyz` [Rz(z), Ry(y), Rx(x)], whose product is the lecture's matrix.
 * @throws RangeError on a non-finite angle or an unknown order
 */
export function eulerFactors(angles: EulerAngles, order: EulerOrder): readonly [EulerFactor, EulerFactor, EulerFactor] {
  const s = spec('eulerFactors', order);
  requireFiniteVec3('eulerFactors', 'angles', angles);
  const factor = (i: number): EulerFactor => ({
    axis: AXES[i]!,
    angle: angleOf(angles, i),
    matrix: ROTATIONS[i]!(angleOf(angles, i)),
  });
  return [factor(s.i), factor(s.j), factor(s.k)];
}

/** Euler angles in degrees (as the URL and the UI give them) to radians, per axis. */
export function anglesToRadians(degrees: EulerAngles): EulerAngles {
  return { x: degToRad(degrees.x), y: degToRad(degrees.y), z: degToRad(degrees.z) };
}

/** Euler angles in radians to degrees, per axis. */
export function anglesToDegrees(radians: EulerAngles): EulerAngles {
  return { x: radToDeg(radians.x), y: radToDeg(radians.y), z: radToDeg(radians.z) };
}

const ROTATIONS = [rotationX, rotationY, rotationZ] as const;

/**
 * The rotation matrix of Euler angles in the given order: R_i R_j R_k with
 * the factors as the order says (`xyz`: Rz(z)·Ry(y)·Rx(x); `XYZ`:
 * Rx(x)·Ry(y)·Rz(z)). The lecture's example is eulerToMatrix({ x: 45°,
 * y: 60°, z: −45° }, 'xyz') (in radians).
 * @throws RangeError on a non-finite angle or an unknown order
 */
export function eulerToMatrix(angles: EulerAngles, order: EulerOrder): Mat3 {
  const s = spec('eulerToMatrix', order);
  requireFiniteVec3('eulerToMatrix', 'angles', angles);
  const factor = (axis: number) => ROTATIONS[axis]!(angleOf(angles, axis));
  return multiplyMat3(multiplyMat3(factor(s.i), factor(s.j)), factor(s.k));
}

/**
 * The unit quaternion of Euler angles: the product q_i q_j q_k of the three
 * axis quaternions (sin(θ/2)·e, cos(θ/2)) in matrix order, so that
 * toMatrix4(eulerToQuat(a, o)) equals eulerToMatrix(a, o). Expanded once for
 * every order with e_i × e_j = parity · e_k.
 * @throws RangeError on a non-finite angle or an unknown order
 */
export function eulerToQuat(angles: EulerAngles, order: EulerOrder): Quat {
  const s = spec('eulerToQuat', order);
  requireFiniteVec3('eulerToQuat', 'angles', angles);
  const a = angleOf(angles, s.i) / 2,
    b = angleOf(angles, s.j) / 2,
    c = angleOf(angles, s.k) / 2;
  const sa = Math.sin(a),
    ca = Math.cos(a),
    sb = Math.sin(b),
    cb = Math.cos(b),
    sc = Math.sin(c),
    cc = Math.cos(c);
  const p = s.parity;
  const qi = sa * cb * cc + p * ca * sb * sc;
  const qj = ca * sb * cc - p * sa * cb * sc;
  const qk = ca * cb * sc + p * sa * sb * cc;
  const w = ca * cb * cc - p * sa * sb * sc;
  return {
    x: s.i === 0 ? qi : s.j === 0 ? qj : qk,
    y: s.i === 1 ? qi : s.j === 1 ? qj : qk,
    z: s.i === 2 ? qi : s.j === 2 ? qj : qk,
    w,
  };
}

/** The result of quatToEuler and matrixToEuler. */
export interface EulerResult {
  /**
   * Angles that reproduce the rotation in the given order. The outer angles
   * are in [−π, π], the middle one in [−π/2, π/2].
   */
  readonly angles: EulerAngles;
  /**
   * |sin(middle angle)| ≥ GIMBAL_LOCK_THRESHOLD. Then the angle of the
   * rightmost matrix factor is set to 0 and the leftmost absorbs the surviving
   * combination (see lockInfo), as three.js does for the same order. Exactly
   * at ±90° the angles reproduce the matrix to rounding. Inside the threshold
   * band but short of ±90° (|middle ∓ 90°| < δ = acos(GIMBAL_LOCK_THRESHOLD)
   * ≈ 4.5e-4 rad) no angles with the rightmost one 0 can be exact, since they
   * have one degree of freedom too few; the rotation they give then differs
   * from the true one by less than 2δ ≈ 9e-4 rad (three.js behaves the same).
   */
  readonly gimbalLock: boolean;
}

/** The decomposition shared by quatToEuler and matrixToEuler (m: Mat3 or Mat4). */
function decompose(m: Mat3 | Mat4, s: OrderSpec): EulerResult {
  const { i, j, k, parity: p } = s;
  // R_i(α) R_j(β) R_k(γ) has m_ik = p·sin β, m_ii = cos β cos γ, m_ij = −p·cos β sin γ,
  // m_kk = cos α cos β, m_jk = −p·sin α cos β.
  const sinMiddle = p * matrixEntry(m, i, k);
  // atan2 with cos β from two other entries keeps β accurate near ±90°, where asin would not.
  const middle = Math.atan2(sinMiddle, Math.hypot(matrixEntry(m, i, i), matrixEntry(m, i, j)));
  if (Math.abs(sinMiddle) >= GIMBAL_LOCK_THRESHOLD) {
    // With γ = 0, m_kj = p·sin α and m_jj = cos α for any β.
    const left = Math.atan2(p * matrixEntry(m, k, j), matrixEntry(m, j, j));
    return { angles: anglesFrom(s, left, middle, 0), gimbalLock: true };
  }
  const left = Math.atan2(-p * matrixEntry(m, j, k), matrixEntry(m, k, k));
  const right = Math.atan2(-p * matrixEntry(m, i, j), matrixEntry(m, i, i));
  return { angles: anglesFrom(s, left, middle, right), gimbalLock: false };
}

/**
 * Euler angles of a rotation matrix (Mat3, or Mat4 without translation) in
 * the given order; see EulerResult for ranges and gimbal lock.
 * @throws RangeError on an unknown order, or when m is not a rotation (ROTATION_TOLERANCE)
 */
export function matrixToEuler(m: Mat3 | Mat4, order: EulerOrder): EulerResult {
  const s = spec('matrixToEuler', order);
  requireRotation('matrixToEuler', m);
  return decompose(m, s);
}

/**
 * Euler angles of the rotation q (normalized first, so any non-zero q will
 * do) in the given order; see EulerResult for ranges and gimbal lock.
 * @throws RangeError on an unknown order, or when q is zero or not finite
 */
export function quatToEuler(q: Quat, order: EulerOrder): EulerResult {
  const s = spec('quatToEuler', order);
  return decompose(toMatrix4(normalize(q)), s);
}

/** Which angle locks in an order, and what survives of the other two. */
export interface LockInfo {
  /** The axis of the middle matrix factor: its angle at ±90° causes the lock. */
  readonly middle: Axis;
  /** The axes of the left and right matrix factors, which then turn about the same line. */
  readonly outer: readonly [left: Axis, right: Axis];
  /**
   * What the matrix still depends on when the middle angle is +90°:
   * 'sum' = left angle + right angle, 'difference' = left angle − right angle.
   */
  readonly atPlus90: LockCombination;
  /** The same at −90° (always the other one). */
  readonly atMinus90: LockCombination;
}

/**
 * The gimbal-lock facts of an order. With parity +1 (XYZ, YZX, ZXY and their
 * twins zyx, xzy, yxz) the sum survives at +90° and the difference at −90°;
 * with parity −1 (XZY, YXZ, ZYX and twins) the other way round. "difference"
 * is always left − right (angles of the left and right matrix factors).
 * The lecture's XYZ case: at β = +90°, Rx(α)Ry(β)Rz(γ) depends only on α + γ.
 * @throws RangeError on an unknown order
 */
export function lockInfo(order: EulerOrder): LockInfo {
  const s = spec('lockInfo', order);
  const plus: LockCombination = s.parity === 1 ? 'sum' : 'difference';
  return {
    middle: AXES[s.j]!,
    outer: [AXES[s.i]!, AXES[s.k]!],
    atPlus90: plus,
    atMinus90: plus === 'sum' ? 'difference' : 'sum',
  };
}

/**
 * The one combination of the outer angles that still matters in gimbal lock,
 * in radians and not wrapped: left + right or left − right as lockInfo says
 * for the sign of sin(middle). null when the angles are not in lock
 * (|sin(middle)| < GIMBAL_LOCK_THRESHOLD), where both outer angles matter.
 * quatToEuler returns this (modulo 2π) as the left angle, with the right one 0.
 * @throws RangeError on a non-finite angle or an unknown order
 */
export function collapsedAngle(angles: EulerAngles, order: EulerOrder): number | null {
  const s = spec('collapsedAngle', order);
  requireFiniteVec3('collapsedAngle', 'angles', angles);
  const sinMiddle = Math.sin(angleOf(angles, s.j));
  if (Math.abs(sinMiddle) < GIMBAL_LOCK_THRESHOLD) return null;
  const info = lockInfo(order);
  const combination = sinMiddle > 0 ? info.atPlus90 : info.atMinus90;
  const left = angleOf(angles, s.i),
    right = angleOf(angles, s.k);
  return combination === 'sum' ? left + right : left - right;
}
