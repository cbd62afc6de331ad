/**
 * The cycle i → j → k → i as a live SVG: the three imaginary units around a
 * circle joined by arrows, 1 in the middle. The chosen product ab is drawn
 * over it: a ringed in p's colour and b in q's, the path from a to b inside
 * the circle — with the arrows for +, against them for − — and the result
 * filled, with its sign. The equation ("ji = −k") and the rule behind it are DOM text above
 * and below the drawing.
 */
import type { Translate } from '../../i18n';
import { UNIT_CYCLE, type QuatUnit } from '../../math/algebra';
import { el } from '../../ui/dom';
import { createMarks } from '../../ui/marks';
import { arrowMarkers, n, svg } from '../../ui/svg';
import { productEquation, signedUnit, type ChosenCell } from './model';
import type { AlgebraKey } from './text.en';

/** The circle's radius is 1; the units sit on it, this big. */
const NODE_RADIUS = 0.23;
/** Where an imaginary unit sits: its angle on screen (y down), so that i → j → k runs clockwise from the top. */
const ANGLE: Readonly<Record<'i' | 'j' | 'k', number>> = { i: -Math.PI / 2, j: Math.PI / 6, k: (5 * Math.PI) / 6 };
/** How far (radians) an arrow stops short of the units it joins. */
const ARROW_GAP = 0.3;
/** The radius of the highlighted path, inside the circle of arrows. */
const PATH_RADIUS = 0.7;
/** Where the sign of the path sits, towards the middle. */
const SIGN_RADIUS = 0.42;

const at = (radius: number, angle: number): [number, number] => [radius * Math.cos(angle), radius * Math.sin(angle)];
const position = (unit: QuatUnit): [number, number] => (unit === '1' ? [0, 0] : at(1, ANGLE[unit]));

/** An arc of the given radius from one angle to another, clockwise on screen when `to` > `from`. */
function arcPath(radius: number, from: number, to: number): string {
  const [x1, y1] = at(radius, from);
  const [x2, y2] = at(radius, to);
  return `M ${n(x1)} ${n(y1)} A ${radius} ${radius} 0 0 ${to > from ? 1 : 0} ${n(x2)} ${n(y2)}`;
}

export function createCycleFigure(t: Translate<AlgebraKey>) {
  const { defs, ids: markerIds } = arrowMarkers('algebra-arrow', ['fixed', 'path'] as const, { size: 4.5, tip: 8 });

  const root = svg('svg', {
    class: 'algebra-cycle',
    viewBox: '-1.62 -1.62 3.24 2.78',
    role: 'img',
    'aria-label': t('algebra.cycle.label'),
    preserveAspectRatio: 'xMidYMid meet',
  });
  root.append(defs);

  // The circle of arrows does not change: drawn once.
  for (const [k, from] of UNIT_CYCLE.entries()) {
    const to = UNIT_CYCLE[(k + 1) % 3]!;
    const end = ANGLE[to] + (ANGLE[to] < ANGLE[from] ? 2 * Math.PI : 0);
    root.append(
      svg('path', {
        d: arcPath(1, ANGLE[from] + ARROW_GAP, end - ARROW_GAP),
        class: 'cycle-arrow',
        'marker-end': `url(#${markerIds.fixed})`,
      }),
    );
  }
  const overlay = svg('g');
  root.append(overlay);
  const marks = createMarks(overlay);
  const nodes = new Map<QuatUnit, { group: SVGGElement; label: SVGTextElement }>();
  for (const unit of ['1', ...UNIT_CYCLE] as const) {
    const [x, y] = position(unit);
    const disc = svg('circle', {
      cx: n(x),
      cy: n(y),
      r: unit === '1' ? NODE_RADIUS * 0.85 : NODE_RADIUS,
      class: 'node',
    });
    const label = svg('text', {
      x: n(x),
      y: n(y),
      class: `node-label${unit === '1' ? ' real' : ''}`,
      'text-anchor': 'middle',
      'dominant-baseline': 'central',
      text: unit,
    });
    const group = svg('g', { 'data-unit': unit }, disc, label);
    nodes.set(unit, { group, label });
    root.append(group);
  }

  const equation = el('p', { className: 'algebra-equation', 'data-product': '' });
  const rule = el('p', { className: 'algebra-rule' });
  const element = el(
    'figure',
    { className: 'algebra-cycle-view' },
    equation,
    root,
    el('figcaption', {}, rule, el('span', { className: 'algebra-facts', text: 'i² = j² = k² = ijk = −1' })),
  );

  /** A ring around a unit, in the colour of the factor it is (a: p's, b: q's); `outer` for the second ring of a square. */
  function ring(unit: QuatUnit, role: 'a' | 'b', outer = false) {
    const [x, y] = position(unit);
    const base = unit === '1' ? NODE_RADIUS * 0.85 : NODE_RADIUS;
    return marks.add('circle', { cx: n(x), cy: n(y), r: base + (outer ? 0.11 : 0.05), class: `ring ring-${role}` });
  }

  return {
    element,
    update(cell: ChosenCell) {
      const { a, b, product } = cell;
      ring(a, 'a', a === b);
      ring(b, 'b');
      if (product.rule === 'forward' || product.rule === 'backward') {
        const from = ANGLE[a as 'i' | 'j' | 'k'];
        const to = from + (product.rule === 'forward' ? 1 : -1) * ((2 * Math.PI) / 3);
        const gap = product.rule === 'forward' ? ARROW_GAP : -ARROW_GAP;
        marks.add('path', {
          d: arcPath(PATH_RADIUS, from + gap, to - gap),
          class: `path path-${product.rule}`,
          'marker-end': `url(#${markerIds.path})`,
        });
        marks.label(at(SIGN_RADIUS, (from + to) / 2), product.sign > 0 ? '+' : '−', 'path-sign');
      } else if (product.rule === 'square') {
        // A loop out of the unit and back: a times itself.
        const angle = ANGLE[a as 'i' | 'j' | 'k'];
        const [cx, cy] = at(1 + NODE_RADIUS + 0.14, angle);
        marks.add('circle', { cx: n(cx), cy: n(cy), r: 0.15, class: 'path path-square' });
      }
      marks.end();
      // The result is filled and carries its sign: "−k", "−1".
      for (const [unit, node] of nodes) {
        const result = unit === product.unit;
        node.group.classList.toggle('result', result);
        node.group.classList.toggle('negative', result && product.sign < 0);
        node.label.textContent = result ? signedUnit(product) : unit;
      }

      equation.textContent = productEquation(a, b);
      rule.textContent = t(`algebra.cycle.${product.rule}`, { a, b });
    },
  };
}
