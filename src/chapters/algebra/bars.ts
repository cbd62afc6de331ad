/**
 * p, q, pq and qp side by side as bars on one scale, so that their sizes
 * compare: the four components x, y, z, w (signed, about a zero line) and the
 * magnitudes, with a dashed line at ‖p‖‖q‖ that the bars of pq and qp reach.
 * The magnitudes are DOM text in the legend under the drawing.
 */
import type { Translate } from '../../i18n';
import { QUAT_COMPONENTS } from '../../math/algebra';
import type { Quat } from '../../math/quaternion';
import { el } from '../../ui/dom';
import { fmt, fmtPow10 } from '../../ui/format';
import { createMarks } from '../../ui/marks';
import { n, svg } from '../../ui/svg';
import type { AlgebraModel } from './model';
import type { AlgebraKey } from './text.en';

const WIDTH = 300;
const HEIGHT = 200;
const PLOT = { left: 40, right: 296, top: 12, bottom: 172 } as const;
const ZERO = (PLOT.top + PLOT.bottom) / 2;
/** Height of a bar of size `scale`. */
const HALF = (PLOT.bottom - PLOT.top) / 2;
const BAR = 9;
const BAR_GAP = 2;

/** The four quaternions drawn, in their order within each group. */
const SERIES = ['p', 'q', 'pq', 'qp'] as const;
type Series = (typeof SERIES)[number];
/** The groups: the four components, then the magnitudes. */
const GROUPS = [...QUAT_COMPONENTS, 'norm'] as const;
const GROUP_LABELS: Readonly<Record<(typeof GROUPS)[number], string>> = { x: 'x', y: 'y', z: 'z', w: 'w', norm: '‖·‖' };

export function createBarsFigure(t: Translate<AlgebraKey>) {
  const root = svg('svg', {
    class: 'algebra-bars',
    viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
    role: 'img',
    'aria-label': t('algebra.bars.label'),
    preserveAspectRatio: 'xMidYMid meet',
  });
  const groupWidth = (PLOT.right - PLOT.left) / GROUPS.length;
  const barsWidth = SERIES.length * BAR + (SERIES.length - 1) * BAR_GAP;
  // The frame, the zero line and the group labels do not change: drawn once.
  root.append(
    svg('line', { x1: PLOT.left, y1: PLOT.top, x2: PLOT.right, y2: PLOT.top, class: 'bars-grid' }),
    svg('line', { x1: PLOT.left, y1: PLOT.bottom, x2: PLOT.right, y2: PLOT.bottom, class: 'bars-grid' }),
    svg('line', { x1: PLOT.left, y1: ZERO, x2: PLOT.right, y2: ZERO, class: 'bars-zero' }),
    svg('line', {
      x1: PLOT.left + 4 * groupWidth,
      y1: PLOT.top,
      x2: PLOT.left + 4 * groupWidth,
      y2: PLOT.bottom,
      class: 'bars-grid',
    }),
    svg('text', {
      x: PLOT.left - 4,
      y: ZERO,
      class: 'bars-tick',
      'text-anchor': 'end',
      'dominant-baseline': 'central',
      text: '0',
    }),
  );
  GROUPS.forEach((group, g) => {
    root.append(
      svg('text', {
        x: n(PLOT.left + (g + 0.5) * groupWidth),
        y: PLOT.bottom + 16,
        class: 'bars-group',
        'text-anchor': 'middle',
        text: GROUP_LABELS[group],
      }),
    );
  });
  const top = svg('text', {
    x: PLOT.left - 4,
    y: PLOT.top,
    class: 'bars-tick',
    'text-anchor': 'end',
    'dominant-baseline': 'central',
  });
  const bottom = svg('text', {
    x: PLOT.left - 4,
    y: PLOT.bottom,
    class: 'bars-tick',
    'text-anchor': 'end',
    'dominant-baseline': 'central',
  });
  const bars = svg('g');
  root.append(top, bottom, bars);
  const marks = createMarks(bars);

  const legendValues = new Map<Series | 'product', HTMLElement>();
  const legend = el('ul', { className: 'algebra-legend' });
  for (const series of SERIES) {
    const value = el('span', { className: 'legend-value', 'data-norm': series });
    legendValues.set(series, value);
    legend.append(el('li', {}, el('span', { className: `swatch swatch-${series}`, 'aria-hidden': 'true' }), value));
  }
  const productValue = el('span', { className: 'legend-value', 'data-norm': 'product' });
  legendValues.set('product', productValue);
  legend.append(
    el(
      'li',
      {},
      el('span', { className: 'swatch swatch-dashed', 'aria-hidden': 'true' }),
      el('span', { className: 'visually-hidden', text: t('algebra.bars.dashed') }),
      productValue,
    ),
  );

  const element = el(
    'figure',
    { className: 'algebra-bars-view' },
    el('figcaption', { className: 'algebra-bars-caption', text: t('algebra.bars.caption') }),
    root,
    legend,
  );

  return {
    element,
    update(model: AlgebraModel) {
      const values: Readonly<Record<Series, Quat>> = { p: model.p.value, q: model.q.value, pq: model.pq, qp: model.qp };
      const height = (v: number) => (v / model.scale) * HALF;
      GROUPS.forEach((group, g) => {
        const start = PLOT.left + g * groupWidth + (groupWidth - barsWidth) / 2;
        SERIES.forEach((series, s) => {
          const v = group === 'norm' ? model.norms[series] : values[series][group];
          const h = height(v);
          marks.add('rect', {
            x: n(start + s * (BAR + BAR_GAP)),
            y: n(h >= 0 ? ZERO - h : ZERO),
            width: BAR,
            height: n(Math.abs(h)),
            class: `bar bar-${series}`,
          });
        });
        if (group === 'norm') {
          const y = ZERO - height(model.normCheck.product);
          marks.add('line', {
            x1: n(start - 3),
            y1: n(y),
            x2: n(start + barsWidth + 3),
            y2: n(y),
            class: 'bars-product',
          });
        }
      });
      marks.end();
      top.textContent = fmtPow10(model.scale);
      bottom.textContent = fmtPow10(-model.scale);
      for (const series of SERIES) legendValues.get(series)!.textContent = `‖${series}‖ = ${fmt(model.norms[series])}`;
      productValue.textContent = `‖p‖‖q‖ = ${fmt(model.normCheck.product)}`;
    },
  };
}
