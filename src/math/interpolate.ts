/**
 * Keyframe interpolation (the lecture's "Keyframe Animation" slides): linear
 * p(t) = (1 − t)p₀ + t p₁ and θ(t) = (1 − t)θ₀ + tθ₁, a higher-order
 * (Catmull–Rom) curve through the keys, and for orientations slerp, nlerp,
 * Shoemake's squad and — to show why it is a bad idea — lerp of Euler angles.
 *
 * A track is keys at strictly increasing times; sampling it at any time gives
 * the interpolated value, and before the first or after the last key the end
 * value is held.
 *
 * @module
 */

import type { EulerOrder } from './euler';
import { eulerToQuat, quatToEuler } from './euler';
import type { Quat } from './quaternion';
import type { Vec3 } from './vector';
import { angleBetween, conjugate, dot, exp, log, multiply, negate, nlerp, slerp } from './quaternion';
import { requireFinite, requireFiniteQuat, requireFiniteVec3 } from './validate';

/** (1 − t)·a + t·b: a at t = 0, b at t = 1, exactly. Assumes finite input. */
export function lerpScalar(a: number, b: number, t: number): number {
  return (1 - t) * a + t * b;
}

/** (1 − t)·a + t·b componentwise. Assumes finite input. */
export function lerpVec3(a: Vec3, b: Vec3, t: number): Vec3 {
  return { x: lerpScalar(a.x, b.x, t), y: lerpScalar(a.y, b.y, t), z: lerpScalar(a.z, b.z, t) };
}

/** The cubic Hermite basis at u: the weights of p0, m0, p1, m1. */
function hermiteBasis(u: number): [number, number, number, number] {
  const u2 = u * u,
    u3 = u2 * u;
  return [2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2];
}

/**
 * The cubic Hermite curve from p0 (u = 0) to p1 (u = 1) with end tangents m0,
 * m1 (dp/du, i.e. already multiplied by the key interval). Assumes finite input.
 */
export function hermite(p0: number, m0: number, p1: number, m1: number, u: number): number {
  const [h00, h10, h01, h11] = hermiteBasis(u);
  return h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
}

/** Interpolation modes for numbers and vectors. */
export type ScalarInterpolation = 'step' | 'linear' | 'cubic';
/** Interpolation modes for orientations; 'euler-lerp' needs the track's `order`. */
export type QuatInterpolation = 'slerp' | 'nlerp' | 'squad' | 'euler-lerp';

/** Keys at strictly increasing times (any unit, e.g. seconds), one value per time. */
export interface Track<T, I extends string> {
  readonly times: readonly number[];
  readonly values: readonly T[];
  readonly interpolation: I;
}
/** A track of numbers (e.g. an angle θ(t) in radians). */
export type ScalarTrack = Track<number, ScalarInterpolation>;
/** A track of vectors (e.g. a position p(t)). */
export type Vec3Track = Track<Vec3, ScalarInterpolation>;
/** Unit quaternion keys. `order` is required for 'euler-lerp' and ignored otherwise. */
export interface QuatTrack extends Track<Quat, QuatInterpolation> {
  readonly order?: EulerOrder;
}

/** Checks a track's keys: a RangeError unless times are finite and strictly increasing, one value each. */
function requireKeys(where: string, times: readonly number[], count: number): void {
  if (times.length === 0) throw new RangeError(`${where}: a track needs at least one key`);
  if (times.length !== count) throw new RangeError(`${where}: ${times.length} times but ${count} values`);
  for (let i = 0; i < times.length; i++) {
    requireFinite(where, 'times', times[i]!, i);
    if (i > 0 && !(times[i]! > times[i - 1]!)) {
      throw new RangeError(
        `${where}: times must be strictly increasing, but times[${i}] = ${times[i]} follows ${times[i - 1]}`,
      );
    }
  }
}

/**
 * Where `time` falls among the keys: segment k (between key k and k + 1) and
 * the fraction u in [0, 1) along it; or a held end, given as the key index with u = 0.
 */
function locate(times: readonly number[], time: number): { k: number; u: number } {
  const n = times.length;
  if (!(time > times[0]!)) return { k: 0, u: 0 };
  if (time >= times[n - 1]!) return { k: n - 1, u: 0 };
  let lo = 0,
    hi = n - 1; // times[lo] < time < times[hi] … up to equality at lo
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid]! <= time) lo = mid;
    else hi = mid;
  }
  return { k: lo, u: (time - times[lo]!) / (times[lo + 1]! - times[lo]!) };
}

