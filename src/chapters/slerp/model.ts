/**
 * Everything the slerp chapter shows, derived in one place from its state
 * (p, q, t, the pole, the long way, the framing, the warm-up): the great
 * circle of the lecture's Fig. 11.11 (b) in its own 2D coordinates, the
 * parallelogram s = l1·p + l2·q and the heights h1, h2 of the proof, the
 * stereographic picture of S³ (with points near the pole turned into arrows
 * to infinity, ±1, ±i, ±j, ±k where they land, and what the camera frames),
 * the speed curves of slerp, nlerp and lerp with how far nlerp falls behind,
 * and the warm-up's projections of a circle, a sphere and S³. Each part has its
 * file (geometry, proof, speed, picture, warmupModel, re-exported here);
 * `slerpModel` gathers them for one state, and the chapter's URL parameters are
 * declared here. Pure: no DOM, no three.js.
 */
import { lastOf } from '../../app/memo';
import type { KitOf } from '../../app/chapter';
import { playParam } from '../../app/play';
import { boolParam, enumParam, listParam, numberParam, quatParam, type StateOf } from '../../app/params';
import { IDENTITY, negate, normalize, type Quat } from '../../math/quaternion';
import { radToDeg } from '../../math/vector';
import type { QuatEditMode } from '../../ui/quatEditor';
import type { SlerpKey } from './text.en';
import {
  POLES,
  resolvePole,
  poleName,
  shownName,
  type Placed,
  placePoint,
  type SlerpPath,
  slerpPath,
} from './geometry';
import { type SlerpPoint, slerpPoint } from './proof';
import { type SpeedCurves, speedCurves, type NlerpGap, nlerpGap } from './speed';
import {
  type SpherePicture,
  FRAMES,
  spherePicture,
  type ReferenceGrid,
  referenceGrid,
  type CircleTicks,
  circleTicks,
} from './picture';
import { WARM_STEPS, type WarmStep, type Warmup, warmup } from './warmupModel';
export * from './geometry';
export * from './proof';
export * from './speed';
export * from './picture';
export * from './warmupModel';
// --- The chapter's state and its model.

/** What the comparisons can add to slerp. */
export const COMPARISONS = ['nlerp', 'lerp'] as const;
/** How the quaternion editors set p and q. */
export const EDIT_MODES = ['euler', 'axis', 'components'] as const satisfies readonly QuatEditMode[];
/** The default q: a 120° turn about the oblique axis (1, 1, 1), which carries x to y, y to z and z to x. */
export const DEFAULT_Q: Quat = { x: 0.5, y: 0.5, z: 0.5, w: 0.5 };

export const params = [
  quatParam('p', IDENTITY),
  quatParam('q', DEFAULT_Q),
  numberParam('t', { default: 0.3, min: 0, max: 1, decimals: 4 }),
  enumParam('pole', POLES, 'auto'),
  boolParam('long', false),
  listParam('show', COMPARISONS, ['nlerp']),
  enumParam('pmode', EDIT_MODES, 'euler'),
  enumParam('qmode', EDIT_MODES, 'euler'),
  enumParam('frame', FRAMES, 'arc'),
  enumParam('warm', WARM_STEPS, '1'),
  numberParam('warmangle', { default: 60, min: -180, max: 180, decimals: 2 }),
] as const;

/** Not in the URL: bumped to aim the S³ camera again when the framing asked for is the one in use. */
export interface SlerpLocal {
  readonly reframe: number;
}
export const slerpLocal = (): SlerpLocal => ({ reframe: 0 });

/** Play: t to 1 at the pace of 0 → 1 in 4 seconds; with reduced motion a press steps t by 0.1. */
export const play = playParam('t', { seconds: 4, reducedStep: 0.1 });

export type SlerpState = StateOf<typeof params> & SlerpLocal;
export type SlerpKit = KitOf<typeof params, SlerpModel, SlerpKey, SlerpLocal>;

/** A starting point: p, q, t and the way. */
export interface Preset {
  readonly id: 'default' | 'half' | 'far' | 'near' | 'wide';
  readonly p: Quat;
  readonly q: Quat;
  readonly t: number;
  readonly long?: boolean;
}

