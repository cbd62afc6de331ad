/**
 * The circle a point sweeps as it turns about an axis through the origin: the
 * picture behind the lecture's "rotate a 3D vector p about an axis u by θ".
 * p splits into its part along u, which stays, and its part across u, which
 * turns in the plane perpendicular to u:
 *
 *   p = c + a,  c = (p·u) u,  a = p − c,  and  p(θ) = c + cos θ · a + sin θ · (u × a)
 *
 * (Rodrigues' formula), which is the imaginary part of q p q* for
 * q = (sin(θ/2)·u, cos(θ/2)).
 *
 * @module
 */

import { requireFinite, requireFiniteVec3, showVec } from './validate';
import type { Vec3 } from './vector';

/** The circle p sweeps about u. All vectors in the units of p. */
export interface SweepCircle {
  /** The unit axis u. */
  readonly axis: Vec3;
  /** c = (p·u) u: the foot of p on the axis, which the rotation leaves where it is. */
  readonly centre: Vec3;
  /** a = p − c: from the centre to p, across the axis (the circle's angle 0). */
  readonly start: Vec3;
  /** u × a: a turned by 90° about u (the circle's angle 90°). */
  readonly side: Vec3;
  /** |a| = |p × u|: 0 when p lies on the axis and does not move. */
  readonly radius: number;
}

/**
 * The circle `p` sweeps when it turns about `axis` (any length but zero; it is
 * normalized here, as the lecture divides u by its length).
 * @throws RangeError when the axis is zero or anything is not finite
 */
export function sweepCircle(axis: Vec3, p: Vec3): SweepCircle {
  requireFiniteVec3('sweepCircle', 'axis', axis);
  requireFiniteVec3('sweepCircle', 'p', p);
  const length = Math.hypot(axis.x, axis.y, axis.z);
  if (!(length > 0))
    throw new RangeError(`sweepCircle: the axis ${showVec(axis)} has zero length, so it names no direction`);
  const u = { x: axis.x / length, y: axis.y / length, z: axis.z / length };
  const along = p.x * u.x + p.y * u.y + p.z * u.z;
  const centre = { x: along * u.x, y: along * u.y, z: along * u.z };
  const start = { x: p.x - centre.x, y: p.y - centre.y, z: p.z - centre.z };
  const side = { x: u.y * start.z - u.z * start.y, y: u.z * start.x - u.x * start.z, z: u.x * start.y - u.y * start.x };
  return { axis: u, centre, start, side, radius: Math.hypot(start.x, start.y, start.z) };
}

/**
 * Where p is after turning by `angle` radians about the circle's axis
 * (right-handed: counter-clockwise seen from the tip of u): c + cos θ·a + sin θ·(u × a).
 * @throws RangeError when the angle is not finite
 */
export function pointOnSweep(circle: SweepCircle, angle: number): Vec3 {
  requireFinite('pointOnSweep', 'angle', angle);
  const c = Math.cos(angle),
    s = Math.sin(angle);
  const { centre, start, side } = circle;
  return {
    x: centre.x + c * start.x + s * side.x,
    y: centre.y + c * start.y + s * side.y,
    z: centre.z + c * start.z + s * side.z,
  };
}

/**
 * Points along the circle from angle `from` to `to` (radians, either way
 * round), `stepsPerTurn` to a full turn and at least 2 segments; an arc of
 * more than a full turn is cut to one turn, as it covers the circle.
 */
export function sweepArc(circle: SweepCircle, from: number, to: number, stepsPerTurn = 96): Vec3[] {
  requireFinite('sweepArc', 'from', from);
  requireFinite('sweepArc', 'to', to);
  const turn = 2 * Math.PI;
  const end = Math.abs(to - from) > turn ? from + Math.sign(to - from) * turn : to;
  const n = Math.max(2, Math.ceil((Math.abs(end - from) / turn) * stepsPerTurn));
  return Array.from({ length: n + 1 }, (_, i) => pointOnSweep(circle, from + ((end - from) * i) / n));
}