/**
 * The Catmull–Rom weights of the keys around segment k at fraction u, for
 * non-uniform times: the curve is Hermite with tangents (per unit time)
 * m_i = (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}), one-sided
 * (p_1 − p_0)/(t_1 − t_0) and (p_n − p_{n−1})/(t_n − t_{n−1}) at the ends,
 * each multiplied by the segment's interval h = t_{k+1} − t_k. Returns
 * [index, weight] pairs whose weighted sum of values is the sample.
 */
function catmullRomWeights(times: readonly number[], k: number, u: number): [number, number][] {
  const h = times[k + 1]! - times[k]!;
  const [h00, h10, h01, h11] = hermiteBasis(u);
  // The neighbours the two tangents are taken from (the key itself at an end: one-sided).
  const before = Math.max(k - 1, 0),
    after = Math.min(k + 2, times.length - 1);
  const c0 = (h10 * h) / (times[k + 1]! - times[before]!);
  const c1 = (h11 * h) / (times[after]! - times[k]!);
  // An index may appear twice: the weighted sum is linear, so that is fine.
  return [
    [k, h00],
    [k + 1, h01],
    [k + 1, c0],
    [before, -c0],
    [after, c1],
    [k, -c1],
  ];
}

/**
 * The non-uniform Catmull–Rom spline through (times[i], values[i]) at `time`:
 * passes through every key, with tangents from the neighbouring keys scaled
 * by the time intervals (see catmullRomWeights), one-sided at the ends; holds
 * the end values outside the keys.
 * @throws RangeError when the keys are not valid (see sampleScalarTrack)
 */
export function catmullRom(times: readonly number[], values: readonly number[], time: number): number {
  return sampleScalarTrack({ times, values, interpolation: 'cubic' }, time);
}

/** The weighted sum Σ w·values[i] for scalars and vectors alike. */
function weightedSum<T>(
  values: readonly T[],
  weights: readonly [number, number][],
  add: (acc: T | null, v: T, w: number) => T,
): T {
  let acc: T | null = null;
  for (const [i, w] of weights) acc = add(acc, values[i]!, w);
  return acc!;
}

const SCALAR_MODES: readonly string[] = ['step', 'linear', 'cubic'] satisfies readonly ScalarInterpolation[];
const QUAT_MODES: readonly string[] = ['slerp', 'nlerp', 'squad', 'euler-lerp'] satisfies readonly QuatInterpolation[];

function requireMode(where: string, mode: string, modes: readonly string[]): void {
  if (!modes.includes(mode)) {
    throw new RangeError(
      `${where}: unknown interpolation ${JSON.stringify(mode)}; expected one of ${modes.join(', ')}`,
    );
  }
}

/** A sample of a number or vector track, given how to form weighted sums. Keys already checked. */
function sampleLinearSpace<T>(
  where: string,
  track: Track<T, ScalarInterpolation>,
  time: number,
  add: (acc: T | null, v: T, w: number) => T,
): T {
  const { times, values, interpolation } = track;
  requireMode(where, interpolation, SCALAR_MODES);
  requireFinite(where, 'time', time);
  const { k, u } = locate(times, time);
  if (u === 0 || interpolation === 'step') return values[k]!;
  const weights: [number, number][] =
    interpolation === 'linear'
      ? [
          [k, 1 - u],
          [k + 1, u],
        ]
      : catmullRomWeights(times, k, u);
  return weightedSum(values, weights, add);
}

const addScalar = (acc: number | null, v: number, w: number) => (acc ?? 0) + w * v;
const addVec3 = (acc: Vec3 | null, v: Vec3, w: number): Vec3 =>
  acc === null
    ? { x: w * v.x, y: w * v.y, z: w * v.z }
    : { x: acc.x + w * v.x, y: acc.y + w * v.y, z: acc.z + w * v.z };

/**
 * A number track at `time`: 'step' holds each key's value until the next
 * key, 'linear' is lerpScalar between neighbouring keys, 'cubic' is the
 * Catmull–Rom spline. Before the first key and after the last, the end value.
 * @throws RangeError when there are no keys, times and values differ in
 * number, times are not strictly increasing, or anything is not finite
 */
