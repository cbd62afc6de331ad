/**
 * Everything the pipeline chapter shows, derived in one place from its state:
 * the lecture's summary as three live steps. (1) The key orientations, each a
 * unit quaternion, every key put on its neighbour's hemisphere (negated when
 * the dot product is negative: the same rotation, the short way); (2) the
 * in-between quaternion at t by slerp (the lecture's) or squad, with the
 * current segment, its own u and the numbers of the formula; (3) its rotation
 * matrix, the lecture's 4×4. Beside them, what blending the key matrices
 * directly would give instead, and the angular speed over the segment.
 */
import type { KitOf } from '../../app/chapter';
import { playParam } from '../../app/play';
import { exact } from '../../app/publish';
import { boolParam, enumParam, keysParam, numberParam, timesParam, type StateOf } from '../../app/params';
import {
  alignHemispheres,
  angularSpeeds,
  frameTimes,
  sampleQuatTrack,
  sampleTimes,
  segmentAt,
  squadControlPoint,
  type Segment,
} from '../../math/interpolate';
import { lastOf } from '../../app/memo';
import { indexAtOrBefore } from '../../math/keyframes';
import { determinantMat3, lerpMat3, mat3FromMat4, type Mat3, type Mat4 } from '../../math/matrix';
import {
  dot,
  normalize,
  quat,
  slerp,
  slerpDetails,
  toMatrix4,
  type Quat,
  type SlerpDetails,
} from '../../math/quaternion';
import type { QuatEditMode } from '../../ui/quatEditor';
import { TIME_TOLERANCE, addKeyBlock, chosenKey, keyTimesOf, trackTime } from '../../app/track';
import type { PipelineKey } from './text.en';

export const INTERPOLATIONS = ['slerp', 'squad'] as const;
export const EDIT_MODES: readonly QuatEditMode[] = ['euler', 'axis', 'components'];
/** Seconds that Play takes over the whole track, and the in-between frames it shows. */
export const PLAY_SECONDS = 4;
export const FRAME_RATE = 30;
/** Samples of the current segment for its angular speed (both ends included). */
export const SPEED_SAMPLES = 21;

const COMPONENT = { min: -1, max: 1, decimals: 6 } as const;
const H = Math.SQRT1_2;
export const keysSpec = keysParam('keys', {
  components: [COMPONENT, COMPONENT, COMPONENT, COMPONENT],
  minKeys: 2,
  maxKeys: 8,
  unit: true,
  default: [
    [0, 0, 0, 1],
    [0, 0, 0.707107, 0.707107],
    [0.5, 0.5, 0.5, 0.5],
    [0.707107, 0, 0, 0.707107],
  ],
});

export const params = [
  keysSpec,
  timesParam('times', 'keys'),
  enumParam('interp', INTERPOLATIONS, 'slerp'),
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
  /** The key chosen for editing, from 0. */
  numberParam('key', { default: 0, min: 0, max: keysSpec.maxKeys - 1, decimals: 0, integer: true }),
  /** How the chosen key is edited: Euler angles, axis and angle, or components. */
  enumParam('mode', EDIT_MODES, 'euler'),
  /** Also show what lerping the key matrices would give. */
  boolParam('mlerp', false),
] as const;
export type PipelineState = StateOf<typeof params>;
export type PipelineKit = KitOf<typeof params, PipelineModel, PipelineKey>;

/** Starting points: the default keys, and a third key written with the other sign (its dot product with the second is negative). */
export const PRESETS = [
  { id: 'lecture', keys: keysSpec.default },
  { id: 'flip', keys: [[0, 0, 0, 1], [0, H, 0, H].map((v) => Number(v.toFixed(6))), [0, -0.92388, 0, -0.382683]] },
] as const;

/** A key as a unit quaternion: the URL's 6 decimals leave its length off 1 by up to 1e-6, which slerp would carry on. */
const asQuat = (k: readonly number[]): Quat => normalize(quat(k[0]!, k[1]!, k[2]!, k[3]!));
const mat3Of = (q: Quat): Mat3 => mat3FromMat4(toMatrix4(q));

export interface KeyRow {
  readonly time: number;
  /** The key as given. */
  readonly given: Quat;
  /** The key used: negated when its dot product with the key before (as used) is negative. */
  readonly used: Quat;
  readonly negated: boolean;
  /** Its dot product, as given, with the key before as used (null for the first). */
  readonly dotBefore: number | null;
}

/** How q(t) is made in the current segment, with its numbers. */
export type Interpolated =
  | { readonly kind: 'slerp'; readonly details: SlerpDetails }
  | {
      readonly kind: 'squad';
      /** Shoemake's inner control points at the segment's two keys. */
      readonly s0: Quat;
      readonly s1: Quat;
      /** slerp(q_i, q_{i+1}, u) and slerp(s_i, s_{i+1}, u). */
      readonly outer: Quat;
      readonly inner: Quat;
      /** 2u(1 − u): how far from the outer slerp towards the inner one. */
      readonly blend: number;
    };

