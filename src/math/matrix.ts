/**
 * 3×3 and 4×4 matrices as the lecture prints them: flat, row-major, readonly.
 * `m[3*i + j]` (Mat3) or `m[4*i + j]` (Mat4) is row i, column j, 0-based (the
 * lecture's m_ij is 1-based, so its m21 is `m[3*1 + 0]`). Matrices act on
 * column vectors: v' = M v. (three.js's `Matrix4.elements` are column-major;
 * only `src/scene/` converts.)
 *
 * Products and transposes assume valid input; checkRotation and the
 * constructors from user data check it.
 *
 * @module
 */

import type { Vec3 } from './vector';
import { requireFinite, requireMatrix } from './validate';

/**
 * A 3×3 matrix: 9 numbers, row-major (`m[3*i + j]` is row i, column j), as a
 * readonly tuple, so that a Mat4 (or an array of unknown length) is a type
 * error where a Mat3 is expected. Entries have no unit (a rotation's are
 * cosines and sines).
 */
export type Mat3 = readonly [number, number, number, number, number, number, number, number, number];
/**
 * A 4×4 matrix: 16 numbers, row-major (`m[4*i + j]` is row i, column j), as a
 * readonly tuple, so that a Mat3 is a type error where a Mat4 is expected.
 */
export type Mat4 = readonly [
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
  number,
];

/**
 * How far a matrix may be from a rotation and still count as one, in both
 * the largest entry of MMᵀ − I and |det M − 1|. 1e-5 accepts a rotation
 * written out with 6 decimals (the URL's precision: each entry off by at most
 * 5e-7, which moves MMᵀ by at most ~3e-6), and rejects anything a student
 * could tell apart from a rotation by eye.
 */
export const ROTATION_TOLERANCE = 1e-5;

/**
 * Row i, column j (0-based, i, j < 3) of a Mat3 or Mat4: the same rotation
 * entry whichever the size. Assumes valid input.
 */
export function matrixEntry(m: Mat3 | Mat4, i: number, j: number): number {
  return m[(m.length === 16 ? 4 : 3) * i + j]!;
}

/**
 * Nine numbers from outside src/math (a URL, typed fields), row by row, as a Mat3.
 * @throws RangeError unless m is 9 finite numbers
 */
export function mat3FromArray(m: readonly number[]): Mat3 {
  requireMatrix('mat3FromArray', m, [9]);
  return m as Mat3;
}

/**
 * Sixteen numbers from outside src/math, row by row, as a Mat4.
 * @throws RangeError unless m is 16 finite numbers
 */
export function mat4FromArray(m: readonly number[]): Mat4 {
  requireMatrix('mat4FromArray', m, [16]);
  return m as Mat4;
}

/** The matrix of f(m[k], k) for every entry k, of the same size as m (Array.map, typed). */
export function mapMatrix<M extends Mat3 | Mat4>(m: M, f: (value: number, index: number) => number): M {
  return (m as readonly number[]).map(f) as readonly number[] as M;
}

/** The 3×3 identity. */
export const IDENTITY3: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
/** The 4×4 identity. */
export const IDENTITY4: Mat4 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * Rotation by `a` radians about x (right-handed: y towards z), as the
 * lecture's R_x. Assumes a finite angle.
 */
export function rotationX(a: number): Mat3 {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [1, 0, 0, 0, c, -s, 0, s, c];
}

/** Rotation by `a` radians about y (z towards x), as the lecture's R_y. Assumes a finite angle. */
export function rotationY(a: number): Mat3 {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [c, 0, s, 0, 1, 0, -s, 0, c];
}

/** Rotation by `a` radians about z (x towards y), as the lecture's R_z. Assumes a finite angle. */
export function rotationZ(a: number): Mat3 {
  const c = Math.cos(a),
    s = Math.sin(a);
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/** The product of two square row-major matrices of side n (n² entries, typed by the caller). */
function multiplySquare(a: readonly number[], b: readonly number[], n: number): readonly number[] {
  const out = new Array<number>(n * n);
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += a[n * i + k]! * b[n * k + j]!;
      out[n * i + j] = s;
    }
  }
  return out;
}

/** The product AB (apply B first, then A). Assumes two Mat3. */
export function multiplyMat3(a: Mat3, b: Mat3): Mat3 {
  return multiplySquare(a, b, 3) as Mat3;
}

/** The product AB (apply B first, then A). Assumes two Mat4. */
export function multiplyMat4(a: Mat4, b: Mat4): Mat4 {
  return multiplySquare(a, b, 4) as Mat4;
}