export function sampleScalarTrack(track: ScalarTrack, time: number): number {
  requireKeys('sampleScalarTrack', track.times, track.values.length);
  for (let i = 0; i < track.values.length; i++) requireFinite('sampleScalarTrack', 'values', track.values[i]!, i);
  return sampleLinearSpace('sampleScalarTrack', track, time, addScalar);
}

/**
 * A vector track at `time`, componentwise as sampleScalarTrack.
 * @throws RangeError as sampleScalarTrack
 */
export function sampleVec3Track(track: Vec3Track, time: number): Vec3 {
  requireKeys('sampleVec3Track', track.times, track.values.length);
  for (let i = 0; i < track.values.length; i++) requireFiniteVec3('sampleVec3Track', 'values', track.values[i]!, i);
  return sampleLinearSpace('sampleVec3Track', track, time, addVec3);
}

/**
 * Shoemake's squad: a smooth curve through unit quaternion keys,
 * slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)), with s0, s1 from
 * squadControlPoint. The keys must already be on one hemisphere (q0·q1 ≥ 0,
 * as sampleQuatTrack arranges); the inner slerps take the arc as given,
 * without flipping, so that the curve is continuous across keys.
 * Gives q0 at t = 0 and q1 at t = 1. The curve is C¹ in t across keys; a
 * track maps t to time per segment, so it is smooth in time for evenly spaced
 * keys, while with uneven spacing the angular speed at a key changes by the
 * ratio of the two intervals (the direction stays). Assumes unit input.
 */
export function squad(q0: Quat, s0: Quat, s1: Quat, q1: Quat, t: number): Quat {
  const asGiven = { shortest: false };
  return slerp(slerp(q0, q1, t, asGiven), slerp(s0, s1, t, asGiven), 2 * t * (1 - t), asGiven);
}

/**
 * Squad's inner control point at key q between its neighbours:
 * s = q · exp(−(log(q* next) + log(q* prev)) / 4). prev and next are first
 * put on q's hemisphere (negated when their dot with q is negative), so the
 * logs take the short way. At an end key pass the key itself as the missing
 * neighbour. Assumes unit input.
 */
export function squadControlPoint(prev: Quat, q: Quat, next: Quat): Quat {
  const qc = conjugate(q);
  const a = log(multiply(qc, dot(q, next) < 0 ? negate(next) : next));
  const b = log(multiply(qc, dot(q, prev) < 0 ? negate(prev) : prev));
  return multiply(q, exp({ x: -(a.x + b.x) / 4, y: -(a.y + b.y) / 4, z: -(a.z + b.z) / 4 }));
}

/**
 * Each key negated where needed so that consecutive keys have a non-negative
 * dot product (the same rotations, on the short way between neighbours). A
 * key left as it is is the same object, so `aligned[i] !== values[i]` says it
 * was negated. Assumes finite input.
 */
export function alignHemispheres(values: readonly Quat[]): Quat[] {
  const out: Quat[] = [];
  for (const q of values) {
    const prev = out[out.length - 1];
    out.push(prev !== undefined && dot(prev, q) < 0 ? negate(q) : q);
  }
  return out;
}

/**
 * An orientation track at `time`, from unit quaternion keys:
 * - 'slerp': slerp between neighbouring keys (shortest arc);
 * - 'nlerp': normalized lerp between them (same path, uneven speed);
 * - 'squad': Shoemake's squad through the keys, after aligning them to one
 *   hemisphere, with squadControlPoint at each key (an end key is its own
 *   missing neighbour);
 * - 'euler-lerp': every key turned into Euler angles in `track.order`
 *   (quatToEuler), those lerped per axis, and turned back (eulerToQuat) —
 *   the naive method the Euler-interpolation chapter shows failing. (For keys
 *   authored as angles, sample a Vec3Track of them and call eulerToQuat.)
 * The keys are first aligned to one hemisphere (each negated where needed so
 * that consecutive keys have p·q ≥ 0: the same rotations), so the sampled
 * path is continuous on S³ too; at and beyond a key time that aligned key is
 * returned, so before the first key and after the last the end orientation
 * is held.
 * @throws RangeError on bad keys (as sampleScalarTrack), a zero or non-finite
 * key, a missing or unknown order for 'euler-lerp', or an unknown interpolation
 */
