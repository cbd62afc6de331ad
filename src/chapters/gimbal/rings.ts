/** The rings' axes in the current pose (the blocked axis among them), and the jump in Euler angles a small turn about it takes. Pure. */
import {
  anglesToDegrees,
  anglesToRadians,
  eulerToMatrix,
  eulerToQuat,
  factorAxes,
  quatToEuler,
  type EulerAngles,
  type EulerOrder,
} from '../../math/euler';
import { applyMat3, multiplyMat3, type Mat3 } from '../../math/matrix';
import { fromAxisAngle, multiply, type Quat } from '../../math/quaternion';
import { degToRad, type Vec3 } from '../../math/vector';
import { ROTATIONS, UNIT, PROBE_DEGREES, angleChange, anglesFor } from './rig';

/** The concatenated matrix of the current angles. */
export const orientation = (anglesDeg: EulerAngles, order: EulerOrder): Mat3 =>
  eulerToMatrix(anglesToRadians(anglesDeg), order);
export const orientationQuat = (anglesDeg: EulerAngles, order: EulerOrder): Quat =>
  eulerToQuat(anglesToRadians(anglesDeg), order);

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

/**
 * The normals of the three ring planes in the world, outermost first, as
 * src/scene/gimbal.ts builds the rig: ring n lies in the plane of its own
 * axis and its child's (the innermost: its own and the outermost's), so its
 * normal is the order's third axis carried by ring n's frame — for the
 * outer ring R_l(a)·e_r, the middle R_l(a)R_m(b)·e_l, the inner M·e_m. A
 * ring is seen edge-on from a direction perpendicular to its normal.
 */
export function ringNormals(anglesDeg: EulerAngles, order: EulerOrder): [Vec3, Vec3, Vec3] {
  const [l, m, r] = factorAxes(order);
  const outerRot = ROTATIONS[l](degToRad(anglesDeg[l]));
  const middleFrame = multiplyMat3(outerRot, ROTATIONS[m](degToRad(anglesDeg[m])));
  return [
    applyMat3(outerRot, UNIT[r]),
    applyMat3(middleFrame, UNIT[l]),
    applyMat3(orientation(anglesDeg, order), UNIT[m]),
  ];
}

/** Where the three ring axes point in the world, and the blocked axis. */
export function ringAxes(anglesDeg: EulerAngles, order: EulerOrder): RingAxes {
  const [l, m, r] = factorAxes(order);
  const outerRot = ROTATIONS[l](degToRad(anglesDeg[l]));
  const middleRot = ROTATIONS[m](degToRad(anglesDeg[m]));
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
  const turned = multiply(fromAxisAngle(axis, degToRad(degrees)), orientationQuat(anglesDeg, order));
  const after = anglesToDegrees(quatToEuler(turned, order).angles);
  const change = {
    x: angleChange(anglesDeg.x, after.x),
    y: angleChange(anglesDeg.y, after.y),
    z: angleChange(anglesDeg.z, after.z),
  };
  const [l, m, r] = factorAxes(order);
  const twin = anglesFor(order, after[l] + 180, 180 - after[m], after[r] + 180);
  const largest = (a: EulerAngles) =>
    Math.max(Math.abs(angleChange(anglesDeg[l], a[l])), Math.abs(angleChange(anglesDeg[r], a[r])));
  return { axis, degrees, after, change, leastOuterChange: Math.min(largest(after), largest(twin)) };
}
