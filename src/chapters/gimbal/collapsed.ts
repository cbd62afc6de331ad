/** The collapsed matrix in lock: a function of one combination of the outermost and innermost angles, with its entries written out. Pure. */
import {
  anglesToRadians,
  collapsedAngle,
  eulerToMatrix,
  lockInfo,
  type Axis,
  type EulerAngles,
  type EulerOrder,
  type LockCombination,
} from '../../math/euler';
import { mat3FromArray, type Mat3 } from '../../math/matrix';
import { degToRad } from '../../math/vector';
import { anglesFor } from './rig';

/**
 * The collapsed matrix of an order in lock, as a function of the one
 * surviving angle φ (radians): with the middle angle at sign·90°,
 * R_l(a)·R_m(±90°)·R_r(c) = R_l(φ)·R_m(±90°), φ = a + c or a − c as
 * lockInfo says. For XYZ at +90° this is the lecture's
 * [[0, 0, 1], [sin φ, cos φ, 0], [−cos φ, sin φ, 0]] with φ = α + γ.
 */
export function collapsedMatrix(phi: number, order: EulerOrder, sign: 1 | -1): Mat3 {
  return eulerToMatrix(anglesFor(order, phi, (sign * Math.PI) / 2, 0), order);
}

/** One entry of the collapsed matrix: coef · (1, sin φ or cos φ), coef ∈ {−1, 0, 1}. */
export interface SymbolicEntry {
  readonly coef: -1 | 0 | 1;
  readonly term: 'one' | 'sin' | 'cos';
}

/**
 * The collapsed matrix written out: every entry is 0, ±1, ±sin φ or ±cos φ.
 * Read off collapsedMatrix itself (entry = A cos φ + B sin φ + C, from φ = 0,
 * 90°, 180°), so the symbols can never disagree with the numbers.
 */
export function symbolicCollapsed(order: EulerOrder, sign: 1 | -1): SymbolicEntry[] {
  const at0 = collapsedMatrix(0, order, sign);
  const at90 = collapsedMatrix(Math.PI / 2, order, sign);
  const at180 = collapsedMatrix(Math.PI, order, sign);
  return at0.map((f0, index) => {
    const f90 = at90[index]!;
    const f180 = at180[index]!;
    const c = Math.round((f0 + f180) / 2);
    const a = Math.round((f0 - f180) / 2);
    const b = Math.round(f90 - (f0 + f180) / 2);
    if (c !== 0) return { coef: c as -1 | 1, term: 'one' };
    if (a !== 0) return { coef: a as -1 | 1, term: 'cos' };
    if (b !== 0) return { coef: b as -1 | 1, term: 'sin' };
    return { coef: 0, term: 'one' };
  });
}

/** Evaluates a symbolic collapsed matrix at φ (radians). */
export function evaluateSymbolic(entries: readonly SymbolicEntry[], phi: number): Mat3 {
  return mat3FromArray(
    entries.map(({ coef, term }) => coef * (term === 'one' ? 1 : term === 'sin' ? Math.sin(phi) : Math.cos(phi))),
  );
}

export interface CollapsedForm {
  readonly sign: 1 | -1;
  readonly combination: LockCombination;
  /** The outer axes: left (outermost ring) and right (innermost ring) factors. */
  readonly left: Axis;
  readonly right: Axis;
  readonly middle: Axis;
  /** The surviving combination, degrees, not wrapped (e.g. α + γ = 50°). */
  readonly degrees: number;
  readonly sin: number;
  readonly cos: number;
  readonly symbolic: readonly SymbolicEntry[];
  /** The collapsed matrix with the live value of the combination. */
  readonly matrix: Mat3;
}

/** The matrix in its collapsed form, or null when the rig is not in lock. */
export function collapsedForm(anglesDeg: EulerAngles, order: EulerOrder): CollapsedForm | null {
  const phi = collapsedAngle(anglesToRadians(anglesDeg), order);
  if (phi === null) return null;
  const info = lockInfo(order);
  const sign: 1 | -1 = Math.sin(degToRad(anglesDeg[info.middle])) < 0 ? -1 : 1;
  const [left, right] = info.outer;
  // The combination in degrees straight from the state, so "30° + 20° = 50°" is exact.
  const combination = sign === 1 ? info.atPlus90 : info.atMinus90;
  const degrees = combination === 'sum' ? anglesDeg[left] + anglesDeg[right] : anglesDeg[left] - anglesDeg[right];
  const symbolic = symbolicCollapsed(order, sign);
  return {
    sign,
    combination,
    left,
    right,
    middle: info.middle,
    degrees,
    sin: Math.sin(phi),
    cos: Math.cos(phi),
    symbolic,
    matrix: collapsedMatrix(phi, order, sign),
  };
}
