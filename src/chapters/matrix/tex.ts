/**
 * TeX for the matrix chapter, built from the model's numbers. Only numbers we
 * format ourselves and fixed TeX go in; nothing typed by the student does.
 */
import { el } from '../../ui/dom';
import { fmt, powerOfTen } from '../../ui/format';
import { matrixTex, renderTex } from '../../ui/formula';
import { productMatrixName, productMatrixSymbolsTex } from '../../ui/tex';
import { wholeSentence } from '../../app/liveText';
import type { Mat4 } from '../../math/matrix';
import type { Quat } from '../../math/quaternion';
import {
  COMPONENTS,
  SQUARE_SIGNS,
  type Component,
  type Difference,
  type EntryFormula,
  type LectureSteps,
  type RobustSteps,
} from './model';

/** The highlight colour matrixTex uses, for the lines we mark ourselves. */
const MARK = '#fde68a';

/** A number as the steps show it: 4 decimals, a power of ten when it is tiny or huge (powerOfTen), NaN and ∞ as such. */
export function numTex(v: number, className?: string): string {
  let body: string;
  const power = powerOfTen(v);
  if (Number.isNaN(v)) body = '\\text{NaN}';
  else if (!Number.isFinite(v)) body = v > 0 ? '\\infty' : '-\\infty';
  else if (power) body = `${power.mantissa}\\times10^{${power.exponent}}`;
  else body = fmt(v);
  return className ? `\\htmlClass{${className}}{${body}}` : body;
}

/** A number as a term in a sum: negative ones in parentheses. */
const term = (v: number, className?: string) => (v < 0 ? `(${numTex(v, className)})` : numTex(v, className));
/** A number squared: in parentheses when negative or a power of ten. */
const pow2 = (v: number) =>
  v < 0 || powerOfTen(v) !== null || !Number.isFinite(v) ? `(${numTex(v)})^2` : `${numTex(v)}^2`;
const mark = (tex: string, on: boolean) => (on ? `\\colorbox{${MARK}}{$${tex}$}` : tex);
const m = (row: number, col: number) => `m_{${row}${col}}`;

/** (x, y, z, w) with each component tagged `className-x`, …, for the DOM. */
export function quatTex(q: Quat, className: string): string {
  return `\\left(${COMPONENTS.map((c) => numTex(q[c], `${className} ${className}-${c}`)).join(',\\ ')}\\right)`;
}

/** An entry's formula in the components of q, as the lecture prints it. */
export function shapeTex(shape: EntryFormula['shape']): string {
  if (shape.kind === 'diagonal') return `1 - 2(q_${shape.a}^2 + q_${shape.b}^2)`;
  return `2(q_${shape.a} q_${shape.b} ${shape.sign > 0 ? '+' : '-'} q_w q_${shape.c})`;
}

/** The same formula with the numbers of q put in. */
function shapeNumbers(shape: EntryFormula['shape'], q: Quat): string {
  if (shape.kind === 'diagonal') return `1 - 2\\left(${pow2(q[shape.a])} + ${pow2(q[shape.b])}\\right)`;
  return `2\\left(${term(q[shape.a])} \\cdot ${term(q[shape.b])} ${shape.sign > 0 ? '+' : '-'} ${term(q.w)} \\cdot ${term(q[shape.c])}\\right)`;
}

/**
 * The lecture's numbers of the equations typeset here, as KaTeX tags: "(11.26)"
 * at the right, where the notes print it, so that a student finds each one.
 * A tag needs display math, so none goes into a sentence's inline math.
 */
const LECTURE_TAG = { matrix: '\\tag{11.26}', derivation: '\\tag{11.29}' } as const;

/** The lecture's 4×4 matrix in symbols, eq. (11.26), one entry marked. */
export function symbolicMatrixTex(entries: readonly EntryFormula[], selected: number): string {
  const rows: string[] = [];
  for (let i = 0; i < 3; i++) {
    const cells = entries.slice(3 * i, 3 * i + 3).map((e, j) => mark(shapeTex(e.shape), 3 * i + j === selected));
    rows.push([...cells, '0'].join(' & '));
  }
  rows.push('0 & 0 & 0 & 1');
  return `\\mathbf M = \\begin{pmatrix} ${rows.join(' \\\\ ')} \\end{pmatrix} ${LECTURE_TAG.matrix}`;
}

