/**
 * Everything the gimbal-lock chapter shows, derived in one place from its
 * state: which ring is which for the order, whether the rig is in (or near)
 * gimbal lock, the collapsed matrix that depends on one combination of the
 * outer angles, the lost axis (the outer and inner ring axes, now one line),
 * the blocked axis no ring can turn about and the jump in Euler angles a small
 * turn about it would take, and the quaternion path (slerp) that crosses the pose
 * smoothly while the Euler angles read back from it swing or jump. The parts have
 * their files (rig, collapsed, rings, quatPath, re-exported here).
 *
 * Angles here are in degrees, as in the URL and the UI; the math module works
 * in radians. Names: α is always the angle about x, β about y, γ about z (the
 * lecture's XYZ case, R = Rx(α)·Ry(β)·Rz(γ)); in another order the middle
 * factor's angle is the one that locks (in YXZ that is α, about x).
 */
import type { KitOf } from '../../app/chapter';
import { EULER_ANGLE_RANGE, enumParam, numberParam, type StateOf } from '../../app/params';
import {
  EULER_ORDERS,
  anglesToRadians,
  eulerFactors,
  factorAxes,
  lockInfo,
  type Axis,
  type EulerAngles,
  type EulerFactor,
  type EulerOrder,
  type LockCombination,
} from '../../math/euler';
import { type Mat3 } from '../../math/matrix';
import { type Quat } from '../../math/quaternion';
import { degToRad, type Vec3 } from '../../math/vector';
import type { GimbalKey } from './text.en';
import { rigOrder, ringAngles, type LockStatus, lockStatus } from './rig';
import { type CollapsedForm, collapsedForm } from './collapsed';
import { orientation, orientationQuat, type RingAxes, ringAxes, type Jump, jumpForTurn } from './rings';
import {
  type SlerpPath,
  slerpPath,
  pathAt,
  readBack,
  type PathSample,
  samplePath,
  largestStep,
  innerAxisOf,
} from './quatPath';
export * from './rig';
export * from './collapsed';
export * from './rings';
export * from './quatPath';
export type { Axis, LockCombination };

/** Who drives the rig: the Euler angles (sliders), or the quaternion along the slerp at `t`. */
export const DRIVES = ['euler', 'quat'] as const;

export const params = [
  enumParam('order', EULER_ORDERS, 'XYZ'),
  numberParam('x', { default: 30, ...EULER_ANGLE_RANGE }),
  numberParam('y', { default: 45, ...EULER_ANGLE_RANGE }),
  numberParam('z', { default: 20, ...EULER_ANGLE_RANGE }),
  enumParam('drive', DRIVES, 'euler'),
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
] as const;
export type GimbalState = StateOf<typeof params>;
/**
 * What the pose shown is derived from: the angles, or the quaternion at t on the slerp path when it drives (the
 * order, drive and t with them). A draw that shows the pose, or anything derived from it, reads these.
 */
export const POSE_KEYS = ['order', 'x', 'y', 'z', 'drive', 't'] as const;
export type GimbalKit = KitOf<typeof params, GimbalModel, GimbalKey>;

/** Samples of the path in the chart (every 0.5° of the quaternion's turn). */
export const CHART_SAMPLES = 181;

/** How far the "Turn α / Turn γ" buttons turn one outer ring (degrees). */
export const TURN_DEGREES = 30;

/** What survives in lock for the sign of the middle angle (DESIGN: sum at +90° for XYZ, YZX, ZXY). */
export const lockCombination = (order: EulerOrder, sign: 1 | -1): LockCombination =>
  sign === 1 ? lockInfo(order).atPlus90 : lockInfo(order).atMinus90;

