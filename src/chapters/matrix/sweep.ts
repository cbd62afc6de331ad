/**
 * The matrix chapter's sweep towards 180°, a figure and a view of its own: a
 * turn by θ about a chosen axis, its matrix written with 4 or 6 decimals as a
 * page prints it, read back by the lecture's method and by the robust one.
 * The two results and their errors at θ stand in a table; against θ they are
 * plotted on logarithmic scales, each step along the angle ten times closer
 * to 180°, so the plot shows where the lecture's method breaks and how fast.
 */
import { el, nextId } from '../../ui/dom';
import { fmtDeg, fmtPow10 } from '../../ui/format';
import { n, svg } from '../../ui/svg';
import {
  COMPONENTS,
  SWEEP_AXIS_IDS,
  SWEEP_CLOSEST,
  SWEEP_RANGE,
  VISIBLE_ERROR,
  type MatrixKit,
  type SweepAxis,
  type SweepPoint,
} from './model';
import type { MatrixKey } from './text.en';
import { numTex, richText } from './tex';

const W = 360;
const H = 226;
/** The plot's box; the half turn itself has a slot of its own right of it, past a break in the axis. */
const BOX = { left: 48, right: 308, top: 28, bottom: 180 } as const;
const HALF_TURN_X = 346;
/** The row above the box where a method that gives no number (NaN) is marked. */
const NAN_Y = 14;
/** Errors from 10⁻⁸ to 10⁵ (powers of ten); smaller ones sit on the floor, larger ones on the ceiling. */
const LOG_ERROR = { min: -8, max: 5 } as const;
const ERROR_TICKS = [-8, -6, -4, -2, 0, 2, 4] as const;
const FAR = Math.log10(180 - SWEEP_RANGE.min);
const NEAR = Math.log10(SWEEP_CLOSEST);
/** The angles marked along the bottom: 90°, then each ten times closer to 180°. */
const ANGLE_TICKS = [90, 170, 179, 179.9, 179.99] as const;

/** Where θ sits: by log10(180° − θ), from 90° on the left to SWEEP_CLOSEST on the right, the half turn in its slot. */
function xOf(degrees: number): number {
  if (degrees >= 180) return HALF_TURN_X;
  const distance = Math.log10(Math.min(180 - SWEEP_RANGE.min, Math.max(180 - degrees, SWEEP_CLOSEST)));
  return BOX.left + ((FAR - distance) / (FAR - NEAR)) * (BOX.right - BOX.left);
}

/** Where an error sits, by its logarithm (NaN: the no-number row). */
function yOf(error: number): number {
  if (Number.isNaN(error)) return NAN_Y;
  const log = error > 0 ? Math.log10(error) : LOG_ERROR.min;
  const clamped = Math.min(LOG_ERROR.max, Math.max(LOG_ERROR.min, log));
  return BOX.bottom - ((clamped - LOG_ERROR.min) / (LOG_ERROR.max - LOG_ERROR.min)) * (BOX.bottom - BOX.top);
}

/** "10⁻⁴", "1", "10²": a power of ten as a tick reads it. */
function powerLabel(exponent: number): string {
  if (exponent === 0) return '1';
  const sup = String(exponent).replace(/[-0-9]/g, (c) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(c)]!);
  return `10${sup}`;
}

/** A path through the points before the half turn, broken where a method gives no number; the half turn is a dot of its own. */
function pathOf(curve: readonly SweepPoint[], error: (p: SweepPoint) => number): string {
  let d = '';
  let drawing = false;
  for (const point of curve) {
    const value = error(point);
    if (point.degrees >= 180 || Number.isNaN(value)) {
      drawing = false;
      continue;
    }
    d += `${drawing ? 'L' : 'M'}${n(xOf(point.degrees))},${n(yOf(value))}`;
    drawing = true;
  }
  return d;
}

/** Small ticks on the no-number row where the lecture's method gives NaN. */
function nanMarks(curve: readonly SweepPoint[]): string {
  return curve
    .filter((p) => Number.isNaN(p.lecture))
    .map((p) => `M${n(xOf(p.degrees))},${NAN_Y - 4}v8`)
    .join('');
}

