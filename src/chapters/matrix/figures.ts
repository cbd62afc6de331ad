/**
 * The matrix chapter's four figures, each a view of its own (in the stage,
 * one at a time, when embedded): q → M entry by entry, the lecture's way back
 * M → q step by step, the robust way with its branch, and the derivation of
 * eq. (11.29). Each typesets a formula again only when its TeX changed.
 */
import type { MatrixKey } from './text.en';
import { el } from '../../ui/dom';
import { fmt, fmtPow10 } from '../../ui/format';
import { matrixTex } from '../../ui/formula';
import { branchDiagonal, ENTRIES, type MatrixKit, type MatrixModel } from './model';
import { entryName } from './sections';
import {
  CHAIN_TEX,
  entryTex,
  leftFactorTex,
  firstElementTex,
  numericMatrixTex,
  numTex,
  productTex,
  quatTex,
  resultTex,
  richText,
  rightFactorTex,
  robustRootTex,
  robustTermsTex,
  rootTex,
  squaresTex,
  sumTex,
  SYMBOLIC_PRODUCT_TEX,
  symbolicMatrixTex,
  texBox,
  xyTex,
  zTex,
} from './tex';

const FIGURE = 'matrix-figure';

/** The lecture's 4×4 matrix of q in symbols and in numbers, and one entry worked out. */
export function quatToMatrixFigure(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('matrix.q2m.heading'),
    (root) => {
      const symbolic = texBox('symbolic');
      const q = texBox('q');
      const numeric = texBox('matrix');
      const entry = texBox('entry');
      const sign = richText('matrix-text matrix-sign', t('matrix.q2m.sign'));
      const choice = el('div', { className: 'matrix-entry-choice' });
      kit.choice(
        choice,
        'entry',
        t('matrix.entry.legend'),
        ENTRIES.map((rc) => ({
          value: rc,
          label: entryName(rc),
          title: t('matrix.typed.entry', { row: rc[0]!, col: rc[1]! }),
        })),
      );
      root.append(
        richText('matrix-text', t('matrix.q2m.lead')).element,
        symbolic.element,
        el('p', { className: 'matrix-text', text: t('matrix.q2m.numbers') }),
        q.element,
        numeric.element,
        el('div', { className: 'matrix-entry-row' }, choice, entry.element),
        sign.element,
        el('p', { className: 'hint', text: t('matrix.entry.hint') }),
      );
      return (model, state) => {
        const selected = ENTRIES.indexOf(state.entry);
        symbolic.set(symbolicMatrixTex(model.entries, selected));
        q.set(`\\mathbf q = (q_x, q_y, q_z, q_w) = ${quatTex(model.q, 'q-entry')}`);
        numeric.set(numericMatrixTex(model.matrix, selected));
        entry.set(entryTex(model.entries[selected]!, model.q));
        sign.element.hidden = !(model.q.w < 0);
      };
    },
    { view: 'matrix', className: FIGURE, reads: ['q', 'entry'] },
  );
}

/** The lecture's way back, M → q, every number shown (a typed matrix made a rotation first), and whether it got q right. */
export function lectureFigure(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('matrix.steps.heading'),
    (root) => {
      const source = richText();
      const sourceMatrix = texBox('source');
      const correctText = richText();
      const corrected = texBox('corrected');
      const correctSize = richText('matrix-text correct-size');
      const correctStep = el(
        'li',
        { 'data-step': 'correct' },
        correctText.element,
        corrected.element,
        correctSize.element,
      );
      const sum = texBox('sum');
      const trace = richText();
      const rootFormula = texBox('root');
      const z = texBox('z');
      const xy = texBox('xy');
      const result = texBox('lecture-result');
      const status = richText('lecture-status');
      const truth = richText('matrix-text lecture-truth');
      const steps = el(
        'ol',
        { className: 'matrix-steps' },
        correctStep,
        el(
          'li',
          { 'data-step': 'sum' },
          richText('matrix-text', t('matrix.steps.sum')).element,
          sum.element,
          trace.element,
        ),
        el('li', { 'data-step': 'root' }, richText('matrix-text', t('matrix.steps.root')).element, rootFormula.element),
        el('li', { 'data-step': 'z' }, richText('matrix-text', t('matrix.steps.z')).element, z.element),
        el('li', { 'data-step': 'xy' }, richText('matrix-text', t('matrix.steps.xy')).element, xy.element),
      );
      root.append(
        source.element,
        richText('hint', t('matrix.steps.indices')).element,
        sourceMatrix.element,
        steps,
        el('p', { className: 'matrix-text', text: t('matrix.steps.result') }),
        result.element,
        status.element,
        truth.element,
      );
      return (model) => {
        const s = model.lecture;
        const { correction } = model;
        const diagonal = { rows: 4, cols: 4, className: 'c-entry', highlight: [0, 5, 10, 15] } as const;
        source.set(t(correction ? 'matrix.steps.fromTyped' : 'matrix.steps.fromQ'));
        // A typed matrix is shown as typed; what the steps convert is its nearest rotation, in the step that makes it one.
        sourceMatrix.set(
          correction
            ? `\\mathbf M = ${matrixTex(correction.typed, { rows: 3, cols: 3, className: 't-entry' })}`
            : `\\mathbf M = ${matrixTex(model.source, diagonal)}`,
        );
        correctStep.hidden = !correction;
        if (correction) {
          const exact = correction.correction === 0;
          correctText.set(
            exact
              ? t('matrix.steps.correctExact')
              : t('matrix.steps.correct', { error: fmtPow10(correction.orthonormalError) }),
          );
          corrected.set(`\\mathbf R = ${matrixTex(model.source, diagonal)}`);
          correctSize.element.hidden = exact;
          if (!exact)
            correctSize.set(
              t('matrix.steps.correctSize', {
                size: numTex(correction.correction, 'correction-size'),
                change: fmtPow10(correction.largestChange),
              }),
            );
        }
        sum.set(sumTex(s));
        trace.set(t('matrix.steps.trace', { trace: fmtPow10(s.trace) }));
        rootFormula.set(rootTex(s));
        z.set(zTex(s));
        xy.set(xyTex(s));
        result.set(resultTex(s.result, s.norm, 'lecture-q'));
        status.element.dataset.status = s.status;
        const vars = {
          divisor: numTex(s.divisor),
          robust: fmt(model.robust.divisor),
          amp: fmtPow10(s.amplification),
          error: fmtPow10(s.error),
          norm: fmtPow10(s.norm),
          sum: fmtPow10(s.sum),
        };
        status.set(t(verdict(model), vars));
        truth.element.hidden = s.status === 'ok';
        if (s.status !== 'ok') truth.set(t('matrix.steps.truth', { truth: numTex(4 * model.robust.result.w ** 2) }));
      };
    },
    // What is converted (model.source) is the typed matrix's nearest rotation when m is one, else the matrix of q.
    { view: 'steps', className: FIGURE, reads: ['q', 'm'] },
  );
}

