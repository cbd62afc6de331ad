/**
 * The algebra chapter's three formula figures, each a view of its own (in the
 * stage, one at a time, when embedded): pq term by term (eq. 11.8) beside qp;
 * pq as M_q p and N_p q (eqs. 11.27, 11.28); and the conjugate and magnitude
 * of a product, each side computed on its own.
 */
import { QUAT_COMPONENTS, UNIT_OF_COMPONENT, type ProductTerm } from '../../math/algebra';
import { el } from '../../ui/dom';
import { fmt, fmtPow10 } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { productEquation, type AlgebraKit, type AlgebraModel } from './model';
import {
  compareTex,
  conjugateCheckTex,
  normCheckTex,
  productMatrixFormTex,
  productMatrixNumbersTex,
  productSymbolsTex,
} from './tex';

const FIGURE = 'algebra-figure-section';

const formulaBox = (name: string) => el('div', { className: 'formula', 'data-formula': name });
/** A factor of a term: negative numbers in parentheses. */
const factor = (v: number) => (fmt(v).startsWith('-') ? `(${fmt(v)})` : fmt(v));
const text = (content = '') => el('p', { className: 'algebra-text', text: content });

/** "p_y q_z" as DOM text, the letters in their roles' colours. */
const termSymbol = (term: ProductTerm) =>
  el(
    'span',
    { className: 'term-symbol' },
    el('span', { className: 'role-p', text: 'p' }),
    el('sub', { text: term.a }),
    el('span', { className: 'role-q', text: 'q' }),
    el('sub', { text: term.b }),
  );

/** Eq. (11.8) in symbols, then its sixteen terms with their numbers, one row per component; and qp beside pq. */
export function productFigure(kit: AlgebraKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('algebra.product.heading'),
    (root) => {
      const symbols = formulaBox('product-symbols');
      // The grid's shape is the same for every p and q: built once from the terms, filled on each redraw.
      const cells = new Map<string, { cell: HTMLElement; numbers: HTMLElement; value: HTMLElement }>();
      const sums = new Map<string, HTMLElement>();
      const body = el('tbody');
      for (const feeds of QUAT_COMPONENTS) {
        // Each cell says which unit it feeds ("jk = i"); the row's name is for assistive technology.
        const row = el(
          'tr',
          { 'data-feeds': feeds },
          el('th', {
            scope: 'row',
            className: 'visually-hidden',
            text: t('algebra.product.row', { unit: UNIT_OF_COMPONENT[feeds] }),
          }),
        );
        for (const term of kit.model.terms.filter((candidate) => candidate.feeds === feeds)) {
          const numbers = el('span', { className: 'term-numbers' });
          const value = el('span', { className: 'term-value' });
          const cell = el(
            'td',
            { className: 'term', 'data-term': `${term.a}${term.b}`, 'data-sign': term.sign > 0 ? 'plus' : 'minus' },
            el('span', {
              className: 'term-units',
              text: productEquation(UNIT_OF_COMPONENT[term.a], UNIT_OF_COMPONENT[term.b]),
            }),
            el('span', { className: 'term-signed' }, term.sign > 0 ? '+' : '−', termSymbol(term)),
            numbers,
            value,
          );
          cells.set(`${term.a}${term.b}`, { cell, numbers, value });
          row.append(cell);
        }
        const sum = el('td', { className: 'term-sum', 'data-sum': feeds });
        sums.set(feeds, sum);
        row.append(sum);
        body.append(row);
      }
      const grid = el(
        'div',
        { className: 'algebra-terms-wrap', tabIndex: 0, role: 'region', 'aria-label': t('algebra.product.numbers') },
        el('table', { className: 'algebra-terms' }, body),
      );
      const compare = formulaBox('compare');
      const verdict = text();
      root.append(
        text(t('algebra.product.lead')),
        symbols,
        text(t('algebra.product.numbers')),
        grid,
        text(t('algebra.product.compare')),
        compare,
        verdict,
      );
      return (model, state) => {
        renderTex(symbols, productSymbolsTex(model.terms));
        const chosen = `${model.cell.term.a}${model.cell.term.b}`;
        for (const term of model.terms) {
          const key = `${term.a}${term.b}`;
          const { cell, numbers, value } = cells.get(key)!;
          numbers.textContent = `${factor(state.p[term.a])}·${factor(state.q[term.b])}`;
          value.textContent = `= ${fmt(term.value)}`;
          cell.classList.toggle('chosen', key === chosen);
        }
        for (const c of QUAT_COMPONENTS)
          sums.get(c)!.textContent = `= ${fmt(model.pq[c])}${c === 'w' ? '' : ` ${UNIT_OF_COMPONENT[c]}`}`;
        renderTex(compare, compareTex(model));
        verdict.textContent = t(model.differing.length > 0 ? 'algebra.product.differ' : 'algebra.product.same');
        verdict.dataset.commute = String(model.differing.length === 0);
      };
    },
    // `a` and `b` through model.cell.term (the chosen cell's term is marked in the grid).
    { view: 'product', className: FIGURE, reads: ['p', 'q', 'a', 'b'] },
  );
}

