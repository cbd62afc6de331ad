/**
 * From a matrix back to q: the lecture's way (the trace, 4q_w, and where it breaks down near 180°), the robust way
 * (the largest of the four squares 4q_c² first), and the derivation q p q* = (M_{q*} N_q) p of eq. (11.29). Pure.
 */
import { checkRotation, mat4FromMat3, multiplyMat4, type Mat3, type Mat4 } from '../../math/matrix';
import {
  conjugate,
  fromRotationMatrix,
  leftMultiplyMatrix,
  rightMultiplyMatrix,
  rotationMatrixBranch,
  toMatrix4,
  type Quat,
  type RotationMatrixBranch,
} from '../../math/quaternion';
import { type Component, COMPONENTS, VISIBLE_ERROR, at4 } from './entries';

export type LectureStatus = 'ok' | 'wrong' | 'fails';

export interface Difference {
  /** The entry subtracted from and the one subtracted, 1-based, and their values. */
  readonly plus: { readonly row: number; readonly col: number; readonly value: number };
  readonly minus: { readonly row: number; readonly col: number; readonly value: number };
  /** plus − minus = 4 q_w q_c. */
  readonly value: number;
  /** value / (4 q_w). */
  readonly component: number;
}

export interface LectureSteps {
  /** m11, m22, m33, m44 of the 4×4 matrix. */
  readonly diagonal: readonly [number, number, number, number];
  /** Their sum, 4 q_w² (for the 3×3 block: trace + 1). */
  readonly sum: number;
  /** The 3×3 trace, 4 q_w² − 1. */
  readonly trace: number;
  /** √(sum) / 2, the positive root; NaN when the sum is negative. */
  readonly w: number;
  /** 4 q_w: every other component is divided by it. */
  readonly divisor: number;
  /** How many times an error in an entry grows in the result: 1 / (4 q_w). */
  readonly amplification: number;
  /** m32 − m23 → q_x, m13 − m31 → q_y, m21 − m12 → q_z. */
  readonly differences: { readonly x: Difference; readonly y: Difference; readonly z: Difference };
  /** The quaternion the method gives, as it comes out (not normalized). */
  readonly result: Quat;
  /** Its length (1 for a right answer). */
  readonly norm: number;
  /** Largest |component| difference from the robust result, up to sign (NaN when the result is not finite). */
  readonly error: number;
  /**
   * ok: right to the digits shown; wrong: a finite but visibly wrong q (errors
   * in the entries divided by a tiny 4q_w); fails: no number at all (q_w = 0
   * or the square root of a negative sum).
   */
  readonly status: LectureStatus;
  /** Why it fails: the sum is exactly 0 (a division by zero) or negative (no real square root). */
  readonly failure: 'zero' | 'negative' | null;
}

/** Rows and columns of the three differences, as the lecture pairs them. */
const DIFFERENCE_ENTRIES: Record<'x' | 'y' | 'z', readonly [[number, number], [number, number]]> = {
  x: [
    [3, 2],
    [2, 3],
  ],
  y: [
    [1, 3],
    [3, 1],
  ],
  z: [
    [2, 1],
    [1, 2],
  ],
};

/** Largest |a_c − b_c| over the four components, for a and for −a (the same rotation). NaN if a is not finite. */
export function quatDistance(a: Quat, b: Quat): number {
  const d = (s: number) => Math.max(...COMPONENTS.map((c) => Math.abs(s * a[c] - b[c])));
  const value = Math.min(d(1), d(-1));
  return COMPONENTS.every((c) => Number.isFinite(a[c])) ? value : NaN;
}

/**
 * The lecture's method, every intermediate number kept: the sum of the 4×4
 * diagonal is 4q_w², so q_w = √sum / 2; then m21 − m12 = 4q_w q_z,
 * m32 − m23 = 4q_w q_x and m13 − m31 = 4q_w q_y, each divided by 4q_w.
 * It never throws: near 180° (q_w → 0) the numbers it returns blow up or are
 * NaN, which is what the chapter shows. `m` is a Mat3 or Mat4 of finite
 * numbers; when it is a rotation, the result is compared with the robust one
 * (fromRotationMatrix), otherwise `error` is NaN.
 */
