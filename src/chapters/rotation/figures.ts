/**
 * The rotation chapter's figures, each a region of a view (in the stage, one
 * view at a time, when embedded): q from u and θ, the product q p q*, the
 * composition r after q with the swapped product, and the double cover. The
 * TeX is tex.ts; a formula is typeset again only when its TeX changed.
 */
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat, fmtVec } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { DEFAULT_R_ANGLE, type RotationKit } from './model';
import {
  Q_NAMES,
  R_NAMES,
  awayTex,
  compositionTex,
  flipTex,
  negTex,
  productOfTwoTex,
  productTex,
  rotationTex,
} from './tex';

const FIGURE = 'rotation-figure';
const formula = (name: string) => el('div', { className: 'formula', 'data-formula': name });
/** The four figures. */
export function figures(kit: RotationKit): void {
  for (const figure of [qFigure, productFigure, composeFigure, coverFigure]) figure(kit);
}

/** From (u, θ) to q, with the half angle. */
function qFigure(kit: RotationKit): HTMLElement {
  const { t } = kit;
  return kit.section(
    'figures',
    t('rotation.q.heading'),
    (root) => {
      const tex = formula('q');
      root.append(el('p', { className: 'rotation-text', text: t('rotation.q.lead') }), tex);
      return (model) => {
        renderTex(tex, rotationTex(model.rotation, Q_NAMES));
      };
    },
    { view: 'qdef', className: FIGURE, reads: ['axis', 'angle'] },
  );
}

/** p as (p, 0), q p, q*, and (q p) q* with the rotated vector marked. */
function productFigure(kit: RotationKit): HTMLElement {
  const { t } = kit;
  return kit.section(
    'figures',
    t('rotation.product.heading'),
    (root) => {
      const tex = formula('product');
      const real = el('p', { className: 'rotation-text', 'data-text': 'real' });
      const onAxis = el('p', { className: 'hint', text: t('rotation.product.onAxis') });
      root.append(el('p', { className: 'rotation-text', text: t('rotation.product.lead') }), tex, real, onAxis);
      return (model) => {
        renderTex(tex, productTex(model));
        real.textContent = t('rotation.product.real', {
          w: fmt(model.product.result.w),
          v: fmtVec(model.product.rotated),
        });
        onAxis.hidden = model.sweep.radius > 1e-9 * model.picture.extent;
      };
    },
    // q p q* from q (axis, angle) and p; the circle p sweeps about u.
    { view: 'product', className: FIGURE, reads: ['axis', 'angle', 'p'] },
  );
}

/** r after q: r, rq and q* r* = (rq)*, the lecture's three lines, and with order qr the two products side by side. */
function composeFigure(kit: RotationKit): HTMLElement {
  const { t } = kit;
  return kit.section(
    'figures',
    t('rotation.compose.heading'),
    (root) => {
      const none = el('div', { className: 'rotation-none' });
      const add = el('button', {
        type: 'button',
        className: 'button',
        'data-action': 'add-r',
        text: t('rotation.compose.add'),
      });
      add.addEventListener('click', () => kit.input({ rangle: DEFAULT_R_ANGLE }));
      none.append(el('p', { className: 'rotation-text', text: t('rotation.compose.none') }), add);
      const body = el('div', { className: 'rotation-compose' });
      const rTex = formula('r');
      const twoTex = formula('rq');
      const stepsTex = formula('steps');
      const result = el('p', { className: 'rotation-text', 'data-text': 'composed' });
      const compare = el('div', { className: 'rotation-compare' });
      const table = el('table', { className: 'rotation-table', 'data-table': 'compare' });
      const verdict = el('p', { className: 'rotation-text', 'data-text': 'verdict' });
      const hint = el('p', { className: 'hint', text: t('rotation.compare.hint') });
      compare.append(el('h3', { text: t('rotation.compare.heading') }), table, verdict);
      body.append(
        rTex,
        twoTex,
        el('p', { className: 'hint', text: t('rotation.compose.conj') }),
        el('p', { className: 'rotation-text', text: t('rotation.compose.lead') }),
        stepsTex,
        result,
        compare,
        hint,
      );
      root.append(none, body);
      let tableShown = '';
      return (model, state) => {
        const second = model.second;
        none.hidden = second !== null;
        body.hidden = second === null;
        if (!second) return;
        renderTex(rTex, rotationTex(second.r, R_NAMES));
        renderTex(twoTex, productOfTwoTex(second));
        renderTex(stepsTex, compositionTex(second));
        result.textContent = t('rotation.compose.result', { v: fmtVec(second.rqRotated) });
        compare.hidden = state.order === 'rq';
        hint.hidden = state.order === 'qr';
        const rows = [
          ['rq', fmtQuat(second.rq), fmtVec(second.rqRotated)],
          ['qr', fmtQuat(second.qr), fmtVec(second.qrRotated)],
        ];
        const text = JSON.stringify(rows);
        if (text !== tableShown) {
          tableShown = text;
          table.replaceChildren(
            el('caption', { className: 'visually-hidden', text: t('rotation.compare.caption') }),
            el(
              'thead',
              {},
              el(
                'tr',
                {},
                ...[t('rotation.compare.product'), t('rotation.compare.quat'), t('rotation.compare.result')].map((h) =>
                  el('th', { scope: 'col', text: h }),
                ),
              ),
            ),
            el(
              'tbody',
              {},
              ...rows.map(([name, q, v]) =>
                el(
                  'tr',
                  { 'data-row': name! },
                  el('th', { scope: 'row', text: name! }),
                  el('td', { text: q! }),
                  el('td', { text: v! }),
                ),
              ),
            ),
          );
        }
        verdict.textContent = second.commute
          ? t('rotation.compare.same')
          : t('rotation.compare.differ', { apart: fmtDeg(second.apart) });
      };
    },
    // model.second: r (raxis, rangle) after q (axis, angle), applied to p.
    { view: 'compose', className: FIGURE, reads: ['axis', 'angle', 'p', 'raxis', 'rangle', 'order'] },
  );
}

/** (u, θ) and (−u, −θ) give one q; q and −q one rotation; a full turn further gives −q; q read back. */
function coverFigure(kit: RotationKit): HTMLElement {
  const { t } = kit;
  return kit.section(
    'figures',
    t('rotation.cover.heading'),
    (root) => {
      const flip = formula('flip');
      const neg = formula('neg');
      const awayText = el('p', { className: 'rotation-text', 'data-text': 'away' });
      const away = formula('away');
      const readBack = el('p', { className: 'rotation-text', 'data-text': 'readBack' });
      root.append(
        el('p', { className: 'rotation-text', text: t('rotation.cover.flip') }),
        flip,
        el('p', { className: 'rotation-text', text: t('rotation.cover.neg') }),
        neg,
        awayText,
        away,
        readBack,
      );
      return (model) => {
        const { cover } = model;
        renderTex(flip, flipTex(cover));
        renderTex(neg, negTex(cover));
        awayText.textContent = t('rotation.cover.away', { angle: fmtDeg(cover.away.angleDeg) });
        renderTex(away, awayTex(cover));
        readBack.textContent = t('rotation.cover.readBack', {
          axis: fmtVec(cover.readBack.axis),
          angle: fmtDeg(cover.readBack.angleDeg),
        });
      };
    },
    // model.cover: (−u, −θ), −q and q read back from axis and angle; −q turning p.
    { view: 'cover', className: FIGURE, reads: ['axis', 'angle', 'p'] },
  );
}
