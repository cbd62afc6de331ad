/**
 * Everything the Euler-interpolation chapter shows, derived in one place from
 * its state (the order, the two key orientations p and q as Euler angles, t,
 * and which methods are shown). Three ways from p to q:
 * - Euler: each angle lerped on its own, θ(t) = (1 − t)θ₀ + tθ₁ (the lecture's
 *   keyframe formula, per axis), then turned into a rotation;
 * - slerp: the keys as unit quaternions, q put on p's side of S³, and slerped;
 * - matrix: the two rotation matrices blended entry by entry, which is no
 *   rotation in between: its determinant falls below 1 and the teapot is
 *   squashed across the axis of the turn from p to q (blendShape); its
 *   "quaternion" is that of its nearest rotation (polar decomposition), or
 *   none where it collapses onto a line and the nearest rotation is no
 *   longer unique.
 * For each, at t: the pose, its quaternion, the angle from slerp's pose, the
 * spout tip; over all of t: the spout tip's path and the angular speed
 * (angleBetween of neighbouring samples over their time). Pure: no DOM, no three.js.
 */
import { lastOf } from '../../app/memo';
import { playParam } from '../../app/play';
import type { KitOf } from '../../app/chapter';
import { EULER_ANGLE_RANGE, enumParam, listParam, numberParam, vec3Param, type StateOf } from '../../app/params';
import {
  EULER_ORDERS,
  anglesToRadians,
  eulerToMatrix,
  eulerToQuat,
  type EulerAngles,
  type EulerOrder,
} from '../../math/euler';
import { angularSpeeds, lerpVec3, sampleQuatTrack, sampleTimes } from '../../math/interpolate';
import { applyMat3, determinantMat3, lerpMat3, mat3FromMat4, nearestRotation, type Mat3 } from '../../math/matrix';
import {
  angleBetween,
  conjugate,
  dot,
  fromRotationMatrix,
  multiply,
  negate,
  slerpDetails,
  toAxisAngle,
  toMatrix4,
  type Quat,
} from '../../math/quaternion';
import { dotVec3, lengthVec3, radToDeg, type Vec3 } from '../../math/vector';
import { niceCeiling } from '../../ui/plot';
import type { EulerInterpolationKey } from './text.en';

/** The three methods, in the order the chapter lists them. */
export const METHODS = ['euler', 'slerp', 'matrix'] as const;
export type Method = (typeof METHODS)[number];

const angleRange = { range: EULER_ANGLE_RANGE, decimals: EULER_ANGLE_RANGE.decimals };

/**
 * Pairs of keys that make the problem plain, as data. Each opens at t = ½.
 * - detour: (0°, 0°, 0°) to (90°, 90°, 90°), which in xyz is one 90° turn about y; the angles take all three
 *   axes on a tour on the way.
 * - wrap: z from 170° to −170°, 20° apart the short way; the lerped angle runs 340° back through 0°.
 * - gimbal: 20° about the body's y across y = 90° (gimbal lock): on the far side the same orientation reads
 *   (180°, 80°, −150°), so two angles jump by 180° and the lerp swings wide.
 * - half: a half turn about y: the lerped matrix collapses onto the y axis at t = ½ (det 0).
 */
export const PRESETS = [
  { id: 'detour', order: 'xyz', from: { x: 0, y: 0, z: 0 }, to: { x: 90, y: 90, z: 90 } },
  { id: 'wrap', order: 'xyz', from: { x: 0, y: 40, z: 170 }, to: { x: 0, y: 40, z: -170 } },
  { id: 'gimbal', order: 'xyz', from: { x: 0, y: 80, z: 30 }, to: { x: 180, y: 80, z: -150 } },
  { id: 'half', order: 'xyz', from: { x: 0, y: 0, z: 0 }, to: { x: 0, y: 180, z: 0 } },
] as const satisfies readonly { id: string; order: EulerOrder; from: EulerAngles; to: EulerAngles }[];
export type PresetId = (typeof PRESETS)[number]['id'];
/** Every preset opens half way, where the methods differ most. */
export const PRESET_T = 0.5;

export const params = [
  enumParam('order', EULER_ORDERS, PRESETS[0].order),
  vec3Param('from', PRESETS[0].from, angleRange),
  vec3Param('to', PRESETS[0].to, angleRange),
  numberParam('t', { default: PRESET_T, min: 0, max: 1, decimals: 4 }),
  listParam('show', METHODS, METHODS),
] as const;
export type EulerInterpolationState = StateOf<typeof params>;
/** Play: t to 1 at the pace of 0 → 1 in 4 seconds, every teapot and spout tip along its path; with reduced motion a press steps t by 0.1. */
export const play = playParam('t', { seconds: 4, reducedStep: 0.1 });
export type EulerInterpolationKit = KitOf<typeof params, EulerInterpolationModel, EulerInterpolationKey>;