/** Starting points worth a look, declared as data. */
export const PRESETS: readonly Preset[] = [
  { id: 'default', p: IDENTITY, q: DEFAULT_Q, t: 0.3 },
  // The example of the issue: 90° about y, halfway: s = (0, sin 22.5°, 0, cos 22.5°).
  { id: 'half', p: IDENTITY, q: { x: 0, y: 0.7071068, z: 0, w: 0.7071068 }, t: 0.5 },
  // 240° about z: p·q = −½, so slerp takes −q, the 120° turn the other way.
  { id: 'far', p: IDENTITY, q: { x: 0, y: 0, z: 0.866025, w: -0.5 }, t: 0.5 },
  // 2·10⁻⁶ rad about z: p·q > 1 − 10⁻¹², inside slerp's fallback.
  { id: 'near', p: IDENTITY, q: { x: 0, y: 0, z: 0.000001, w: 1 }, t: 0.5 },
  // 300° about z the long way: φ = 150°, where nlerp's curve bends plainly away from slerp's line.
  { id: 'wide', p: IDENTITY, q: { x: 0, y: 0, z: 0.5, w: -0.8660254 }, t: 0.25, long: true },
];

/** What choosing a preset changes: p, q, t and the way (the short one unless it says otherwise). */
export const presetPatch = (preset: Preset): Partial<SlerpState> => ({
  p: preset.p,
  q: preset.q,
  t: preset.t,
  long: preset.long ?? false,
});

/** The preset where nlerp's bend is plain, named where the speed plot shows too little of it. */
export const WIDE_PRESET = PRESETS.find((preset) => preset.id === 'wide')!;

/** The naive acos(p·q) is worth pointing out once it has lost this much of φ (relative). */
export const NAIVE_VISIBLE_ERROR = 1e-12;
/** Below this sin φ the p ≈ q figure says that φ is tiny but still exact. */
const TINY_SIN = 1e-3;

/** What the p ≈ q figure says: slerp's fallback, a tiny but exact φ, or nothing special. */
export type NearCase = 'fallback' | 'accurate' | 'normal';
/** What the naive acos version gets: NaN (0/0), fewer digits of φ, or the same coefficients. */
export type NaiveCase = 'nan' | 'digits' | 'same';
/** The note under the proof: slerp's fallback, q = −p the long way, a plane picked among many, or none. */
export type ProofCase = 'fallback' | 'antipodal' | 'arbitrary' | null;

export interface SlerpModel {
  readonly path: SlerpPath;
  readonly point: SlerpPoint;
  readonly curves: SpeedCurves;
  readonly ticks: CircleTicks;
  /** The pole in use, its name as written (−1, i, …; '' when it has none), and the picture of S³ from it. */
  readonly pole: Quat;
  readonly poleText: string;
  readonly picture: SpherePicture;
  readonly grid: ReferenceGrid;
  /** Where s lands in the picture. */
  readonly sPlaced: Placed;
  /** The orientation the teapot shows: s as a unit quaternion. */
  readonly teapot: Quat;
  readonly showNlerp: boolean;
  readonly showLerp: boolean;
  /** φ and θ in degrees. */
  readonly phiDeg: number;
  readonly thetaDeg: number;
  /** The points (p, q, −p, −q, s) drawn as arrows off to infinity, and those at the pole itself. */
  readonly farNames: readonly string[];
  readonly poleNames: readonly string[];
  /** The speed readouts in degrees: turned from p so far, and the angular speed per unit of t (null: nlerp undefined). */
  readonly speed: {
    readonly slerp: number;
    readonly nlerp: number | null;
    readonly rate: number;
    readonly nlerpRate: number | null;
  };
  /** lerp's shortest length, at t = ½: cos(φ/2). */
  readonly lerpMin: number;
  readonly near: NearCase;
  readonly naive: NaiveCase;
  /** How much of φ the naive acos version loses (relative). */
  readonly naiveError: number;
  readonly proof: ProofCase;
  /** How far nlerp lags behind slerp on this path. */
  readonly gap: NlerpGap;
  /** The name of the point opposite the pole, which lands at the centre ('' when it has none). */
  readonly centreText: string;
  readonly warmup: Warmup;
}

