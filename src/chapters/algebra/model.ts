/**
 * Everything the "Quaternion algebra" chapter shows, derived in one place
 * from its state: the multiplication table of 1, i, j, k and the chosen cell
 * with the rule behind it (the cycle i → j → k → i); two general quaternions
 * p and q with their conjugates and magnitudes; pq term by term (eq. 11.8)
 * beside qp; pq as M_q p (eq. 11.27) and N_p q (eq. 11.28); and the checks
 * (pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖, each side computed on its own.
 */
import type { KitOf } from '../../app/chapter';
import { enumParam, quatParam, type StateOf } from '../../app/params';
import {
  applyMat4,
  COMPONENT_OF_UNIT,
  productTerms,
  QUAT_COMPONENTS,
  QUAT_UNITS,
  unitProduct,
  type ProductTerm,
  type QuatComponent,
  type QuatUnit,
  type UnitProduct,
} from '../../math/algebra';
import type { Mat4 } from '../../math/matrix';
import {
  conjugate,
  leftMultiplyMatrix,
  multiply,
  norm,
  quat,
  rightMultiplyMatrix,
  type Quat,
} from '../../math/quaternion';
import type { AlgebraKey } from './text.en';

/** What p and q may hold: any number from −1000 to 1000 in each component (not normalized; 0 is a number too). */
export const COMPONENT_RANGE = { min: -1000, max: 1000 } as const;
/** Decimals a typed component keeps: the 6 a link writes, so that a reload shows the same. */
export const COMPONENT_DECIMALS = 6;

/** Small whole numbers a student can multiply out by hand; pq and qp differ, and ‖p‖ = ‖q‖ = √6 gives ‖pq‖ = 6. */
export const DEFAULT_P: Quat = quat(1, 2, 0, 1);
export const DEFAULT_Q: Quat = quat(0, 1, 1, 2);

export const params = [
  quatParam('p', DEFAULT_P, { general: COMPONENT_RANGE }),
  quatParam('q', DEFAULT_Q, { general: COMPONENT_RANGE }),
  /** The table's cell: the left factor a and the right factor b. */
  enumParam('a', QUAT_UNITS, 'i'),
  enumParam('b', QUAT_UNITS, 'j'),
] as const;

export type AlgebraState = StateOf<typeof params>;
export type AlgebraKit = KitOf<typeof params, AlgebraModel, AlgebraKey>;
/** The two quaternions the student types (the keys of the state that hold them). */
export type Operand = 'p' | 'q';
export const OPERANDS: readonly Operand[] = ['p', 'q'];

/**
 * ‖q‖ within this of 1 reads 1.0000 in the 4 decimals shown, and q is called
 * a unit quaternion (a normalized q written to a link with 6 decimals stays one).
 */
export const UNIT_TOLERANCE = 5e-5;

/**
 * Two results that are equal in exact arithmetic (the two sides of an
 * identity, pq and qp when they commute) are taken as equal when they differ
 * by at most this fraction of ‖p‖‖q‖ (at least 1): far above the rounding of
 * a few double operations (~1e-16), far below the 4 decimals shown.
 */
export const RELATIVE_TOLERANCE = 1e-12;

/** Largest |a_c − b_c| over the four components. */
function quatDifference(a: Quat, b: Quat): number {
  return Math.max(...QUAT_COMPONENTS.map((c) => Math.abs(a[c] - b[c])));
}

/** What the chapter says about one of p and q. */
export interface OperandFacts {
  readonly value: Quat;
  readonly conjugate: Quat;
  readonly norm: number;
  /** ‖q‖ = 1 to the digits shown. */
  readonly unit: boolean;
  /** The zero quaternion: it has no direction and cannot be normalized. */
  readonly zero: boolean;
}

function operandFacts(q: Quat): OperandFacts {
  const n = norm(q);
  return { value: q, conjugate: conjugate(q), norm: n, unit: Math.abs(n - 1) < UNIT_TOLERANCE, zero: n === 0 };
}

/** The table's chosen cell: its product of units, and the term of pq it is (p_a q_b with the units' components). */
export interface ChosenCell {
  readonly a: QuatUnit;
  readonly b: QuatUnit;
  readonly product: UnitProduct;
  readonly term: ProductTerm;
}

