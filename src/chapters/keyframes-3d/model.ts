/**
 * Everything the 3D keyframe chapter shows, derived in one place from its
 * state: keys in position (x, y, z) and orientation (three Euler angles in
 * degrees, combined in `order`), the six channel graphs over t (the lecture's
 * figure), the track sampled N times (its seven teapots), the pose at t, and
 * the numbers behind the current segment — the lecture's straight line, or
 * the higher-order Catmull–Rom curve in Hermite form. The angles are
 * interpolated one by one, as numbers: the set-up of the next chapter.
 */
import type { KitOf } from '../../app/chapter';
import { lastOf } from '../../app/memo';
import { playParam } from '../../app/play';
import { EULER_ANGLE_RANGE, enumParam, keysParam, numberParam, timesParam, type StateOf } from '../../app/params';
import { EULER_ORDERS, anglesToRadians, eulerFactors, eulerToMatrix, type EulerFactor } from '../../math/euler';
import { sampleTimes, segmentAt, type Segment } from '../../math/interpolate';
import {
  catmullRomTangents,
  channel,
  hermiteWeights,
  indexAtOrBefore,
  sampleChannels,
  type ChannelInterpolation,
} from '../../math/keyframes';
import type { Mat3 } from '../../math/matrix';
import type { Vec3 } from '../../math/vector';
import { TIME_TOLERANCE, addKeyBlock, chosenKey, keyTimesOf, trackTime } from '../../app/track';
import type { Keyframes3dKey } from './text.en';

export const INTERPOLATIONS = ['linear', 'cubic'] as const satisfies readonly ChannelInterpolation[];
/** The six channels, in key order: position, then the angles about x, y and z. */
export const CHANNELS = ['x', 'y', 'z', 'ax', 'ay', 'az'] as const;
export type Channel = (typeof CHANNELS)[number];

const POSITION = { min: -10, max: 10, decimals: 2 } as const;
export const keysSpec = keysParam('keys', {
  components: [POSITION, POSITION, POSITION, EULER_ANGLE_RANGE, EULER_ANGLE_RANGE, EULER_ANGLE_RANGE],
  minKeys: 2,
  maxKeys: 8,
  default: [
    [-3, 0, 0, 0, 0, 0],
    [-1, 1.5, 0.5, 0, 60, 30],
    [1, -0.5, -0.5, 45, 120, 0],
    [3, 1, 0, 90, 180, -30],
  ],
});

export const params = [
  keysSpec,
  enumParam('order', EULER_ORDERS, 'xyz'),
  timesParam('times', 'keys'),
  enumParam('interp', INTERPOLATIONS, 'linear'),
  numberParam('samples', { default: 7, min: 2, max: 30, decimals: 0, integer: true }),
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
  /** The key chosen for editing, from 0. */
  numberParam('key', { default: 0, min: 0, max: keysSpec.maxKeys - 1, decimals: 0, integer: true }),
] as const;
export type Keyframes3dState = StateOf<typeof params>;
export type Keyframes3dKit = KitOf<typeof params, Keyframes3dModel, Keyframes3dKey>;

/** Seconds that Play takes over the whole track. */
export const PLAY_SECONDS = 5;
/** Play: t over the whole track in PLAY_SECONDS; with reduced motion a press steps t by 0.1. */
export const play = playParam('t', { seconds: PLAY_SECONDS, reducedStep: 0.1 });
/** Points of each channel's curve, for the graphs and the path in the scene. */
export const CURVE_SAMPLES = 121;

/** A pose of the teapot: where it is and how it is turned. */
export interface Pose3 {
  readonly t: number;
  /** All six channels: x, y, z, then the angles about x, y and z in degrees. */
  readonly values: readonly number[];
  readonly position: Vec3;
  /** eulerToMatrix of the three angles in the order. */
  readonly rotation: Mat3;
}

function poseAt(
  times: readonly number[],
  keys: readonly (readonly number[])[],
  interpolation: ChannelInterpolation,
  order: Keyframes3dState['order'],
  t: number,
): Pose3 {
  const values = sampleChannels({ times, keys, interpolation }, t);
  return poseOf(t, values, order);
}
function poseOf(t: number, values: readonly number[], order: Keyframes3dState['order']): Pose3 {
  const [x, y, z, ax, ay, az] = values as [number, number, number, number, number, number];
  return { t, values, position: { x, y, z }, rotation: eulerToMatrix(anglesToRadians({ x: ax, y: ay, z: az }), order) };
}

