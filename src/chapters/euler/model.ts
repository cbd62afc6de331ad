/**
 * Everything the Euler chapter shows, derived in one place from its state:
 * the factor matrices in multiplication order, the two readings of the
 * order, the pose after each of the three rotations (for stepping), and the
 * comparison teapot's matrix.
 */
import type { KitOf } from '../../app/chapter';
import { EULER_ANGLE_RANGE, boolParam, enumParam, numberParam, type StateOf } from '../../app/params';
import {
  EULER_ORDERS,
  anglesToRadians,
  eulerFactors,
  eulerToMatrix,
  isExtrinsic,
  rotationSequence,
  twinOrder,
  type Axis,
  type EulerAngles,
  type EulerFactor,
  type EulerOrder,
} from '../../math/euler';
import { IDENTITY3, multiplyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../math/matrix';
import { degToRad } from '../../math/vector';
import type { EulerKey } from './text.en';

export const params = [
  enumParam('order', EULER_ORDERS, 'xyz'),
  numberParam('x', { default: 30, ...EULER_ANGLE_RANGE }),
  numberParam('y', { default: 40, ...EULER_ANGLE_RANGE }),
  numberParam('z', { default: 60, ...EULER_ANGLE_RANGE }),
  enumParam('compare', EULER_ORDERS, 'yxz'),
  /** Rotations shown, 0–3: the step-through stops here. */
  numberParam('step', { default: 3, min: 0, max: 3, decimals: 0, integer: true }),
  /** The two views orbit together (link=0: each on its own). */
  boolParam('link', true),
  /** Each body axis carries its matrix column at its tip. */
  boolParam('columns', false),
] as const;

/**
 * Not in the URL: how far a step animation is (fractional while a rotation animates; null when none runs, and the
 * pose is then `step`'s: one source for it), and whether the step-through left faint copies.
 */
export interface EulerLocal {
  readonly progress: number | null;
  readonly trail: boolean;
}
export type EulerState = StateOf<typeof params> & EulerLocal;

/** A link opens at its step, with no faint copies until the student steps. */
export const eulerLocal = (): EulerLocal => ({ progress: null, trail: false });

/** How far the step-through is: the running animation's progress, else the step shown. */
export const progressOf = (state: Pick<EulerState, 'progress' | 'step'>): number => state.progress ?? state.step;
export type EulerKit = KitOf<typeof params, EulerModel, EulerKey, EulerLocal>;

const ROTATIONS: Record<Axis, (angle: number) => Mat3> = { x: rotationX, y: rotationY, z: rotationZ };

/** Both readings of an order: about the fixed axes (x, then y, then z) and about the body's axes (Z, then Y′, then X″). */
export function readings(order: EulerOrder): { fixed: string[]; body: string[] } {
  const fixed = [...rotationSequence(isExtrinsic(order) ? order : twinOrder(order))];
  const primes = ['', '′', '″'];
  const body = [...fixed].reverse().map((axis, i) => axis.toUpperCase() + primes[i]);
  return { fixed, body };
}

/**
 * The pose after `completed` of the three rotations plus `fraction` of the
 * next one. Extrinsic orders turn about the world axes (the new rotation
 * multiplies on the left); intrinsic ones about the body's axes (on the right).
 * Both end at eulerToMatrix after all three. Angles in degrees.
 */
export function poseAfter(anglesDeg: EulerAngles, order: EulerOrder, completed: number, fraction = 0): Mat3 {
  const axes = rotationSequence(order);
  const extrinsic = isExtrinsic(order);
  let pose = IDENTITY3;
  for (let i = 0; i < 3; i++) {
    const amount = i < completed ? 1 : i === completed ? fraction : 0;
    if (amount === 0) continue;
    const axis = axes[i]!;
    const step = ROTATIONS[axis](degToRad(anglesDeg[axis]) * amount);
    pose = extrinsic ? multiplyMat3(step, pose) : multiplyMat3(pose, step);
  }
  return pose;
}

/** The concatenated matrix M of the order, from the math module. Angles in degrees. */
export function orientation(anglesDeg: EulerAngles, order: EulerOrder): Mat3 {
  return eulerToMatrix(anglesToRadians(anglesDeg), order);
}

export interface EulerModel {
  readonly anglesDeg: EulerAngles;
  /** The teapot's pose now (part way through a rotation while stepping). */
  readonly pose: Mat3;
  /** Faint copies at the poses passed on the way. */
  readonly ghosts: readonly Mat3[];
  readonly matrix: Mat3;
  readonly factors: readonly EulerFactor[];
  readonly compareMatrix: Mat3;
  readonly compareFactors: readonly EulerFactor[];
  /** The two orders give different matrices. */
  readonly differs: boolean;
  readonly readings: { fixed: string[]; body: string[] };
  /** The axes in the order they are turned about. */
  readonly sequence: readonly Axis[];
}

export function eulerModel(state: EulerState): EulerModel {
  const anglesDeg = { x: state.x, y: state.y, z: state.z };
  const progress = progressOf(state);
  const completed = Math.min(3, Math.floor(progress + 1e-9));
  const ghosts: Mat3[] = [];
  if (state.trail) for (let k = 1; k < Math.min(progress, 3); k++) ghosts.push(poseAfter(anglesDeg, state.order, k));
  const matrix = orientation(anglesDeg, state.order);
  const compareMatrix = orientation(anglesDeg, state.compare);
  return {
    anglesDeg,
    pose: poseAfter(anglesDeg, state.order, completed, progress - completed),
    ghosts,
    matrix,
    factors: eulerFactors(anglesToRadians(anglesDeg), state.order),
    compareMatrix,
    compareFactors: eulerFactors(anglesToRadians(anglesDeg), state.compare),
    differs: matrix.some((v, i) => Math.abs(v - compareMatrix[i]!) > 1e-9),
    readings: readings(state.order),
    sequence: rotationSequence(state.order),
  };
}
