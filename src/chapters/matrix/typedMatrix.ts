/** A typed 3×3 matrix: parsed, rounded as the URL keeps it, checked as a rotation and corrected to the nearest one. Pure. */
import { typedNumber } from '../../app/exact';
import { checkRotation, mapMatrix, mat3FromArray, nearestRotation, type Mat3, type Mat4 } from '../../math/matrix';
import { fromRotationMatrix, type Quat } from '../../math/quaternion';
import { MATRIX_DECIMALS, TYPED_TOLERANCE } from './entries';

export type TypedMatrix =
  | { readonly kind: 'notNumber'; readonly row: number; readonly col: number }
  /** The rows are not orthonormal (within TYPED_TOLERANCE), whatever the determinant. */
  | { readonly kind: 'notOrthonormal'; readonly orthonormalError: number; readonly determinant: number }
  /** Orthonormal rows, det M near −1: a mirror image. */
  | { readonly kind: 'reflection'; readonly orthonormalError: number; readonly determinant: number }
  /** Nearly orthonormal rows, but det M further than TYPED_TOLERANCE from +1 (every row a little too long or short). */
  | { readonly kind: 'determinant'; readonly orthonormalError: number; readonly determinant: number }
  | {
      readonly kind: 'rotation';
      /** The nine numbers as typed (rounded to MATRIX_DECIMALS). */
      readonly typed: Mat3;
      /** The rotation nearest to them (polar decomposition): what is converted and shown. */
      readonly matrix: Mat3;
      readonly q: Quat;
      readonly orthonormalError: number;
      readonly determinant: number;
      /** ‖R − M‖ (Frobenius): how far the correction moved the typed matrix (0 for a rotation). */
      readonly correction: number;
      /** The largest change of one entry, |R − M| at its largest. */
      readonly largestChange: number;
    };

/**
 * Checks nine numbers (row by row) as a rotation, within TYPED_TOLERANCE in
 * both MMᵀ = I and det M = +1 (det −1 is a reflection). A rotation is
 * replaced by its nearest rotation (nearestRotation, the polar decomposition:
 * unlike Gram–Schmidt it is the closest one, and it treats the three rows
 * alike), and the size of that correction is kept to be shown.
 */
export function checkTypedMatrix(entries: readonly number[]): TypedMatrix {
  const values = mat3FromArray(entries);
  const { orthonormalError, determinant } = checkRotation(values, TYPED_TOLERANCE);
  if (!(orthonormalError <= TYPED_TOLERANCE)) return { kind: 'notOrthonormal', orthonormalError, determinant };
  if (determinant < 0) return { kind: 'reflection', orthonormalError, determinant };
  const nearest = Math.abs(determinant - 1) <= TYPED_TOLERANCE ? nearestRotation(values) : null;
  if (!nearest) return { kind: 'determinant', orthonormalError, determinant };
  const largestChange = Math.max(...nearest.rotation.map((v, k) => Math.abs(v - values[k]!)));
  return {
    kind: 'rotation',
    typed: values,
    matrix: nearest.rotation,
    q: fromRotationMatrix(nearest.rotation),
    orthonormalError,
    determinant,
    correction: nearest.correction,
    largestChange,
  };
}

/**
 * Parses nine typed texts (row by row: decimals or exact forms such as √2/2), rounds them to the
 * MATRIX_DECIMALS the URL keeps (so a reload shows the same), then checks
 * them; the first text that is not a number is named.
 */
export function parseTypedMatrix(texts: readonly string[]): TypedMatrix {
  const values: number[] = [];
  for (let k = 0; k < 9; k++) {
    const value = typedNumber(texts[k] ?? '');
    if (value === null) return { kind: 'notNumber', row: Math.floor(k / 3) + 1, col: (k % 3) + 1 };
    values.push(value);
  }
  return checkTypedMatrix(roundMatrix(mat3FromArray(values)));
}

/** Rounds to the decimals a typed matrix is written with. */
export function roundMatrix<M extends Mat3 | Mat4>(m: M, decimals = MATRIX_DECIMALS): M {
  const k = 10 ** decimals;
  return mapMatrix(m, (v) => {
    const r = Math.round(v * k) / k;
    if (!Number.isFinite(r)) return v; // beyond ~1e302: nothing to round, and checkRotation reports it
    return r === 0 ? 0 : r;
  });
}