/** How many times, both ends included, t is sampled at for the paths and the speed plots (sampleTimes). */
export const SAMPLES = 101;
/** The teapot's size in scene units (TeapotGeometry's `size`). */
export const TEAPOT_SIZE = 0.5;
/**
 * The spout tip of a TeapotGeometry of size 1: its vertex farthest along +x, the way the spout points
 * (a unit test reads it back from three.js).
 */
export const SPOUT_TIP_UNIT: Vec3 = { x: 2.1798, y: 0.5688, z: 0 };
/** The marked point whose path is traced, in the teapot's own coordinates. */
export const SPOUT_TIP: Vec3 = {
  x: SPOUT_TIP_UNIT.x * TEAPOT_SIZE,
  y: SPOUT_TIP_UNIT.y * TEAPOT_SIZE,
  z: SPOUT_TIP_UNIT.z * TEAPOT_SIZE,
};
/**
 * The speed plot's axis stops at this many times the larger of slerp's speed and the Euler lerp's fastest, so
 * that the matrix lerp's spike near a collapse (its speed grows without bound as the keys near 180°) does not
 * flatten the curves it is compared with; what goes beyond is clipped at the top and said in words.
 */
export const SPEED_CLIP = 3;

/** The two keys as every method needs them. */
export interface Keys {
  /** The key Euler angles, degrees, as given. */
  readonly from: EulerAngles;
  readonly to: EulerAngles;
  /** The keys as unit quaternions (eulerToQuat), q as it comes. */
  readonly p: Quat;
  readonly q: Quat;
  /** p·q < 0: slerp (like the pipeline) aligns q to p, taking −q, the same orientation. */
  readonly flipped: boolean;
  /** The q slerp heads for: −q when flipped. */
  readonly qAligned: Quat;
  /** The keys' rotation matrices. */
  readonly rp: Mat3;
  readonly rq: Mat3;
  /** The rotation angle between the keys (angleBetween), radians in [0, π]. */
  readonly theta: number;
  /**
   * The unit axis a of the turn from p to q, R_pᵀR_q, in the teapot's own axes as it stands at p (the axis of
   * p*·q, on the side where that turn is θ); null when the keys are one orientation.
   */
  readonly axis: Vec3 | null;
}

export function keysOf(order: EulerOrder, from: EulerAngles, to: EulerAngles): Keys {
  const p = eulerToQuat(anglesToRadians(from), order);
  const q = eulerToQuat(anglesToRadians(to), order);
  const flipped = dot(p, q) < 0;
  const theta = angleBetween(p, q);
  const turn = multiply(conjugate(p), flipped ? negate(q) : q);
  return {
    from,
    to,
    p,
    q,
    flipped,
    qAligned: flipped ? negate(q) : q,
    rp: eulerToMatrix(anglesToRadians(from), order),
    rq: eulerToMatrix(anglesToRadians(to), order),
    theta,
    axis: theta > 0 ? toAxisAngle(turn).axis : null,
  };
}

/** One method's teapot at one t. */
export interface Pose {
  /** What turns the teapot: a rotation for Euler and slerp; for the matrix method the blend itself. */
  readonly matrix: Mat3;
  /** The orientation as a unit quaternion; for the matrix method its nearest rotation's (w ≥ 0), null where it collapsed. */
  readonly quat: Quat | null;
  /** The spout tip, where `matrix` takes it. */
  readonly tip: Vec3;
}

export interface EulerPose extends Pose {
  readonly quat: Quat;
  /** The lerped angles, degrees. */
  readonly angles: EulerAngles;
}

/**
 * The Euler angles lerped per axis, then turned into a rotation in `order`. The keys are lerped as given — as
 * sampleQuatTrack's own note advises for keys authored as angles: reading each key back from its quaternion
 * (its 'euler-lerp') would first replace typed angles such as y = 180° by another triple of the same orientation.
 */
export function eulerPose(keys: Keys, order: EulerOrder, t: number): EulerPose {
  const anglesDeg = lerpVec3(keys.from, keys.to, t);
  const radians = anglesToRadians(anglesDeg);
  const matrix = eulerToMatrix(radians, order);
  return { angles: anglesDeg, matrix, quat: eulerToQuat(radians, order), tip: applyMat3(matrix, SPOUT_TIP) };
}

