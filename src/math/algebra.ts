/**
 * Quaternion algebra as the lecture introduces it ("Quaternion"): the units
 * 1, i, j, k and their products — i² = j² = k² = −1; ij = k, ji = −k,
 * jk = i, kj = −i, ki = j, ik = −j — read off the cycle i → j → k → i; the
 * product pq of eq. (11.8) as its 16 signed terms p_a q_b, each fed to the
 * component its two units multiply to; and pq as a 4×4 matrix times a
 * column, eqs. (11.27) and (11.28).
 *
 * Components are `x, y, z, w` with w last, as in quaternion.ts: x goes with i,
 * y with j, z with k and w with the real unit 1.
 *
 * @module
 */

import type { Mat4 } from './matrix';
import type { Quat } from './quaternion';

/** One of the four units of a quaternion: the real unit 1 and the imaginary units i, j, k. */
export type QuatUnit = '1' | 'i' | 'j' | 'k';
/** A quaternion's component: x (with i), y (with j), z (with k), w (with 1). */
export type QuatComponent = 'x' | 'y' | 'z' | 'w';

/** The units in the order the lecture writes a quaternion, q_x i + q_y j + q_z k + q_w. */
export const QUAT_UNITS: readonly QuatUnit[] = ['i', 'j', 'k', '1'];
/** The components in the same order. */
export const QUAT_COMPONENTS: readonly QuatComponent[] = ['x', 'y', 'z', 'w'];

/** The component that goes with each unit. */
export const COMPONENT_OF_UNIT: Readonly<Record<QuatUnit, QuatComponent>> = { i: 'x', j: 'y', k: 'z', '1': 'w' };
/** The unit that goes with each component. */
export const UNIT_OF_COMPONENT: Readonly<Record<QuatComponent, QuatUnit>> = { x: 'i', y: 'j', z: 'k', w: '1' };

/** The imaginary units around the cycle whose arrows give the + sign: i → j → k → i. */
export const UNIT_CYCLE: readonly ('i' | 'j' | 'k')[] = ['i', 'j', 'k'];

/**
 * Why a product of two units comes out as it does:
 * `identity` — one factor is 1; `square` — i² = j² = k² = −1;
 * `forward` — from a to b follows the arrows of i → j → k → i, and the third unit comes with +;
 * `backward` — from a to b goes against them, and the third unit comes with −.
 */
export type UnitRule = 'identity' | 'square' | 'forward' | 'backward';

/** The product ab of two units: ±1 times one unit, and the rule that gives it. */
export interface UnitProduct {
  readonly sign: 1 | -1;
  readonly unit: QuatUnit;
  readonly rule: UnitRule;
}

/**
 * The product ab of two units by the lecture's rules: 1 changes nothing,
 * an imaginary unit squared is −1, and two different imaginary units give
 * the third one, with + when a → b follows the cycle i → j → k → i (ij = k)
 * and − when it goes against it (ji = −k).
 */
export function unitProduct(a: QuatUnit, b: QuatUnit): UnitProduct {
  if (a === '1') return { sign: 1, unit: b, rule: 'identity' };
  if (b === '1') return { sign: 1, unit: a, rule: 'identity' };
  if (a === b) return { sign: -1, unit: '1', rule: 'square' };
  const from = UNIT_CYCLE.indexOf(a);
  const to = UNIT_CYCLE.indexOf(b);
  const forward = (from + 1) % 3 === to;
  // The indices of i, j, k add up to 0 + 1 + 2 = 3, so the third unit's index is 3 minus the other two.
  return { sign: forward ? 1 : -1, unit: UNIT_CYCLE[3 - from - to]!, rule: forward ? 'forward' : 'backward' };
}

/** A unit as a quaternion: i = (1, 0, 0, 0), j = (0, 1, 0, 0), k = (0, 0, 1, 0), 1 = (0, 0, 0, 1). */
export function unitQuaternion(unit: QuatUnit): Quat {
  const component = COMPONENT_OF_UNIT[unit];
  return {
    x: component === 'x' ? 1 : 0,
    y: component === 'y' ? 1 : 0,
    z: component === 'z' ? 1 : 0,
    w: component === 'w' ? 1 : 0,
  };
}

/** One of the 16 terms of pq in eq. (11.8): ±p_a q_b, added to one component of pq. */
export interface ProductTerm {
  /** The component of p in the term. */
  readonly a: QuatComponent;
  /** The component of q in the term. */
  readonly b: QuatComponent;
  /** The component of pq the term feeds: the unit of a's unit times b's unit. */
  readonly feeds: QuatComponent;
  /** Its sign: the sign of that unit product. */
  readonly sign: 1 | -1;
  /** sign · p_a · q_b. */
  readonly value: number;
}

/**
 * The 16 terms of pq, eq. (11.8): multiplying out (p_x i + p_y j + p_z k + p_w)
 * (q_x i + q_y j + q_z k + q_w), the term p_a q_b carries the unit product of
 * a's and b's units, which gives its sign and the component it feeds. Grouped
 * by that component (x, y, z, w: the lecture's lines i, j, k, real), each
 * group in the lecture's order p_x, p_y, p_z, p_w. Assumes valid input.
 */
export function productTerms(p: Quat, q: Quat): ProductTerm[] {
  const terms: ProductTerm[] = [];
  for (const feeds of QUAT_COMPONENTS) {
    for (const a of QUAT_COMPONENTS) {
      // Of the four units b, exactly one multiplies a's unit into the unit of `feeds`.
      for (const b of QUAT_COMPONENTS) {
        const product = unitProduct(UNIT_OF_COMPONENT[a], UNIT_OF_COMPONENT[b]);
        if (COMPONENT_OF_UNIT[product.unit] !== feeds) continue;
        terms.push({ a, b, feeds, sign: product.sign, value: product.sign * (p[a] * q[b]) });
      }
    }
  }
  return terms;
}

/**
 * Adds up the terms of each component in the order given: for the terms of
 * productTerms(p, q) this is multiply(p, q) to the last bit (the same sums in
 * the same order as eq. 11.8).
 */
export function sumTerms(terms: readonly ProductTerm[]): Quat {
  // −0 is the identity of addition for every double (0 is not: 0 + (−0) = 0), so a lone −0 term stays −0, as in multiply.
  const sum = { x: -0, y: -0, z: -0, w: -0 };
  for (const term of terms) sum[term.feeds] += term.value;
  return sum;
}

/**
 * The row-major 4×4 matrix m times the column (v_x, v_y, v_z, v_w), as a
 * quaternion: rightMultiplyMatrix(q) times p is pq (eq. 11.27), and
 * leftMultiplyMatrix(p) times q is pq too (eq. 11.28). Assumes valid input.
 */
export function applyMat4(m: Mat4, v: Quat): Quat {
  const row = (i: number) => m[4 * i]! * v.x + m[4 * i + 1]! * v.y + m[4 * i + 2]! * v.z + m[4 * i + 3]! * v.w;
  return { x: row(0), y: row(1), z: row(2), w: row(3) };
}
