/**
 * TeX builders more than one chapter shows, with live numbers. Only numbers we
 * format ourselves go into the TeX (see formula.ts).
 */
import { radToDeg } from '../math/vector';
import type { Axis, EulerFactor } from '../math/euler';
import type { Mat3 } from '../math/matrix';
import { matrixTex } from './formula';
import { fmt } from './format';

export interface EulerProductOptions {
  /** Also write the product with these symbols first, "R = R_x(α) R_y(β) R_z(γ)" (the gimbal's lecture slide). */
  readonly symbols?: Readonly<Record<Axis, string>>;
  /** Also write out the three factor matrices (entries tagged `f-entry`). */
  readonly showFactors?: boolean;
}

/**
 * "R_z(−45°) R_y(60°) R_x(45°) = (factors) = (M)": an Euler product in the
 * order its factors multiply, its angles in degrees, and its matrix.
 */
export function eulerProductTex(factors: readonly EulerFactor[], matrix: Mat3, { symbols, showFactors = false }: EulerProductOptions = {}): string {
  const numeric = factors.map((f) => `R_${f.axis}(${fmt(radToDeg(f.angle), 2)}^\\circ)`).join('\\,');
  const lines = symbols ? [`R &= ${factors.map((f) => `R_${f.axis}(${symbols[f.axis]})`).join('\\,')}`, `&= ${numeric}`] : [`& ${numeric}`];
  if (showFactors) lines.push(`&= ${factors.map((f) => matrixTex(f.matrix, { rows: 3, cols: 3, className: 'f-entry' })).join('')}`);
  lines.push(`&= ${matrixTex(matrix, { rows: 3, cols: 3 })}`);
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}
