/**
 * Everything the "Quaternion and Matrix" chapter shows, derived in one place
 * from its state: the lecture's 4×4 matrix of q with each entry's formula,
 * the lecture's step-by-step way back from a matrix to q (and where it breaks
 * down), the robust way with the branch it takes, the derivation
 * q p q* = (M_{q*} N_q) p of eq. (11.29), the check of a typed 3×3 matrix and
 * its correction to the nearest rotation, and the sweep towards 180° that
 * sets the two ways back against each other on a matrix written with a few
 * decimals; and the chapter's state (its URL parameters and local values).
 *
 * Indices in names and in what the student reads are the lecture's, 1-based
 * (m21 is row 2, column 1); the arrays are row-major and 0-based as in
 * src/math (m21 of a Mat4 is `m[4 * 1 + 0]`).
 */
import type { KitOf } from '../../app/chapter';
import { typedNumber } from '../../app/exact';
import { enumParam, numberParam, numbersParam, quatParam, type StateOf } from '../../app/params';
import { anglesToRadians, eulerToQuat } from '../../math/euler';
import {
  checkRotation,
  mat3FromMat4,
  mat4FromMat3,
  multiplyMat4,
  nearestRotation,
  type Mat3,
  type Mat4,
} from '../../math/matrix';
import {
  conjugate,
  fromAxisAngle,
  fromRotationMatrix,
  leftMultiplyMatrix,
  normalize,
  quat,
  rightMultiplyMatrix,
  rotationMatrixBranch,
  toAxisAngle,
  toMatrix4,
  type Quat,
  type RotationMatrixBranch,
} from '../../math/quaternion';
import { degToRad, radToDeg, type Vec3 } from '../../math/vector';
import type { QuatEditMode } from '../../ui/quatEditor';
import type { MatrixKey } from './text.en';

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

// ---------------------------------------------------------------------------
// Quaternion → matrix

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

