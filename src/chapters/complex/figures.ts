/**
 * The complex chapter's figures: pq and the matrix result worked out side by
 * side (a view of its own: a lecturer may embed the two computations), why
 * multiplying by q turns by θ (the similar triangles in numbers), and the
 * bridge to 3D (the same turn as a unit quaternion about z). Each builds its
 * elements once and returns how it redraws; formulas are typeset again only
 * when their TeX changed (renderTex).
 */
import { buildHash } from '../../app/route';
import { formatUrlNumber } from '../../app/params';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtPow10 } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { ANGLE_RANGE, POINT_DECIMALS, type ComplexKit, type ComplexModel } from './model';
import { bridgeTex, matrixProductTex, productTex, UNITS_TEX } from './tex';

const formula = (name: string) => el('div', { className: 'formula', 'data-formula': name });

/** The product the lecture's way and the matrix the lecture's way, with the same numbers, and that they agree. */
export function computeFigure(kit: ComplexKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('complex.compute.section'),
    (root) => {
      const product = formula('product');
      const matrixLead = el('p', { className: 'complex-text' });
      const matrix = formula('matrix');
      const same = el('p', { className: 'complex-text complex-same', text: t('complex.compute.same') });
      const rounding = el('p', { className: 'hint', 'data-readout': 'gap' });
      root.append(
        el('p', { className: 'complex-text', text: t('complex.compute.product') }),
        product,
        matrixLead,
        matrix,
        same,
        rounding,
      );
      return (model) => {
        renderTex(product, productTex(model));
        matrixLead.textContent = t(model.free ? 'complex.compute.matrixScaled' : 'complex.compute.matrix');
        renderTex(matrix, matrixProductTex(model));
        rounding.hidden = model.gap === 0;
        rounding.textContent = model.gap === 0 ? '' : t('complex.compute.rounding', { gap: fmtPow10(model.gap) });
      };
    },
    // `r` through model.free and model.length; every number from p and θ (`angle`).
    { view: 'compute', className: 'complex-compute', reads: ['p', 'angle', 'r'] },
  );
}

/** The similar triangles in numbers: the map z ↦ pz, the angle at 0 it keeps, the ratio of sides it keeps. */
export function trianglesFigure(kit: ComplexKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('complex.triangles.section'),
    (root) => {
      const lines = {
        map: el('p', { className: 'complex-text', 'data-readout': 'map' }),
        angle: el('p', { className: 'complex-text', 'data-readout': 'angle' }),
        ratio: el('p', { className: 'complex-text', 'data-readout': 'ratio' }),
        wrapped: el('p', { className: 'hint', 'data-readout': 'wrapped' }),
      };
      const conclusion = el('p', {
        className: 'complex-text complex-conclusion',
        text: t('complex.triangles.conclusion'),
      });
      root.append(lines.map, lines.angle, lines.ratio, lines.wrapped, conclusion);
      return (model) => {
        const zero = model.pArgDeg === null || model.productTurnDeg === null || model.ratio === null;
        lines.map.textContent = zero
          ? t('complex.triangles.zero')
          : t('complex.triangles.map', { arg: fmtDeg(model.pArgDeg), abs: fmt(model.pAbs) });
        lines.angle.hidden = zero;
        lines.ratio.hidden = zero;
        if (!zero) {
          lines.angle.textContent = t('complex.triangles.angle', {
            one: fmtDeg(model.turnDeg),
            two: fmtDeg(model.productTurnDeg),
          });
          lines.ratio.textContent = t('complex.triangles.ratio', {
            ratio: fmt(model.ratio),
            length: fmt(model.length),
          });
        }
        const wrapped = fmt(model.turnDeg, 2) !== fmt(model.angleDeg, 2);
        lines.wrapped.hidden = !wrapped;
        lines.wrapped.textContent = wrapped
          ? t('complex.triangles.wrapped', { angle: fmtDeg(model.angleDeg), turn: fmtDeg(model.turnDeg) })
          : '';
      };
    },
    { reads: ['p', 'angle', 'r'] },
  );
}

/** Where the same turn opens in the 3D chapter: about z by θ, p = (x, y, 0), in the language and modes in use. */
function rotationLink(kit: ComplexKit, model: ComplexModel): string {
  const pairs: [string, string][] = [
    ['axis', '0,0,1'],
    ['angle', formatUrlNumber(model.angleDeg, ANGLE_RANGE.decimals)],
    ['p', [model.p.re, model.p.im, 0].map((v) => formatUrlNumber(v, POINT_DECIMALS)).join(',')],
    ['lang', kit.lang],
  ];
  if (kit.present) pairs.push(['present', '1']);
  // Embedded, the next chapter opens embedded in the same frame (embed=1 may have stood in the hash).
  if (kit.embed) pairs.push(['embed', '1']);
  return buildHash('rotation', pairs);
}

/** On to 3D: why one imaginary unit is not enough, the quaternion's units, and this turn as a quaternion about z. */
export function bridgeFigure(kit: ComplexKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('complex.bridge.section'),
    (root) => {
      const units = formula('units');
      renderTex(units, UNITS_TEX);
      const bridge = formula('bridge');
      const scaled = el('p', { className: 'hint', 'data-readout': 'bridge-scaled' });
      const link = el('a', {
        className: 'complex-next',
        text: t('complex.bridge.link'),
        'data-action': 'open-rotation',
      });
      root.append(
        el('p', { className: 'complex-text', text: t('complex.bridge.lead') }),
        el('p', { className: 'complex-text', text: t('complex.bridge.units') }),
        units,
        el('p', { className: 'complex-text', text: t('complex.bridge.same') }),
        bridge,
        el('p', { className: 'complex-text', text: t('complex.bridge.match') }),
        scaled,
        el('p', {}, link),
      );
      return (model) => {
        renderTex(bridge, bridgeTex(model));
        scaled.hidden = !model.free;
        scaled.textContent = model.free ? t('complex.bridge.scaled', { length: fmt(model.length) }) : '';
        link.href = rotationLink(kit, model);
      };
    },
    // The link also reads kit.lang and kit.present, not state keys: a switch of either redraws everything.
    { reads: ['p', 'angle', 'r'] },
  );
}