export interface SlerpPose extends Pose {
  readonly quat: Quat;
  /** The lecture's slerp coefficients: φ with cos φ = p·q (q aligned), l₁ = sin(φ(1 − t))/sin φ, l₂ = sin(φt)/sin φ. */
  readonly phi: number;
  readonly l1: number;
  readonly l2: number;
}

/** slerp of the key quaternions, q aligned to p (sampleQuatTrack aligns each key to the one before). */
export function slerpPose(keys: Keys, t: number): SlerpPose {
  const quat = sampleQuatTrack({ times: [0, 1], values: [keys.p, keys.q], interpolation: 'slerp' }, t);
  const { phi, l1, l2 } = slerpDetails(keys.p, keys.qAligned, t);
  const matrix = mat3FromMat4(toMatrix4(quat));
  return { quat, matrix, tip: applyMat3(matrix, SPOUT_TIP), phi, l1, l2 };
}

export interface MatrixPose extends Pose {
  /**
   * det M(t) = 1 − 2t(1 − t)(1 − cos θ) for keys θ apart: R_pᵀR_q turns by θ about some u, and the blend
   * R_p((1 − t)I + tR_pᵀR_q) keeps u and scales the plane across it by |(1 − t) + te^{iθ}|. So 1 at the keys,
   * cos²(θ/2) at t = ½, and 0 there for keys 180° apart (the blend collapses onto u).
   */
  readonly det: number;
  /** The nearest rotation (polar decomposition), null where the blend collapsed. */
  readonly nearest: Mat3 | null;
  /** How far the blend is from that rotation, ‖R − M‖ (Frobenius). */
  readonly correction: number | null;
}

/** The element-wise blend (1 − t)R_p + tR_q, and the rotation nearest to it. */
export function matrixPose(keys: Keys, t: number): MatrixPose {
  const matrix = lerpMat3(keys.rp, keys.rq, t);
  const nearest = nearestRotation(matrix);
  return {
    matrix,
    det: determinantMat3(matrix),
    nearest: nearest?.rotation ?? null,
    correction: nearest?.correction ?? null,
    quat: nearest ? fromRotationMatrix(nearest.rotation) : null,
    tip: applyMat3(matrix, SPOUT_TIP),
  };
}

/** Below this, a component of the turn's unit axis counts as 0: the axis is a coordinate axis. */
export const COORDINATE_AXIS_TOLERANCE = 1e-9;
/** Above this, 1 − det M counts as 0: the blend is a rotation (t at a key, or the keys one orientation). */
const ROTATION_DEFECT = 1e-12;

const AXIS_NAMES = ['x', 'y', 'z'] as const;
export type AxisName = (typeof AXIS_NAMES)[number];

/**
 * How the blend M = (1 − t)R_p + tR_q = R_p((1 − t)I + t·R_pᵀR_q) deforms the teapot. R_pᵀR_q turns by θ
 * about a unit axis a (in the teapot's own axes at p), and MᵀM = c·I + (1 − c)·aaᵀ with
 * c = 1 − 2t(1 − t)(1 − cos θ) = det M. So M keeps lengths along a, shrinks every length across a by √c, and its
 * columns (where M takes the teapot's own x, y and z axes) stay perpendicular exactly when a is a coordinate
 * axis: the off-diagonal entries of MᵀM are (1 − c)·a_i·a_j.
 * - 'rotation': c = 1 (t at a key, or the keys one orientation): M is a rotation.
 * - 'perpendicular': a is the coordinate axis `axis`; the columns are perpendicular, two of them shorter.
 * - 'oblique': a is no coordinate axis; the columns are not perpendicular either.
 * - 'collapsed': c = 0 (keys half a turn apart, at t = ½): M = R_p·aaᵀ has collapsed onto the line through
 *   R_p·a, and every R_p·R(a, φ) is equally near it (‖R − M‖ = √2), so its nearest rotation is not unique.
 *   Below SINGULAR_DETERMINANT (nearestRotation gives null) the blend is taken as collapsed.
 */
export type BlendShape =
  | { readonly kind: 'rotation' }
  | { readonly kind: 'collapsed' }
  | (BlendDeformation & { readonly kind: 'perpendicular'; readonly axis: AxisName })
  | (BlendDeformation & {
      readonly kind: 'oblique';
      readonly axis: Vec3;
      /** The two columns furthest from perpendicular, as the teapot axes they are the images of. */
      readonly pair: readonly [AxisName, AxisName];
      /** The angle between those two columns, radians. */
      readonly pairAngle: number;
    });

