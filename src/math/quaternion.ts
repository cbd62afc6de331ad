/**
 * Quaternions, as the lecture writes them: q = q_x i + q_y j + q_z k + q_w =
 * (q_v, q_w), components `x, y, z, w` with w last.
 *
 * Values are plain immutable objects. Every function returns a new value and
 * none normalizes behind the caller's back: `quat(1, 2, 3, 4)` keeps its norm
 * √30. A unit quaternion (sin(θ/2)·u, cos(θ/2)) is the rotation by θ radians
 * about the unit axis u; q and −q are the same rotation.
 *
 * Functions marked "assumes valid input" skip all checks so that they stay
 * cheap enough for per-frame use; the others throw a `RangeError` on bad input.
 *
 * @module
 */

import type { Mat3, Mat4 } from './matrix';
import { matrixEntry, requireRotation } from './matrix';
import { requireFinite, requireFiniteQuat, requireFiniteVec3, showVec } from './validate';
import type { Vec3 } from './vector';

/** A quaternion (x, y, z, w) = x i + y j + z k + w. */
export interface Quat {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

export type { Vec3 } from './vector';

/**
 * Above this value of p·q (cos φ) slerp switches to normalized lerp.
 *
 * slerp's φ comes from the stable 2·asin(|p − q|/2), so the lecture's
 * formula is accurate down to tiny φ; the fallback only has to catch φ → 0,
 * where sin φ vanishes. At 1 − 1e-12, φ < 1.5e-6 rad and nlerp's angle differs
 * from slerp's by under 0.02·φ³ < 1e-19 rad: below what a double can show.
 * (three.js switches already at 0.9995, where nlerp is off by ~5e-7 rad.)
 */
export const SLERP_LINEAR_THRESHOLD = 1 - 1e-12;

/** The identity rotation (0, 0, 0, 1). */
export const IDENTITY: Quat = { x: 0, y: 0, z: 0, w: 1 };

/**
 * Makes the quaternion x i + y j + z k + w, storing exactly what it is given.
 * @throws RangeError when a component is NaN or ±Infinity
 */
export function quat(x: number, y: number, z: number, w: number): Quat {
  const q = { x, y, z, w };
  requireFiniteQuat('quat', 'q', q);
  return q;
}

/**
 * The Hamilton product pq, lecture eq. (11.8). As rotations, pq applies q
 * first, then p (r(q v q*)r* = (rq) v (rq)*). Assumes valid input.
 */
export function multiply(p: Quat, q: Quat): Quat {
  return {
    x: p.x * q.w + p.y * q.z - p.z * q.y + p.w * q.x,
    y: -p.x * q.z + p.y * q.w + p.z * q.x + p.w * q.y,
    z: p.x * q.y - p.y * q.x + p.z * q.w + p.w * q.z,
    w: -p.x * q.x - p.y * q.y - p.z * q.z + p.w * q.w,
  };
}

/** The conjugate q* = (−q_v, q_w). (pq)* = q* p*. Assumes valid input. */
export function conjugate(q: Quat): Quat {
  return { x: -q.x, y: -q.y, z: -q.z, w: q.w };
}

/** The magnitude ‖q‖ = √(q_x² + q_y² + q_z² + q_w²). Assumes valid input. */
export function norm(q: Quat): number {
  return Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

/** The 4D dot product p·q = cos φ for unit p, q (the lecture's slerp angle). Assumes valid input. */
export function dot(p: Quat, q: Quat): number {
  return p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w;
}

/** −q: the same rotation as q, on the opposite side of the 4D sphere. Assumes valid input. */
export function negate(q: Quat): Quat {
  return { x: -q.x, y: -q.y, z: -q.z, w: -q.w };
}

/** Scales q by s. */
function scale(q: Quat, s: number): Quat {
  return { x: q.x * s, y: q.y * s, z: q.z * s, w: q.w * s };
}

/** q / d, dividing each component: 1/d overflows for a subnormal d. */
function divide(q: Quat, d: number): Quat {
  return { x: q.x / d, y: q.y / d, z: q.z / d, w: q.w / d };
}

/**
 * The length of v and its unit direction (null for v = 0). Scaling by the
 * largest component first keeps subnormal and huge vectors exact, where
 * v / hypot(v) would come out visibly non-unit.
 */
function direction(v: Vec3): { length: number; unit: Vec3 | null } {
  const m = Math.max(Math.abs(v.x), Math.abs(v.y), Math.abs(v.z));
  if (m === 0) return { length: 0, unit: null };
  const x = v.x / m,
    y = v.y / m,
    z = v.z / m;
  const n = Math.sqrt(x * x + y * y + z * z);
  return { length: m * n, unit: { x: x / n, y: y / n, z: z / n } };
}

/**
 * ‖q‖, scaled so that it neither underflows nor overflows; a RangeError when
 * q is zero or not finite (the divisor of normalize, inverse and log).
 */
function nonZeroNorm(where: string, q: Quat): number {
  requireFiniteQuat(where, 'q', q);
  const m = Math.max(Math.abs(q.x), Math.abs(q.y), Math.abs(q.z), Math.abs(q.w));
  if (m === 0) throw new RangeError(`${where}: the quaternion is zero, which has no direction and no inverse`);
  return m * norm(divide(q, m));
}

/**
 * q / ‖q‖, the unit quaternion in the direction of q.
 * @throws RangeError when q is zero or has a non-finite component
 */
export function normalize(q: Quat): Quat {
  return divide(q, nonZeroNorm('normalize', q));
}

/**
 * The inverse q⁻¹ = q* / ‖q‖², so that q q⁻¹ = q⁻¹ q = 1. Equals q* for a unit q.
 * @throws RangeError when q is zero or has a non-finite component
 */
export function inverse(q: Quat): Quat {
  const n = nonZeroNorm('inverse', q);
  // Two divisions by ‖q‖ rather than one by ‖q‖², which can underflow.
  return divide(divide(conjugate(q), n), n);
}

/**
 * The rotation by `angle` radians about `axis`: (sin(θ/2)·u, cos(θ/2)) with
 * u = axis / |axis| (lecture, "3D rotation through quaternions"). The axis
 * need not be unit; the angle may be any finite number (θ and θ + 4π give the
 * same quaternion, θ + 2π gives −q).
 * @throws RangeError when the axis is zero or anything is not finite
 */
export function fromAxisAngle(axis: Vec3, angle: number): Quat {
  requireFiniteVec3('fromAxisAngle', 'axis', axis);
  requireFinite('fromAxisAngle', 'angle', angle);
  const u = direction(axis).unit;
  if (u === null)
    throw new RangeError(`fromAxisAngle: the axis ${showVec(axis)} has zero length, so it names no direction`);
  const s = Math.sin(angle / 2);
  return { x: u.x * s, y: u.y * s, z: u.z * s, w: Math.cos(angle / 2) };
}

/**
 * The axis and angle of the rotation q: q ∝ (sin(θ/2)·u, cos(θ/2)) with u a
 * unit vector and θ in [0, 2π] (θ > π when q_w < 0; use angleBetween for the
 * shortest angle). Depends only on the direction of q, so q need not be unit.
 * Identity (q_v = 0) gives axis (1, 0, 0) and angle 0 (or 2π for q_w < 0).
 * @throws RangeError when q is zero or not finite
 */
export function toAxisAngle(q: Quat): { axis: Vec3; angle: number } {
  nonZeroNorm('toAxisAngle', q);
  const { length, unit } = direction(q);
  // atan2 stays accurate at both ends, where acos(q_w) and asin(|q_v|) lose digits.
  const angle = 2 * Math.atan2(length, q.w);
  return { axis: unit ?? { x: 1, y: 0, z: 0 }, angle };
}

/**
 * The imaginary part of q (v, 0) q*: v rotated by q. Expanded as
 * (q_w² − |q_v|²) v + 2 (q_v·v) q_v + 2 q_w (q_v × v), which is q v q* for
 * every q (a non-unit q also scales v by ‖q‖²). Assumes valid input.
 */
export function rotateVector(q: Quat, v: Vec3): Vec3 {
  const { x, y, z, w } = q;
  const s = w * w - (x * x + y * y + z * z);
  const d = 2 * (x * v.x + y * v.y + z * v.z);
  const w2 = 2 * w;
  return {
    x: s * v.x + d * x + w2 * (y * v.z - z * v.y),
    y: s * v.y + d * y + w2 * (z * v.x - x * v.z),
    z: s * v.z + d * z + w2 * (x * v.y - y * v.x),
  };
}

/** Options of slerp, nlerp and lerp. */
export interface InterpolationOptions {
  /**
   * true (default): when p·q < 0, interpolate towards −q instead, the same
   * rotation on p's side of the 4D sphere, so the path is the shorter arc.
   * false: go to q as given, the long way round when p·q < 0.
   */
  readonly shortest?: boolean;
}

/** What slerpDetails reports: the result and every quantity of the lecture's proof. */
export interface SlerpDetails {
  /** The interpolated unit quaternion s = l1·p + l2·q' (eq. 11.23). */
  readonly result: Quat;
  /** φ in [0, π]: the angle between p and q' on the 4D unit sphere, cos φ = p·q'. */
  readonly phi: number;
  /** sin(φ(1 − t)) / sin φ (eq. 11.24); 1 − t in the linear fallback. */
  readonly l1: number;
  /** sin(φt) / sin φ (eq. 11.25); t in the linear fallback. */
  readonly l2: number;
  /** true when q' = −q was used (shortest arc and p·q < 0). */
  readonly flipped: boolean;
  /** true when p·q' > SLERP_LINEAR_THRESHOLD and the result is normalized lerp. */
  readonly linearFallback: boolean;
  /**
   * true when q' = −p exactly (only on the long way): every great circle
   * through p and −p is a half-circle, so l1·p + l2·q' cannot describe the arc
   * (sin φ = 0). The result then follows the circle through p and
   * perpendicular(p): cos(πt)·p + sin(πt)·perpendicular(p), and l1, l2 are
   * reported as cos(πt) and sin(πt), the coefficients of p and perpendicular(p).
   */
  readonly antipodal: boolean;
}

/**
 * A deterministic unit quaternion orthogonal to the unit quaternion p on the
 * 4D sphere: k·p = (−p_y, p_x, p_w, −p_z), the rotation p followed by a half
 * turn about z. Used where a great circle through p is needed and nothing else
 * picks one (p and −p). Assumes valid input.
 */
export function perpendicular(p: Quat): Quat {
  return { x: -p.y, y: p.x, z: p.w, w: -p.z };
}

/**
 * The unit quaternion e2 orthogonal to p in the plane of p and q, on q's
 * side: (q − (p·q)p) / |q − (p·q)p|, so that the great circle from p through
 * q is cos θ·p + sin θ·e2. When q = ±p, where no plane is given,
 * perpendicular(p). p is assumed unit, both finite.
 */
export function towards(p: Quat, q: Quat): Quat {
  return orthogonalDirection(p, q) ?? perpendicular(p);
}

/** towards without the fallback: null when q = ±p. */
function orthogonalDirection(p: Quat, q: Quat): Quat | null {
  // q − (p·q)p equals v − (v·p)p for v = q ∓ p; the smaller of the two is exact
  // in floating point when q is near ±p, so the direction keeps its digits.
  const s = dot(p, q) >= 0 ? -1 : 1;
  const vx = q.x + s * p.x,
    vy = q.y + s * p.y,
    vz = q.z + s * p.z,
    vw = q.w + s * p.w;
  const vp = vx * p.x + vy * p.y + vz * p.z + vw * p.w;
  const r = { x: vx - vp * p.x, y: vy - vp * p.y, z: vz - vp * p.z, w: vw - vp * p.w };
  const m = Math.max(Math.abs(r.x), Math.abs(r.y), Math.abs(r.z), Math.abs(r.w));
  if (m === 0) return null;
  const r1 = divide(r, m);
  return scale(r1, 1 / norm(r1));
}

/**
 * Spherical linear interpolation with everything the proof view shows:
 * s = sin(φ(1−t))/sin φ · p + sin(φt)/sin φ · q (eqs. 11.22–11.25).
 *
 * p and q are unit quaternions (assumed, not checked). t may be any real:
 * outside [0, 1] the point keeps moving along the same great circle at the
 * same speed. t = 0 returns p exactly. φ is computed as 2·asin(|p − q'|/2)
 * (or π − 2·asin(|p + q'|/2) past 90°), accurate for every φ, so the result
 * stays smooth as p → q; for p·q' > SLERP_LINEAR_THRESHOLD it falls back to
 * normalized lerp (then l1 = 1 − t, l2 = t). On the long way past φ = 90°
 * the result is computed in the equivalent form cos(tφ)·p + sin(tφ)·e2,
 * which stays unit as q' → −p where l1 and l2 blow up (see `antipodal`).
 */
export function slerpDetails(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): SlerpDetails {
  const c = dot(p, q);
  const flipped = (opts?.shortest ?? true) && c < 0;
  const sign = flipped ? -1 : 1;
  const cosPhi = sign * c;
  const h = halfChord(p, q, sign, cosPhi);
  const phi = arcAngle(h, cosPhi);
  const q1 = flipped ? negate(q) : q;

  if (cosPhi > SLERP_LINEAR_THRESHOLD) {
    const l1 = 1 - t,
      l2 = t;
    const result = t === 0 ? copy(p) : normalize(combine(p, l1, q1, l2));
    return { result, phi, l1, l2, flipped, linearFallback: true, antipodal: false };
  }
  const invSinPhi = 1 / (2 * h * Math.sqrt(1 - h * h));
  const l1 = arcWeight(phi, invSinPhi, 1 - t);
  const l2 = arcWeight(phi, invSinPhi, t);
  if (cosPhi >= 0) {
    const result = t === 0 ? copy(p) : combine(p, l1, q1, l2);
    return { result, phi, l1, l2, flipped, linearFallback: false, antipodal: false };
  }
  // Past 90° (only on the long way) l1 and l2 grow like 1/sin φ and cancel as
  // φ → π; the same point, written as cos(tφ)·p + sin(tφ)·e2, keeps unit length.
  const along = orthogonalDirection(p, q1);
  const antipodal = along === null;
  const c1 = Math.cos(phi * t),
    c2 = Math.sin(phi * t);
  const result = t === 0 ? copy(p) : combine(p, c1, along ?? perpendicular(p), c2);
  if (antipodal) return { result, phi, l1: c1, l2: c2, flipped, linearFallback: false, antipodal };
  return { result, phi, l1, l2, flipped, linearFallback: false, antipodal };
}

/**
 * Below this cos φ (φ above 25.8°), acos(cos φ) and √(1 − cos²φ) lose at most
 * a few units in the last place (the error of acos grows like cos φ / sin φ),
 * so slerp takes that short way; above it, halfChord.
 */
const ACOS_ACCURATE_BELOW = 0.9;

/**
 * sin(φ/2) from |p − q'| = 2 sin(φ/2), or cos(φ/2) from |p + q'| = 2 cos(φ/2)
 * past 90° (q' = sign·q): always the smaller half-chord, at most 1/√2, whose
 * asin keeps every digit of φ near 0 and π, where acos(p·q') loses half of them.
 */
function halfChord(p: Quat, q: Quat, sign: number, cosPhi: number): number {
  const e = cosPhi >= 0 ? -sign : sign;
  const dx = p.x + e * q.x,
    dy = p.y + e * q.y,
    dz = p.z + e * q.z,
    dw = p.w + e * q.w;
  return Math.min(1, Math.sqrt(dx * dx + dy * dy + dz * dz + dw * dw) / 2);
}

/** φ from halfChord. (sin φ = 2h√(1 − h²) either way: a square root is cheaper than a sine.) */
function arcAngle(h: number, cosPhi: number): number {
  return cosPhi >= 0 ? 2 * Math.asin(h) : Math.PI - 2 * Math.asin(h);
}

/** The lecture's slerp weight sin(φs)/sin φ, given 1/sin φ: l1 at s = 1 − t, l2 at s = t (eqs. 11.24, 11.25). */
function arcWeight(phi: number, invSinPhi: number, s: number): number {
  return Math.sin(phi * s) * invSinPhi;
}

function copy(p: Quat): Quat {
  return { x: p.x, y: p.y, z: p.z, w: p.w };
}

/** a·p + b·q. */
function combine(p: Quat, a: number, q: Quat, b: number): Quat {
  return { x: a * p.x + b * q.x, y: a * p.y + b * q.y, z: a * p.z + b * q.z, w: a * p.w + b * q.w };
}

/**
 * Spherical linear interpolation from p (t = 0) to q (t = 1), eq. (11.22):
 * constant angular speed along the great circle through p and q. The result
 * of slerpDetails, without the details; see there for t, the hemisphere rule
 * and the fallback. Assumes unit p, q (not checked).
 */
export function slerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const c = dot(p, q);
  const sign = (opts?.shortest ?? true) && c < 0 ? -1 : 1;
  const cosPhi = sign * c;
  // The common case inline, without building the details (slerp runs per frame);
  // t = 0, the linear fallback and the long way past 90° take the full path.
  if (t === 0 || cosPhi < 0 || cosPhi > SLERP_LINEAR_THRESHOLD) return slerpDetails(p, q, t, opts).result;
  let phi: number, invSinPhi: number;
  if (cosPhi < ACOS_ACCURATE_BELOW) {
    phi = Math.acos(cosPhi);
    invSinPhi = 1 / Math.sqrt(1 - cosPhi * cosPhi);
  } else {
    const h = halfChord(p, q, sign, cosPhi);
    phi = 2 * Math.asin(h);
    invSinPhi = 1 / (2 * h * Math.sqrt(1 - h * h));
  }
  const l1 = arcWeight(phi, invSinPhi, 1 - t);
  const l2 = sign * arcWeight(phi, invSinPhi, t);
  return { x: l1 * p.x + l2 * q.x, y: l1 * p.y + l2 * q.y, z: l1 * p.z + l2 * q.z, w: l1 * p.w + l2 * q.w };
}

/**
 * Linear interpolation (1 − t)·p + t·q' in 4D, not normalized: the chord
 * under slerp's arc (q' = −q when the shortest rule flips, as in slerp).
 * Assumes valid input.
 */
export function lerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const sign = (opts?.shortest ?? true) && dot(p, q) < 0 ? -t : t;
  return combine(p, 1 - t, q, sign);
}

