/**
 * TeX builders more than one chapter shows, with live numbers. Only numbers we
 * format ourselves go into the TeX (see formula.ts).
 */
import { radToDeg } from '../math/vector';
import type { Axis, EulerFactor } from '../math/euler';
import type { Mat3, Mat4 } from '../math/matrix';
import { QUAT_COMPONENTS, UNIT_OF_COMPONENT, unitQuaternion } from '../math/algebra';
import { leftMultiplyMatrix, rightMultiplyMatrix, type Quat } from '../math/quaternion';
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
export function eulerProductTex(
  factors: readonly EulerFactor[],
  matrix: Mat3,
  { symbols, showFactors = false }: EulerProductOptions = {},
): string {
  const numeric = factors.map((f) => `R_${f.axis}(${fmt(radToDeg(f.angle), 2)}^\\circ)`).join('\\,');
  const lines = symbols
    ? [`R &= ${factors.map((f) => `R_${f.axis}(${symbols[f.axis]})`).join('\\,')}`, `&= ${numeric}`]
    : [`& ${numeric}`];
  if (showFactors)
    lines.push(`&= ${factors.map((f) => matrixTex(f.matrix, { rows: 3, cols: 3, className: 'f-entry' })).join('')}`);
  lines.push(`&= ${matrixTex(matrix, { rows: 3, cols: 3 })}`);
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}

/** The two 4×4 matrices of a product pq: M of eq. (11.27), built on q (pq = M_q p), and N of eq. (11.28), built on p (pq = N_p q). */
export type ProductMatrixKind = 'M' | 'N';

const PRODUCT_MATRIX: Readonly<Record<ProductMatrixKind, (of: Quat) => Mat4>> = {
  M: rightMultiplyMatrix,
  N: leftMultiplyMatrix,
};

/** "M_{\mathbf q}", "N_{\mathbf p}", or "M_{\mathbf q^*}" when it is built on the conjugate (eq. 11.29). */
export function productMatrixName(kind: ProductMatrixKind, letter: string, conjugated = false): string {
  return `${kind}_{\\mathbf ${letter}${conjugated ? '^*' : ''}}`;
}

/**
 * The lecture's matrix of eq. (11.27) (M) or (11.28) (N) in symbols, its
 * entries components of the quaternion named `letter`: "q_w & q_z & -q_y &
 * q_x \\ …". Built on the conjugate (M_{q*} in eq. 11.29), the signs of x, y
 * and z flip. The symbols are read off the math module's matrix, so they are
 * the formula its numbers come from.
 */
export function productMatrixSymbolsTex(kind: ProductMatrixKind, letter: string, conjugated = false): string {
  const build = PRODUCT_MATRIX[kind];
  const byComponent = QUAT_COMPONENTS.map((component) => ({
    component,
    matrix: build(unitQuaternion(UNIT_OF_COMPONENT[component])),
  }));
  const rows: string[] = [];
  for (let i = 0; i < 4; i++) {
    const cells: string[] = [];
    for (let j = 0; j < 4; j++) {
      // Every entry is ± one component: the one whose unit quaternion puts a nonzero number there.
      const { component, matrix } = byComponent.find((candidate) => candidate.matrix[4 * i + j] !== 0)!;
      const sign = matrix[4 * i + j]! * (conjugated && component !== 'w' ? -1 : 1);
      cells.push(`${sign < 0 ? '-' : ''}${letter}_${component}`);
    }
    rows.push(cells.join(' & '));
  }
  return `\\begin{pmatrix} ${rows.join(' \\\\ ')} \\end{pmatrix}`;
}
