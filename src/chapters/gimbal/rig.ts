/**
 * The gimbal's rig and its lock: the lecture's letters α, β, γ, which ring is which for an order, the rings' angles,
 * and whether the rig is in (or near) gimbal lock. Angles in degrees, as in the URL. Pure.
 */
import {
  GIMBAL_LOCK_THRESHOLD,
  factorAxes,
  isExtrinsic,
  lockInfo,
  twinOrder,
  type Axis,
  type EulerAngles,
  type EulerOrder,
} from '../../math/euler';
import { rotationX, rotationY, rotationZ, type Mat3 } from '../../math/matrix';
import { degToRad, type Vec3 } from '../../math/vector';
import { roundShown } from '../../ui/format';

export const ROTATIONS: Record<Axis, (angle: number) => Mat3> = { x: rotationX, y: rotationY, z: rotationZ };
export const UNIT: Record<Axis, Vec3> = { x: { x: 1, y: 0, z: 0 }, y: { x: 0, y: 1, z: 0 }, z: { x: 0, y: 0, z: 1 } };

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

/** An angle in degrees wrapped to [−180, 180) — the range of the sliders. */
export function wrapDegrees(a: number): number {
  const w = ((((a + 180) % 360) + 360) % 360) - 180;
  return Object.is(w, -0) ? 0 : w;
}

/** Signed difference b − a in degrees, wrapped to [−180, 180). */
export const angleChange = (a: number, b: number): number => wrapDegrees(b - a);

/** Rounds to the URL's 2 decimals, as the URL writes them (so state, URL and screen agree). */
export const round2 = (v: number): number => roundShown(v, 2);

/**
 * The rig's reading of an order. Its rings are the order's factor axes
 * (factorAxes), outermost first: the outermost ring is the leftmost factor,
 * the innermost the rightmost. A lowercase (extrinsic) order is built as its
 * uppercase twin, which is the same matrix: `xyz` ≡ `ZYX` gives rings z, y, x.
 */
export const rigOrder = (order: EulerOrder): EulerOrder => (isExtrinsic(order) ? twinOrder(order) : order);

/** The three ring angles (degrees), outermost first. */
export function ringAngles(anglesDeg: EulerAngles, order: EulerOrder): [number, number, number] {
  const [a, b, c] = factorAxes(order);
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
  const sinMiddle = Math.sin(degToRad(m));
  const distance = Math.min(Math.abs(wrapDegrees(m - 90)), Math.abs(wrapDegrees(m + 90)));
  const locked = Math.abs(sinMiddle) >= GIMBAL_LOCK_THRESHOLD;
  const state: LockState = locked ? 'locked' : distance <= NEAR_LOCK_DEGREES + 1e-9 ? 'near' : 'free';
  return { state, middle, middleDegrees: m, distance, sign: sinMiddle < 0 ? -1 : 1 };
}

/** The angles object with `left` on the left factor's axis, `middle` on the middle one and `right` on the right one. */
export function anglesFor(order: EulerOrder, left: number, middle: number, right: number): EulerAngles {
  const [l, m, r] = factorAxes(order);
  const v = { x: 0, y: 0, z: 0 };
  v[l] = left;
  v[m] = middle;
  v[r] = right;
  return v;
}
