/**
 * The gimbal chapter's formulas with live numbers: the product of its rings
 * as the lecture writes it, and the collapsed matrix in lock, symbolically
 * and with its numbers. Only numbers we format ourselves go into the TeX.
 */
import { factorAxes, type EulerAngles, type EulerFactor, type EulerOrder } from '../../math/euler';
import type { Mat3 } from '../../math/matrix';
import { fmt, fmtDeg } from '../../ui/format';
import { matrixTex } from '../../ui/formula';
import { eulerProductTex } from '../../ui/tex';
import { GREEK, GREEK_TEX, type Axis, type CollapsedForm, type LockCombination, type SymbolicEntry } from './model';

/** "R = Rx(α) Ry(β) Rz(γ) = Rx(30.00°) Ry(90.00°) Rz(20.00°) = (numbers)", factors in multiplication order. */
export const productTex = (factors: readonly EulerFactor[], matrix: Mat3): string =>
  eulerProductTex(factors, matrix, { symbols: GREEK_TEX });

function entryTex(entry: SymbolicEntry, phi: string): string {
  if (entry.coef === 0) return '0';
  const sign = entry.coef < 0 ? '-' : '';
  if (entry.term === 'one') return `${sign}1`;
  return `${sign}\\${entry.term}(${phi})`;
}

/** The lecture's last line for this order and sign, then the same matrix with its live numbers. */
export function collapsedTex(form: CollapsedForm, order: EulerOrder): string {
  const phi = `${GREEK_TEX[form.left]} ${form.combination === 'sum' ? '+' : '-'} ${GREEK_TEX[form.right]}`;
  const rows = [0, 1, 2]
    .map((i) => [0, 1, 2].map((j) => entryTex(form.symbolic[3 * i + j]!, phi)).join(' & '))
    .join(' \\\\ ');
  const [l, m, r] = factorAxes(order);
  // Three lines, so that it fits a phone: the product with the middle angle put in, its symbols, its numbers.
  return `\\begin{aligned} & R_${l}(${GREEK_TEX[l]})\\,R_${m}(${form.sign === 1 ? '' : '-'}90^\\circ)\\,R_${r}(${GREEK_TEX[r]}) \\\\ &= \\begin{pmatrix} ${rows} \\end{pmatrix} \\\\ &= ${matrixTex(form.matrix, { rows: 3, cols: 3 })} \\end{aligned}`;
}

/** "α + γ" or "β − γ": left first, as lockInfo defines the difference. */
export const comboLabel = (left: Axis, right: Axis, combination: LockCombination): string =>
  `${GREEK[left]} ${combination === 'sum' ? '+' : '−'} ${GREEK[right]}`;

/** "α + γ = 30.00° + 20.00° = 50.00°; sin(α + γ) = sin(50.00°) = 0.7660; cos(α + γ) = cos(50.00°) = 0.6428". */
export function collapsedValueText(form: CollapsedForm, angles: EulerAngles): string {
  const op = form.combination === 'sum' ? '+' : '−';
  const combo = comboLabel(form.left, form.right, form.combination);
  const term = (v: number) => (v < 0 ? `(${fmtDeg(v)})` : fmtDeg(v));
  const phi = fmtDeg(form.degrees);
  return `${combo} = ${term(angles[form.left])} ${op} ${term(angles[form.right])} = ${phi}; sin(${combo}) = sin(${phi}) = ${fmt(form.sin)}; cos(${combo}) = cos(${phi}) = ${fmt(form.cos)}`;
}