/** Everything the chapter shows, from its state (see gimbalModel). */
export interface GimbalModel {
  /** The sliders' angles (degrees); the slerp's pose at t = 0.5 when the quaternion drives. */
  readonly anglesDeg: EulerAngles;
  /** The angles the rig shows, degrees: the sliders', or those read back from the quaternion when it drives. */
  readonly shown: EulerAngles;
  /** The factor axes, outermost ring first: left, middle (the one that locks), right. */
  readonly axes: readonly [Axis, Axis, Axis];
  /** The order the rig is built as (a lowercase order as its uppercase twin). */
  readonly rigOrder: EulerOrder;
  /** The ring angles the rig shows, radians, outermost first. */
  readonly rings: readonly [number, number, number];
  /** The pose shown: the quaternion along the slerp, or the one of the angles. */
  readonly quat: Quat;
  readonly matrix: Mat3;
  /** The factors of the matrix shown, left to right, for its TeX. */
  readonly factors: readonly EulerFactor[];
  readonly status: LockStatus;
  /** What survives of the outer angles at the sign the middle angle has now. */
  readonly combination: LockCombination;
  /** The collapsed matrix, in lock; else null. */
  readonly form: CollapsedForm | null;
  readonly ringAxes: RingAxes;
  /** What a small turn about the blocked axis costs the rig, in lock; else null. */
  readonly jump: Jump | null;
  /** The inner ring's turn (degrees) that, in lock, moves the teapot as TURN_DEGREES of the outer ring does. */
  readonly innerTurn: number;
  readonly path: SlerpPath;
  /** The path sampled for the chart (CHART_SAMPLES). */
  readonly samples: readonly PathSample[];
  /** The inner ring's axis along the path (unit vectors), for the trace in the quaternion view. */
  readonly trace: readonly Vec3[];
  readonly largestStep: { readonly euler: number; readonly quaternion: number };
  /** The Euler angles read back from the pose shown (quatToEuler). */
  readonly readBack: { readonly anglesDeg: EulerAngles; readonly gimbalLock: boolean };
}

interface PathParts {
  readonly key: string;
  readonly path: SlerpPath;
  readonly samples: readonly PathSample[];
  readonly trace: readonly Vec3[];
  readonly largestStep: { readonly euler: number; readonly quaternion: number };
}
// The path depends on the angles and the order only: kept while the slerp plays (only t changes).
let lastPath: PathParts | null = null;
function pathParts(angles: EulerAngles, order: EulerOrder): PathParts {
  const key = `${order} ${angles.x} ${angles.y} ${angles.z}`;
  if (lastPath?.key !== key) {
    const path = slerpPath(angles, order);
    const samples = samplePath(path, order, CHART_SAMPLES);
    lastPath = {
      key,
      path,
      samples,
      trace: samples.map((s) => innerAxisOf(s.q, order)),
      largestStep: largestStep(samples, order),
    };
  }
  return lastPath;
}

/** Every number the chapter shows, derived from its state in one place. */
export function gimbalModel(state: GimbalState): GimbalModel {
  const { order } = state;
  const anglesDeg = { x: state.x, y: state.y, z: state.z };
  const { path, samples, trace, largestStep: steps } = pathParts(anglesDeg, order);
  const quat = state.drive === 'quat' ? pathAt(path, state.t) : orientationQuat(anglesDeg, order);
  const back = readBack(quat, order);
  const shown = state.drive === 'quat' ? back.anglesDeg : anglesDeg;
  const status = lockStatus(shown, order);
  const combination = lockCombination(order, status.sign);
  return {
    anglesDeg,
    shown,
    axes: factorAxes(order),
    rigOrder: rigOrder(order),
    rings: ringAngles(shown, order).map(degToRad) as [number, number, number],
    quat,
    matrix: orientation(shown, order),
    factors: eulerFactors(anglesToRadians(shown), order),
    status,
    combination,
    form: collapsedForm(shown, order),
    ringAxes: ringAxes(shown, order),
    jump: status.state === 'locked' ? jumpForTurn(shown, order) : null,
    innerTurn: combination === 'sum' ? TURN_DEGREES : -TURN_DEGREES,
    path,
    samples,
    trace,
    largestStep: steps,
    readBack: back,
  };
}

/** What `data-state` carries beside the state, for the tests (the runtime rounds it to the 4 decimals shown). */
export function publish(model: GimbalModel): Record<string, unknown> {
  const { form, jump } = model;
  return {
    shown: model.shown,
    lock: model.status.state,
    middle: model.axes[1],
    matrix: model.matrix,
    collapsed: form
      ? { combination: form.combination, sign: form.sign, degrees: form.degrees, matrix: form.matrix }
      : null,
    quat: model.quat,
    readBack: model.readBack.anglesDeg,
    jump: jump ? { after: jump.after, change: jump.change, leastOuterChange: jump.leastOuterChange } : null,
    largestStep: model.largestStep,
  };
}
