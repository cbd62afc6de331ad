/**
 * The rotation chapter's formulas with live numbers: q from (u, θ), the
 * product q p q* with its imaginary part marked, the lecture's three lines of
 * the composition, and the double cover. Every number is tagged with a class
 * (e.g. `q-x`), so that it is in the DOM as text and tests can read it back.
 * Only numbers we format ourselves go into the TeX.
 */
import type { Quat, Vec3 } from '../../math/quaternion';
import { fmt } from '../../ui/format';
import { texNumber, trigArgTex } from '../../ui/formula';
import type { AxisAngleRotation, Composition, Cover, RotationModel } from './model';

/** The mark for the rotated vector inside (p′, 0): the highlight the matrix figures use. */
const MARK = '#fde68a';
const COMPONENTS = ['x', 'y', 'z', 'w'] as const;

/** (x, y, z) with each component tagged `cls cls-x`, …. */
export function vecTex(v: Vec3, cls: string): string {
  return `\\left(${(['x', 'y', 'z'] as const).map((c) => texNumber(v[c], `${cls} ${cls}-${c}`)).join(',\\ ')}\\right)`;
}

/** (x, y, z, w) tagged likewise; `markVector` marks the imaginary part (the rotated vector in (p′, 0)). */
export function quatTex(q: Quat, cls: string, markVector = false): string {
  const [x, y, z, w] = COMPONENTS.map((c) => texNumber(q[c], `${cls} ${cls}-${c}`));
  const vector = `${x},\\ ${y},\\ ${z}`;
  return `\\left(${markVector ? `\\colorbox{${MARK}}{$${vector}$}` : vector},\\ ${w}\\right)`;
}

/** An angle in degrees as an argument: "60.00^\circ", "(-60.00^\circ)". */
/** An angle in degrees, 2 decimals, tagged like the other numbers. */
const degreesTex = (degrees: number, cls: string) => `\\htmlClass{${cls}}{${fmt(degrees, 2)}}^\\circ`;

/** How one rotation's symbols are written: q from u and θ, or r from u_r and θ_r. */
export interface RotationNames {
  readonly quat: string;
  readonly unit: string;
  readonly axis: string;
  readonly angle: string;
  /** Class prefix of its tagged numbers. */
  readonly cls: string;
}
export const Q_NAMES: RotationNames = { quat: '\\mathbf q', unit: '\\mathbf u', axis: 'u', angle: '\\theta', cls: 'q' };
export const R_NAMES: RotationNames = {
  quat: '\\mathbf r',
  unit: '\\mathbf u_r',
  axis: 'u_r',
  angle: '\\theta_r',
  cls: 'r',
};

/**
 * The lecture's construction with the numbers put in: u divided by its length
 * (when it was not unit), the half angle, and (sin(θ/2)·u, cos(θ/2)).
 */
export function rotationTex(rotation: AxisAngleRotation, n: RotationNames): string {
  const { axis } = rotation;
  const unitLine = axis.wasUnit
    ? `${n.unit} &= ${vecTex(axis.unit, `${n.cls}u`)}`
    : `${n.unit} &= \\frac{${n.axis}}{\\lVert ${n.axis} \\rVert} = \\frac{${vecTex(axis.raw, `${n.cls}raw`)}}{${texNumber(axis.length, `${n.cls}-length`)}} = ${vecTex(axis.unit, `${n.cls}u`)}`;
  const half = trigArgTex(rotation.halfDeg);
  return [
    '\\begin{aligned}',
    `${unitLine} \\\\`,
    `${n.angle}/2 &= ${trigArgTex(rotation.angleDeg)}/2 = ${degreesTex(rotation.halfDeg, `${n.cls}-half`)} \\\\`,
    `${n.quat} &= \\left(\\sin\\frac{${n.angle}}{2}\\,${n.unit},\\ \\cos\\frac{${n.angle}}{2}\\right) = \\left(\\sin ${half}\\,${n.unit},\\ \\cos ${half}\\right) \\\\`,
    `&= \\left(${texNumber(rotation.sinHalf, `${n.cls}-sin`)}\\,${n.unit},\\ ${texNumber(rotation.cosHalf, `${n.cls}-cos`)}\\right) = ${quatTex(rotation.q, n.cls)}`,
    '\\end{aligned}',
  ].join(' ');
}