interface BlendDeformation {
  /** √c = √det M: the factor lengths across the axis are scaled by. */
  readonly shrink: number;
  /** The lengths of M's three columns, the images of the teapot's own x, y and z axes. */
  readonly columnLengths: readonly [number, number, number];
}

/** The columns of a Mat3 (row-major), as vectors. */
const columnsOf = (m: Mat3): [Vec3, Vec3, Vec3] =>
  [0, 1, 2].map((j) => ({ x: m[j]!, y: m[3 + j]!, z: m[6 + j]! })) as [Vec3, Vec3, Vec3];
const PAIRS = [
  [0, 1],
  [0, 2],
  [1, 2],
] as const;

/** The shape of the blend `pose` of `keys` (see BlendShape). */
export function blendShape(keys: Keys, pose: MatrixPose): BlendShape {
  if (pose.nearest === null) return { kind: 'collapsed' };
  if (keys.axis === null || 1 - pose.det < ROTATION_DEFECT) return { kind: 'rotation' };
  const columns = columnsOf(pose.matrix);
  const lengths = columns.map((c) => lengthVec3(c)) as [number, number, number];
  const deformation = { shrink: Math.sqrt(pose.det), columnLengths: lengths };
  const components = [keys.axis.x, keys.axis.y, keys.axis.z];
  const along = components.map((v) => Math.abs(v) > COORDINATE_AXIS_TOLERANCE);
  if (along.filter(Boolean).length === 1)
    return { kind: 'perpendicular', axis: AXIS_NAMES[along.indexOf(true)]!, ...deformation };
  const cosines = PAIRS.map(([i, j]) => dotVec3(columns[i], columns[j]) / (lengths[i] * lengths[j]));
  const worst = cosines.reduce((best, c, k) => (Math.abs(c) > Math.abs(cosines[best]!) ? k : best), 0);
  const [i, j] = PAIRS[worst]!;
  return {
    kind: 'oblique',
    axis: keys.axis,
    pair: [AXIS_NAMES[i], AXIS_NAMES[j]],
    pairAngle: Math.acos(Math.max(-1, Math.min(1, cosines[worst]!))),
    ...deformation,
  };
}

/** One method over all of t. */
export interface MethodTrack {
  /** The orientation at each sample time (null where the matrix blend collapsed). */
  readonly quats: readonly (Quat | null)[];
  /** The spout tip at each sample time. */
  readonly tips: readonly Vec3[];
  /** Angular speed on each interval between samples, radians per unit of t (null beside a collapse). */
  readonly speeds: readonly (number | null)[];
  /** The angle from slerp's pose at each sample time, radians (null where there is no orientation). */
  readonly offSlerp: readonly (number | null)[];
}

export interface Tracks {
  readonly times: readonly number[];
  /** The middle of each interval, where its speed is plotted. */
  readonly midTimes: readonly number[];
  readonly euler: MethodTrack;
  readonly slerp: MethodTrack;
  readonly matrix: MethodTrack;
  /** det M at each sample time. */
  readonly dets: readonly number[];
}

/** angularSpeeds on each interval whose two ends have an orientation; null on the others. */
export function speedsWithGaps(quats: readonly (Quat | null)[], times: readonly number[]): (number | null)[] {
  const speeds: (number | null)[] = [];
  for (let i = 0; i + 1 < quats.length; i++) {
    const a = quats[i],
      b = quats[i + 1];
    speeds.push(a && b ? angularSpeeds([a, b], [times[i]!, times[i + 1]!])[0]! : null);
  }
  return speeds;
}

export function tracksOf(keys: Keys, order: EulerOrder): Tracks {
  const times = sampleTimes(SAMPLES);
  const poses = {
    euler: times.map((t) => eulerPose(keys, order, t)),
    slerp: times.map((t) => slerpPose(keys, t)),
    matrix: times.map((t) => matrixPose(keys, t)),
  };
  const track = (list: readonly Pose[]): MethodTrack => {
    const quats = list.map((pose) => pose.quat);
    return {
      quats,
      tips: list.map((pose) => pose.tip),
      speeds: speedsWithGaps(quats, times),
      offSlerp: quats.map((quat, i) => (quat ? angleBetween(quat, poses.slerp[i]!.quat) : null)),
    };
  };
  return {
    times,
    midTimes: times.slice(1).map((t, i) => (t + times[i]!) / 2),
    euler: track(poses.euler),
    slerp: track(poses.slerp),
    matrix: track(poses.matrix),
    dets: poses.matrix.map((pose) => pose.det),
  };
}