export function lectureSteps(m: Mat3 | Mat4): LectureSteps {
  const m4 = m.length === 9 ? mat4FromMat3(m) : m;
  const diagonal = [at4(m4, 1, 1), at4(m4, 2, 2), at4(m4, 3, 3), at4(m4, 4, 4)] as const;
  const sum = diagonal[0] + diagonal[1] + diagonal[2] + diagonal[3];
  const trace = diagonal[0] + diagonal[1] + diagonal[2];
  const w = Math.sqrt(sum) / 2;
  const divisor = 4 * w;
  const difference = (c: 'x' | 'y' | 'z'): Difference => {
    const [[pi, pj], [mi, mj]] = DIFFERENCE_ENTRIES[c];
    const plus = { row: pi, col: pj, value: at4(m4, pi, pj) };
    const minus = { row: mi, col: mj, value: at4(m4, mi, mj) };
    const value = plus.value - minus.value;
    return { plus, minus, value, component: value / divisor };
  };
  const differences = { x: difference('x'), y: difference('y'), z: difference('z') };
  const result: Quat = { x: differences.x.component, y: differences.y.component, z: differences.z.component, w };
  const norm = Math.hypot(result.x, result.y, result.z, result.w);
  const error = checkRotation(m).ok ? quatDistance(result, fromRotationMatrix(m)) : NaN;
  const finite = COMPONENTS.every((c) => Number.isFinite(result[c]));
  const status: LectureStatus = !finite ? 'fails' : error >= VISIBLE_ERROR ? 'wrong' : 'ok';
  return {
    diagonal,
    sum,
    trace,
    w,
    divisor,
    amplification: 1 / divisor,
    differences,
    result,
    norm,
    error,
    status,
    failure: sum < 0 ? 'negative' : sum === 0 ? 'zero' : null,
  };
}

// ---------------------------------------------------------------------------
// Matrix → quaternion, the robust way

export interface RobustTerm {
  /** The component this term gives. */
  readonly component: Component;
  /** Two off-diagonal entries (1-based) and whether they are added or subtracted. */
  readonly a: { readonly row: number; readonly col: number; readonly value: number };
  readonly b: { readonly row: number; readonly col: number; readonly value: number };
  readonly op: '+' | '-';
  /** (a op b) — equal to 4 · chosen · component. */
  readonly numerator: number;
  /** numerator / divisor. */
  readonly value: number;
}

export interface RobustSteps {
  /** 4q_w² = 1 + m11 + m22 + m33, 4q_x² = 1 + m11 − m22 − m33, … (each from the diagonal alone). */
  readonly squares: Readonly<Record<Component, number>>;
  /** The component whose square 4q² is largest: found first, from that square's root (rotationMatrixBranch). */
  readonly branch: RotationMatrixBranch;
  /** That component, √(4q²) / 2 (at least 1/2, since the four squares add up to 4). */
  readonly root: number;
  /** 4 · root (at least 2). */
  readonly divisor: number;
  /** The other three components, from sums and differences of off-diagonal entries. */
  readonly terms: readonly RobustTerm[];
  /** The four components before the sign rule. */
  readonly raw: Quat;
  /** True when raw had q_w < 0 and was negated (−q is the same rotation; the result keeps q_w ≥ 0). */
  readonly flipped: boolean;
  /** fromRotationMatrix(m): the same numbers after the sign rule, normalized. */
  readonly result: Quat;
}

/** Which pair of off-diagonal entries gives each component, per branch (1-based), as fromRotationMatrix uses them. */
const ROBUST_TERMS: Record<
  RotationMatrixBranch,
  readonly { component: Component; a: [number, number]; b: [number, number]; op: '+' | '-' }[]
> = {
  w: [
    { component: 'x', a: [3, 2], b: [2, 3], op: '-' },
    { component: 'y', a: [1, 3], b: [3, 1], op: '-' },
    { component: 'z', a: [2, 1], b: [1, 2], op: '-' },
  ],
  x: [
    { component: 'w', a: [3, 2], b: [2, 3], op: '-' },
    { component: 'y', a: [1, 2], b: [2, 1], op: '+' },
    { component: 'z', a: [1, 3], b: [3, 1], op: '+' },
  ],
  y: [
    { component: 'w', a: [1, 3], b: [3, 1], op: '-' },
    { component: 'x', a: [1, 2], b: [2, 1], op: '+' },
    { component: 'z', a: [2, 3], b: [3, 2], op: '+' },
  ],
  z: [
    { component: 'w', a: [2, 1], b: [1, 2], op: '-' },
    { component: 'x', a: [1, 3], b: [3, 1], op: '+' },
    { component: 'y', a: [2, 3], b: [3, 2], op: '+' },
  ],
};

