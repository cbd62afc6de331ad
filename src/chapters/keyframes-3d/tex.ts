/**
 * The 3D keyframe chapter's formulas with live numbers: the current segment's
 * u, then its pose — the lecture's straight line, or the Catmull–Rom curve in
 * Hermite form with its tangents — and the Euler product that turns the
 * teapot. Only numbers we format ourselves go into the TeX.
 */
import { fmt } from '../../ui/format';
import { texNumber } from '../../ui/formula';
import { eulerProductTex } from '../../ui/tex';
import { degrees, lerpTex, plain, type TexFormat } from '../../ui/trackTex';
import type { Keyframes3dModel } from './model';

const column = (v: readonly number[], format: TexFormat) =>
  `\\begin{pmatrix} ${v.map(format).join(' \\\\ ')} \\end{pmatrix}`;
/** "0.5000", "+ 0.0417" or "- 0.0417": a coefficient in a sum. */
const term = (v: number, first: boolean) => (first ? fmt(v) : v < 0 ? `- ${fmt(-v)}` : `+ ${fmt(v)}`);

/** The pose's position and angles in the current segment, linear or Catmull–Rom, with the numbers. */
export function segmentPoseTex(model: Keyframes3dModel): string[] {
  const { form, segment, now } = model;
  const i = segment.index,
    j = i + 1;
  const parts = [
    { symbol: 'p', channels: [0, 1, 2], format: plain('p-entry') },
    { symbol: '\\boldsymbol\\theta', channels: [3, 4, 5], format: degrees },
  ];
  return parts.map(({ symbol, channels, format }) => {
    const pick = (v: readonly number[]) => channels.map((c) => v[c]!);
    const result = pick(now.values);
    if (form.kind === 'linear') return lerpTex(symbol, i, segment.u, pick(form.from), pick(form.to), result, format);
    const [w0, w1, w2, w3] = form.weights;
    const slope = (v: readonly number[]) => column(pick(v), (x) => fmt(x, 2));
    return [
      `\\begin{aligned} ${symbol}(u) &= h_{00}\\,${symbol}_{${i}} + h_{10}\\,h\\,m_{${i}} + h_{01}\\,${symbol}_{${j}} + h_{11}\\,h\\,m_{${j}}`,
      `&= ${term(w0, true)} ${column(pick(form.from), format)} ${term(w1 * form.h, false)} ${slope(form.tangentFrom)} ${term(w2, false)} ${column(pick(form.to), format)} ${term(w3 * form.h, false)} ${slope(form.tangentTo)}`,
      `&= ${column(result, format)} \\end{aligned}`,
    ].join(' \\\\ ');
  });
}

/** "h₀₀ = 0.5000, h₁₀ = 0.1250, h₀₁ = 0.5000, h₁₁ = −0.1250, h = 0.3333": the Hermite weights at u. */
export function weightsTex(model: Keyframes3dModel): string | null {
  const { form } = model;
  if (form.kind !== 'cubic') return null;
  const [w0, w1, w2, w3] = form.weights;
  return `h_{00} = ${texNumber(w0, 'w-entry')},\\ h_{10} = ${texNumber(w1, 'w-entry')},\\ h_{01} = ${texNumber(w2, 'w-entry')},\\ h_{11} = ${texNumber(w3, 'w-entry')},\\ h = t_{${model.segment.index + 1}} - t_{${model.segment.index}} = ${fmt(form.h)}`;
}

/** The teapot's rotation at t: the Euler product of the three interpolated angles in the order. */
export const rotationTex = (model: Keyframes3dModel): string => eulerProductTex(model.factors, model.now.rotation);