/**
 * Normalized lerp: lerp projected back onto the unit sphere. Same path as
 * slerp, but not at constant speed. Throws only when the chord passes
 * through 0 (p = −q the long way, at t = ½).
 */
export function nlerp(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat {
  const r = nlerpOrNull(p, q, t, opts);
  if (!r) throw new RangeError('nlerp: the chord passes through zero (p = −q, t = ½), which has no direction');
  return r;
}

/**
 * nlerp, or null where the chord passes through 0 (p = −q the long way, at t = ½) and has no direction to
 * normalize: for code that draws every t and leaves that one out, without an exception for control flow.
 */
export function nlerpOrNull(p: Quat, q: Quat, t: number, opts?: InterpolationOptions): Quat | null {
  const r = lerp(p, q, t, opts);
  const n2 = dot(r, r);
  return n2 > 0 ? scale(r, 1 / Math.sqrt(n2)) : null;
}

/**
 * The rotation angle, in [0, π] radians, that takes orientation p to
 * orientation q: 2·acos(|p·q|), computed as 4·asin(|p − q'|/2) with q' = ±q
 * on p's side (twice slerp's φ), which keeps its digits near 0, where the
 * acos form loses half of them. For unit inputs (not checked).
 */
export function angleBetween(p: Quat, q: Quat): number {
  const sign = dot(p, q) < 0 ? -1 : 1;
  return 4 * Math.asin(halfChord(p, q, sign, 1));
}

/**
 * The quaternion exponential. For a pure quaternion (v, 0) = θ/2·u:
 * exp = (sin|v|·v/|v|, cos|v|), the rotation by 2|v| about v. A full
 * quaternion (v, w) gives e^w times that. Inverts log. Input is assumed finite.
 */
export function exp(v: Vec3 | Quat): Quat {
  const theta = Math.hypot(v.x, v.y, v.z);
  // sin(θ)/θ, with its Taylor series where the division would lose digits.
  const sinc = theta < 1e-4 ? 1 - (theta * theta) / 6 : Math.sin(theta) / theta;
  const e = 'w' in v ? Math.exp(v.w) : 1;
  return { x: e * sinc * v.x, y: e * sinc * v.y, z: e * sinc * v.z, w: e * Math.cos(theta) };
}

/**
 * The principal quaternion logarithm: (u·atan2(|q_v|, q_w), ln‖q‖). For a
 * unit q = (sin(θ/2)·u, cos(θ/2)) that is the pure quaternion (θ/2·u, 0),
 * θ in [0, 2π]. For q_v = 0 the vector part is 0 (q > 0) or π·(1, 0, 0) (q < 0).
 * @throws RangeError when q is zero or not finite
 */
export function log(q: Quat): Quat {
  const n = nonZeroNorm('log', q);
  const { length, unit } = direction(q);
  const half = Math.atan2(length, q.w);
  const u = unit ?? { x: 1, y: 0, z: 0 };
  return { x: u.x * half, y: u.y * half, z: u.z * half, w: Math.log(n) };
}

/**
 * q raised to the real power s: exp(s·log q). For a unit q about u by θ this
 * is the rotation about u by s·θ, with θ in [0, 2π] as toAxisAngle gives it
 * (so for q_w < 0 it takes the long way; negate q first for the short one).
 * @throws RangeError when q is zero or anything is not finite
 */
export function pow(q: Quat, s: number): Quat {
  requireFinite('pow', 's', s);
  return exp(scale(log(q), s));
}

/**
 * The lecture's 4×4 rotation matrix of a unit quaternion (the slide "Quaternion
 * and Matrix"), row-major: m[4i + j] is row i, column j, and M·(v, 1) rotates
 * v as q v q* does. Uses the unit form 1 − 2(q_y² + q_z²) etc., so q must be
 * unit (not checked).
 */
export function toMatrix4(q: Quat): Mat4 {
  const { x, y, z, w } = q;
  const x2 = x + x,
    y2 = y + y,
    z2 = z + z;
  const xx = x * x2,
    yy = y * y2,
    zz = z * z2;
  const xy = x * y2,
    xz = x * z2,
    yz = y * z2;
  const wx = w * x2,
    wy = w * y2,
    wz = w * z2;
  return [
    1 - (yy + zz),
    xy - wz,
    xz + wy,
    0,
    xy + wz,
    1 - (xx + zz),
    yz - wx,
    0,
    xz - wy,
    yz + wx,
    1 - (xx + yy),
    0,
    0,
    0,
    0,
    1,
  ];
}

/** The component fromRotationMatrix finds first, as half the square root of its square 4q_c². */
export type RotationMatrixBranch = 'w' | 'x' | 'y' | 'z';

/**
 * Which component the robust matrix → quaternion method finds first, from the
 * square root of its square 4q_c² (which gives 2|q_c|): the largest of 4q_w² = 1 + tr, 4q_x² = 1 + 2m₀₀ − tr, 4q_y² = 1 + 2m₁₁ − tr,
 * 4q_z² = 1 + 2m₂₂ − tr, i.e. the largest of tr, m₀₀, m₁₁, m₂₂ (ties go to
 * the earlier of w, x, y, z). The lecture's trace method is the 'w' branch;
 * it fails near 180°, where q_w → 0 and it divides by it. Input is assumed
 * to be a Mat3 or Mat4 (not checked).
 */
export function rotationMatrixBranch(m: Mat3 | Mat4): RotationMatrixBranch {
  return branchOf(matrixEntry(m, 0, 0), matrixEntry(m, 1, 1), matrixEntry(m, 2, 2));
}

function branchOf(m00: number, m11: number, m22: number): RotationMatrixBranch {
  const tr = m00 + m11 + m22;
  if (tr >= m00 && tr >= m11 && tr >= m22) return 'w';
  if (m00 >= m11 && m00 >= m22) return 'x';
  return m11 >= m22 ? 'y' : 'z';
}

/**
 * The unit quaternion, with q_w ≥ 0, of a rotation matrix (Mat3, or Mat4 with
 * no translation), inverting toMatrix4. The lecture's method: tr + 1 = 4q_w²
 * and m₁₀ − m₀₁ = 4q_w q_z (its m21 − m12), and likewise for q_x, q_y; but
 * built on whichever of q_w, q_x, q_y, q_z is largest (rotationMatrixBranch),
 * so nothing is divided by a small number and 180° rotations come out right.
 * A matrix within ROTATION_TOLERANCE of a rotation is accepted and its
 * quaternion normalized.
 * @throws RangeError when m is not 9 or 16 finite numbers, or not a rotation
 */
export function fromRotationMatrix(m: Mat3 | Mat4): Quat {
  requireRotation('fromRotationMatrix', m);
  const n = m.length === 16 ? 4 : 3;
  const m00 = m[0],
    m01 = m[1],
    m02 = m[2];
  const m10 = m[n],
    m11 = m[n + 1]!,
    m12 = m[n + 2]!;
  const m20 = m[2 * n]!,
    m21 = m[2 * n + 1]!,
    m22 = m[2 * n + 2]!;
  // Each branch forms 4q_c·(q_x, q_y, q_z, q_w) for its component c: e.g. for w,
  // (m21 − m12, m02 − m20, m10 − m01, 1 + tr) = 4q_w·q. Normalizing then gives q
  // with one square root and one division, and makes a nearly-orthonormal typed
  // matrix give a unit quaternion.
  let x: number, y: number, z: number, w: number;
  switch (branchOf(m00, m11, m22)) {
    case 'w':
      w = 1 + m00 + m11 + m22;
      x = m21 - m12;
      y = m02 - m20;
      z = m10 - m01;
      break;
    case 'x':
      x = 1 + m00 - m11 - m22;
      w = m21 - m12;
      y = m01 + m10;
      z = m02 + m20;
      break;
    case 'y':
      y = 1 - m00 + m11 - m22;
      w = m02 - m20;
      x = m01 + m10;
      z = m12 + m21;
      break;
    case 'z':
      z = 1 - m00 - m11 + m22;
      w = m10 - m01;
      x = m02 + m20;
      y = m12 + m21;
      break;
  }
  const k = (w < 0 ? -1 : 1) / Math.sqrt(x * x + y * y + z * z + w * w);
  return { x: x * k, y: y * k, z: z * k, w: w * k };
}

/**
 * M_q of eq. (11.27): the 4×4 matrix with pq = M_q · p, acting on the column
 * (p_x, p_y, p_z, p_w). Row-major Mat4. Assumes valid input.
 */
export function rightMultiplyMatrix(q: Quat): Mat4 {
  const { x, y, z, w } = q;
  return [w, z, -y, x, -z, w, x, y, y, -x, w, z, -x, -y, -z, w];
}

/**
 * N_p of eq. (11.28): the 4×4 matrix with pq = N_p · q, acting on the column
 * (q_x, q_y, q_z, q_w). Row-major Mat4. Assumes valid input.
 */
export function leftMultiplyMatrix(p: Quat): Mat4 {
  const { x, y, z, w } = p;
  return [w, -z, y, x, z, w, -x, y, -y, x, w, z, -x, -y, -z, w];
}