export function sampleQuatTrack(track: QuatTrack, time: number): Quat {
  const where = 'sampleQuatTrack';
  const { times, values, interpolation, order } = track;
  requireKeys(where, times, values.length);
  for (let i = 0; i < values.length; i++) requireFiniteQuat(where, 'values', values[i]!, i);
  requireMode(where, interpolation, QUAT_MODES);
  if (interpolation === 'euler-lerp' && order === undefined)
    throw new RangeError(`${where}: 'euler-lerp' needs the track's order`);
  requireFinite(where, 'time', time);
  const keys = alignHemispheres(values);
  const { k, u } = locate(times, time);
  if (u === 0) return keys[k]!;
  const p = keys[k]!,
    q = keys[k + 1]!;
  switch (interpolation) {
    case 'slerp':
      return slerp(p, q, u);
    case 'nlerp':
      return nlerp(p, q, u);
    case 'squad': {
      const last = keys.length - 1;
      const control = (i: number) =>
        squadControlPoint(keys[Math.max(i - 1, 0)]!, keys[i]!, keys[Math.min(i + 1, last)]!);
      return squad(p, control(k), control(k + 1), q, u);
    }
    case 'euler-lerp': {
      const a = quatToEuler(p, order!).angles,
        b = quatToEuler(q, order!).angles;
      return eulerToQuat(lerpVec3(a, b, u), order!);
    }
  }
}

/** Where a time on the whole track falls: the segment from key `index` to key `index + 1`, and the parameter u along it. */
export interface Segment {
  readonly index: number;
  /** The segment's own parameter in [0, 1] (the lecture's t in p(t) = (1 − t)p₀ + t·p₁). */
  readonly u: number;
}

/**
 * The segment current at time `t` among key `times` (strictly increasing, at
 * least two): at a key, the segment that starts there is current; at or past
 * the last key, the last segment with u = 1; before the first, the first with u = 0.
 * @throws RangeError on fewer than two times, or times that are not finite and strictly increasing
 */
export function segmentAt(times: readonly number[], t: number): Segment {
  requireKeys('segmentAt', times, times.length);
  if (times.length < 2) throw new RangeError('segmentAt: a track needs at least two keys to have a segment');
  requireFinite('segmentAt', 't', t);
  const last = times.length - 2;
  if (t >= times[last + 1]!) return { index: last, u: 1 };
  if (!(t > times[0]!)) return { index: 0, u: 0 };
  const { k, u } = locate(times, t);
  return { index: k, u };
}

/**
 * The times of the frames of an animation of `duration` seconds at `fps`
 * frames per second, on a track from 0 to 1: k/(fps·duration) for k = 0, 1, …,
 * and 1 itself when the last frame falls short of it.
 * @throws RangeError unless fps and duration are finite and positive
 */
export function frameTimes(fps: number, duration: number): number[] {
  requireFinite('frameTimes', 'fps', fps);
  requireFinite('frameTimes', 'duration', duration);
  if (!(fps > 0) || !(duration > 0))
    throw new RangeError(`frameTimes: fps (${fps}) and duration (${duration}) must be positive`);
  const frames = fps * duration;
  const times: number[] = [];
  for (let k = 0; k / frames < 1 - 1e-12; k++) times.push(k / frames);
  times.push(1);
  return times;
}

/**
 * `n` sample times spread over the track with both ends included: i/(n − 1)
 * (the lecture's seven teapots are sampleTimes(7)).
 * @throws RangeError unless n is a whole number ≥ 2
 */
export function sampleTimes(n: number): number[] {
  if (!Number.isInteger(n) || n < 2) throw new RangeError(`sampleTimes: n must be a whole number ≥ 2, not ${n}`);
  return Array.from({ length: n }, (_, i) => i / (n - 1));
}

/**
 * The angular speed between consecutive orientations, in radians per unit of
 * time: angleBetween(q_i, q_{i+1}) / (t_{i+1} − t_i). Constant for slerp.
 * @throws RangeError unless there is one time per orientation, strictly increasing
 */
export function angularSpeeds(orientations: readonly Quat[], times: readonly number[]): number[] {
  requireKeys('angularSpeeds', times, orientations.length);
  const speeds: number[] = [];
  for (let i = 0; i + 1 < orientations.length; i++)
    speeds.push(angleBetween(orientations[i]!, orientations[i + 1]!) / (times[i + 1]! - times[i]!));
  return speeds;
}
