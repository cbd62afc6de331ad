/** The quaternion path: a slerp through the pose about the blocked axis, sampled for the chart, read back as Euler angles, and dragged. Pure. */
import {
  anglesToDegrees,
  factorAxes,
  quatToEuler,
  type Axis,
  type EulerAngles,
  type EulerOrder,
} from '../../math/euler';
import {
  angleBetween,
  fromAxisAngle,
  multiply,
  normalize,
  rotateVector,
  slerp,
  type Quat,
} from '../../math/quaternion';
import { degToRad, lengthVec3, radToDeg, type Vec3 } from '../../math/vector';
import { UNIT, SLERP_SPAN_DEGREES, angleChange, round2, lockStatus } from './rig';
import { orientationQuat, ringAxes } from './rings';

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
  const span = degToRad(SLERP_SPAN_DEGREES);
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
export function readBack(q: Quat, order: EulerOrder): { anglesDeg: EulerAngles; gimbalLock: boolean } {
  const r = quatToEuler(q, order);
  return { anglesDeg: anglesToDegrees(r.angles), gimbalLock: r.gimbalLock };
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
    return { t, q, euler: readBack(q, order).anglesDeg };
  });
}

/** The largest change of one outer angle between neighbouring samples (degrees), and the quaternion's (constant) step. */
export function largestStep(samples: readonly PathSample[], order: EulerOrder): { euler: number; quaternion: number } {
  const [l, , r] = factorAxes(order);
  let euler = 0;
  let quaternion = 0;
  for (let i = 1; i < samples.length; i++) {
    const a = samples[i - 1]!;
    const b = samples[i]!;
    euler = Math.max(
      euler,
      Math.abs(angleChange(a.euler[l], b.euler[l])),
      Math.abs(angleChange(a.euler[r], b.euler[r])),
    );
    quaternion = Math.max(quaternion, radToDeg(angleBetween(a.q, b.q)));
  }
  return { euler, quaternion };
}

/**
 * Turns a pose by `angle` (radians) about a world axis — a drag on the
 * quaternion view — and reads the Euler angles back, rounded to the URL's
 * 0.01°. Returns null for a zero axis or angle (nothing to do).
 */
export function dragTurn(
  q: Quat,
  axis: Vec3,
  angle: number,
  order: EulerOrder,
): { q: Quat; anglesDeg: EulerAngles } | null {
  if (!(lengthVec3(axis) > 1e-12) || !(Math.abs(angle) > 1e-12)) return null;
  const turned = normalize(multiply(fromAxisAngle(axis, angle), q));
  const a = readBack(turned, order).anglesDeg;
  return { q: turned, anglesDeg: { x: round2(a.x), y: round2(a.y), z: round2(a.z) } };
}

/** The world direction of the inner ring's axis for a pose q (its body axis), for the trace in the quaternion view. */
export function innerAxisOf(q: Quat, order: EulerOrder): Vec3 {
  return rotateVector(q, UNIT[factorAxes(order)[2]]);
}

/** The unit vector of an axis. */
export const unit = (axis: Axis): Vec3 => UNIT[axis];
