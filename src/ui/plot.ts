/**
 * A line plot over t in [0, 1] as SVG: axes with ticks at 0, ½ and 1, the
 * y ticks the caller gives, curves that break where a value is missing and
 * run off the top (clipped) where it is too large, a line at the current t
 * and a dot on each curve there. The axes and curves are drawn again only when
 * their data changes; the t line and the dots are the same elements, moved.
 * The chapter colours the curves by their classes; the base styles are
 * `.line-plot` in src/app/styles.css.
 */
import { nextId } from './dom';
import { n, pointsAttr, svg } from './svg';

const W = 320;
const H = 150;
const M = { left: 46, right: 10, top: 20, bottom: 30 } as const;

export interface PlotCurve {
  /** Classes of the curve's line (and of its dot, prefixed `dot-`). */
  readonly className: string;
  /** The x of each value, in [0, 1]. */
  readonly xs: readonly number[];
  /** One value per x; null leaves a gap. Pass the same array again to keep the drawn line (only the dot moves). */
  readonly values: readonly (number | null)[];
  /** The curve's value at the current t, drawn as a dot (null: none). */
  readonly now?: number | null;
}

export interface PlotState {
  /** The top of the y axis (the bottom is 0); larger values run off the top. */
  readonly yMax: number;
  readonly yTicks: readonly { readonly value: number; readonly text: string }[];
  readonly curves: readonly PlotCurve[];
  /** The current t, marked by a vertical line. */
  readonly t: number;
  /** Dashed guide lines across the plot at these values (e.g. det = 1). */
  readonly guides?: readonly number[];
}

export interface LinePlot {
  readonly element: SVGSVGElement;
  update(state: PlotState): void;
}

