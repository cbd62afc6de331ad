/**
 * A keyframe track as the keyframe chapters keep it in their state (keys, their times, t, the chosen key), and
 * the changes an animator makes to it: a key put in at the current t, the chosen key taken out, moved along the
 * track or given a new value — each a patch of the state, rounded as the URL writes it. Pure: the three keyframe
 * models and the timeline (ui/timeline.ts) share it.
 */
import { evenTimes, type KeysParam } from './params';
import { evenlySpaced, insertKey, moveKeyTime, removeKey } from '../math/keyframes';
import { roundShown } from '../ui/format';

/** Decimals of t and of key times, as the URL writes them. */
export const TIME_DECIMALS = 4;
/** Half a unit in the last written decimal of t: a t read back from the URL is "at" a time this close. */
export const TIME_TOLERANCE = 5e-5;
/** The least time between neighbouring keys moved along the track (a typed time may come closer, down to 0.0001). */
export const KEY_DRAG_GAP = 0.01;
/** The least time between neighbouring keys at all: one unit of the last written decimal. */
export const KEY_GAP = 1e-4;

/** The part of a chapter's state that is a keyframe track and its time. */
export interface KeyframeState {
  readonly keys: readonly (readonly number[])[];
  /** Key times on the whole track; null: evenly spaced. */
  readonly times: readonly number[] | null;
  /** Time on the whole track, 0 to 1. */
  readonly t: number;
  /** The key chosen for editing (clamped to the keys there are). */
  readonly key: number;
}

/** The key times in use: the state's own, or evenly spaced. */
export const keyTimesOf = (state: Pick<KeyframeState, 'keys' | 'times'>): readonly number[] =>
  state.times ?? evenTimes(state.keys.length);

/**
 * The time the track is read at: t itself, or the key's own time when t is at
 * a key as the URL writes it (1/3 is written 0.3333): at a key, the segment
 * that starts there is current and the key's own value is shown.
 */
export function trackTime(times: readonly number[], t: number): number {
  return times.find((time) => Math.abs(time - t) <= TIME_TOLERANCE) ?? t;
}

/** The chosen key, within the keys there are. */
export const chosenKey = (state: Pick<KeyframeState, 'keys' | 'key'>): number =>
  Math.min(Math.max(0, Math.round(state.key)), state.keys.length - 1);

/** Times as the URL writes them (4 decimals), or null when they are evenly spaced (the URL leaves them out). */
export function timesForState(times: readonly number[]): readonly number[] | null {
  const rounded = times.map((v) => roundShown(v, TIME_DECIMALS));
  if (evenlySpaced(rounded, TIME_TOLERANCE)) return null;
  // Rounding can make two close keys one: then the keys are spread evenly instead.
  return rounded.every((v, i) => i === 0 || v > rounded[i - 1]!) ? rounded : null;
}

/** A key's numbers as the URL writes them (each component's decimals). */
export function roundKey(values: readonly number[], spec: KeysParam): number[] {
  return values.map((v, i) => roundShown(v, spec.components[i]?.decimals ?? 6));
}

/** Why no key can go in at t now, or null when one can. */
export function addKeyBlock(state: KeyframeState, spec: KeysParam): 'full' | 'atKey' | null {
  if (state.keys.length >= spec.maxKeys) return 'full';
  const times = keyTimesOf(state);
  return times.some((time) => Math.abs(time - state.t) <= TIME_TOLERANCE) ? 'atKey' : null;
}

/** A key with `value` put in at the current t, and chosen; null when addKeyBlock says no. */
export function addKeyPatch(
  state: KeyframeState,
  value: readonly number[],
  spec: KeysParam,
): Pick<KeyframeState, 'keys' | 'times' | 'key'> | null {
  if (addKeyBlock(state, spec)) return null;
  const inserted = insertKey(state.keys, keyTimesOf(state), state.t, roundKey(value, spec), TIME_TOLERANCE);
  return inserted && { keys: inserted.keys, times: timesForState(inserted.times), key: inserted.index };
}

/** The chosen key taken out (its neighbour chosen next); null when only the fewest keys are left. */
export function removeKeyPatch(
  state: KeyframeState,
  spec: KeysParam,
): Pick<KeyframeState, 'keys' | 'times' | 'key'> | null {
  const index = chosenKey(state);
  const removed = removeKey(state.keys, keyTimesOf(state), index, spec.minKeys);
  return (
    removed && {
      keys: removed.keys,
      times: timesForState(removed.times),
      key: Math.min(index, removed.keys.length - 1),
    }
  );
}

/** Key `index` moved to `time` on the track, kept `gap` from its neighbours (the ends stay at 0 and 1). */
export function keyTimePatch(
  state: KeyframeState,
  index: number,
  time: number,
  gap = KEY_GAP,
): Pick<KeyframeState, 'times'> {
  return { times: timesForState(moveKeyTime(keyTimesOf(state), index, roundShown(time, TIME_DECIMALS), gap)) };
}

/** Component `component` of key `index` set to `value` (rounded as the URL writes it). */
export function keyValuePatch(
  state: KeyframeState,
  index: number,
  component: number,
  value: number,
  spec: KeysParam,
): Pick<KeyframeState, 'keys'> {
  return {
    keys: state.keys.map((key, i) =>
      i === index
        ? roundKey(
            key.map((v, c) => (c === component ? value : v)),
            spec,
          )
        : key,
    ),
  };
}

/** A whole key replaced (rounded as the URL writes it). */
export function keyPatch(
  state: KeyframeState,
  index: number,
  values: readonly number[],
  spec: KeysParam,
): Pick<KeyframeState, 'keys'> {
  return { keys: state.keys.map((key, i) => (i === index ? roundKey(values, spec) : key)) };
}

const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';
/** "k₁₂": a letter with an index as subscript digits (a key's name). */
export const subscripted = (letter: string, index: number): string =>
  letter + String(index).replace(/\d/g, (d) => SUBSCRIPTS[Number(d)]!);
