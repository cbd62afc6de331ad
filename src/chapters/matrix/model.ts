/**
 * Everything the "Quaternion and Matrix" chapter shows, derived in one place
 * from its state: the lecture's 4×4 matrix of q with each entry's formula,
 * the lecture's step-by-step way back from a matrix to q (and where it breaks
 * down), the robust way with the branch it takes, the derivation
 * q p q* = (M_{q*} N_q) p of eq. (11.29), the check of a typed 3×3 matrix and
 * its correction to the nearest rotation, and the sweep towards 180° that
 * sets the two ways back against each other on a matrix written with a few
 * decimals; and the chapter's state (its URL parameters and local values).
 * The parts have their files (entries, wayBack, typedMatrix, examples,
 * sweepModel, re-exported here); this one gathers them in matrixModel.
 *
 * Indices in names and in what the student reads are the lecture's, 1-based
 * (m21 is row 2, column 1); the arrays are row-major and 0-based as in
 * src/math (m21 of a Mat4 is `m[4 * 1 + 0]`).
 */
import type { KitOf } from '../../app/chapter';
import { enumParam, numberParam, numbersParam, quatParam, type StateOf } from '../../app/params';
import { mat3FromMat4, mat4FromMat3, type Mat3, type Mat4 } from '../../math/matrix';
import { fromAxisAngle, normalize, toAxisAngle, toMatrix4, type Quat } from '../../math/quaternion';
import { degToRad, radToDeg, type Vec3 } from '../../math/vector';
import type { QuatEditMode } from '../../ui/quatEditor';
import type { MatrixKey } from './text.en';
import { MATRIX_DECIMALS, type EntryFormula, entryFormulas } from './entries';
import { type LectureSteps, lectureSteps, type RobustSteps, robustSteps, type Derivation, derivation } from './wayBack';
import { type TypedMatrix, checkTypedMatrix } from './typedMatrix';
import { HALF_TURN_AXIS, halfTurnQuat, LECTURE_Q } from './examples';
import {
  SWEEP_AXES,
  SWEEP_AXIS_IDS,
  SWEEP_DIGITS,
  type SweepDigits,
  SWEEP_RANGE,
  type SweepPoint,
  type SweepAt,
  sweepAt,
  curveFor,
} from './sweepModel';
export * from './entries';
export * from './wayBack';
export * from './typedMatrix';
export * from './examples';
export * from './sweepModel';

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
  readonly angleDeg: number;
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
    angleDeg: radToDeg(angle),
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