/** The speed at t is measured over [t − h, t + h] (within [0, 1]): short enough to be the speed at t, not across a jump. */
const SPEED_HALF_STEP = 1e-4;

/**
 * The angular speed at t, radians per unit of t: angleBetween of the orientations a step either side of t over
 * that step (the plot's measure, on a finer step); null where there is no orientation at t or beside it.
 */
export function speedAt(orientation: (t: number) => Quat | null, t: number): number | null {
  const a = Math.max(0, t - SPEED_HALF_STEP),
    b = Math.min(1, t + SPEED_HALF_STEP);
  const qa = orientation(a),
    qt = orientation(t),
    qb = orientation(b);
  return qa && qt && qb ? angularSpeeds([qa, qb], [a, b])[0]! : null;
}

/** A method at t, with what is read off it. */
export interface MethodAt<P extends Pose> {
  readonly pose: P;
  /** The angle from slerp's pose, radians (null: no orientation). */
  readonly offSlerp: number | null;
  /** Angular speed at t, radians per unit of t. */
  readonly speed: number | null;
}

export interface EulerInterpolationModel {
  readonly keys: Keys;
  readonly tracks: Tracks;
  readonly euler: MethodAt<EulerPose>;
  readonly slerp: MethodAt<SlerpPose>;
  readonly matrix: MethodAt<MatrixPose>;
  /** How the blend at t deforms the teapot. */
  readonly shape: BlendShape;
  readonly shown: Readonly<Record<Method, boolean>>;
  /** The top of the speed plot, a round number of degrees per unit of t, and whether some shown curve goes beyond it. */
  readonly speedTopDeg: number;
  readonly speedClipped: boolean;
  /** The fastest the shown matrix lerp turns (radians per unit of t; null when it is not shown or has no speed). */
  readonly matrixTopSpeed: number | null;
  /** The preset the state is, if it is one. */
  readonly preset: PresetId | null;
}

const keysAndTracksOf = lastOf((order: EulerOrder, from: EulerAngles, to: EulerAngles) => {
  const keys = keysOf(order, from, to);
  return { keys, tracks: tracksOf(keys, order) };
});

const finite = (values: readonly (number | null)[]) =>
  values.filter((v): v is number => v !== null && Number.isFinite(v));
const maxOf = (values: readonly number[]) => values.reduce((a, b) => Math.max(a, b), 0);
const sameAngles = (a: EulerAngles, b: EulerAngles) => a.x === b.x && a.y === b.y && a.z === b.z;

export function presetOf(state: Pick<EulerInterpolationState, 'order' | 'from' | 'to'>): PresetId | null {
  return (
    PRESETS.find((p) => p.order === state.order && sameAngles(p.from, state.from) && sameAngles(p.to, state.to))?.id ??
    null
  );
}

export function eulerInterpolationModel(state: EulerInterpolationState): EulerInterpolationModel {
  const { keys, tracks } = keysAndTracksOf(state.order, state.from, state.to);
  const { t, order } = state;
  const shown = {
    euler: state.show.includes('euler'),
    slerp: state.show.includes('slerp'),
    matrix: state.show.includes('matrix'),
  };
  const euler = eulerPose(keys, order, t);
  const slerp = slerpPose(keys, t);
  const matrix = matrixPose(keys, t);
  const off = (quat: Quat | null) => (quat ? angleBetween(quat, slerp.quat) : null);

  const eulerMax = maxOf(finite(tracks.euler.speeds));
  const matrixSpeeds = finite(tracks.matrix.speeds);
  const shownMax = maxOf(METHODS.filter((m) => shown[m]).flatMap((m) => finite(tracks[m].speeds)));
  const clip = SPEED_CLIP * Math.max(keys.theta, shown.euler ? eulerMax : 0);
  const speedTopDeg = niceCeiling(radToDeg(Math.min(shownMax, clip)));
  return {
    keys,
    tracks,
    euler: { pose: euler, offSlerp: off(euler.quat), speed: speedAt((u) => eulerPose(keys, order, u).quat, t) },
    slerp: { pose: slerp, offSlerp: 0, speed: speedAt((u) => slerpPose(keys, u).quat, t) },
    matrix: { pose: matrix, offSlerp: off(matrix.quat), speed: speedAt((u) => matrixPose(keys, u).quat, t) },
    shape: blendShape(keys, matrix),
    shown,
    speedTopDeg,
    speedClipped: radToDeg(shownMax) > speedTopDeg * (1 + 1e-9),
    matrixTopSpeed: shown.matrix && matrixSpeeds.length ? maxOf(matrixSpeeds) : null,
    preset: presetOf(state),
  };
}