export interface TrackCurves {
  readonly times: readonly number[];
  /** The track at CURVE_SAMPLES times from 0 to 1: the graphs' curves and the path. */
  readonly curve: readonly Pose3[];
  /** The track sampled N times, ends included: the teapot instances. */
  readonly samples: readonly Pose3[];
  readonly sampleTimes: readonly number[];
}

/** The curves and the samples (kept while only t or the chosen key change: the arguments are the state's own values). */
export const trackCurves = lastOf(
  (
    keys: Keyframes3dState['keys'],
    ownTimes: Keyframes3dState['times'],
    interpolation: ChannelInterpolation,
    order: Keyframes3dState['order'],
    count: number,
  ): TrackCurves => {
    const times = keyTimesOf({ keys, times: ownTimes });
    const at = (t: number) => poseAt(times, keys, interpolation, order, t);
    const instants = sampleTimes(count);
    return { times, curve: sampleTimes(CURVE_SAMPLES).map(at), samples: instants.map(at), sampleTimes: instants };
  },
);

/** How the current segment is computed, with its numbers. */
export type SegmentForm =
  | { readonly kind: 'linear'; readonly from: readonly number[]; readonly to: readonly number[] }
  | {
      readonly kind: 'cubic';
      readonly from: readonly number[];
      readonly to: readonly number[];
      /** The segment's length in time, h = t_{i+1} − t_i. */
      readonly h: number;
      /** Each channel's Catmull–Rom tangent (per unit of t) at the segment's two keys. */
      readonly tangentFrom: readonly number[];
      readonly tangentTo: readonly number[];
      /** The Hermite weights of p_i, h·m_i, p_{i+1}, h·m_{i+1} at u. */
      readonly weights: readonly [number, number, number, number];
    };

/** The keys' positions (their first three channels), kept while the keys are. */
const positionsOf = lastOf((keys: Keyframes3dState['keys']): Vec3[] =>
  keys.map(([x, y, z]) => ({ x: x!, y: y!, z: z! })),
);

export interface Keyframes3dModel {
  readonly times: readonly number[];
  readonly keyPositions: readonly Vec3[];
  readonly chosen: number;
  readonly curves: TrackCurves;
  readonly segment: Segment;
  readonly now: Pose3;
  readonly factors: readonly EulerFactor[];
  readonly form: SegmentForm;
  /** The sample at or before t, from 0; and whether t is on it. */
  readonly sample: number;
  readonly onSample: boolean;
  readonly addBlock: 'full' | 'atKey' | null;
}

export function keyframes3dModel(state: Keyframes3dState): Keyframes3dModel {
  const curves = trackCurves(state.keys, state.times, state.interp, state.order, state.samples);
  const { times } = curves;
  // At a key, or at a sample (1/6 is written 0.1667), the track is read at that time itself.
  const at = trackTime([...times, ...curves.sampleTimes], state.t);
  const segment = segmentAt(times, at);
  const i = segment.index;
  const from = state.keys[i]!,
    to = state.keys[i + 1]!;
  const now = poseAt(times, state.keys, state.interp, state.order, at);
  const sample = indexAtOrBefore(curves.sampleTimes, state.t, TIME_TOLERANCE);
  const tangents = (k: number) => CHANNELS.map((_, c) => catmullRomTangents(times, channel(state.keys, c))[k]!);
  const form: SegmentForm =
    state.interp === 'linear'
      ? { kind: 'linear', from, to }
      : {
          kind: 'cubic',
          from,
          to,
          h: times[i + 1]! - times[i]!,
          tangentFrom: tangents(i),
          tangentTo: tangents(i + 1),
          weights: hermiteWeights(segment.u),
        };
  const [, , , ax, ay, az] = now.values as number[];
  return {
    times,
    keyPositions: positionsOf(state.keys),
    chosen: chosenKey(state),
    curves,
    segment,
    now,
    factors: eulerFactors(anglesToRadians({ x: ax!, y: ay!, z: az! }), state.order),
    form,
    sample,
    onSample: Math.abs(curves.sampleTimes[sample]! - state.t) <= TIME_TOLERANCE,
    addBlock: addKeyBlock(state, keysSpec),
  };
}

/** What `data-state` carries beside the state, for the tests. */
export function publishKeyframes3d(model: Keyframes3dModel): Record<string, unknown> {
  return {
    segment: model.segment.index,
    u: model.segment.u,
    now: model.now.values,
    rotation: model.now.rotation,
    sampleTimes: model.curves.sampleTimes,
    samplePoses: model.curves.samples.map((p) => p.values),
    keyTimes: model.times,
  };
}
