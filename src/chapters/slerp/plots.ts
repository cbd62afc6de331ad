/**
 * The speed plots: the rotation turned from p against t for slerp (a straight
 * line: constant angular velocity) and nlerp (a bent curve), and the length
 * of lerp's unnormalized point against t (it sags inside the sphere).
 */
import type { Translate } from '../../i18n';
import { radToDeg } from '../../math/vector';
import { fmt, fmtSci } from '../../ui/format';
import { createMarks, type Marks } from '../../ui/marks';
import { n, pointsAttr, svg } from '../../ui/svg';
import type { SpeedCurves } from './model';
import type { SlerpKey } from './text.en';

const W = 320;
const H = 150;
const M = { left: 46, right: 10, top: 20, bottom: 30 } as const;

interface Axes {
  x(t: number): number;
  y(v: number): number;
}

function frame(yMax: number): Axes {
  const x = (t: number) => M.left + t * (W - M.left - M.right);
  const y = (v: number) => H - M.bottom - (yMax > 0 ? v / yMax : 0) * (H - M.top - M.bottom);
  return { x, y };
}

function axesMarks(
  marks: Marks,
  a: Axes,
  yTicks: readonly { value: number; text: string }[],
  xLabel: string,
  yLabel: string,
): void {
  const x0 = a.x(0),
    x1 = a.x(1),
    y0 = H - M.bottom;
  marks.add('line', { x1: x0, y1: y0, x2: x1, y2: y0, class: 'plot-axis' });
  marks.add('line', { x1: x0, y1: M.top, x2: x0, y2: y0, class: 'plot-axis' });
  for (const t of [0, 0.5, 1]) {
    marks.add('line', { x1: n(a.x(t)), y1: y0, x2: n(a.x(t)), y2: y0 + 4, class: 'plot-axis' });
    marks.add('text', {
      x: n(a.x(t)),
      y: y0 + 14,
      class: 'plot-tick',
      'text-anchor': 'middle',
      text: t === 0.5 ? '½' : String(t),
    });
  }
  for (const tick of yTicks) {
    marks.add('line', {
      x1: x0 - 4,
      y1: n(a.y(tick.value)),
      x2: x1,
      y2: n(a.y(tick.value)),
      class: tick.value === 0 ? 'plot-axis' : 'plot-grid',
    });
    marks.add('text', {
      x: x0 - 6,
      y: n(a.y(tick.value) + 3.5),
      class: 'plot-tick',
      'text-anchor': 'end',
      text: tick.text,
    });
  }
  marks.add('text', { x: n((x0 + x1) / 2), y: H - 3, class: 'plot-label', 'text-anchor': 'middle', text: xLabel });
  marks.add('text', { x: M.left, y: 12, class: 'plot-label', text: yLabel });
}

/** Polylines through the defined values (a gap where a value is null). */
function curve(marks: Marks, a: Axes, ts: readonly number[], values: readonly (number | null)[], cls: string): void {
  const pieces: [number, number][][] = [];
  let current: [number, number][] = [];
  values.forEach((v, i) => {
    if (v === null) {
      if (current.length > 1) pieces.push(current);
      current = [];
    } else current.push([a.x(ts[i]!), a.y(v)]);
  });
  if (current.length > 1) pieces.push(current);
  for (const points of pieces) marks.add('polyline', { points: pointsAttr(points), class: cls });
}

export interface SpeedPlotState {
  readonly curves: SpeedCurves;
  readonly t: number;
  /** The whole turn of the path (2φ), radians: the top of the angle axis. */
  readonly turn: number;
  readonly turnSlerp: number;
  readonly turnNlerp: number | null;
  readonly lerpNorm: number;
  readonly showNlerp: boolean;
  readonly showLerp: boolean;
}

