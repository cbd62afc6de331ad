/**
 * The matrix chapter's shared terms (components, the decimals written, the tolerances) and the lecture's 4×4 matrix of
 * q entry by entry, each with its formula in q's components. Indices are the lecture's, 1-based. Pure.
 */
import { type Mat4 } from '../../math/matrix';
import { toMatrix4, type Quat } from '../../math/quaternion';

export type Component = 'x' | 'y' | 'z' | 'w';
export const COMPONENTS: readonly Component[] = ['x', 'y', 'z', 'w'];

/**
 * A result that differs from the right one by at least this much shows in the
 * 4 decimals the page prints (half a unit in the last place), so the student
 * can see it is wrong.
 */
export const VISIBLE_ERROR = 5e-5;

/** Decimals of a typed matrix as it is written to the URL and the input fields. */
export const MATRIX_DECIMALS = 6;

/**
 * How far a typed matrix may be from a rotation and still be taken for one,
 * in both the largest entry of MMᵀ − I and |det M − 1|. A rotation copied
 * with the 4 decimals the page prints has each entry off by up to 5·10⁻⁵,
 * which moves MMᵀ by less than 2√3·5·10⁻⁵ ≈ 1.8·10⁻⁴ and det M by less than
 * 3√3·5·10⁻⁵ ≈ 2.6·10⁻⁴ (the cofactors of a rotation are its entries); so
 * 5·10⁻⁴ takes any such copy, and still refuses a slip of 0.001.
 */
export const TYPED_TOLERANCE = 5e-4;

/** Row i, column j (1-based, as the lecture) of a Mat4. */
export function at4(m: Mat4, i: number, j: number): number {
  return m[4 * (i - 1) + (j - 1)]!;
}

/** One entry of the lecture's 4×4 matrix: where it sits, its formula's parts and its value. */
export interface EntryFormula {
  /** 1-based row and column. */
  readonly row: number;
  readonly col: number;
  /** The entry as it is computed from q: one of the three shapes the lecture's matrix has. */
  readonly shape:
    | { readonly kind: 'diagonal'; readonly a: Component; readonly b: Component } // 1 − 2(q_a² + q_b²)
    | {
        readonly kind: 'off';
        readonly a: Component;
        readonly b: Component;
        readonly sign: 1 | -1;
        readonly c: Component;
      }; // 2(q_a q_b ± q_w q_c)
  readonly value: number;
}

/** The formulas of the upper 3×3 block of the lecture's matrix, row by row (the last row and column are 0, 0, 0, 1). */
const SHAPES: readonly EntryFormula['shape'][] = [
  { kind: 'diagonal', a: 'y', b: 'z' },
  { kind: 'off', a: 'x', b: 'y', sign: -1, c: 'z' },
  { kind: 'off', a: 'x', b: 'z', sign: 1, c: 'y' },
  { kind: 'off', a: 'x', b: 'y', sign: 1, c: 'z' },
  { kind: 'diagonal', a: 'x', b: 'z' },
  { kind: 'off', a: 'y', b: 'z', sign: -1, c: 'x' },
  { kind: 'off', a: 'x', b: 'z', sign: -1, c: 'y' },
  { kind: 'off', a: 'y', b: 'z', sign: 1, c: 'x' },
  { kind: 'diagonal', a: 'x', b: 'y' },
];

/** Evaluates one entry's formula with q's numbers (what the student checks by hand). */
export function evaluateShape(shape: EntryFormula['shape'], q: Quat): number {
  if (shape.kind === 'diagonal') return 1 - 2 * (q[shape.a] ** 2 + q[shape.b] ** 2);
  return 2 * (q[shape.a] * q[shape.b] + shape.sign * q.w * q[shape.c]);
}

/** The nine entries of the rotation part, each with its formula and its value from toMatrix4 (q unit). */
export function entryFormulas(q: Quat): EntryFormula[] {
  const m = toMatrix4(q);
  return SHAPES.map((shape, k) => {
    const row = Math.floor(k / 3) + 1,
      col = (k % 3) + 1;
    return { row, col, shape, value: at4(m, row, col) };
  });
}
