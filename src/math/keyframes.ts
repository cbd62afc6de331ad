/**
 * The keyframe chapters' shared track math (the lecture's "Keyframe
 * Animation" slides): keys of several number channels sampled at any time
 * (x, y, θ in 2D; x, y, z and three Euler angles in 3D), the Catmull–Rom
 * tangents behind the higher-order curve, stepping between keys, frames or
 * samples, and the edits an animator makes — a key put in at a time, a key
 * taken out, a key moved along the track — on plain arrays of keys and times.
 *
 * Times are on the whole track (0 at the first key, 1 at the last); a
 * segment's own parameter is u (see segmentAt in interpolate.ts).
 *
 * @module
 */

import { hermite, sampleScalarTrack } from './interpolate';

/** How the channels run between keys: straight lines (the lecture's p(t), θ(t)) or the Catmull–Rom curve. */
export type ChannelInterpolation = 'linear' | 'cubic';

/** Keys of several number channels at strictly increasing times: `keys[i][c]` is channel c at `times[i]`. */
export interface ChannelTrack {
  readonly times: readonly number[];
  readonly keys: readonly (readonly number[])[];
  readonly interpolation: ChannelInterpolation;
}

/** Channel c of every key, in time order. */
export function channel(keys: readonly (readonly number[])[], c: number): number[] {
  return keys.map((key) => key[c]!);
}

/**
 * Every channel of the track at time `t`, each sampled on its own
 * (sampleScalarTrack): for 'linear', (1 − u)·k_i + u·k_{i+1} in the segment
 * around t, the lecture's p(t) = (1 − t)p₀ + t·p₁ with its t read as the
 * segment's u; at a key, that key; outside the keys, the end key.
 * @throws RangeError on keys of different lengths, times that do not increase strictly, or non-finite numbers
 */
export function sampleChannels(track: ChannelTrack, t: number): number[] {
  const { times, keys, interpolation } = track;
  const width = keys[0]?.length ?? 0;
  if (keys.some((key) => key.length !== width))
    throw new RangeError('sampleChannels: every key needs the same number of channels');
  return Array.from({ length: width }, (_, c) =>
    sampleScalarTrack({ times, values: channel(keys, c), interpolation }, t),
  );
}

/**
 * The Catmull–Rom tangent (per unit time) of one channel at every key, as the
 * 'cubic' tracks of interpolate.ts use them: m_i = (v_{i+1} − v_{i−1}) /
 * (t_{i+1} − t_{i−1}) inside, one-sided (v_1 − v_0)/(t_1 − t_0) and
 * (v_n − v_{n−1})/(t_n − t_{n−1}) at the ends. Assumes at least two keys at
 * strictly increasing times.
 */
export function catmullRomTangents(times: readonly number[], values: readonly number[]): number[] {
  const last = times.length - 1;
  return values.map((_, i) => {
    const before = Math.max(i - 1, 0),
      after = Math.min(i + 1, last);
    return (values[after]! - values[before]!) / (times[after]! - times[before]!);
  });
}

/** The four cubic Hermite weights at u, of p_i, h·m_i, p_{i+1} and h·m_{i+1} (h the segment's length in time). */
export function hermiteWeights(u: number): [number, number, number, number] {
  return [hermite(1, 0, 0, 0, u), hermite(0, 1, 0, 0, u), hermite(0, 0, 1, 0, u), hermite(0, 0, 0, 1, u)];
}

/**
 * The index of the last entry of the sorted list at or before `t`, allowing
 * `tolerance` for a t that was rounded (e.g. to the URL's 4 decimals); 0 when
 * t is before them all.
 */
export function indexAtOrBefore(list: readonly number[], t: number, tolerance = 0): number {
  let found = 0;
  for (let i = 0; i < list.length; i++) if (list[i]! <= t + tolerance) found = i;
  return found;
}

/**
 * The nearest entry of the sorted list strictly after `t` (direction 1) or
 * strictly before it (−1), beyond `tolerance`; null when there is none. Used
 * to step t from key to key, frame to frame, or sample to sample.
 */
export function stepTime(list: readonly number[], t: number, direction: 1 | -1, tolerance = 0): number | null {
  if (direction === 1) return list.find((v) => v > t + tolerance) ?? null;
  for (let i = list.length - 1; i >= 0; i--) if (list[i]! < t - tolerance) return list[i]!;
  return null;
}

/**
 * A new key put in at time `t` (strictly between 0 and 1, and not at a key
 * already there): the keys and times with it, and its index. null when t is at
 * a key time (within `tolerance`) or outside (0, 1).
 */
export function insertKey<K>(
  keys: readonly K[],
  times: readonly number[],
  t: number,
  key: K,
  tolerance = 0,
): { keys: K[]; times: number[]; index: number } | null {
  if (!(t > tolerance && t < 1 - tolerance)) return null;
  if (times.some((time) => Math.abs(time - t) <= tolerance)) return null;
  const index = times.findIndex((time) => time > t);
  if (index < 0) return null;
  return {
    keys: [...keys.slice(0, index), key, ...keys.slice(index)],
    times: [...times.slice(0, index), t, ...times.slice(index)],
    index,
  };
}

/**
 * The keys and times without key `index`. Taking out the first or the last
 * key leaves a track that no longer spans 0 to 1, so the times left are
 * stretched back onto [0, 1] (the animation keeps its shape, on the shorter
 * track). null when fewer than `minKeys` would be left, or for no such key.
 */
export function removeKey<K>(
  keys: readonly K[],
  times: readonly number[],
  index: number,
  minKeys = 2,
): { keys: K[]; times: number[] } | null {
  if (!Number.isInteger(index) || index < 0 || index >= keys.length || keys.length - 1 < minKeys) return null;
  const left = times.filter((_, i) => i !== index);
  const from = left[0]!,
    to = left[left.length - 1]!;
  return { keys: keys.filter((_, i) => i !== index), times: left.map((time) => (time - from) / (to - from)) };
}

/**
 * The times with key `index` moved to `time`, kept at least `gap` from its
 * neighbours. The first and the last key stay at 0 and 1.
 */
export function moveKeyTime(times: readonly number[], index: number, time: number, gap: number): number[] {
  if (index <= 0 || index >= times.length - 1 || !Number.isFinite(time)) return [...times];
  const lo = times[index - 1]! + gap,
    hi = times[index + 1]! - gap;
  const moved = Math.min(hi, Math.max(lo, time));
  return times.map((v, i) => (i === index ? moved : v));
}

/** Are these key times evenly spaced, i/(n − 1) (what a track without its own times uses)? */
export function evenlySpaced(times: readonly number[], tolerance = 1e-9): boolean {
  const n = times.length;
  return n >= 2 && times.every((v, i) => Math.abs(v - i / (n - 1)) <= tolerance);
}
