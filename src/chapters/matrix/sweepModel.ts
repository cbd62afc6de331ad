/** The sweep towards 180°: a rotation's matrix written with a few decimals, and both ways back from it, along a curve of angles. Pure. */
import { mat3FromMat4, type Mat3 } from '../../math/matrix';
import { fromAxisAngle, toMatrix4, type Quat } from '../../math/quaternion';
import { degToRad, type Vec3 } from '../../math/vector';
import { quatDistance, lectureSteps, robustParts } from './wayBack';
import { roundMatrix } from './typedMatrix';
import { HALF_TURN_AXIS } from './examples';

/** The axes the sweep turns about: the principal axes, and the examples' (1, 2, 2)/3. */
export const SWEEP_AXES = {
  x: { x: 1, y: 0, z: 0 },
  y: { x: 0, y: 1, z: 0 },
  z: { x: 0, y: 0, z: 1 },
  '122': { x: HALF_TURN_AXIS.x / 3, y: HALF_TURN_AXIS.y / 3, z: HALF_TURN_AXIS.z / 3 },
} as const satisfies Record<string, Vec3>;
export type SweepAxis = keyof typeof SWEEP_AXES;
export const SWEEP_AXIS_IDS = Object.keys(SWEEP_AXES) as SweepAxis[];
/** The decimals the swept matrix is written with: as the page prints it, or as a link keeps it. */
export const SWEEP_DIGITS = ['4', '6'] as const;
export type SweepDigits = (typeof SWEEP_DIGITS)[number];
/** The sweep's angles, degrees: from a quarter turn to the half turn. */
export const SWEEP_RANGE = { min: 90, max: 180 } as const;
/** The plot's nearest approach to 180° short of the half turn itself (the sweep's 0.01° step), degrees. */
export const SWEEP_CLOSEST = 0.01;
/** Samples for each tenfold step towards 180° in the plot. */
const SAMPLES_PER_DECADE = 40;

/** The matrix of a turn by `degrees` about the unit `axis`, written with `digits` decimals, as one copies it from a page. */
export function writtenMatrix(degrees: number, axis: Vec3, digits: number): Mat3 {
  return roundMatrix(mat3FromMat4(toMatrix4(fromAxisAngle(axis, degToRad(degrees)))), digits);
}

/** How far each way back lands from the exact q of a turn, from its matrix written with a few decimals. */
export interface SweepPoint {
  readonly degrees: number;
  /** Largest component error of the lecture's q as its steps give it (quatDistance); NaN when they give no number. */
  readonly lecture: number;
  /** The same for the robust method's q (before normalizing, after the sign rule). */
  readonly robust: number;
}

/** The sweep at one angle: the numbers behind its point, shown beside the plot. */
export interface SweepAt extends SweepPoint {
  /** The exact q of the turn (q_w ≥ 0 up to 180°). */
  readonly truth: Quat;
  /** The turn's matrix as written. */
  readonly matrix: Mat3;
  readonly lectureQ: Quat;
  readonly robustQ: Quat;
  /** 4q_w as the lecture's method finds it in the written matrix: what it divides by. */
  readonly divisor: number;
}

/**
 * Both ways back from the matrix of a turn by `degrees` (≤ 180) about the
 * unit `axis`, written with `digits` decimals, set against the exact q. The
 * lecture's divides the rounding of the entries by 4q_w, which goes to 0 at
 * 180°; the robust one never divides by less than 2.
 */
export function sweepAt(degrees: number, axis: Vec3, digits: number): SweepAt {
  const truth = fromAxisAngle(axis, degToRad(degrees));
  const matrix = writtenMatrix(degrees, axis, digits);
  const lecture = lectureSteps(matrix);
  const { raw } = robustParts(matrix);
  const robustQ = raw.w < 0 ? { x: -raw.x, y: -raw.y, z: -raw.z, w: -raw.w } : raw;
  return {
    degrees,
    truth,
    matrix,
    lectureQ: lecture.result,
    robustQ,
    divisor: lecture.divisor,
    lecture: quatDistance(lecture.result, truth),
    robust: quatDistance(robustQ, truth),
  };
}

/**
 * The sweep's curve: from 90° towards 180°, evenly spaced in the logarithm of
 * 180° − θ (so each tenfold step closer gets as much room) down to
 * SWEEP_CLOSEST, then the half turn itself.
 */
export function sweepCurve(axis: Vec3, digits: number): SweepPoint[] {
  const farthest = 180 - SWEEP_RANGE.min;
  const steps = Math.ceil(Math.log10(farthest / SWEEP_CLOSEST) * SAMPLES_PER_DECADE);
  const degrees = Array.from(
    { length: steps + 1 },
    (_, k) => 180 - farthest * (SWEEP_CLOSEST / farthest) ** (k / steps),
  );
  return [...degrees, 180].map((d) => {
    const { lecture, robust } = sweepAt(d, axis, digits);
    return { degrees: d, lecture, robust };
  });
}

// The curve depends on the axis and the decimals only: kept while the angle moves.
let lastCurve: { readonly key: string; readonly curve: readonly SweepPoint[] } | null = null;
export function curveFor(axis: SweepAxis, digits: SweepDigits): readonly SweepPoint[] {
  const key = `${axis} ${digits}`;
  if (lastCurve?.key !== key) lastCurve = { key, curve: sweepCurve(SWEEP_AXES[axis], Number(digits)) };
  return lastCurve.curve;
}
