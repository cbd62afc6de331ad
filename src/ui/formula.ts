/**
 * Formulas and matrices typeset by KaTeX with live numbers. Matrix entries
 * carry the class `m-entry`, so the numbers are in the DOM as text (and tests
 * read them back). Only numbers we format ourselves go into the TeX.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { fmt } from './format';
import { gateOf } from './texGates';

/** How the app typesets (the tests typeset the same way, to assert what KaTeX makes of the TeX). */
export const KATEX_OPTIONS = {
  throwOnError: false,
  output: 'htmlAndMathml',
  // \htmlClass tags the entries; nothing else needs trust, and no user text is ever typeset.
  trust: (context: { command: string }) => context.command === '\\htmlClass',
  strict: 'ignore',
} as const;

/** The TeX each element shows now: typesetting the same formula again is skipped (redraws run on every change). */
const shownTex = new WeakMap<HTMLElement, string>();

/**
 * Renders TeX into `target`, replacing what was there (nothing is done when it already shows this TeX). Under a
 * gate, the typesetting may come later (see TexGate).
 */
export function renderTex(target: HTMLElement, tex: string, display = true): void {
  const key = `${display ? 'D' : 'I'}${tex}`;
  const gate = gateOf(target);
  if (shownTex.get(target) === key) {
    gate?.drop(target);
    return;
  }
  const typeset = () => {
    shownTex.set(target, key);
    katex.render(tex, target, { ...KATEX_OPTIONS, displayMode: display });
    // A wide formula scrolls sideways on a phone; keyboard users must be able to scroll it too.
    if (display && !target.hasAttribute('tabindex')) target.tabIndex = 0;
  };
  if (!gate || gate.admit(target, typeset)) typeset();
}

/**
 * One number as TeX, 4 decimals, tagged so it can be found in the DOM. KaTeX
 * lays a matrix out column by column, so `index` (row-major) is in the class
 * too (`m-entry i-5`) for reading entries back in the lecture's order.
 */
export function texNumber(value: number, className = 'm-entry', index?: number): string {
  return `\\htmlClass{${className}${index === undefined ? '' : ` i-${index}`}}{${fmt(value)}}`;
}

/**
 * An angle in degrees (2 decimals) as the argument of sin or cos: `90.00^\circ`, or `(-90.00^\circ)` when it is
 * negative, so that cos −90° cannot be read as −cos 90°.
 */
export function trigArgTex(degrees: number): string {
  const text = `${fmt(degrees, 2)}^\\circ`;
  return degrees < 0 && text.startsWith('-') ? `(${text})` : text;
}

export interface MatrixTexOptions {
  readonly rows: number;
  readonly cols: number;
  /** Entries to emphasize (row-major indices), e.g. the branch the robust method uses. */
  readonly highlight?: readonly number[];
  readonly className?: string;
  /** Bracket style: "pmatrix" (the lecture's) or "bmatrix". */
  readonly env?: 'pmatrix' | 'bmatrix';
}

/** A row-major matrix with live numbers as a TeX string. */
export function matrixTex(
  m: readonly number[],
  { rows, cols, highlight = [], className = 'm-entry', env = 'pmatrix' }: MatrixTexOptions,
): string {
  const lines: string[] = [];
  for (let i = 0; i < rows; i++) {
    const cells: string[] = [];
    for (let j = 0; j < cols; j++) {
      const index = cols * i + j;
      const cell = texNumber(m[index] ?? NaN, className, index);
      cells.push(highlight.includes(index) ? `\\colorbox{#fde68a}{$${cell}$}` : cell);
    }
    lines.push(cells.join(' & '));
  }
  return `\\begin{${env}} ${lines.join(' \\\\ ')} \\end{${env}}`;
}
