/**
 * Pictures of the unit 3-sphere S³ of unit quaternions, for the slerp chapter:
 * stereographic projection to 3D space and back, a pole chooser, and the
 * plane through p and q (the lecture's Fig. 11.11 cross-section).
 *
 * Stereographic projection from a pole N (a unit quaternion) sends the unit
 * quaternion u ≠ N to (u − (u·N)N) / (1 − u·N), a point of the 3-space
 * orthogonal to N, written in the basis b_k = −e_k N (e_k = i, j, k). In that
 * basis the coordinates are simply the vector part of −u N*, divided by
 * 1 − u·N. For the default pole N = (0, 0, 0, −1) the basis is i, j, k and
 * (x, y, z, w) goes to (x, y, z)/(1 + w): the identity lands at the centre,
 * and −1 at infinity. Great circles become circles or lines.
 *
 * @module
 */

import type { Quat } from './quaternion';
import type { Vec3 } from './vector';
import { dot, multiply, normalize, towards } from './quaternion';
import { requireFiniteQuat, requireFiniteVec3 } from './validate';

/** The default pole (0, 0, 0, −1): identity at the centre of the picture. */
export const DEFAULT_POLE: Quat = { x: 0, y: 0, z: 0, w: -1 };

/** −u N* as a quaternion: the isometry of R⁴ that moves N to (0, 0, 0, −1). */
function toSouthPole(u: Quat, pole: Quat): Quat {
  const r = multiply(u, { x: -pole.x, y: -pole.y, z: -pole.z, w: pole.w });
  return { x: -r.x, y: -r.y, z: -r.z, w: -r.w };
}

/** The pole as a unit quaternion; a RangeError when it is zero or not finite. */
function unitPole(where: string, pole: Quat): Quat {
  requireFiniteQuat(where, 'pole', pole);
  return normalize(pole);
}

/**
 * The stereographic image of the unit quaternion u from `pole` (default
 * DEFAULT_POLE; normalized first, so any non-zero direction will do). Points
 * close to the pole go far out; the pole itself has no image: null. (The view
 * draws a point that comes back farther than it can show as an arrow to
 * infinity in that point's direction.) u is assumed unit.
 * @throws RangeError when the pole is zero or not finite
 */
export function stereographicProject(u: Quat, pole: Quat = DEFAULT_POLE): Vec3 | null {
  const n = unitPole('stereographicProject', pole);
  const r = toSouthPole(u, n);
  // 1 − u·N = |u − N|²/2 for unit u, N: the difference keeps its digits next to the pole.
  const dx = u.x - n.x,
    dy = u.y - n.y,
    dz = u.z - n.z,
    dw = u.w - n.w;
  const denom = (dx * dx + dy * dy + dz * dz + dw * dw) / 2;
  if (denom === 0) return null;
  return { x: r.x / denom, y: r.y / denom, z: r.z / denom };
}

/**
 * The inverse of stereographicProject: the unit quaternion whose image from
 * `pole` is v. From the south pole, v ↦ (2v, 1 − |v|²) / (1 + |v|²); then
 * moved back by u = −p N.
 * @throws RangeError when v or the pole is not finite, or the pole is zero
 */
export function stereographicUnproject(v: Vec3, pole: Quat = DEFAULT_POLE): Quat {
  requireFiniteVec3('stereographicUnproject', 'v', v);
  const n = unitPole('stereographicUnproject', pole);
  const v2 = v.x * v.x + v.y * v.y + v.z * v.z;
  const k = 2 / (1 + v2);
  const p = { x: k * v.x, y: k * v.y, z: k * v.z, w: (1 - v2) / (1 + v2) };
  const r = multiply(p, n);
  return { x: -r.x, y: -r.y, z: -r.z, w: -r.w };
}

/**
 * The 24 candidate poles, in the order ties are decided: the 8 axis points
 * ±w, ±x, ±y, ±z (−w first, the default) and the 16 points (±½, ±½, ±½, ±½),
 * together the vertices of the 24-cell, spread evenly over S³.
 */
export const POLE_CANDIDATES: readonly Quat[] = (() => {
  const axes: Quat[] = [
    DEFAULT_POLE,
    { x: 0, y: 0, z: 0, w: 1 },
    { x: 1, y: 0, z: 0, w: 0 },
    { x: -1, y: 0, z: 0, w: 0 },
    { x: 0, y: 1, z: 0, w: 0 },
    { x: 0, y: -1, z: 0, w: 0 },
    { x: 0, y: 0, z: 1, w: 0 },
    { x: 0, y: 0, z: -1, w: 0 },
  ];
  const halves: Quat[] = [];
  for (let bits = 0; bits < 16; bits++) {
    const c = (b: number) => ((bits >> b) & 1 ? -0.5 : 0.5);
    halves.push({ x: c(3), y: c(2), z: c(1), w: c(0) });
  }
  return [...axes, ...halves];
})();

/**
 * A pole that keeps every given point, and its negative (the same rotation),
 * well away from infinity: of POLE_CANDIDATES, the one whose largest |c·p|
 * over the points is smallest (first candidate on ties, so deterministic).
 * For a single point the pole is at least 60° from ±p on S³ (|c·p| ≤ ½:
 * the four axis candidates' (c·p)² add up to 1). With no points,
 * DEFAULT_POLE. Points are assumed unit.
 * @throws RangeError when a point is not finite
 */
export function choosePole(points: readonly Quat[]): Quat {
  points.forEach((p, i) => requireFiniteQuat('choosePole', 'points', p, i));
  let best = POLE_CANDIDATES[0]!;
  let bestScore = Infinity;
  for (const c of POLE_CANDIDATES) {
    let worst = 0;
    for (const p of points) worst = Math.max(worst, Math.abs(dot(c, p)));
    if (worst < bestScore) {
      bestScore = worst;
      best = c;
    }
  }
  return best;
}

/**
 * An orthonormal basis of the plane through 0, p and q in R⁴, the plane of
 * the great circle slerp follows: e1 = p and e2 = towards(p, q), the unit
 * part of q orthogonal to p. Every point of the circle is cos θ·e1 + sin θ·e2,
 * with q at θ = φ (cos φ = p·q). When q = ±p the plane is not determined and
 * e2 = perpendicular(p), chosen deterministically. p is assumed unit.
 * @throws RangeError when p or q is not finite
 */
export function greatCircleBasis(p: Quat, q: Quat): { e1: Quat; e2: Quat } {
  requireFiniteQuat('greatCircleBasis', 'p', p);
  requireFiniteQuat('greatCircleBasis', 'q', q);
  return { e1: p, e2: towards(p, q) };
}
