/**
 * Everything the Euler chapter shows, derived in one place from its state:
 * the factor matrices in multiplication order, the two readings of the
 * order, and the pose after each of the three rotations (for stepping).
 */
import { IDENTITY3, multiplyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../math/matrix';
import { eulerToMatrix, twinOrder, type Axis, type EulerAngles, type EulerOrder } from '../../math/euler';

export type { Axis };
const ROTATIONS: Record<Axis, (angle: number) => Mat3> = { x: rotationX, y: rotationY, z: rotationZ };
const DEG = Math.PI / 180;

/** Lowercase orders rotate about the fixed world axes; UPPERCASE about the body's own, moving axes. */
export const isExtrinsic = (order: EulerOrder): boolean => order === order.toLowerCase();

/** The axes in the sequence the rotations are performed (the order string, read left to right). */
export function sequence(order: EulerOrder): Axis[] {
  return [...order.toLowerCase()] as Axis[];
}

/** The axes of the three factor matrices, left to right, as they are multiplied: xyz → Rz·Ry·Rx, XYZ → Rx·Ry·Rz. */
export function factorAxes(order: EulerOrder): Axis[] {
  const axes = sequence(order);
  return isExtrinsic(order) ? axes.reverse() : axes;
}

/** Both readings of an order: about the fixed axes (x, then y, then z) and about the body's axes (Z, then Y′, then X″). */
export function readings(order: EulerOrder): { fixed: string[]; body: string[] } {
  const extrinsic = isExtrinsic(order) ? order : twinOrder(order);
  const fixed = [...extrinsic];
  const primes = ['', '′', '″'];
  const body = [...fixed].reverse().map((axis, i) => axis.toUpperCase() + primes[i]);
  return { fixed, body };
}

export interface Factor {
  readonly axis: Axis;
  /** Degrees, as the student set it. */
  readonly degrees: number;
  readonly matrix: Mat3;
}

/** The three factor matrices in multiplication order, with their angles. */
export function factors(anglesDeg: EulerAngles, order: EulerOrder): Factor[] {
  return factorAxes(order).map((axis) => ({ axis, degrees: anglesDeg[axis], matrix: ROTATIONS[axis](anglesDeg[axis] * DEG) }));
}

export const toRadians = (anglesDeg: EulerAngles): EulerAngles => ({ x: anglesDeg.x * DEG, y: anglesDeg.y * DEG, z: anglesDeg.z * DEG });

/**
 * The pose after `completed` of the three rotations plus `fraction` of the
 * next one. Extrinsic orders turn about the world axes (the new rotation
 * multiplies on the left); intrinsic ones about the body's axes (on the right).
 * Both end at eulerToMatrix after all three.
 */
export function poseAfter(anglesDeg: EulerAngles, order: EulerOrder, completed: number, fraction = 0): Mat3 {
  const axes = sequence(order);
  const extrinsic = isExtrinsic(order);
  let pose = IDENTITY3;
  for (let i = 0; i < 3; i++) {
    const amount = i < completed ? 1 : i === completed ? fraction : 0;
    if (amount === 0) continue;
    const axis = axes[i]!;
    const step = ROTATIONS[axis](anglesDeg[axis] * DEG * amount);
    pose = extrinsic ? multiplyMat3(step, pose) : multiplyMat3(pose, step);
  }
  return pose;
}

/** The concatenated matrix M of the order, from the math module. */
export function orientation(anglesDeg: EulerAngles, order: EulerOrder): Mat3 {
  return eulerToMatrix(toRadians(anglesDeg), order);
}