export interface PipelineModel {
  readonly times: readonly number[];
  readonly rows: readonly KeyRow[];
  readonly chosen: number;
  readonly segment: Segment;
  readonly q: Quat;
  readonly how: Interpolated;
  /** Step 3: the lecture's 4×4 matrix of q(t), and its 3×3 rotation. */
  readonly matrix4: Mat4;
  readonly matrix: Mat3;
  readonly determinant: number;
  /** Instead: the key matrices blended entry by entry, (1 − u)M_i + u·M_{i+1}, and its determinant. */
  readonly lerped: Mat3;
  readonly lerpedDeterminant: number;
  /** The angular speed (radians per unit of t) between SPEED_SAMPLES samples of the current segment. */
  readonly speeds: readonly number[];
  /** The in-between frames at FRAME_RATE over PLAY_SECONDS. */
  readonly frames: readonly number[];
  readonly addBlock: 'full' | 'atKey' | null;
}

/** The key rows (kept while the keys and times are). */
const keyRows = lastOf((keys: PipelineState['keys'], ownTimes: PipelineState['times']): KeyRow[] => {
  const times = keyTimesOf({ keys, times: ownTimes });
  const given = keys.map(asQuat);
  const used = alignHemispheres(given);
  return given.map((q, i) => ({
    time: times[i]!,
    given: q,
    used: used[i]!,
    negated: used[i] !== q,
    dotBefore: i === 0 ? null : dot(used[i - 1]!, q),
  }));
});

const frames = frameTimes(FRAME_RATE, PLAY_SECONDS);
/**
 * Play: t over the whole track in PLAY_SECONDS, shown at the in-between frame at or before the time; with reduced
 * motion a press steps t by 0.1.
 */
export const play = playParam<PipelineState, PipelineModel>('t', {
  seconds: PLAY_SECONDS,
  reducedStep: 0.1,
  shown: (time) => frames[indexAtOrBefore(frames, time)]!,
});

export function pipelineModel(state: PipelineState): PipelineModel {
  const rows = keyRows(state.keys, state.times);
  const times = rows.map((r) => r.time);
  const values = rows.map((r) => r.given);
  const track = { times, values, interpolation: state.interp };
  const at = trackTime(times, state.t);
  const segment = segmentAt(times, at);
  const i = segment.index,
    { u } = segment;
  const a = rows[i]!.used,
    b = rows[i + 1]!.used;
  const q = sampleQuatTrack(track, at);
  let how: Interpolated;
  if (state.interp === 'slerp') how = { kind: 'slerp', details: slerpDetails(a, b, u) };
  else {
    const used = rows.map((r) => r.used);
    const control = (k: number) =>
      squadControlPoint(used[Math.max(k - 1, 0)]!, used[k]!, used[Math.min(k + 1, used.length - 1)]!);
    const s0 = control(i),
      s1 = control(i + 1);
    const asGiven = { shortest: false };
    how = {
      kind: 'squad',
      s0,
      s1,
      outer: slerp(a, b, u, asGiven),
      inner: slerp(s0, s1, u, asGiven),
      blend: 2 * u * (1 - u),
    };
  }
  const matrix4 = toMatrix4(q);
  const matrix = mat3FromMat4(matrix4);
  const lerped = lerpMat3(mat3Of(a), mat3Of(b), u);
  const segmentTimes = sampleTimes(SPEED_SAMPLES).map((s) => times[i]! + s * (times[i + 1]! - times[i]!));
  return {
    times,
    rows,
    chosen: chosenKey(state),
    segment,
    q,
    how,
    matrix4,
    matrix,
    determinant: determinantMat3(matrix),
    lerped,
    lerpedDeterminant: determinantMat3(lerped),
    speeds: angularSpeeds(
      segmentTimes.map((time) => sampleQuatTrack(track, time)),
      segmentTimes,
    ),
    frames,
    addBlock: addKeyBlock(state, keysSpec),
  };
}

/** Is t on key `index` (the key's own quaternion is then the one shown)? */
export const atKey = (model: PipelineModel, t: number): number | null => {
  const index = model.times.findIndex((time) => Math.abs(time - t) <= TIME_TOLERANCE);
  return index < 0 ? null : index;
};

/** What `data-state` carries beside the state, for the tests (speeds unrounded: constant for slerp to 1e-6). */
export function publishPipeline(model: PipelineModel): Record<string, unknown> {
  return {
    segment: model.segment.index,
    u: model.segment.u,
    q: model.q,
    used: model.rows.map((r) => r.used),
    negated: model.rows.map((r) => r.negated),
    matrix: model.matrix,
    determinant: model.determinant,
    lerpedDeterminant: model.lerpedDeterminant,
    speeds: exact(model.speeds),
    keyTimes: model.times,
  };
}