export interface AlgebraModel {
  /** Rows a, columns b, both in the lecture's order i, j, k, 1. */
  readonly table: readonly (readonly UnitProduct[])[];
  readonly cell: ChosenCell;
  readonly p: OperandFacts;
  readonly q: OperandFacts;
  /** The 16 terms of pq (eq. 11.8), by the component they feed. */
  readonly terms: readonly ProductTerm[];
  readonly pq: Quat;
  readonly qp: Quat;
  /** pq − qp = (2 p_v × q_v, 0). */
  readonly commutator: Quat;
  /** The components where pq and qp differ (never w: their real parts are the same sum). */
  readonly differing: readonly QuatComponent[];
  /** (pq)* = q*p*, the two sides computed separately; and p*q*, which keeps the order and is wrong unless pq = qp. */
  readonly conjugateCheck: {
    readonly pqConjugate: Quat;
    readonly reversed: Quat;
    readonly sameOrder: Quat;
    readonly difference: number;
    readonly sameOrderDifference: number;
    readonly sameOrderHolds: boolean;
  };
  /** ‖pq‖ = ‖p‖‖q‖: the left side from the components of pq, the right from the two magnitudes. */
  readonly normCheck: { readonly pqNorm: number; readonly product: number; readonly difference: number };
  /** pq = M_q p (eq. 11.27) = N_p q (eq. 11.28). */
  readonly matrices: {
    readonly m: Mat4;
    readonly n: Mat4;
    readonly mp: Quat;
    readonly nq: Quat;
    readonly difference: number;
  };
  /** ‖p‖, ‖q‖, ‖pq‖ and ‖qp‖ (the last two are equal in exact arithmetic). */
  readonly norms: { readonly p: number; readonly q: number; readonly pq: number; readonly qp: number };
  /** The largest size the bars draw: the largest magnitude, or 1 when everything is zero. */
  readonly scale: number;
}

/** The table of unit products, rows a and columns b in QUAT_UNITS order. */
const TABLE = QUAT_UNITS.map((a) => QUAT_UNITS.map((b) => unitProduct(a, b)));

export function algebraModel(state: AlgebraState): AlgebraModel {
  const p = operandFacts(state.p);
  const q = operandFacts(state.q);
  const terms = productTerms(state.p, state.q);
  const pq = multiply(state.p, state.q);
  const qp = multiply(state.q, state.p);
  const tolerance = RELATIVE_TOLERANCE * Math.max(1, p.norm * q.norm);

  const termOf = (a: QuatUnit, b: QuatUnit) =>
    terms.find((t) => t.a === COMPONENT_OF_UNIT[a] && t.b === COMPONENT_OF_UNIT[b])!;
  const commutator = { x: pq.x - qp.x, y: pq.y - qp.y, z: pq.z - qp.z, w: pq.w - qp.w };

  const pqConjugate = conjugate(pq);
  const reversed = multiply(q.conjugate, p.conjugate);
  const sameOrder = multiply(p.conjugate, q.conjugate);
  const sameOrderDifference = quatDifference(sameOrder, pqConjugate);

  const m = rightMultiplyMatrix(state.q);
  const n = leftMultiplyMatrix(state.p);
  const mp = applyMat4(m, state.p);
  const nq = applyMat4(n, state.q);
  const pqNorm = norm(pq);
  const norms = { p: p.norm, q: q.norm, pq: pqNorm, qp: norm(qp) };

  return {
    table: TABLE,
    cell: { a: state.a, b: state.b, product: unitProduct(state.a, state.b), term: termOf(state.a, state.b) },
    p,
    q,
    terms,
    pq,
    qp,
    commutator,
    differing: QUAT_COMPONENTS.filter((c) => Math.abs(commutator[c]) > tolerance),
    conjugateCheck: {
      pqConjugate,
      reversed,
      sameOrder,
      difference: quatDifference(reversed, pqConjugate),
      sameOrderDifference,
      sameOrderHolds: sameOrderDifference <= tolerance,
    },
    normCheck: { pqNorm, product: p.norm * q.norm, difference: Math.abs(pqNorm - p.norm * q.norm) },
    matrices: { m, n, mp, nq, difference: Math.max(quatDifference(mp, pq), quatDifference(nq, pq)) },
    norms,
    scale: Math.max(norms.p, norms.q, norms.pq, norms.qp) || 1,
  };
}

/** A unit with its sign, as the lecture writes it: "k", "−k", "−1". */
export function signedUnit({ sign, unit }: UnitProduct): string {
  return `${sign < 0 ? '−' : ''}${unit}`;
}

/** Two units multiplied, as the lecture writes them: "ij", "i²", or "1·j" where a factor is 1. */
export function unitPairText(a: QuatUnit, b: QuatUnit): string {
  if (a === '1' || b === '1') return `${a}·${b}`;
  return a === b ? `${a}²` : `${a}${b}`;
}

/** "ij = k", "ji = −k", "i² = −1", "1·j = j". */
export function productEquation(a: QuatUnit, b: QuatUnit): string {
  return `${unitPairText(a, b)} = ${signedUnit(unitProduct(a, b))}`;
}

/** The change the student makes to one of p and q. */
export const operandPatch = (key: Operand, value: Quat): Partial<AlgebraState> =>
  key === 'p' ? { p: value } : { q: value };
