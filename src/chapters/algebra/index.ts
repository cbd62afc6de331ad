/**
 * Chapter "Quaternion algebra": the multiplication table of 1, i, j, k read
 * off the cycle i → j → k → i (with the arrows +, against them −), two
 * general quaternions p and q with their conjugates and magnitudes, pq term
 * by term (eq. 11.8) beside qp, pq as M_q p and N_p q (eqs. 11.27, 11.28),
 * and the checks (pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖. The main view is the cycle
 * beside bars that compare the sizes of p, q, pq and qp.
 */
import { defineChapter } from '../../app/chapter';
import { algebraCode } from './code';
import { el } from '../../ui/dom';
import { createBarsFigure } from './bars';
import { createCycleFigure } from './cycle';
import { checksFigure, matricesFigure, productFigure } from './figures';
import { algebraModel, params, signedUnit } from './model';
import { operandsSection, tableSection } from './sections';
import './style.css';

export default defineChapter({
  params,
  texts: { en: () => import('./text.en'), ko: () => import('./text.ko') },
  intro: ['algebra.intro1', 'algebra.intro2'],
  prose: ['algebra.prose1', 'algebra.prose2', 'algebra.prose3'],
  views: [
    { id: 'figure', label: (t) => t('algebra.view.figure') },
    { id: 'product', label: (t) => t('algebra.view.product') },
    { id: 'matrices', label: (t) => t('algebra.view.matrices') },
    { id: 'checks', label: (t) => t('algebra.view.checks') },
  ],
  model: algebraModel,
  code: algebraCode,
  codeReads: ['p', 'q'],
  publish: (model) => ({
    product: signedUnit(model.cell.product),
    rule: model.cell.product.rule,
    pq: model.pq,
    qp: model.qp,
    commute: model.differing.length === 0,
    conjugates: { p: model.p.conjugate, q: model.q.conjugate },
    norms: model.norms,
    unit: { p: model.p.unit, q: model.q.unit },
    checks: {
      pqConjugate: model.conjugateCheck.pqConjugate,
      reversed: model.conjugateCheck.reversed,
      sameOrder: model.conjugateCheck.sameOrder,
      pNormTimesQNorm: model.normCheck.product,
    },
    matrices: { mp: model.matrices.mp, nq: model.matrices.nq },
  }),
  mount(kit) {
    // The main view: the cycle of i, j, k beside the bars of p, q, pq and qp.
    const cycle = createCycleFigure(kit.t);
    const bars = createBarsFigure(kit.t);
    const figure = el('div', { className: 'algebra-main' }, cycle.element, bars.element);
    kit.view(
      { element: figure, regions: { figure } },
      (model) => {
        cycle.update(model.cell);
        bars.update(model);
      },
      // The cycle draws the chosen cell (a, b); the bars draw p, q, pq and qp.
      ['a', 'b', 'p', 'q'],
    );
    tableSection(kit);
    operandsSection(kit);
    productFigure(kit);
    matricesFigure(kit);
    checksFigure(kit);
  },
});
