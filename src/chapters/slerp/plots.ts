/**
 * The speed plots: the rotation turned from p against t for slerp (a straight
 * line: constant angular velocity) and nlerp (a bent curve), and the length
 * of lerp's unnormalized point against t (it sags inside the sphere), on the
 * app's line plot (ui/plot.ts), with their key.
 */
import type { Translate } from '../../i18n';
import { radToDeg } from '../../math/vector';
import { fmt, fmtSci } from '../../ui/format';
import { createLinePlot, type PlotCurve } from '../../ui/plot';
import type { SpeedCurves } from './model';
import type { SlerpKey } from './text.en';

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

/** The curves in degrees, made once per set of curves (the plot keeps its lines while the same arrays come). */
function inDegrees(curves: SpeedCurves) {
  return {
    slerp: curves.slerp.map(radToDeg),
    nlerp: curves.nlerp.map((v) => (v === null ? null : radToDeg(v))),
  };
}

export function createSpeedPlots(t: Translate<SlerpKey>) {
  const turnPlot = createLinePlot({
    label: t('slerp.speed.turnPlot'),
    xLabel: 't',
    yLabel: t('slerp.speed.turnAxis'),
    name: 'turn',
  });
  const normPlot = createLinePlot({
    label: t('slerp.speed.normPlot'),
    xLabel: 't',
    yLabel: t('slerp.speed.normAxis'),
    name: 'norm',
  });
  const legend = document.createElement('p');
  legend.className = 'plot-legend';
  let degrees: { of: SpeedCurves; slerp: readonly number[]; nlerp: readonly (number | null)[] } | null = null;

  return {
    turnPlot: turnPlot.element,
    normPlot: normPlot.element,
    legend,
    update(s: SpeedPlotState) {
      const { curves } = s;
      if (degrees?.of !== curves) degrees = { of: curves, ...inDegrees(curves) };
      const yMaxDeg = Math.max(radToDeg(s.turn), 1e-6);
      const deg = (v: number) => `${yMaxDeg < 1 ? fmtSci(v, 1) : fmt(v, 1)}°`;
      const turnCurves: PlotCurve[] = [
        { className: 'plot-slerp', xs: curves.t, values: degrees.slerp, now: radToDeg(s.turnSlerp) },
      ];
      if (s.showNlerp)
        turnCurves.push({
          className: 'plot-nlerp',
          xs: curves.t,
          values: degrees.nlerp,
          now: s.turnNlerp === null ? null : radToDeg(s.turnNlerp),
        });
      turnPlot.update({
        yMax: yMaxDeg,
        yTicks: [
          { value: 0, text: '0°' },
          { value: yMaxDeg / 2, text: deg(yMaxDeg / 2) },
          { value: yMaxDeg, text: deg(yMaxDeg) },
        ],
        curves: turnCurves,
        t: s.t,
      });

      normPlot.element.toggleAttribute('hidden', !s.showLerp);
      if (s.showLerp)
        normPlot.update({
          yMax: 1,
          yTicks: [
            { value: 0, text: '0' },
            { value: 0.5, text: '0.5' },
            { value: 1, text: '1' },
          ],
          // The unit sphere's radius: where lerp's point would have to stay.
          guides: [1],
          curves: [{ className: 'plot-lerp', xs: curves.t, values: curves.lerpNorm, now: s.lerpNorm }],
          t: s.t,
        });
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