// ---------------------------------------------------------------------------
// Matrix → quaternion, the lecture's way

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
function robustParts(m: Mat3 | Mat4): Omit<RobustSteps, 'flipped' | 'result'> {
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

// ---------------------------------------------------------------------------
// A typed 3×3 matrix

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
export function checkTypedMatrix(values: readonly number[]): TypedMatrix {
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
  return checkTypedMatrix(roundMatrix(values));
}

/** Rounds to the decimals a typed matrix is written with. */
export function roundMatrix(m: readonly number[], decimals = MATRIX_DECIMALS): number[] {
  const k = 10 ** decimals;
  return m.map((v) => {
    const r = Math.round(v * k) / k;
    if (!Number.isFinite(r)) return v; // beyond ~1e302: nothing to round, and checkRotation reports it
    return r === 0 ? 0 : r;
  });
}

// ---------------------------------------------------------------------------
// Examples

/** The lecture's Euler example Rz(−45°) Ry(60°) Rx(45°) (order xyz), in degrees. */
export const LECTURE_EULER = { x: 45, y: 60, z: -45 } as const;

/** The axis of the two half-turn examples: (1, 2, 2), length 3, so u = (1/3, 2/3, 2/3). */
export const HALF_TURN_AXIS = { x: 1, y: 2, z: 2 } as const;
/**
 * The angle of the "near 180°" example. Its true 4q_w² ≈ 1.2·10⁻⁷ is below
 * the rounding of its matrix written with 6 decimals, so from that matrix the
 * lecture's method gives nonsense while the robust method is right.
 */
export const NEAR_HALF_TURN_DEGREES = 179.98;

/** Exactly 180° about (1, 2, 2): q_w = 0, so the lecture's method divides 0 by 0. */
export function halfTurnQuat(): Quat {
  return normalize(quat(HALF_TURN_AXIS.x, HALF_TURN_AXIS.y, HALF_TURN_AXIS.z, 0));
}

/** The lecture's Euler example as a quaternion: the default, so the chapter opens on a familiar rotation. */
export const LECTURE_Q: Quat = eulerToQuat(anglesToRadians(LECTURE_EULER), 'xyz');

// ---------------------------------------------------------------------------
// Sweeping towards 180°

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
function curveFor(axis: SweepAxis, digits: SweepDigits): readonly SweepPoint[] {
  const key = `${axis} ${digits}`;
  if (lastCurve?.key !== key) lastCurve = { key, curve: sweepCurve(SWEEP_AXES[axis], Number(digits)) };
  return lastCurve.curve;
}

// ---------------------------------------------------------------------------
// The whole chapter

/** Below this rotation angle (radians) there is no axis to draw. */
const NO_ROTATION = 1e-9;

export interface MatrixModel {
  /** The rotation being shown (unit). */
  readonly q: Quat;
  /** toMatrix4(q). */
  readonly matrix: Mat4;
  /** Its rotation part, what turns the teapot. */
  readonly rotation: Mat3;
  /** The rotation axis u of q (unit), and the angle about it in degrees; axis null when q turns nothing. */
  readonly axis: Vec3 | null;
  readonly angle: number;
  readonly entries: readonly EntryFormula[];
  /** The matrix converted back: the typed one when there is one, else toMatrix4(q). */
  readonly source: Mat4;
  /** Its 3×3 block (the typed matrix itself, or the rotation part of M). */
  readonly source3: Mat3;
  readonly typed: boolean;
  /** The typed matrix in use, checked: as typed, its nearest rotation (the source above) and the size of the correction. */
  readonly correction: TypedRotation | null;
  readonly lecture: LectureSteps;
  readonly robust: RobustSteps;
  readonly derivation: Derivation;
  /** The sweep towards 180° at its angle, and its curve. */
  readonly sweep: { readonly at: SweepAt; readonly curve: readonly SweepPoint[] };
}

/**
 * Everything shown, from the state's q, typed matrix m (a rotation within
 * TYPED_TOLERANCE, or null) and sweep. q is normalized first: the URL lets a
 * quaternion off unit length by up to 1e-5 through, and the lecture's matrix
 * is that of a unit q. A typed m is converted as its nearest rotation.
 */
export function matrixModel(state: Pick<MatrixState, 'q' | 'm' | 'sweep' | 'about' | 'digits'>): MatrixModel {
  const check = state.m ? checkTypedMatrix(state.m) : null;
  const correction = check?.kind === 'rotation' ? check : null;
  const q = normalize(state.q);
  const matrix = toMatrix4(q);
  const source = correction ? mat4FromMat3(correction.matrix) : matrix;
  const { axis, angle } = toAxisAngle(q);
  const rotating = angle > NO_ROTATION && angle < 2 * Math.PI - NO_ROTATION;
  return {
    q,
    matrix,
    rotation: mat3FromMat4(matrix),
    axis: rotating ? axis : null,
    angle: radToDeg(angle),
    entries: entryFormulas(q),
    source,
    source3: mat3FromMat4(source),
    typed: correction !== null,
    correction,
    lecture: lectureSteps(source),
    robust: robustSteps(source),
    derivation: derivation(q),
    sweep: {
      at: sweepAt(state.sweep, SWEEP_AXES[state.about], Number(state.digits)),
      curve: curveFor(state.about, state.digits),
    },
  };
}

/** The rotation part of q's matrix: what the typed fields show for q. */
export function matrixOf(q: Quat): Mat3 {
  return mat3FromMat4(toMatrix4(normalize(q)));
}

// ---------------------------------------------------------------------------
// The chapter's state

/** The entries of the 3×3 block, 1-based row and column: the one picked is worked out. */
export const ENTRIES = ['11', '12', '13', '21', '22', '23', '31', '32', '33'] as const;
const MODES: readonly QuatEditMode[] = ['euler', 'axis', 'components'];

export const params = [
  quatParam('q', LECTURE_Q),
  numbersParam('m', 9, null, MATRIX_DECIMALS),
  enumParam('entry', ENTRIES, '11'),
  enumParam('mode', MODES, 'euler'),
  /** The sweep's angle (degrees), the axis it turns about, and the decimals its matrix is written with. */
  numberParam('sweep', { default: 170, ...SWEEP_RANGE, decimals: 2 }),
  enumParam('about', SWEEP_AXIS_IDS, '122'),
  enumParam('digits', SWEEP_DIGITS, '4'),
] as const;

export type TypedRotation = Extract<TypedMatrix, { kind: 'rotation' }>;
/** A typed matrix that is no rotation, and why. */
export type TypedProblem = Exclude<TypedMatrix, { kind: 'rotation' }>;

/** What the typed-matrix section says under its fields. */
export type TypedNote =
  /** Apply (or the "Near 180°" example) took a rotation. */
  | { readonly kind: 'applied'; readonly check: TypedRotation }
  /** Apply found no rotation: the last rotation was kept. */
  | { readonly kind: 'kept'; readonly check: TypedProblem }
  /** The link's m was no rotation: q is shown instead. */
  | { readonly kind: 'fromLink'; readonly check: TypedProblem }
  /** The link's m is the rotation in use. */
  | { readonly kind: 'active' };

/** Not in the URL: the link's typed matrix as it was checked, and the typed-matrix form. */
export interface MatrixLocal {
  /** The link's m, checked once when the chapter opens (null without one): a rotation gives q, anything else is dropped. */
  readonly link: TypedMatrix | null;
  readonly typedNote: TypedNote | null;
  /**
   * The numbers the chapter last put into the typed fields. The form writes
   * them whenever this is a new array, even of the same numbers ("Show the
   * current matrix" replaces what was typed); a rejected matrix leaves it, so
   * what the student typed stays to be corrected.
   */
  readonly typedFields: readonly number[];
}

export type MatrixUrlState = StateOf<typeof params>;
export type MatrixState = MatrixUrlState & MatrixLocal;
export type MatrixKit = KitOf<typeof params, MatrixModel, MatrixKey, MatrixLocal>;

/** The local values a link opens with: its m checked, and the fields showing it (or the matrix of q). */
export function matrixLocal(state: MatrixUrlState): MatrixLocal {
  const link = state.m ? checkTypedMatrix(state.m) : null;
  return {
    link,
    typedNote: link === null ? null : link.kind === 'rotation' ? { kind: 'active' } : { kind: 'fromLink', check: link },
    typedFields: state.m ?? matrixOf(state.q),
  };
}

/** What the link's m changes when the chapter opens: a rotation sets q, anything else is dropped from the URL. */
export function linkPatch(link: TypedMatrix | null): Partial<MatrixState> | null {
  if (!link) return null;
  return link.kind === 'rotation' ? { q: link.q } : { m: null };
}

/** A new q (the editor, an example): any typed matrix is dropped, and the fields show the matrix of q. */
export function quatPatch(q: Quat): Partial<MatrixState> {
  return { q, m: null, typedNote: null, typedFields: matrixOf(q) };
}

/** A typed matrix: a rotation is applied (the URL keeps it as typed); anything else changes nothing but the message. */
export function typedPatch(check: TypedMatrix): Partial<MatrixState> {
  if (check.kind !== 'rotation') return { typedNote: { kind: 'kept', check } };
  return { m: check.typed, q: check.q, typedNote: { kind: 'applied', check }, typedFields: check.typed };
}

/** An example near or at the half turn about (1, 2, 2): q, and the sweep at the same angle and axis. */
export function halfTurnExamplePatch(degrees: number, digits?: SweepDigits): Partial<MatrixState> {
  const q = degrees === 180 ? halfTurnQuat() : fromAxisAngle(HALF_TURN_AXIS, degToRad(degrees));
  return { ...quatPatch(q), sweep: degrees, about: '122', ...(digits ? { digits } : {}) };
}