function createPlot(t: (key: MatrixKey) => string) {
  const element = svg('svg', {
    viewBox: `0 0 ${W} ${H}`,
    class: 'sweep-plot',
    role: 'img',
    'aria-label': t('matrix.sweep.plotLabel'),
  });
  const frame = svg('g', { class: 'sweep-frame' });
  frame.append(
    svg('rect', {
      x: BOX.left,
      y: BOX.top,
      width: BOX.right - BOX.left,
      height: BOX.bottom - BOX.top,
      class: 'sweep-box',
    }),
  );
  for (const exponent of ERROR_TICKS) {
    const y = yOf(10 ** exponent);
    frame.append(svg('line', { x1: BOX.left, x2: BOX.right, y1: y, y2: y, class: 'sweep-grid' }));
    frame.append(
      svg('text', { x: BOX.left - 4, y: y + 3, class: 'sweep-tick', 'text-anchor': 'end', text: powerLabel(exponent) }),
    );
  }
  for (const degrees of [...ANGLE_TICKS, 180]) {
    const x = xOf(degrees);
    frame.append(
      svg('line', {
        x1: x,
        x2: x,
        y1: BOX.top,
        y2: BOX.bottom + 4,
        class: degrees === 180 ? 'sweep-half' : 'sweep-grid',
      }),
    );
    frame.append(
      svg('text', { x, y: BOX.bottom + 15, class: 'sweep-tick', 'text-anchor': 'middle', text: `${degrees}°` }),
    );
  }
  // The break between the last tick and the half turn's slot.
  frame.append(
    svg('path', {
      d: `M${BOX.right + 6},${BOX.bottom + 5}l4,-10M${BOX.right + 11},${BOX.bottom + 5}l4,-10`,
      class: 'sweep-break',
    }),
  );
  const visible = yOf(VISIBLE_ERROR);
  frame.append(svg('line', { x1: BOX.left, x2: BOX.right, y1: visible, y2: visible, class: 'sweep-visible' }));
  frame.append(
    svg('text', {
      x: BOX.right - 3,
      y: visible - 4,
      class: 'sweep-note',
      'text-anchor': 'end',
      text: t('matrix.sweep.plotVisible'),
    }),
  );
  // Left on its row: where the lecture's method gives no number is always near 180°, on the right.
  frame.append(svg('text', { x: BOX.left + 2, y: NAN_Y + 3, class: 'sweep-tick', text: t('matrix.sweep.plotNaN') }));
  frame.append(
    svg('text', {
      x: (BOX.left + BOX.right) / 2,
      y: H - 8,
      class: 'sweep-title',
      'text-anchor': 'middle',
      text: t('matrix.sweep.plotAngle'),
    }),
  );
  frame.append(
    svg('text', {
      x: 10,
      y: (BOX.top + BOX.bottom) / 2,
      class: 'sweep-title',
      'text-anchor': 'middle',
      transform: `rotate(-90 10 ${(BOX.top + BOX.bottom) / 2})`,
      text: t('matrix.sweep.plotError'),
    }),
  );
  element.append(frame);

  const lecture = svg('path', { class: 'sweep-line sweep-lecture', 'data-line': 'lecture' });
  const robust = svg('path', { class: 'sweep-line sweep-robust', 'data-line': 'robust' });
  const nan = svg('path', { class: 'sweep-nan', 'data-line': 'nan' });
  const halfLecture = svg('circle', { r: 2.5, class: 'sweep-dot sweep-lecture' });
  const halfRobust = svg('circle', { r: 2.5, class: 'sweep-dot sweep-robust' });
  const marker = svg('line', { y1: NAN_Y - 6, y2: BOX.bottom, class: 'sweep-marker' });
  const nowLecture = svg('circle', { r: 4, class: 'sweep-now sweep-lecture' });
  const nowRobust = svg('circle', { r: 4, class: 'sweep-now sweep-robust' });
  element.append(robust, lecture, nan, halfRobust, halfLecture, marker, nowRobust, nowLecture);

  const place = (dot: SVGCircleElement, x: number, y: number) => {
    dot.setAttribute('cx', n(x));
    dot.setAttribute('cy', n(y));
  };
  let drawn: readonly SweepPoint[] | null = null;
  return {
    element,
    update(curve: readonly SweepPoint[], at: SweepPoint) {
      // The curves change with the axis and the decimals, not with θ.
      if (curve !== drawn) {
        drawn = curve;
        lecture.setAttribute(
          'd',
          pathOf(curve, (p) => p.lecture),
        );
        robust.setAttribute(
          'd',
          pathOf(curve, (p) => p.robust),
        );
        nan.setAttribute('d', nanMarks(curve));
        const half = curve[curve.length - 1]!;
        place(halfLecture, HALF_TURN_X, yOf(half.lecture));
        place(halfRobust, HALF_TURN_X, yOf(half.robust));
      }
      const x = xOf(at.degrees);
      marker.setAttribute('x1', n(x));
      marker.setAttribute('x2', n(x));
      place(nowLecture, x, yOf(at.lecture));
      place(nowRobust, x, yOf(at.robust));
    },
  };
}

/** What one method came to at θ: right in the digits shown, wrong in them, or no number. */
function verdict(error: number): 'ok' | 'wrong' | 'fails' {
  if (Number.isNaN(error)) return 'fails';
  return error >= VISIBLE_ERROR ? 'wrong' : 'ok';
}