export function createSpeedPlots(t: Translate<SlerpKey>) {
  const turnPlot = svg('svg', {
    class: 'slerp-plot',
    viewBox: `0 0 ${W} ${H}`,
    role: 'img',
    'aria-label': t('slerp.speed.turnPlot'),
    'data-plot': 'turn',
  });
  const normPlot = svg('svg', {
    class: 'slerp-plot',
    viewBox: `0 0 ${W} ${H}`,
    role: 'img',
    'aria-label': t('slerp.speed.normPlot'),
    'data-plot': 'norm',
  });
  const legend = document.createElement('p');
  legend.className = 'plot-legend';
  const turnMarks = createMarks(turnPlot);
  const normMarks = createMarks(normPlot);

  return {
    turnPlot,
    normPlot,
    legend,
    update(s: SpeedPlotState) {
      const { curves } = s;
      const yMaxDeg = Math.max(radToDeg(s.turn), 1e-6);
      const a = frame(yMaxDeg);
      const deg = (v: number) => `${yMaxDeg < 1 ? fmtSci(v, 1) : fmt(v, 1)}°`;
      axesMarks(
        turnMarks,
        a,
        [
          { value: 0, text: '0°' },
          { value: yMaxDeg / 2, text: deg(yMaxDeg / 2) },
          { value: yMaxDeg, text: deg(yMaxDeg) },
        ],
        't',
        t('slerp.speed.turnAxis'),
      );
      curve(turnMarks, a, curves.t, curves.slerp.map(radToDeg), 'plot-slerp');
      if (s.showNlerp)
        curve(
          turnMarks,
          a,
          curves.t,
          curves.nlerp.map((v) => (v === null ? null : radToDeg(v))),
          'plot-nlerp',
        );
      const xt = n(a.x(s.t));
      turnMarks.add('line', { x1: xt, y1: M.top, x2: xt, y2: H - M.bottom, class: 'plot-now' });
      turnMarks.add('circle', { cx: xt, cy: n(a.y(radToDeg(s.turnSlerp))), r: 3.5, class: 'plot-dot-slerp' });
      if (s.showNlerp && s.turnNlerp !== null)
        turnMarks.add('circle', { cx: xt, cy: n(a.y(radToDeg(s.turnNlerp))), r: 3.5, class: 'plot-dot-nlerp' });
      turnMarks.end();

      normPlot.toggleAttribute('hidden', !s.showLerp);
      if (s.showLerp) {
        const b = frame(1);
        axesMarks(
          normMarks,
          b,
          [
            { value: 0, text: '0' },
            { value: 0.5, text: '0.5' },
            { value: 1, text: '1' },
          ],
          't',
          t('slerp.speed.normAxis'),
        );
        curve(
          normMarks,
          b,
          curves.t,
          curves.t.map(() => 1),
          'plot-unit',
        );
        curve(normMarks, b, curves.t, curves.lerpNorm, 'plot-lerp');
        normMarks.add('line', { x1: n(b.x(s.t)), y1: M.top, x2: n(b.x(s.t)), y2: H - M.bottom, class: 'plot-now' });
        normMarks.add('circle', { cx: n(b.x(s.t)), cy: n(b.y(s.lerpNorm)), r: 3.5, class: 'plot-dot-lerp' });
        normMarks.end();
      }
      // The key: a span per curve shown, kept (and only rewritten where it changed) between redraws.
      const keys: [string, string][] = [['key-slerp', t('slerp.speed.key.slerp')]];
      if (s.showNlerp) keys.push(['key-nlerp', t('slerp.speed.key.nlerp')]);
      if (s.showLerp) keys.push(['key-lerp', t('slerp.speed.key.lerp')]);
      keys.forEach(([cls, text], i) => {
        let span = legend.children[i] as HTMLElement | undefined;
        if (!span) {
          span = document.createElement('span');
          legend.append(span);
        }
        if (span.className !== `plot-key ${cls}`) span.className = `plot-key ${cls}`;
        if (span.textContent !== text) span.textContent = text;
      });
      while (legend.children.length > keys.length) legend.lastElementChild!.remove();
    },
  };
}
