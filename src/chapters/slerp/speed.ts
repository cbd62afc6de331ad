/** The speed of slerp against nlerp and lerp along a path: the turn from p at equal steps of t, and how far nlerp falls behind. Pure. */
import { lerp, nlerpOrNull, norm, slerpDetails } from '../../math/quaternion';
import { SPEED_SAMPLES, turnAlongPath, type SlerpPath } from './geometry';

/** The speed plots: at equal steps of t, the turn from p along slerp and nlerp, and the length of lerp. */
export interface SpeedCurves {
  readonly t: readonly number[];
  readonly slerp: readonly number[];
  readonly nlerp: readonly (number | null)[];
  readonly lerpNorm: readonly number[];
}

export function speedCurves(path: SlerpPath, samples = SPEED_SAMPLES): SpeedCurves {
  const opts = { shortest: !path.long };
  const ts = Array.from({ length: samples + 1 }, (_, i) => i / samples);
  return {
    t: ts,
    slerp: ts.map((t) => turnAlongPath(path.p, slerpDetails(path.p, path.q, t, opts).result)),
    nlerp: ts.map((t) => {
      const point = nlerpOrNull(path.p, path.q, t, opts);
      return point && turnAlongPath(path.p, point);
    }),
    lerpNorm: ts.map((t) => norm(lerp(path.p, path.q, t, opts))),
  };
}

/**
 * How far nlerp falls behind slerp: the largest lead of slerp's turn over nlerp's on the first
 * half of the path (the second half mirrors it), in radians, and the t where it is.
 */
export interface NlerpGap {
  readonly turn: number;
  readonly t: number;
  /** The lead as a share of the whole turn 2φ: how plainly the plot shows the bend. */
  readonly share: number;
}

export function nlerpGap(curves: SpeedCurves, turn: number): NlerpGap {
  let best = { turn: 0, t: 0 };
  curves.t.forEach((t, i) => {
    const nl = curves.nlerp[i];
    if (t > 0.5 || nl === null || nl === undefined) return;
    const lead = curves.slerp[i]! - nl;
    if (lead > best.turn) best = { turn: lead, t };
  });
  return { ...best, share: turn > 0 ? best.turn / turn : 0 };
}

/** A bend of at least this share of the whole turn is plain on the plot (φ above about 75°). */
export const PLAIN_GAP = 0.03;