/** A plot with its accessible name, the x axis' label and the y axis' label. */
export function createLinePlot({
  label,
  xLabel,
  yLabel,
  name,
}: {
  label: string;
  xLabel: string;
  yLabel: string;
  name: string;
}): LinePlot {
  const element = svg('svg', {
    class: 'line-plot',
    viewBox: `0 0 ${W} ${H}`,
    role: 'img',
    'aria-label': label,
    'data-plot': name,
  });
  const clipId = nextId(`plot-${name}`);
  const x = (t: number) => M.left + t * (W - M.left - M.right);
  const y0 = H - M.bottom;
  element.append(
    svg(
      'defs',
      {},
      svg(
        'clipPath',
        { id: clipId },
        svg('rect', { x: M.left, y: M.top, width: W - M.left - M.right, height: y0 - M.top }),
      ),
    ),
  );
  const fixed = svg('g');
  fixed.append(
    svg('line', { x1: x(0), y1: y0, x2: x(1), y2: y0, class: 'plot-axis' }),
    svg('line', { x1: x(0), y1: M.top, x2: x(0), y2: y0, class: 'plot-axis' }),
  );
  for (const t of [0, 0.5, 1]) {
    fixed.append(
      svg('line', { x1: n(x(t)), y1: y0, x2: n(x(t)), y2: y0 + 4, class: 'plot-axis' }),
      svg('text', {
        x: n(x(t)),
        y: y0 + 14,
        class: 'plot-tick',
        'text-anchor': 'middle',
        text: t === 0.5 ? '½' : String(t),
      }),
    );
  }
  fixed.append(
    svg('text', { x: n((x(0) + x(1)) / 2), y: H - 3, class: 'plot-label', 'text-anchor': 'middle', text: xLabel }),
    svg('text', { x: M.left, y: 12, class: 'plot-label', text: yLabel }),
  );
  const scale = svg('g');
  const lines = svg('g', { 'clip-path': `url(#${clipId})` });
  const marks = svg('g');
  const now = svg('line', { y1: M.top, y2: y0, class: 'plot-now' });
  marks.append(now);
  const dots: SVGCircleElement[] = [];
  element.append(fixed, scale, lines, marks);

  // The axis and the curves change with the data, not with t: drawn again only when they differ.
  let drawn: { top: number; ticks: string; curves: readonly PlotCurve[] } | null = null;
  return {
    element,
    update(state) {
      const top = state.yMax > 0 ? state.yMax : 1;
      // Far beyond the top is drawn just beyond it: the clip hides it the same, and no coordinate is huge.
      const y = (v: number) => y0 - (Math.min(v, 1.5 * top) / top) * (y0 - M.top);
      const ticks = JSON.stringify([state.yTicks, state.guides]);
      const sameCurves =
        drawn !== null &&
        drawn.curves.length === state.curves.length &&
        state.curves.every(
          (c, i) => c.values === drawn!.curves[i]!.values && c.className === drawn!.curves[i]!.className,
        );
      if (drawn?.top !== top || drawn.ticks !== ticks) {
        scale.replaceChildren(
          ...state.yTicks.flatMap((tick) => [
            svg('line', {
              x1: x(0) - 4,
              y1: n(y(tick.value)),
              x2: x(1),
              y2: n(y(tick.value)),
              class: tick.value === 0 ? 'plot-axis' : 'plot-grid',
            }),
            svg('text', {
              x: x(0) - 6,
              y: n(y(tick.value) + 3.5),
              class: 'plot-tick',
              'text-anchor': 'end',
              text: tick.text,
            }),
          ]),
          ...(state.guides ?? []).map((g) =>
            svg('line', { x1: x(0), y1: n(y(g)), x2: x(1), y2: n(y(g)), class: 'plot-guide' }),
          ),
        );
      }
      if (drawn?.top !== top || !sameCurves) {
        lines.replaceChildren(
          ...state.curves.flatMap((curve) =>
            pieces(curve).map((points) =>
              svg('polyline', {
                points: pointsAttr(points.map(([t, v]) => [x(t), y(v)])),
                class: `plot-curve ${curve.className}`,
              }),
            ),
          ),
        );
      }
      drawn = { top, ticks, curves: state.curves };
      // The t line and the dots move: their elements stay (nothing is made anew while t plays).
      const xt = n(x(state.t));
      now.setAttribute('x1', xt);
      now.setAttribute('x2', xt);
      while (dots.length < state.curves.length) dots.push(marks.appendChild(svg('circle', { r: 3.5 })));
      for (const dot of dots.splice(state.curves.length)) dot.remove();
      state.curves.forEach((curve, i) => {
        const dot = dots[i]!;
        const value = curve.now ?? null;
        const shown = value !== null && value <= top;
        setIfChanged(dot, 'class', `plot-dot ${curve.className}`);
        setIfChanged(dot, 'display', shown ? 'inline' : 'none');
        if (shown) {
          dot.setAttribute('cx', xt);
          dot.setAttribute('cy', n(y(value)));
        }
      });
    },
  };
}

const setIfChanged = (element: Element, name: string, value: string) => {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
};

/** The runs of a curve between its gaps, as (x, value) points. */
function pieces(curve: PlotCurve): [number, number][][] {
  const runs: [number, number][][] = [];
  let run: [number, number][] = [];
  curve.values.forEach((v, i) => {
    if (v === null || !Number.isFinite(v)) {
      if (run.length > 1) runs.push(run);
      run = [];
    } else run.push([curve.xs[i]!, v]);
  });
  if (run.length > 1) runs.push(run);
  return runs;
}

/** The smallest of 1, 2, 2.5 and 5 times a power of ten that is at least `value` (a round top for an axis); 1 for 0. */
export function niceCeiling(value: number): number {
  if (!(value > 0) || !Number.isFinite(value)) return 1;
  const power = 10 ** Math.floor(Math.log10(value));
  // A hair of slack: rounding noise just above a round number (100.0000000001) keeps that number as the top.
  const mantissa = value / power;
  const step = [1, 2, 2.5, 5, 10].find((s) => s >= mantissa - 1e-9)!;
  return step * power;
}
