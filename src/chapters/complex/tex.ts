/**
 * TeX for the complex-numbers chapter, from the model's numbers: the product
 * pq the lecture's way, the same point by the 2×2 matrix, and the rotation
 * about z as a quaternion for the bridge to 3D. Only numbers we format
 * ourselves and fixed TeX go in. Tagged numbers (`\htmlClass`) are what the
 * tests read back: pq-re / pq-im (with `neg` when the imaginary part is
 * written after a minus), m-entry (the matrix), mv-entry (its result),
 * b-entry (the bridge).
 */
import type { Complex } from '../../math/complex';
import { fmt } from '../../ui/format';
import { matrixTex, texNumber, trigArgTex } from '../../ui/formula';
import type { ComplexModel } from './model';

/** A number as a factor: negative ones in parentheses. */
const factor = (v: number) => (fmt(v).startsWith('-') ? `(${fmt(v)})` : fmt(v));
/** "a·b" with the numbers as shown. */
const times = (a: number, b: number) => `${factor(a)} \\cdot ${factor(b)}`;
/** "a·b − c·d" or "a·b + c·d". */
const sum = (first: string, sign: '+' | '-', second: string) => `${first} ${sign} ${second}`;

/** re + im·i as TeX, the imaginary part after a minus when it is negative as shown; each part tagged when `className` is given. */
export function complexTex({ re, im }: Complex, className?: string): string {
  const tag = (value: number, part: string) => (className ? texNumber(value, `${className}-${part}`) : fmt(value));
  const negative = fmt(im).startsWith('-');
  const imaginary = className ? texNumber(Math.abs(im), `${className}-im${negative ? ' neg' : ''}`) : fmt(Math.abs(im));
  return `${tag(re, 're')} ${negative ? '-' : '+'} ${imaginary}\\,i`;
}

const column = (a: number, b: number, className: string) => matrixTex([a, b], { rows: 2, cols: 1, className });
const symbolicRotation =
  '\\begin{pmatrix} \\cos\\theta & -\\sin\\theta \\\\ \\sin\\theta & \\cos\\theta \\end{pmatrix}';
const symbolicParts = '(x\\cos\\theta - y\\sin\\theta) + (x\\sin\\theta + y\\cos\\theta)\\,i';

/** The parts of pq with q = a + bi put in: (x·a − y·b) and (x·b + y·a). */
function workedParts(m: ComplexModel): { re: string; im: string } {
  const { p, q } = m;
  return { re: sum(times(p.re, q.re), '-', times(p.im, q.im)), im: sum(times(p.re, q.im), '+', times(p.im, q.re)) };
}

const aligned = (lines: readonly string[]) => `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;

/**
 * pq as the lecture multiplies it, then with the live numbers, one step a line
 * (so that a phone scrolls it little). With a free length, r stands in front.
 */
export function productTex(m: ComplexModel): string {
  const p = complexTex(m.p);
  const angle = trigArgTex(m.angleDeg);
  const worked = workedParts(m);
  const r = m.free ? 'r' : '';
  return aligned([
    `\\mathbf{pq} &= (x + yi)${m.free ? '\\cdot ' : ''}${r}(\\cos\\theta + \\sin\\theta\\, i)`,
    m.free ? `&= r\\big[${symbolicParts}\\big]` : `&= ${symbolicParts}`,
    `&= (${p})${m.free ? `\\cdot ${fmt(m.length)}` : ''}(\\cos ${angle} + \\sin ${angle}\\, i)`,
    `&= (${p})(${complexTex(m.q)})`,
    `&= (${worked.re})`,
    `&\\phantom{=}\\ + (${worked.im})\\,i`,
    `&= ${complexTex(m.product, 'pq')}`,
  ]);
}

const xyName = '\\begin{pmatrix} x \\\\ y \\end{pmatrix}';
const symbolicColumn =
  '\\begin{pmatrix} x\\cos\\theta - y\\sin\\theta \\\\ x\\sin\\theta + y\\cos\\theta \\end{pmatrix}';

/** (x′, y′) as the rotation matrix (times r, with a free length) times (x, y), then with the live numbers. */
export function matrixProductTex(m: ComplexModel): string {
  const { p } = m;
  const xy = column(p.re, p.im, 'p-entry');
  const worked = workedParts(m);
  const r = m.free ? 'r' : '';
  return aligned([
    `\\begin{pmatrix} x' \\\\ y' \\end{pmatrix} &= ${r}${symbolicRotation}${xyName}`,
    `&= ${r}${symbolicColumn}`,
    ...(m.free ? [`&= ${fmt(m.length)}${matrixTex(m.rotation, { rows: 2, cols: 2, className: 'r-entry' })}${xy}`] : []),
    `&= ${matrixTex(m.matrix, { rows: 2, cols: 2 })}${xy}`,
    `&= \\begin{pmatrix} ${worked.re} \\\\ ${worked.im} \\end{pmatrix}`,
    `&= ${column(m.matrixResult.x, m.matrixResult.y, 'mv-entry')}`,
  ]);
}

/** The rules of the three imaginary units, as the lecture gives them, and a quaternion's four components. */
export const UNITS_TEX = aligned([
  'i^2 = j^2 = k^2 &= -1, \\quad ij = k,\\ ji = -k',
  '\\mathbf q = q_x i + q_y j + q_z k + q_w &= (q_x, q_y, q_z, q_w)',
]);

/** θ about z as the lecture's unit quaternion, and q p q* for p = (x, y, 0) with the live numbers. */
export function bridgeTex(m: ComplexModel): string {
  const half = trigArgTex(m.angleDeg / 2);
  const { quat, turned } = m.bridge;
  const components = (values: readonly number[]) => values.map((v) => texNumber(v, 'b-entry')).join(',\\ ');
  return aligned([
    '\\mathbf q &= \\big(\\sin\\tfrac{\\theta}{2}\\,\\mathbf u,\\ \\cos\\tfrac{\\theta}{2}\\big), \\quad \\mathbf u = (0, 0, 1)',
    `&= (0,\\ 0,\\ \\sin ${half},\\ \\cos ${half})`,
    `&= \\big(${components([quat.x, quat.y, quat.z, quat.w])}\\big)`,
    `\\mathbf p &= (x, y, 0, 0) = (${fmt(m.p.re)},\\ ${fmt(m.p.im)},\\ 0,\\ 0)`,
    `\\operatorname{Im}(\\mathbf q\\mathbf p\\mathbf q^*) &= \\big(${components([turned.x, turned.y, turned.z])}\\big)`,
  ]);
}
