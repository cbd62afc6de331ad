/**
 * TeX the keyframe chapters share, with live numbers: the current segment's
 * own parameter u from the track's t, and the lecture's linear interpolation
 * p(u) = (1 − u)·p_i + u·p_{i+1} of numbers or vectors. Only numbers we
 * format ourselves go into the TeX (see formula.ts).
 */
import { fmt } from './format';
import { texNumber } from './formula';

/** How a number is written in a formula (4 decimals; angles with 2 and a degree sign). */
export type TexFormat = (value: number) => string;
/** A number tagged with `className`, 4 decimals. */
export const plain =
  (className: string): TexFormat =>
  (v) =>
    texNumber(v, className);
/** An angle in degrees, 2 decimals. */
export const degrees: TexFormat = (v) => `${fmt(v, 2)}^\\circ`;

/** "u = (t − t_i)/(t_{i+1} − t_i) = (0.2500 − 0.0000)/(0.5000 − 0.0000) = 0.5000", the segment's own parameter. */
export function segmentTex(t: number, index: number, from: number, to: number, u: number): string {
  const i = index,
    j = index + 1;
  return `u = \\frac{t - t_{${i}}}{t_{${j}} - t_{${i}}} = \\frac{${fmt(t)} - ${fmt(from)}}{${fmt(to)} - ${fmt(from)}} = ${texNumber(u, 'u-entry')}`;
}

/** A value as TeX: a number, or a vector as a column. */
const value = (v: readonly number[], format: TexFormat) =>
  v.length === 1 ? format(v[0]!) : `\\begin{pmatrix} ${v.map(format).join(' \\\\ ')} \\end{pmatrix}`;

/**
 * "p(u) = (1 − u)·p_0 + u·p_1 = (1 − 0.5000)·(…) + 0.5000·(…) = (…)": the
 * lecture's linear interpolation in segment `index`, for a number or a vector
 * (a column) written with `symbol` (TeX, e.g. "p" or "\\theta").
 */
export function lerpTex(
  symbol: string,
  index: number,
  u: number,
  from: readonly number[],
  to: readonly number[],
  result: readonly number[],
  format: TexFormat,
): string {
  const i = index,
    j = index + 1;
  return `\\begin{aligned} ${symbol}(u) &= (1-u)\\,${symbol}_{${i}} + u\\,${symbol}_{${j}} \\\\ &= (1 - ${fmt(u)}) \\cdot ${value(from, format)} + ${fmt(u)} \\cdot ${value(to, format)} \\\\ &= ${value(result, format)} \\end{aligned}`;
}