/** What the lecture's method came to: right (and whether the robust method does the same), wrong, or no number at all. */
function verdict(model: MatrixModel): MatrixKey {
  const s = model.lecture;
  if (s.status === 'ok') return model.robust.branch === 'w' ? 'matrix.steps.ok.same' : 'matrix.steps.ok.small';
  if (s.status === 'wrong') return 'matrix.steps.wrong';
  return s.failure === 'zero'
    ? 'matrix.steps.fails.zero'
    : s.failure === 'negative'
      ? 'matrix.steps.fails.negative'
      : 'matrix.steps.fails.other';
}

/** The robust way: the four squares, the root of the largest, the other three, the sign rule. */
export function robustFigure(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('matrix.robust.heading'),
    (root) => {
      const badge = richText('robust-branch');
      const matrix = texBox('robust-matrix');
      const squares = texBox('squares');
      const choice = richText();
      const rootFormula = texBox('robust-root');
      const rest = richText();
      const terms = texBox('robust-terms');
      const flip = richText('matrix-text robust-flip', t('matrix.robust.flip'));
      const result = texBox('robust-result');
      root.append(
        badge.element,
        richText('matrix-text', t('matrix.robust.squares')).element,
        el('div', { className: 'matrix-side' }, matrix.element, squares.element),
        choice.element,
        rootFormula.element,
        rest.element,
        terms.element,
        flip.element,
        richText('matrix-text', t('matrix.robust.result')).element,
        result.element,
      );
      return (model) => {
        const r = model.robust;
        const c = `q_${r.branch}`;
        const m3 = model.source3;
        root.dataset.branch = r.branch;
        badge.set(t('matrix.robust.branch', { c }));
        matrix.set(matrixTex(m3, { rows: 3, cols: 3, className: 'r-entry', highlight: branchDiagonal(r.branch) }));
        squares.set(squaresTex(r, [m3[0], m3[4], m3[8]]));
        choice.set(t('matrix.robust.choice', { c, square: numTex(r.squares[r.branch]) }));
        rootFormula.set(robustRootTex(r));
        rest.set(t('matrix.robust.rest', { c, divisor: numTex(r.divisor) }));
        terms.set(robustTermsTex(r));
        flip.element.hidden = !r.flipped;
        result.set(resultTex(r.result, Math.hypot(r.result.x, r.result.y, r.result.z, r.result.w), 'robust-q'));
      };
    },
    // As the lecture's steps: model.source3 from m or q.
    { view: 'robust', className: FIGURE, reads: ['q', 'm'] },
  );
}

/** Eq. (11.29): q p q* = (M_{q*} N_q) p, both factors and their product filled in with q. */
export function derivationFigure(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('matrix.deriv.heading'),
    (root) => {
      const chain = texBox('chain');
      const symbolic = texBox('symbolic-product');
      // Side by side where there is room, one under the other where not.
      const left = texBox('left-factor');
      const right = texBox('right-factor');
      const product = texBox('product');
      const equal = richText('matrix-text deriv-equal');
      const first = texBox('first');
      chain.set(CHAIN_TEX);
      symbolic.set(SYMBOLIC_PRODUCT_TEX);
      root.append(
        richText('matrix-text', t('matrix.deriv.lead')).element,
        chain.element,
        symbolic.element,
        richText('matrix-text', t('matrix.deriv.which')).element,
        el('div', { className: 'matrix-side' }, left.element, right.element),
        el('p', { className: 'matrix-text', text: t('matrix.deriv.product') }),
        product.element,
        equal.element,
        richText('matrix-text', t('matrix.deriv.first')).element,
        first.element,
      );
      return (model) => {
        const d = model.derivation;
        left.set(leftFactorTex(d.left));
        right.set(rightFactorTex(d.right));
        product.set(productTex(d.product));
        equal.set(t('matrix.deriv.equal', { diff: fmtPow10(d.maxDifference) }));
        first.set(firstElementTex(model.q, d.first.expanded, d.first.unitForm));
      };
    },
    { view: 'derivation', className: FIGURE, reads: ['q'] },
  );
}