const pathOf = lastOf((p: Quat, q: Quat, long: boolean) => {
  const path = slerpPath(p, q, long);
  const curves = speedCurves(path);
  return { path, curves, ticks: circleTicks(path), gap: nlerpGap(curves, path.turn) };
});
// The path comes from pathOf, the same object while p, q and the way stay: compared at once.
const pictureOf = lastOf((path: SlerpPath, pole: Quat) => spherePicture(path, pole));
const gridOf = lastOf(referenceGrid);
const warmupOf = lastOf((step: WarmStep, alphaDeg: number) => warmup(step, alphaDeg));

const placedNames = (points: Readonly<Record<string, Placed>>, kind: Placed['kind']) =>
  Object.entries(points)
    .filter(([, placed]) => placed.kind === kind)
    .map(([name]) => name);

export function slerpModel(state: SlerpState): SlerpModel {
  const { path, curves, ticks, gap } = pathOf(state.p, state.q, state.long);
  const pole = resolvePole(state.pole, path.p, path.q);
  const picture = pictureOf(path, pole);
  const point = slerpPoint(path, state.t);
  const sPlaced = placePoint(point.s, pole);
  const points = {
    p: picture.points.p,
    q: picture.points.q,
    '−p': picture.points.negP,
    '−q': picture.points.negQ,
    s: sPlaced,
  };
  const naive = point.naive;
  const naiveError = path.phi > 0 ? Math.abs(naive.phi - path.phi) / path.phi : 0;
  return {
    path,
    point,
    curves,
    ticks,
    pole,
    poleText: shownName(poleName(pole) ?? ''),
    centreText: shownName(poleName(negate(pole)) ?? ''),
    picture,
    grid: gridOf(pole),
    sPlaced,
    teapot: normalize(point.s),
    showNlerp: state.show.includes('nlerp'),
    showLerp: state.show.includes('lerp'),
    phiDeg: radToDeg(path.phi),
    thetaDeg: radToDeg(path.theta),
    farNames: placedNames(points, 'far'),
    poleNames: placedNames(points, 'pole'),
    speed: {
      slerp: radToDeg(point.turnSlerp),
      nlerp: point.turnNlerp === null ? null : radToDeg(point.turnNlerp),
      rate: radToDeg(point.speedSlerp),
      nlerpRate: point.speedNlerp === null ? null : radToDeg(point.speedNlerp),
    },
    lerpMin: Math.cos(path.phi / 2),
    near: point.linearFallback ? 'fallback' : point.sinPhi < TINY_SIN ? 'accurate' : 'normal',
    naive: !(Number.isFinite(naive.l1) && Number.isFinite(naive.l2))
      ? 'nan'
      : naiveError > NAIVE_VISIBLE_ERROR
        ? 'digits'
        : 'same',
    naiveError,
    proof: point.linearFallback ? 'fallback' : point.antipodal ? 'antipodal' : path.planeArbitrary ? 'arbitrary' : null,
    gap,
    warmup: warmupOf(state.warm, state.warmangle),
  };
}

/** What `data-state` carries beside the state: the numbers the page shows (rounded to its 4 decimals by the runtime). */
export function publishSlerp(model: SlerpModel): Readonly<Record<string, unknown>> {
  const { s } = model.point;
  const q4 = (u: Quat) => [u.x, u.y, u.z, u.w];
  return {
    s: q4(s),
    dot: model.path.dot,
    phi: model.phiDeg,
    theta: model.thetaDeg,
    l1: model.point.l1,
    l2: model.point.l2,
    farSide: model.path.farSide,
    flipped: model.path.flipped,
    linearFallback: model.point.linearFallback,
    poleUsed: q4(model.pole),
    teapotQuat: q4(model.teapot),
    circleS: model.point.circle.s,
    gap: radToDeg(model.gap.turn),
    warmImage: model.warmup.current.image,
  };
}