/** Eqs. (11.27) and (11.28): the matrices in symbols and filled in, each times its column. */
export function matricesFigure(kit: AlgebraKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('algebra.matrices.heading'),
    (root) => {
      const boxes = {
        mSymbols: formulaBox('m-symbols'),
        mNumbers: formulaBox('m-numbers'),
        nSymbols: formulaBox('n-symbols'),
        nNumbers: formulaBox('n-numbers'),
      };
      renderTex(boxes.mSymbols, productMatrixFormTex('M'));
      renderTex(boxes.nSymbols, productMatrixFormTex('N'));
      const same = text();
      root.append(
        text(t('algebra.matrices.lead')),
        text(t('algebra.matrices.right')),
        boxes.mSymbols,
        boxes.mNumbers,
        text(t('algebra.matrices.left')),
        boxes.nSymbols,
        boxes.nNumbers,
        same,
      );
      return (model, state) => {
        const { m, n, mp, nq, difference } = model.matrices;
        renderTex(boxes.mNumbers, productMatrixNumbersTex('M', m, state.p, mp));
        renderTex(boxes.nNumbers, productMatrixNumbersTex('N', n, state.q, nq));
        same.textContent = t('algebra.matrices.same', { diff: fmtPow10(difference) });
      };
    },
    { view: 'matrices', className: FIGURE, reads: ['p', 'q'] },
  );
}

/** (pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖, each side from its own computation, and p*q* for the order that does not work. */
export function checksFigure(kit: AlgebraKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('algebra.checks.heading'),
    (root) => {
      const conjugate = formulaBox('conjugate-check');
      const conjugateDiff = text();
      const sameOrder = text();
      const norm = formulaBox('norm-check');
      const normDiff = text();
      conjugateDiff.dataset.check = 'conjugate';
      normDiff.dataset.check = 'norm';
      root.append(
        text(t('algebra.checks.conjugate')),
        conjugate,
        conjugateDiff,
        sameOrder,
        text(t('algebra.checks.norm')),
        norm,
        normDiff,
      );
      return (model: AlgebraModel) => {
        const c = model.conjugateCheck;
        renderTex(conjugate, conjugateCheckTex(model));
        conjugateDiff.textContent = t('algebra.checks.conjugateDiff', { diff: fmtPow10(c.difference) });
        sameOrder.textContent = c.sameOrderHolds
          ? t('algebra.checks.sameOrderHolds')
          : t('algebra.checks.sameOrder', { diff: fmtPow10(c.sameOrderDifference) });
        sameOrder.dataset.holds = String(c.sameOrderHolds);
        renderTex(norm, normCheckTex(model));
        normDiff.textContent = t('algebra.checks.normDiff', { diff: fmtPow10(model.normCheck.difference) });
      };
    },
    { view: 'checks', className: FIGURE, reads: ['p', 'q'] },
  );
}