/** The signs of m11, m22, m33 in 4q_c² = 1 ± m11 ± m22 ± m33. */
export const SQUARE_SIGNS: Readonly<Record<Component, readonly [1 | -1, 1 | -1, 1 | -1]>> = {
  w: [1, 1, 1],
  x: [1, -1, -1],
  y: [-1, 1, -1],
  z: [-1, -1, 1],
};

/**
 * The robust method, step by step: the four squares 4q_c² from the diagonal,
 * the root of the largest (so the divisor is at least 2), the other three
 * components from the off-diagonal entries, then the sign rule q_w ≥ 0.
 * `m` must be a rotation (as the chapter's state always is).
 */
export function robustSteps(m: Mat3 | Mat4): RobustSteps {
  const parts = robustParts(m);
  return { ...parts, flipped: parts.raw.w < 0, result: fromRotationMatrix(m) };
}

/** The robust method's steps up to its raw result; they need no rotation (the sweep runs them on a rounded one). */
export function robustParts(m: Mat3 | Mat4): Omit<RobustSteps, 'flipped' | 'result'> {
  const m4 = m.length === 9 ? mat4FromMat3(m) : m;
  const d = [at4(m4, 1, 1), at4(m4, 2, 2), at4(m4, 3, 3)] as const;
  // Added in the lecture's order (diagonal first, then the 1), so 4q_w² is the lecture's sum to the last bit.
  const square = (c: Component) =>
    SQUARE_SIGNS[c][0] * d[0] + SQUARE_SIGNS[c][1] * d[1] + SQUARE_SIGNS[c][2] * d[2] + 1;
  const squares = { x: square('x'), y: square('y'), z: square('z'), w: square('w') };
  const branch = rotationMatrixBranch(m);
  const root = Math.sqrt(Math.max(0, squares[branch])) / 2;
  const divisor = 4 * root;
  const entry = (row: number, col: number) => ({ row, col, value: at4(m4, row, col) });
  const terms = ROBUST_TERMS[branch].map(({ component, a, b, op }): RobustTerm => {
    const ea = entry(...a),
      eb = entry(...b);
    const numerator = op === '+' ? ea.value + eb.value : ea.value - eb.value;
    return { component, a: ea, b: eb, op, numerator, value: numerator / divisor };
  });
  const values: Record<Component, number> = { x: 0, y: 0, z: 0, w: 0 };
  values[branch] = root;
  for (const term of terms) values[term.component] = term.value;
  return { squares, branch, root, divisor, terms, raw: { x: values.x, y: values.y, z: values.z, w: values.w } };
}

/** Row-major indices in a Mat3 of the diagonal entries the branch is chosen by (all three for w: the trace). */
export function branchDiagonal(branch: RotationMatrixBranch): number[] {
  return branch === 'w' ? [0, 4, 8] : [{ x: 0, y: 4, z: 8 }[branch]];
}

// ---------------------------------------------------------------------------
// The derivation of eq. (11.29)

export interface Derivation {
  readonly conjugate: Quat;
  /** M_{q*}: eq. (11.27) built on q*, so that (qp)q* = M_{q*} (qp). */
  readonly left: Mat4;
  /** N_q: eq. (11.28) built on q, so that qp = N_q p. */
  readonly right: Mat4;
  /** M_{q*} N_q. */
  readonly product: Mat4;
  /** The lecture's matrix of q (toMatrix4). */
  readonly matrix: Mat4;
  /** Largest |entry| of product − matrix (0 up to rounding for a unit q). */
  readonly maxDifference: number;
  /** The first element: q_w² − q_z² − q_y² + q_x², and its unit form 1 − 2(q_y² + q_z²). */
  readonly first: { readonly expanded: number; readonly unitForm: number };
}

export function derivation(q: Quat): Derivation {
  const qc = conjugate(q);
  const left = rightMultiplyMatrix(qc);
  const right = leftMultiplyMatrix(q);
  const product = multiplyMat4(left, right);
  const matrix = toMatrix4(q);
  const maxDifference = Math.max(...product.map((v, i) => Math.abs(v - matrix[i]!)));
  return {
    conjugate: qc,
    left,
    right,
    product,
    matrix,
    maxDifference,
    first: { expanded: q.w ** 2 - q.z ** 2 - q.y ** 2 + q.x ** 2, unitForm: 1 - 2 * (q.y ** 2 + q.z ** 2) },
  };
}
