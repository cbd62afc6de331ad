/**
 * The lecture's proof at one t (Fig. 11.11 b): s = l₁p + l₂q, the heights h₁ and h₂, the fallback near p = q, and
 * the same formula computed naively. Pure.
 */
import { dot, lerp, negate, nlerpOrNull, norm, slerpDetails, type Quat } from '../../math/quaternion';
import { turnAlongPath, type Point2, coords2d, type SlerpPath } from './geometry';

/** The lecture's formula done naively, as a textbook would code it: φ = acos(p·q), l = sin(…)/sin φ. */
export interface NaiveSlerp {
  readonly phi: number;
  readonly sinPhi: number;
  readonly l1: number;
  readonly l2: number;
}

export function naiveCoefficients(path: SlerpPath, t: number): NaiveSlerp {
  const phi = Math.acos(Math.min(1, Math.max(-1, dot(path.p, path.target))));
  const sinPhi = Math.sin(phi);
  return { phi, sinPhi, l1: Math.sin(phi * (1 - t)) / sinPhi, l2: Math.sin(phi * t) / sinPhi };
}

/** What depends on t as well: s and every quantity of the proof, and the comparisons. */
export interface SlerpPoint {
  readonly t: number;
  readonly s: Quat;
  readonly l1: number;
  readonly l2: number;
  readonly linearFallback: boolean;
  /** q = −p on the long way: l1, l2 are the coefficients of p and e2 (see slerpDetails). */
  readonly antipodal: boolean;
  /** The second side of the parallelogram: the target, or e2 when antipodal. */
  readonly side2: Quat;
  /** h1 = sin(φ(1 − t)) = l1 sin φ: the height of s over the line of the target. */
  readonly h1: number;
  /** h2 = sin(φt) = l2 sin φ: the height of s over the line of p. */
  readonly h2: number;
  readonly sinPhi: number;
  /** The 2D picture: p at (1, 0), the target at (cos φ, sin φ). */
  readonly circle: {
    readonly p: Point2;
    readonly target: Point2;
    readonly other: Point2;
    readonly negP: Point2;
    readonly s: Point2;
    readonly side2: Point2;
    /** The corners l1·p and l2·target of the parallelogram. */
    readonly l1p: Point2;
    readonly l2q: Point2;
    /** Feet of the heights: h2 drops onto the line of p, h1 onto the line of the target. */
    readonly foot2: Point2;
    readonly foot1: Point2;
  };
  /** nlerp at t (null when the chord passes through 0: q = −p the long way, t = ½). */
  readonly nlerp: Quat | null;
  /** lerp at t, not normalized, and its length. */
  readonly lerp: Quat;
  readonly lerpNorm: number;
  /** Rotation turned from p so far, along the path. */
  readonly turnSlerp: number;
  readonly turnNlerp: number | null;
  /** Angular speed d(turn)/dt now (radians per unit of t). */
  readonly speedSlerp: number;
  readonly speedNlerp: number | null;
  readonly naive: NaiveSlerp;
}

export function slerpPoint(path: SlerpPath, t: number): SlerpPoint {
  const opts = { shortest: !path.long };
  const d = slerpDetails(path.p, path.q, t, opts);
  const { e1, e2 } = path;
  const c2 = (u: Quat) => coords2d(u, e1, e2);
  const side2 = d.antipodal ? e2 : path.target;
  const sideV = c2(side2);
  const s2 = c2(d.result);
  const sinPhi = Math.sin(d.phi);
  const dotAlong = s2[0] * sideV[0] + s2[1] * sideV[1];
  const nl = nlerpOrNull(path.p, path.q, t, opts);
  const lp = lerp(path.p, path.q, t, opts);
  const lerpNorm = norm(lp);
  return {
    t,
    s: d.result,
    l1: d.l1,
    l2: d.l2,
    linearFallback: d.linearFallback,
    antipodal: d.antipodal,
    side2,
    h1: Math.sin(d.phi * (1 - t)),
    h2: Math.sin(d.phi * t),
    sinPhi,
    circle: {
      p: c2(path.p),
      target: c2(path.target),
      other: c2(path.other),
      negP: c2(negate(path.p)),
      s: s2,
      side2: sideV,
      l1p: [d.l1, 0],
      l2q: [d.l2 * sideV[0], d.l2 * sideV[1]],
      foot2: [s2[0], 0],
      foot1: [dotAlong * sideV[0], dotAlong * sideV[1]],
    },
    nlerp: nl,
    lerp: lp,
    lerpNorm,
    turnSlerp: turnAlongPath(path.p, d.result),
    turnNlerp: nl ? turnAlongPath(path.p, nl) : null,
    speedSlerp: 2 * path.phi,
    // nlerp's point in the plane is L(t) = (1 − t)·(1, 0) + t·(cos φ, sin φ); its angle α has dα/dt = sin φ / |L|².
    speedNlerp: lerpNorm > 0 ? (2 * Math.sin(path.phi)) / (lerpNorm * lerpNorm) : null,
    naive: naiveCoefficients(path, t),
  };
}
