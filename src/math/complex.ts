/**
 * Complex numbers for 2D rotation (the lecture's "2D Rotation through Complex
 * Numbers"): the point (x, y) is p = x + yi, the rotation by θ is the unit
 * complex number q = cos θ + i sin θ, and pq is p rotated by θ, because
 * (x + yi)(cos θ + i sin θ) = (x cos θ − y sin θ) + (x sin θ + y cos θ)i.
 *
 * @module
 */

import { requireFinite, requireFiniteFields } from './validate';

/** The complex number re + im·i. */
export interface Complex {
  readonly re: number;
  readonly im: number;
}

/** A point in the plane. */
export interface Vec2 {
  readonly x: number;
  readonly y: number;
}

/** A 2×2 matrix, 4 numbers row by row: [m00, m01, m10, m11]. */
export type Mat2 = readonly number[];

/**
 * Makes re + im·i, storing what it is given.
 * @throws RangeError when a part is not finite
 */
export function complex(re: number, im: number): Complex {
  const c = { re, im };
  requireFiniteFields('complex', 'c', c, ['re', 'im']);
  return c;
}

/** The product ab = (a_re b_re − a_im b_im) + (a_re b_im + a_im b_re)i. Assumes valid input. */
export function complexMultiply(a: Complex, b: Complex): Complex {
  return { re: a.re * b.re - a.im * b.im, im: a.re * b.im + a.im * b.re };
}

/** The conjugate re − im·i (the inverse rotation, for a unit number). Assumes valid input. */
export function complexConjugate(c: Complex): Complex {
  return { re: c.re, im: -c.im };
}

/** The magnitude |c| = √(re² + im²); 1 for a rotation. Assumes valid input. */
export function complexAbs(c: Complex): number {
  return Math.hypot(c.re, c.im);
}

/** The argument atan2(im, re) in (−π, π]: the angle a unit number rotates by. Assumes valid input. */
export function complexArg(c: Complex): number {
  return Math.atan2(c.im, c.re);
}

/**
 * The unit complex number cos θ + i sin θ: rotation by θ radians
 * (counter-clockwise).
 * @throws RangeError when θ is not finite
 */
export function fromAngle(theta: number): Complex {
  requireFinite('fromAngle', 'theta', theta);
  return { re: Math.cos(theta), im: Math.sin(theta) };
}

/**
 * The 2×2 matrix of multiplication by c, row-major: [re, −im, im, re]. For
 * c = cos θ + i sin θ it is the lecture's [cos θ, −sin θ; sin θ, cos θ].
 * Assumes valid input.
 */
export function toMatrix2(c: Complex): Mat2 {
  return [c.re, -c.im, c.im, c.re];
}

/**
 * The point p rotated by θ radians about the origin, computed as the lecture
 * does: the real and imaginary parts of (x + yi)(cos θ + i sin θ).
 * @throws RangeError when θ is not finite
 */
export function rotatePoint(p: Vec2, theta: number): Vec2 {
  const r = complexMultiply({ re: p.x, im: p.y }, fromAngle(theta));
  return { x: r.re, y: r.im };
}

/**
 * The complex number of length `length` at angle θ radians:
 * length·(cos θ + i sin θ). Multiplying by it turns by θ and scales by
 * `length` (a q off the unit circle); `fromPolar(1, θ)` is `fromAngle(θ)`.
 * @throws RangeError when an argument is not finite
 */
export function fromPolar(length: number, theta: number): Complex {
  requireFinite('fromPolar', 'length', length);
  requireFinite('fromPolar', 'theta', theta);
  return { re: length * Math.cos(theta), im: length * Math.sin(theta) };
}

/**
 * The 2×2 matrix (row-major) times the column (x, y): the lecture's
 * (x′, y′) = [m00 m01; m10 m11](x, y). With `toMatrix2(q)` it gives the same
 * point as the product pq, computed the matrix way. Assumes valid input.
 */
export function applyMat2(m: Mat2, v: Vec2): Vec2 {
  return { x: m[0]! * v.x + m[1]! * v.y, y: m[2]! * v.x + m[3]! * v.y };
}