/** Mᵀ; for a rotation, its inverse. Assumes a Mat3. */
export function transposeMat3(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** det M, by the rule of Sarrus; +1 for a rotation, −1 for a reflection. Assumes a Mat3. */
export function determinantMat3(m: Mat3): number {
  return det3(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}

/** The 3×3 determinant of the rows (a b c), (d e f), (g h i). */
function det3(
  a: number,
  b: number,
  c: number,
  d: number,
  e: number,
  f: number,
  g: number,
  h: number,
  i: number,
): number {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/** M v, v as a column. Assumes a Mat3. */
export function applyMat3(m: Mat3, v: Vec3): Vec3 {
  return {
    x: m[0] * v.x + m[1] * v.y + m[2] * v.z,
    y: m[3] * v.x + m[4] * v.y + m[5] * v.z,
    z: m[6] * v.x + m[7] * v.y + m[8] * v.z,
  };
}

/** The upper-left 3×3 block of a Mat4, unchecked. */
function upper3(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}

/**
 * The upper-left 3×3 block of a Mat4 (its rotation part when it has no
 * translation or projection).
 * @throws RangeError unless m is 16 finite numbers
 */
export function mat3FromMat4(m: Mat4): Mat3 {
  requireMatrix('mat3FromMat4', m, [16]);
  return upper3(m);
}

/**
 * The Mat4 with m as its upper-left block and (0, 0, 0, 1) as last row and
 * column: the same linear map on (v, 1).
 * @throws RangeError unless m is 9 finite numbers
 */
export function mat4FromMat3(m: Mat3): Mat4 {
  requireMatrix('mat4FromMat3', m, [9]);
  return [m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1];
}

/** What checkRotation finds. */
export interface RotationCheck {
  /** true when both errors are within the tolerance: m is (close enough to) a rotation. */
  readonly ok: boolean;
  /**
   * The largest |entry| of MMᵀ − I over the upper 3×3 (0 for an orthonormal
   * matrix); for a Mat4, also the largest deviation of the last row and
   * column from (0, 0, 0, 1). NaN never occurs: non-finite input throws.
   */
  readonly orthonormalError: number;
  /** det of the upper 3×3: +1 for a rotation, −1 for a reflection, anything for a typo. */
  readonly determinant: number;
}

/** The lengths of a Mat3 and a Mat4. */
const MATRIX_LENGTHS = [9, 16] as const;

/**
 * The largest |entry| of MMᵀ − I over the upper 3×3 (and, for a Mat4, the
 * largest deviation of the last row and column from (0, 0, 0, 1)).
 * Straight-line code: fromRotationMatrix runs it on every call.
 */
function orthonormalErrorOf(m: Mat3 | Mat4): number {
  const n = m.length === 16 ? 4 : 3;
  const err = orthonormalError3(m[0], m[1], m[2], m[n], m[n + 1]!, m[n + 2]!, m[2 * n]!, m[2 * n + 1]!, m[2 * n + 2]!);
  if (n === 3) return err;
  return Math.max(
    err,
    Math.abs(m[3]),
    Math.abs(m[7]),
    Math.abs(m[11]!),
    Math.abs(m[12]!),
    Math.abs(m[13]!),
    Math.abs(m[14]!),
    Math.abs(m[15]! - 1),
  );
}

/** The largest |entry| of MMᵀ − I for the rows (a b c), (d e f), (g h i): row lengths minus 1, dots of distinct rows. */
function orthonormalError3(
  a: number,
  b: number,
  c: number,
  d: number,
  e: number,
  f: number,
  g: number,
  h: number,
  i: number,
): number {
  return Math.max(
    Math.abs(a * a + b * b + c * c - 1),
    Math.abs(d * d + e * e + f * f - 1),
    Math.abs(g * g + h * h + i * i - 1),
    Math.abs(a * d + b * e + c * f),
    Math.abs(a * g + b * h + c * i),
    Math.abs(d * g + e * h + f * i),
  );
}

/** det of the upper 3×3 of a Mat3 or Mat4. */
function upperDeterminant(m: Mat3 | Mat4): number {
  const n = m.length === 16 ? 4 : 3;
  return det3(m[0], m[1], m[2], m[n], m[n + 1]!, m[n + 2]!, m[2 * n]!, m[2 * n + 1]!, m[2 * n + 2]!);
}

/** Whether both errors are within the tolerance. (NaN, from a non-finite entry, is not.) */
function isWithin(orthonormalError: number, determinant: number, tolerance: number): boolean {
  return orthonormalError <= tolerance && Math.abs(determinant - 1) <= tolerance;
}

/**
 * How far a (typed) Mat3 or Mat4 is from a rotation: a rotation has
 * orthonormal rows (MMᵀ = I) and determinant +1.
 * @param tolerance  the largest error still accepted (default ROTATION_TOLERANCE)
 * @throws RangeError unless m is 9 or 16 finite numbers, or tolerance is not finite
 */
export function checkRotation(m: Mat3 | Mat4, tolerance: number = ROTATION_TOLERANCE): RotationCheck {
  requireMatrix('checkRotation', m, MATRIX_LENGTHS);
  requireFinite('checkRotation', 'tolerance', tolerance);
  const orthonormalError = orthonormalErrorOf(m),
    determinant = upperDeterminant(m);
  return { ok: isWithin(orthonormalError, determinant, tolerance), orthonormalError, determinant };
}

/**
 * The check of every function that needs a rotation matrix: throws unless m
 * is a Mat3 or Mat4 within ROTATION_TOLERANCE of a rotation.
 * @param where  the public function asking, for the message
 * @throws RangeError naming the wrong length, a non-finite entry, or how far m is from a rotation
 */
export function requireRotation(where: string, m: Mat3 | Mat4): void {
  // Fast path first: a NaN or ±Infinity entry makes the errors NaN or Infinity, so
  // `ok` is false, and the full entry-by-entry check then only runs to word the message.
  if (!Array.isArray(m) || (m.length !== 9 && m.length !== 16)) requireMatrix(where, m, MATRIX_LENGTHS);
  const orthonormalError = orthonormalErrorOf(m),
    determinant = upperDeterminant(m);
  if (!isWithin(orthonormalError, determinant, ROTATION_TOLERANCE)) {
    requireMatrix(where, m, MATRIX_LENGTHS);
    throw new RangeError(
      `${where}: not a rotation matrix (largest entry of MMᵀ − I is ${orthonormalError.toExponential(2)}, determinant ${determinant.toPrecision(6)}; a rotation has 0 and 1)`,
    );
  }
}

/**
 * Below this |det M| a 3×3 matrix counts as collapsed: at det M = 0 its nearest rotation is no longer unique
 * (a rank-1 M = R·aaᵀ is equally near every R·R(a, φ)), and just above 0 it is too ill-conditioned to compute.
 */
export const SINGULAR_DETERMINANT = 1e-9;

/**
 * M⁻¹ by the adjugate, (1/det M)·adj(M); null when |det M| < SINGULAR_DETERMINANT.
 * Assumes a Mat3 of finite numbers.
 */
export function inverseMat3(m: Mat3): Mat3 | null {
  const [a, b, c, d, e, f, g, h, i] = m;
  const det = det3(a, b, c, d, e, f, g, h, i);
  if (!(Math.abs(det) >= SINGULAR_DETERMINANT)) return null;
  const k = 1 / det;
  return [
    (e * i - f * h) * k,
    (c * h - b * i) * k,
    (b * f - c * e) * k,
    (f * g - d * i) * k,
    (a * i - c * g) * k,
    (c * d - a * f) * k,
    (d * h - e * g) * k,
    (b * g - a * h) * k,
    (a * e - b * d) * k,
  ];
}

/** The element-wise blend (1 − t)·A + t·B of two Mat3s; of two rotations it is no rotation in general. */
export function lerpMat3(a: Mat3, b: Mat3, t: number): Mat3 {
  return mapMatrix(a, (v, k) => (1 - t) * v + t * b[k]!);
}

/** What nearestRotation finds. */
export interface NearestRotation {
  /** The rotation closest to M in the Frobenius norm (the orthogonal factor of M's polar decomposition). */
  readonly rotation: Mat3;
  /** ‖R − M‖_F: how far M had to move to become a rotation (0 for a rotation). */
  readonly correction: number;
}

/**
 * The rotation nearest to a 3×3 matrix M: the orthogonal factor R of the
 * polar decomposition M = R·S (S symmetric positive definite), found by the
 * scaled Newton iteration X ← ½(γX + X⁻ᵀ/γ) (Higham). Unlike Gram–Schmidt it
 * does not depend on the order of the rows. null when M is (nearly) singular
 * (|det M| < SINGULAR_DETERMINANT) or has det M < 0 (its nearest orthogonal
 * matrix is then a reflection, not a rotation).
 * @throws RangeError unless m is 9 finite numbers
 */
export function nearestRotation(m: Mat3): NearestRotation | null {
  requireMatrix('nearestRotation', m, [9]);
  if (!(determinantMat3(m) >= SINGULAR_DETERMINANT)) return null;
  let x: Mat3 = m;
  for (let step = 0; step < 100; step++) {
    const inverse = inverseMat3(x);
    if (!inverse) return null;
    const inverseT = transposeMat3(inverse);
    const gamma = Math.sqrt(frobenius(inverse) / frobenius(x));
    const next = mapMatrix(x, (v, k) => 0.5 * (gamma * v + inverseT[k]! / gamma));
    const moved = Math.max(...next.map((v, k) => Math.abs(v - x[k]!)));
    x = next;
    if (moved < 1e-15) break;
  }
  return { rotation: x, correction: frobenius(mapMatrix(x, (v, k) => v - m[k]!)) };
}

function frobenius(m: Mat3): number {
  return Math.sqrt(m.reduce((sum, v) => sum + v * v, 0));
}
