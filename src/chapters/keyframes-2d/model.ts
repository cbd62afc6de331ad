/**
 * Everything the 2D keyframe chapter shows, derived in one place from its
 * state: the keys (centre p and angle θ of the shape at each key time), the
 * current segment and its own parameter u, the in-between p(t) and θ(t) by
 * the lecture's p(t) = (1 − t)p₀ + t·p₁ and θ(t) = (1 − t)θ₀ + t·θ₁ (its t is
 * u here), and the in-between frames at the frame rate. Angles are degrees,
 * as in the URL and the UI.
 */
import type { KitOf } from '../../app/chapter';
import { playParam } from '../../app/play';
import { boolParam, keysParam, numberParam, timesParam, type StateOf } from '../../app/params';
import { frameTimes, lerpScalar, segmentAt, type Segment } from '../../math/interpolate';
import { lastOf } from '../../app/memo';
import { indexAtOrBefore, sampleChannels } from '../../math/keyframes';
import { TIME_TOLERANCE, addKeyBlock, chosenKey, keyTimesOf, trackTime } from '../../app/track';
import type { Keyframes2dKey } from './text.en';

/** The plane's extent: x and y in [−EXTENT, EXTENT]. */
export const EXTENT = 10;

export const keysSpec = keysParam('keys', {
  components: [
    { min: -EXTENT, max: EXTENT, decimals: 2 },
    { min: -EXTENT, max: EXTENT, decimals: 2 },
    { min: -720, max: 720, decimals: 2 },
  ],
  minKeys: 2,
  maxKeys: 8,
  default: [
    [-7, -4, 0],
    [-1, 3, 90],
    [7, -1, -45],
  ],
});

export const params = [
  keysSpec,
  timesParam('times', 'keys'),
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
  numberParam('fps', { default: 30, min: 1, max: 120, decimals: 2 }),
  numberParam('duration', { default: 2, min: 0.5, max: 20, decimals: 2 }),
  boolParam('onion', false),
  /** The key chosen for editing, from 0. */
  numberParam('key', { default: 0, min: 0, max: keysSpec.maxKeys - 1, decimals: 0, integer: true }),
] as const;
export type Keyframes2dState = StateOf<typeof params>;

/**
 * Play: t over the whole track in the animation's duration, shown at the in-between frame at or before the time,
 * so that a low frame rate is seen stepping; with reduced motion a press steps t by 0.1.
 */
export const play = playParam<Keyframes2dState, Keyframes2dModel>('t', {
  seconds: (state) => state.duration,
  reducedStep: 0.1,
  shown: (time, model) => model.frames.times[indexAtOrBefore(model.frames.times, time)]!,
});
export type Keyframes2dKit = KitOf<typeof params, Keyframes2dModel, Keyframes2dKey>;

/** The shape's pose: centre p = (x, y) and angle θ in degrees, counter-clockwise from +x. */
export interface Pose2 {
  readonly x: number;
  readonly y: number;
  readonly angleDeg: number;
}
const pose = (values: readonly number[]): Pose2 => ({ x: values[0]!, y: values[1]!, angleDeg: values[2]! });

/** Onion skins drawn at most: above this, every k-th frame. */
export const MAX_ONION = 120;

export interface FramePoses {
  /** The in-between frames' times on the track: k/(fps·duration), and 1. */
  readonly times: readonly number[];
  readonly poses: readonly Pose2[];
  /** Every `stride`-th frame gets an onion skin. */
  readonly stride: number;
}

/** The pose at every in-between frame (kept while only t changes: the arguments are the state's own values). */
export const framePoses = lastOf(
  (keys: Keyframes2dState['keys'], ownTimes: Keyframes2dState['times'], fps: number, duration: number): FramePoses => {
    const frames = frameTimes(fps, duration);
    const times = keyTimesOf({ keys, times: ownTimes });
    return {
      times: frames,
      poses: frames.map((time) => pose(sampleChannels({ times, keys, interpolation: 'linear' }, time))),
      stride: Math.ceil(frames.length / MAX_ONION),
    };
  },
);

export interface Keyframes2dModel {
  readonly keys: readonly Pose2[];
  readonly times: readonly number[];
  readonly chosen: number;
  /** The current segment (at a key, the one that starts there) and its own u. */
  readonly segment: Segment;
  /** The segment's first and last key. */
  readonly from: Pose2;
  readonly to: Pose2;
  /** p(t) and θ(t). */
  readonly now: Pose2;
  readonly frames: FramePoses;
  /** The in-between frame at or before t, from 0; and whether t is on it. */
  readonly frame: number;
  readonly onFrame: boolean;
  /** Frames per track (fps · duration): frame k is at k / frameSpan. */
  readonly frameSpan: number;
  /** Seconds into the animation at t. */
  readonly seconds: number;
  /** Why no key can go in at t now, or null. */
  readonly addBlock: 'full' | 'atKey' | null;
  /** The key times are the even spacing (the URL has no times). */
  readonly evenTimes: boolean;
}

export function keyframes2dModel(state: Keyframes2dState): Keyframes2dModel {
  const times = keyTimesOf(state);
  const keys = state.keys.map(pose);
  const segment = segmentAt(times, trackTime(times, state.t));
  const from = keys[segment.index]!,
    to = keys[segment.index + 1]!;
  const { u } = segment;
  const frames = framePoses(state.keys, state.times, state.fps, state.duration);
  const frame = indexAtOrBefore(frames.times, state.t, TIME_TOLERANCE);
  return {
    keys,
    times,
    chosen: chosenKey(state),
    segment,
    from,
    to,
    now: {
      x: lerpScalar(from.x, to.x, u),
      y: lerpScalar(from.y, to.y, u),
      angleDeg: lerpScalar(from.angleDeg, to.angleDeg, u),
    },
    frames,
    frame,
    onFrame: Math.abs(frames.times[frame]! - state.t) <= TIME_TOLERANCE,
    frameSpan: state.fps * state.duration,
    seconds: state.t * state.duration,
    addBlock: addKeyBlock(state, keysSpec),
    evenTimes: state.times === null,
  };
}

/** What `data-state` carries beside the state, for the tests. */
export function publishKeyframes2d(model: Keyframes2dModel): Record<string, unknown> {
  return {
    segment: model.segment.index,
    u: model.segment.u,
    p: [model.now.x, model.now.y],
    theta: model.now.angleDeg,
    frame: model.frame,
    frames: model.frames.times.length,
    keyTimes: model.times,
  };
}
