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
import type { KitOf } from '../../app/chapter';
import { EULER_ANGLE_RANGE, enumParam, numberParam, type StateOf } from '../../app/params';
import {
  EULER_ORDERS,
  GIMBAL_LOCK_THRESHOLD,
  anglesToDegrees,
  anglesToRadians,
  collapsedAngle,
  eulerFactors,
  eulerToMatrix,
  eulerToQuat,
  factorAxes,
  isExtrinsic,
  lockInfo,
  quatToEuler,
  twinOrder,
  type Axis,
  type EulerAngles,
  type EulerFactor,
  type EulerOrder,
  type LockCombination,
} from '../../math/euler';
import { applyMat3, multiplyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../math/matrix';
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
import { roundShown } from '../../ui/format';
import type { GimbalKey } from './text.en';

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
export type GimbalKit = KitOf<typeof params, GimbalModel, GimbalKey>;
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
  const phi = collapsedAngle(anglesToRadians(anglesDeg), order);
  if (phi === null) return null;
  const info = lockInfo(order);
  const sign: 1 | -1 = Math.sin(degToRad(anglesDeg[info.middle])) < 0 ? -1 : 1;
  const [left, right] = info.outer;
  // The combination in degrees straight from the state, so "30° + 20° = 50°" is exact.
  const combination = sign === 1 ? info.atPlus90 : info.atMinus90;
  const degrees = combination === 'sum' ? anglesDeg[left] + anglesDeg[right] : anglesDeg[left] - anglesDeg[right];
  const symbolic = symbolicCollapsed(order, sign);
  return {
    sign,
    combination,
    left,
    right,
    middle: info.middle,
    degrees,
    sin: Math.sin(phi),
    cos: Math.cos(phi),
    symbolic,
    matrix: collapsedMatrix(phi, order, sign),
  };
}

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
export function readBack(q: Quat, order: EulerOrder): { angles: EulerAngles; gimbalLock: boolean } {
  const r = quatToEuler(q, order);
  return { angles: anglesToDegrees(r.angles), gimbalLock: r.gimbalLock };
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
): { q: Quat; angles: EulerAngles } | null {
  if (!(lengthVec3(axis) > 1e-12) || !(Math.abs(angle) > 1e-12)) return null;
  const turned = normalize(multiply(fromAxisAngle(axis, angle), q));
  const a = readBack(turned, order).angles;
  return { q: turned, angles: { x: round2(a.x), y: round2(a.y), z: round2(a.z) } };
}

/** The world direction of the inner ring's axis for a pose q (its body axis), for the trace in the quaternion view. */
export function innerAxisOf(q: Quat, order: EulerOrder): Vec3 {
  return rotateVector(q, UNIT[factorAxes(order)[2]]);
}

/** The unit vector of an axis. */
export const unit = (axis: Axis): Vec3 => UNIT[axis];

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
  readonly angles: EulerAngles;
  /** The angles the rig shows: the sliders', or those read back from the quaternion when it drives. */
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
  readonly readBack: { readonly angles: EulerAngles; readonly gimbalLock: boolean };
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
  const angles = { x: state.x, y: state.y, z: state.z };
  const { path, samples, trace, largestStep: steps } = pathParts(angles, order);
  const quat = state.drive === 'quat' ? pathAt(path, state.t) : orientationQuat(angles, order);
  const back = readBack(quat, order);
  const shown = state.drive === 'quat' ? back.angles : angles;
  const status = lockStatus(shown, order);
  const combination = lockCombination(order, status.sign);
  return {
    angles,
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
    readBack: model.readBack.angles,
    jump: jump ? { after: jump.after, change: jump.change, leastOuterChange: jump.leastOuterChange } : null,
    largestStep: model.largestStep,
  };
}