/** The numeric 4×4 matrix, the selected entry (index into the 3×3 block) marked. */
export function numericMatrixTex(matrix: Mat4, selected: number): string {
  const index = 4 * Math.floor(selected / 3) + (selected % 3);
  return `\\mathbf M = ${matrixTex(matrix, { rows: 4, cols: 4, highlight: [index] })}`;
}

/** m_ij = formula = formula with numbers = value. */
export function entryTex(entry: EntryFormula, q: Quat): string {
  return `${m(entry.row, entry.col)} = ${shapeTex(entry.shape)} = ${shapeNumbers(entry.shape, q)} = ${numTex(entry.value, 'entry-value')}`;
}

// --- The lecture's method -----------------------------------------------

export function sumTex(s: LectureSteps): string {
  const [a, b, c, d] = s.diagonal;
  return `\\begin{aligned} ${m(1, 1)} + ${m(2, 2)} + ${m(3, 3)} + ${m(4, 4)} &= 4 - 4(q_x^2 + q_y^2 + q_z^2) = 4 - 4(1 - q_w^2) = 4q_w^2 \\\\ &= ${numTex(a)} + ${term(b)} + ${term(c)} + ${term(d)} = ${numTex(s.sum, 'lecture-sum')} \\end{aligned}`;
}

export function rootTex(s: LectureSteps): string {
  return `q_w = \\frac{\\sqrt{${m(1, 1)} + ${m(2, 2)} + ${m(3, 3)} + ${m(4, 4)}}}{2} = \\frac{\\sqrt{${term(s.sum)}}}{2} = ${numTex(s.w, 'lecture-w')}`;
}

function differenceTex(c: 'x' | 'y' | 'z', d: Difference, divisor: number, align = false): string {
  return `q_${c} ${align ? '&' : ''}= \\frac{${m(d.plus.row, d.plus.col)} - ${m(d.minus.row, d.minus.col)}}{4q_w} = \\frac{${numTex(d.plus.value)} - ${term(d.minus.value)}}{${numTex(divisor)}} = \\frac{${numTex(d.value)}}{${numTex(divisor)}} = ${numTex(d.component, `lecture-c lecture-${c}`)}`;
}

export function zTex(s: LectureSteps): string {
  return `\\begin{aligned} ${m(2, 1)} - ${m(1, 2)} &= 2(q_xq_y + q_wq_z) - 2(q_xq_y - q_wq_z) = 4q_wq_z \\\\ ${differenceTex('z', s.differences.z, s.divisor, true)} \\end{aligned}`;
}

export function xyTex(s: LectureSteps): string {
  return `\\begin{gathered} ${differenceTex('x', s.differences.x, s.divisor)} \\\\ ${differenceTex('y', s.differences.y, s.divisor)} \\end{gathered}`;
}

export function resultTex(q: Quat, norm: number, className: string): string {
  return `\\mathbf q = ${quatTex(q, className)}, \\quad \\lVert\\mathbf q\\rVert = ${numTex(norm, `${className}-norm`)}`;
}

// --- The robust method ----------------------------------------------------

const SQUARE_NAMES: Record<Component, string> = { w: 'q_w', x: 'q_x', y: 'q_y', z: 'q_z' };

export function squaresTex(r: RobustSteps, diagonal: readonly [number, number, number]): string {
  const lines = (['w', 'x', 'y', 'z'] as const).map((c) => {
    const signs = SQUARE_SIGNS[c];
    const symbols = signs.map((s, k) => `${s > 0 ? '+' : '-'} ${m(k + 1, k + 1)}`).join(' ');
    const numbers = signs.map((s, k) => `${s > 0 ? '+' : '-'} ${term(diagonal[k]!)}`).join(' ');
    return mark(
      `4${SQUARE_NAMES[c]}^2 = 1 ${symbols} = 1 ${numbers} = ${numTex(r.squares[c], `square square-${c}`)}`,
      c === r.branch,
    );
  });
  return `\\begin{array}{l} ${lines.join(' \\\\ ')} \\end{array}`;
}

export function robustRootTex(r: RobustSteps): string {
  const c = SQUARE_NAMES[r.branch];
  return `${c} = \\frac{\\sqrt{4${c}^2}}{2} = \\frac{\\sqrt{${numTex(r.squares[r.branch])}}}{2} = ${numTex(r.root, 'robust-root')}`;
}

