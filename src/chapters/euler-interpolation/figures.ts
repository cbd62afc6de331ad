/**
 * The Euler-interpolation chapter's figures: the plots over t (angular speed,
 * the angle from slerp's pose, the blend's determinant), a view of their own
 * when embedded, and the three formulas with their live numbers. Each builds
 * its elements once and returns how it redraws from the model.
 */
import { radToDeg } from '../../math/vector';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { createLinePlot } from '../../ui/plot';
import { METHODS, SAMPLES, type EulerInterpolationKit, type Method } from './model';
import { NONE } from './sections';
import { eulerTex, matrixTex, nearestTex, slerpTex } from './tex';

const toDeg = (values: readonly (number | null)[]) => values.map((v) => (v === null ? null : radToDeg(v)));
/** Each track's curves in degrees, once per track (the plots then redraw only their dots as t moves). */
const degreesOf = new WeakMap<readonly (number | null)[], (number | null)[]>();
const inDegrees = (values: readonly (number | null)[]) => {
  let degrees = degreesOf.get(values);
  if (!degrees) degreesOf.set(values, (degrees = toDeg(values)));
  return degrees;
};
const curveClass = (method: Method) => `curve-${method}`;

/** The plots over t: how fast each method turns, how far it is from slerp, and what the matrix blend's det does. */
export function plotsSection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('euler-interpolation.plots.section'),
    (root) => {
      const xLabel = 't';
      const speedPlot = createLinePlot({
        name: 'speed',
        label: t('euler-interpolation.plot.speed.label'),
        xLabel,
        yLabel: t('euler-interpolation.plot.speed.axis'),
      });
      const offPlot = createLinePlot({
        name: 'off',
        label: t('euler-interpolation.plot.off.label'),
        xLabel,
        yLabel: t('euler-interpolation.plot.off.axis'),
      });
      // Notation, the same in every language.
      const detPlot = createLinePlot({
        name: 'det',
        label: t('euler-interpolation.plot.det.label'),
        xLabel,
        yLabel: 'det M(t)',
      });
      const legend = el('p', { className: 'ei-legend' });
      const keys = METHODS.map((method) => {
        const key = el('span', {
          className: `ei-key-line ${curveClass(method)}`,
          text: t(`euler-interpolation.short.${method}`),
        });
        legend.append(key);
        return key;
      });
      const now = el('p', { 'data-readout': 'speeds' });
      const clipped = el('p', { className: 'hint', 'data-readout': 'clipped' });
      const hint = el('p', { className: 'hint' });
      root.append(
        legend,
        el('div', { className: 'ei-plots' }, speedPlot.element, offPlot.element, detPlot.element),
        now,
        clipped,
        hint,
      );
      return (model, state) => {
        const { tracks, shown } = model;
        const top = model.speedTopDeg;
        const shownMethods = METHODS.filter((m) => shown[m]);
        METHODS.forEach((method, i) => (keys[i]!.hidden = !shown[method]));
        speedPlot.update({
          yMax: top,
          yTicks: [0, top / 2, top].map((value) => ({
            value,
            text: fmtDeg(value, value === Math.round(value) ? 0 : 1),
          })),
          curves: shownMethods.map((m) => ({
            className: curveClass(m),
            xs: tracks.midTimes,
            values: inDegrees(tracks[m].speeds),
            now: model[m].speed === null ? null : radToDeg(model[m].speed),
          })),
          t: state.t,
        });
        offPlot.update({
          yMax: 180,
          yTicks: [0, 90, 180].map((value) => ({ value, text: fmtDeg(value, 0) })),
          curves: shownMethods.map((m) => ({
            className: curveClass(m),
            xs: tracks.times,
            values: inDegrees(tracks[m].offSlerp),
            now: model[m].offSlerp === null ? null : radToDeg(model[m].offSlerp),
          })),
          t: state.t,
        });
        detPlot.element.toggleAttribute('hidden', !shown.matrix);
        detPlot.update({
          yMax: 1,
          yTicks: [0, 0.5, 1].map((value) => ({ value, text: String(value) })),
          curves: [
            { className: curveClass('matrix'), xs: tracks.times, values: tracks.dets, now: model.matrix.pose.det },
          ],
          t: state.t,
          guides: [1],
        });
        const list = shownMethods.map(
          (m) =>
            `${t(`euler-interpolation.short.${m}`)} ${model[m].speed === null ? NONE : fmtDeg(radToDeg(model[m].speed))}`,
        );
        now.textContent = list.length
          ? t('euler-interpolation.plots.now', { t: fmt(state.t), list: list.join(', ') })
          : t('euler-interpolation.plots.nothing');
        clipped.hidden = !model.speedClipped;
        clipped.textContent =
          model.speedClipped && model.matrixTopSpeed !== null
            ? t('euler-interpolation.plots.clipped', { max: fmtDeg(radToDeg(model.matrixTopSpeed)) })
            : '';
        hint.textContent = t('euler-interpolation.plots.hint', {
          samples: SAMPLES,
          theta: fmtDeg(radToDeg(model.keys.theta)),
        });
      };
    },
    // The curves from the keys (order, from, to), their dots at t, the plot's top and the curves shown from `show`.
    { view: 'plots', className: 'ei-plots-section', reads: ['order', 'from', 'to', 't', 'show'] },
  );
}

/** The three formulas at t: the angles lerped, slerp with the lecture's coefficients, the matrices blended and det M. */
export function formulasSection(kit: EulerInterpolationKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('euler-interpolation.formulas.section'),
    (root) => {
      const block = (method: Method | 'nearest') => {
        const text = el('p', { className: 'ei-formula-text' });
        const formula = el('div', { className: 'formula', 'data-formula': method });
        const box = el('div', { className: 'ei-formula', 'data-method': method }, text, formula);
        root.append(box);
        return { box, text, formula };
      };
      const euler = block('euler');
      const slerp = block('slerp');
      const matrix = block('matrix');
      const nearest = block('nearest');
      euler.text.textContent = t('euler-interpolation.formulas.euler');
      slerp.text.textContent = t('euler-interpolation.formulas.slerp');
      matrix.text.textContent = t('euler-interpolation.formulas.matrix');
      return (model, state) => {
        renderTex(euler.formula, eulerTex(model.keys, model.euler.pose, state.t));
        renderTex(slerp.formula, slerpTex(model.keys, model.slerp.pose));
        renderTex(matrix.formula, matrixTex(model.matrix.pose, model.keys.theta, state.t));
        const { nearest: rotation } = model.matrix.pose;
        nearest.text.textContent = t(
          rotation ? 'euler-interpolation.formulas.nearest' : 'euler-interpolation.formulas.collapsed',
        );
        nearest.formula.hidden = rotation === null;
        if (rotation) renderTex(nearest.formula, nearestTex(rotation, model.matrix.pose.quat!));
        euler.box.hidden = !model.shown.euler;
        slerp.box.hidden = !model.shown.slerp;
        matrix.box.hidden = nearest.box.hidden = !model.shown.matrix;
      };
    },
    // The poses at t from the keys (order, from, to); the boxes shown with `show` (model.shown).
    { reads: ['order', 'from', 'to', 't', 'show'] },
  );
}