/** p as (p, 0), q p, q*, and (q p) q* = (p′, 0) with p′ marked. */
export function productTex(model: RotationModel): string {
  const { product } = model;
  return [
    '\\begin{aligned}',
    `\\mathbf p &= (p, 0) = ${quatTex(product.p, 'pq')} \\\\`,
    `\\mathbf q\\mathbf p &= ${quatTex(product.qp, 'qp')} \\\\`,
    `\\mathbf q^* &= (-\\mathbf q_v, q_w) = ${quatTex(product.qConj, 'qc')} \\\\`,
    `\\mathbf q\\mathbf p\\mathbf q^* &= (\\mathbf q\\mathbf p)\\,\\mathbf q^* = ${quatTex(product.result, 'qpq', true)} = (p', 0)`,
    '\\end{aligned}',
  ].join(' ');
}

/** The lecture's three lines r p′ r* = r(q p q*)r* = (rq) p (q* r*) = (rq) p (rq)*, each with its own product. */
export function compositionTex(second: Composition): string {
  const [a, b, c] = second.steps;
  return [
    '\\begin{array}{rll}',
    `\\mathbf r\\mathbf p'\\mathbf r^* & = \\mathbf r(\\mathbf q\\mathbf p\\mathbf q^*)\\mathbf r^* & = ${quatTex(a, 'step1')} \\\\`,
    `& = (\\mathbf r\\mathbf q)\\,\\mathbf p\\,(\\mathbf q^*\\mathbf r^*) & = ${quatTex(b, 'step2')} \\\\`,
    `& = (\\mathbf r\\mathbf q)\\,\\mathbf p\\,(\\mathbf r\\mathbf q)^* & = ${quatTex(c, 'step3', true)}`,
    '\\end{array}',
  ].join(' ');
}

/** rq, and q* r* = (rq)*. */
export function productOfTwoTex(second: Composition): string {
  return `\\begin{aligned} \\mathbf r\\mathbf q &= ${quatTex(second.rq, 'rq')} \\\\ \\mathbf q^*\\mathbf r^* &= ${quatTex(second.qConjRConj, 'qcrc')} = (\\mathbf r\\mathbf q)^* \\end{aligned}`;
}

/** (−u, −θ) gives the same q: the signs, then the numbers. */
export function flipTex(c: Cover): string {
  const { flipped } = c;
  const half = trigArgTex(flipped.halfDeg);
  return [
    '\\begin{aligned}',
    `\\mathbf q_{(-\\mathbf u,\\,-\\theta)} &= \\left(\\sin\\frac{-\\theta}{2}\\,(-\\mathbf u),\\ \\cos\\frac{-\\theta}{2}\\right) = \\left(\\sin\\frac{\\theta}{2}\\,\\mathbf u,\\ \\cos\\frac{\\theta}{2}\\right) \\\\`,
    `&= \\left(\\sin ${half}\\,${vecTex(flipped.axis.unit, 'flipu')},\\ \\cos ${half}\\right) \\\\`,
    `&= ${quatTex(flipped.q, 'flip')} = \\mathbf q`,
    '\\end{aligned}',
  ].join(' ');
}

/** −q, and (−q) p (−q)* = (p′, 0). */
export function negTex(c: Cover): string {
  const rotated: Quat = { ...c.negRotated, w: 0 };
  return `\\begin{aligned} -\\mathbf q &= ${quatTex(c.negQ, 'negq')} \\\\ (-\\mathbf q)\\,\\mathbf p\\,(-\\mathbf q)^* &= ${quatTex(rotated, 'negp', true)} = (p', 0) \\end{aligned}`;
}

/** q a full turn away: (sin((θ ± 360°)/2)·u, cos((θ ± 360°)/2)) = −q. */
export function awayTex(c: Cover): string {
  const { away } = c;
  const half = trigArgTex(away.halfDeg);
  return `\\left(\\sin ${half}\\,\\mathbf u,\\ \\cos ${half}\\right) = ${quatTex(away.q, 'away')} = -\\mathbf q`;
}