export function robustTermsTex(r: RobustSteps): string {
  const c = SQUARE_NAMES[r.branch];
  const lines = r.terms.map((t) => {
    const op = t.op === '+' ? '+' : '-';
    return `${SQUARE_NAMES[t.component]} = \\frac{${m(t.a.row, t.a.col)} ${op} ${m(t.b.row, t.b.col)}}{4${c}} = \\frac{${numTex(t.a.value)} ${op} ${term(t.b.value)}}{${numTex(r.divisor)}} = ${numTex(t.value)}`;
  });
  return `\\begin{gathered} ${lines.join(' \\\\ ')} \\end{gathered}`;
}

// --- The derivation of eq. (11.29) -----------------------------------------

/** Eq. (11.29) as the lecture writes it out; its last step, the two matrices in symbols, is SYMBOLIC_PRODUCT_TEX. */
export const CHAIN_TEX = `\\mathbf q\\mathbf p\\mathbf q^* = (\\mathbf q\\mathbf p)\\mathbf q^* = M_{\\mathbf q^*}(\\mathbf q\\mathbf p) = M_{\\mathbf q^*}(N_{\\mathbf q}\\mathbf p) = (M_{\\mathbf q^*}N_{\\mathbf q})\\,\\mathbf p ${LECTURE_TAG.derivation}`;

/** M_{q*} N_q in symbols: eq. (11.27) built on q* times eq. (11.28) built on q (the symbolic matrices are shared with the algebra chapter). */
export const SYMBOLIC_PRODUCT_TEX = `${productMatrixName('M', 'q', true)}${productMatrixName('N', 'q')} = ${productMatrixSymbolsTex('M', 'q', true)} ${productMatrixSymbolsTex('N', 'q')}`;

/** M_{q*}, eq. (11.27) built on q*. */
export function leftFactorTex(left: Mat4): string {
  return `M_{\\mathbf q^*} = ${matrixTex(left, { rows: 4, cols: 4, className: 'd-left' })}`;
}

/** N_q, eq. (11.28) built on q. */
export function rightFactorTex(right: Mat4): string {
  return `N_{\\mathbf q} = ${matrixTex(right, { rows: 4, cols: 4, className: 'd-right' })}`;
}

export function productTex(product: Mat4): string {
  return `M_{\\mathbf q^*}N_{\\mathbf q} = ${matrixTex(product, { rows: 4, cols: 4, className: 'd-product' })} = \\mathbf M`;
}

export function firstElementTex(q: Quat, expanded: number, unitForm: number): string {
  return `\\begin{aligned} q_w^2 - q_z^2 - q_y^2 + q_x^2 &= ${pow2(q.w)} - ${pow2(q.z)} - ${pow2(q.y)} + ${pow2(q.x)} = ${numTex(expanded, 'first-expanded')} \\\\ 1 - 2(q_y^2 + q_z^2) &= 1 - 2\\left(${pow2(q.y)} + ${pow2(q.z)}\\right) = ${numTex(unitForm, 'first-unit')} \\end{aligned}`;
}

// --- Sentences with inline math ---------------------------------------------

/**
 * Fills `target` with a sentence from the dictionaries in which `$…$` marks
 * inline math (our own TeX and numbers only; never anything the user typed).
 */
export function renderRich(target: HTMLElement, text: string): void {
  wholeSentence(target, text, (translated) => renderRich(target, translated));
  target.replaceChildren();
  text.split('$').forEach((part, i) => {
    if (i % 2 === 0) {
      if (part) target.append(part);
      return;
    }
    const span = document.createElement('span');
    span.className = 'inline-math';
    renderTex(span, part, false);
    target.append(span);
  });
}

/** A formula or a sentence that is typeset again only when its text changed (every figure redraws on any change). */
export interface Typeset {
  readonly element: HTMLElement;
  set(text: string): void;
}

function typesetter(element: HTMLElement, render: (target: HTMLElement, text: string) => void): Typeset {
  let shown: string | null = null;
  return {
    element,
    set(text) {
      if (text === shown) return;
      shown = text;
      render(element, text);
    },
  };
}

/** A displayed formula, `data-formula` named for the tests. */
export function texBox(name: string): Typeset {
  return typesetter(el('div', { className: 'formula', 'data-formula': name }), (target, tex) => renderTex(target, tex));
}

/** A sentence with inline math (renderRich). */
export function richText(className = 'matrix-text', text?: string): Typeset {
  const typeset = typesetter(el('p', { className }), renderRich);
  if (text !== undefined) typeset.set(text);
  return typeset;
}