/** The sweep: its three controls, the two results at θ, what they came to, and the plot. */
export function sweepFigure(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('matrix.sweep.heading'),
    (root) => {
      const axisName = (axis: SweepAxis) => (axis === '122' ? '(1, 2, 2)' : axis);
      const controls = el('div', { className: 'sweep-controls' });
      kit.choice(
        controls,
        'about',
        t('matrix.sweep.about'),
        SWEEP_AXIS_IDS.map((axis) => ({ value: axis, label: axisName(axis) })),
      );
      kit.choice(controls, 'digits', t('matrix.sweep.digits'), [
        { value: '4', label: t('matrix.sweep.digits4') },
        { value: '6', label: t('matrix.sweep.digits6') },
      ]);
      kit.sliders(controls, [{ key: 'sweep', label: t('matrix.sweep.angle'), step: 0.01, unit: '°' }]);
      // What the table holds, above it rather than its caption: the table scrolls sideways on a phone, the sentence must not.
      const caption = el('p', { className: 'sweep-caption', id: nextId('sweep-caption') });
      const table = el('table', { className: 'sweep-table', 'data-table': 'sweep', 'aria-describedby': caption.id });
      const verdicts = el('div', { className: 'sweep-verdicts', 'aria-live': 'polite' });
      const divisor = richText('matrix-text sweep-divisor');
      const plot = createPlot(t);
      const legend = el(
        'p',
        { className: 'sweep-legend' },
        el('span', { className: 'sweep-key sweep-lecture', text: t('matrix.sweep.lecture') }),
        el('span', { className: 'sweep-key sweep-robust', text: t('matrix.sweep.robust') }),
      );
      // The plot first, under its controls; where there is room (embedded, a wide frame) the numbers stand beside it.
      root.append(
        el('p', { className: 'matrix-text', text: t('matrix.sweep.lead') }),
        el(
          'div',
          { className: 'sweep-layout' },
          controls,
          el('div', { className: 'sweep-graph' }, plot.element, legend),
          el(
            'div',
            { className: 'sweep-numbers' },
            caption,
            el('div', { className: 'sweep-table-wrap', tabIndex: 0 }, table),
            verdicts,
            divisor.element,
          ),
        ),
        el('p', { className: 'hint', text: t('matrix.sweep.note') }),
      );
      let shown = '';
      return (model, state) => {
        const { at, curve } = model.sweep;
        const rows = [
          { name: t('matrix.sweep.exact'), key: 'exact', q: at.truth, error: null },
          { name: t('matrix.sweep.lecture'), key: 'lecture', q: at.lectureQ, error: at.lecture },
          { name: t('matrix.sweep.robust'), key: 'robust', q: at.robustQ, error: at.robust },
        ];
        const described = t('matrix.sweep.caption', {
          angle: fmtDeg(state.sweep),
          axis: axisName(state.about),
          digits: state.digits,
        });
        const text = JSON.stringify([described, rows]);
        // Rebuilt only when a number changed (every redraw of the chapter comes here).
        if (text !== shown) {
          shown = text;
          caption.textContent = described;
          table.replaceChildren(
            // The error next to the method's name: on a narrow screen the components scroll, the verdict stays in sight.
            el(
              'thead',
              {},
              el(
                'tr',
                {},
                el('th', { scope: 'col', text: t('matrix.sweep.method') }),
                el('th', { scope: 'col', text: t('matrix.sweep.error') }),
                ...COMPONENTS.map((c) => el('th', { scope: 'col', text: c })),
              ),
            ),
            el(
              'tbody',
              {},
              ...rows.map((row) =>
                el(
                  'tr',
                  { 'data-row': row.key },
                  el('th', { scope: 'row', text: row.name }),
                  el('td', { 'data-error': row.key, text: row.error === null ? '' : fmtPow10(row.error) }),
                  ...COMPONENTS.map((c) => el('td', { text: fmtPow10(row.q[c]) })),
                ),
              ),
            ),
          );
          verdicts.replaceChildren(
            ...(['lecture', 'robust'] as const).map((method) => {
              const error = at[method];
              const kind = verdict(error);
              return el('p', {
                className: 'sweep-verdict',
                'data-method': method,
                'data-verdict': kind,
                text: t(`matrix.sweep.${kind}`, { method: t(`matrix.sweep.${method}`), error: fmtPow10(error) }),
              });
            }),
          );
        }
        divisor.set(t('matrix.sweep.divisor', { divisor: numTex(at.divisor) }));
        plot.update(curve, at);
      };
    },
    // model.sweep: its point at the angle, and its curve for the axis and the decimals.
    { view: 'sweep', className: 'matrix-figure', reads: ['sweep', 'about', 'digits'] },
  );
}
