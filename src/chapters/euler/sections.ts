/**
 * The Euler chapter's sections: each builds its elements once and returns how
 * it redraws from the model. The step-through's animation is `steps.ts`.
 */
import { EULER_ORDERS, isExtrinsic, twinOrder } from '../../math/euler';
import { el } from '../../ui/dom';
import { fmtDeg } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { eulerAngleSliderSpecs } from '../../ui/slider';
import { eulerProductTex } from '../../ui/tex';
import { progressOf, type EulerKit } from './model';
import { LECTURE_EXAMPLE, goToStep, playSteps } from './steps';

const orderChoices = EULER_ORDERS.map((o) => ({ value: o, label: o }));

/** The three angles, and the lecture's example one click away. */
export function angleSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section('panel', t('euler.angles'), (root) => {
    kit.sliders(
      root,
      eulerAngleSliderSpecs((axis) => t(`euler.angle.${axis}`)),
    );
  });
}

/** The order, its two readings, and a button that replays it read the other way. */
export function orderSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('euler.order'),
    (root) => {
      // The section's title says it already; the legend stays for screen readers.
      kit.choice(root, 'order', t('euler.order'), orderChoices, { legendHidden: true });
      const fixed = el('p', { className: 'reading', 'data-reading': 'fixed' });
      const body = el('p', { className: 'reading', 'data-reading': 'body' });
      const same = el('p', { className: 'hint' });
      root.append(el('p', { className: 'hint', text: t('euler.orderHint') }), fixed, body, same);
      return (model, state) => {
        const [a, b, c] = model.readings.fixed;
        const [d, e, f] = model.readings.body;
        fixed.textContent = t('euler.reading.fixed', { a: a!, b: b!, c: c! });
        body.textContent = t('euler.reading.body', { a: d!, b: e!, c: f! });
        fixed.classList.toggle('current', isExtrinsic(state.order));
        body.classList.toggle('current', !isExtrinsic(state.order));
        same.textContent = t('euler.reading.same', {
          product: model.factors.map((factor) => `R${factor.axis}`).join('·'),
        });
      };
    },
    // The readings and the factors' axes follow from the order alone (the angles are not shown here).
    { reads: ['order'] },
  );
}

/** Beside the view: the lecture's example, and the three rotations one at a time. */
export function stepSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('euler.steps'),
    (root) => {
      const status = el('p', { className: 'step-status', 'aria-live': 'polite' });
      const button = (action: string, text: string, primary = false) =>
        el('button', { type: 'button', className: primary ? 'button primary' : 'button', text, 'data-action': action });
      const buttons = {
        reset: button('reset', t('euler.step.reset')),
        prev: button('prev', t('euler.step.prev')),
        next: button('next', t('euler.step.next'), true),
        play: button('play', t('euler.step.play')),
      };
      const lecture = kit.presets([{ id: 'lecture', patch: { ...LECTURE_EXAMPLE, step: 3 } }], {
        label: () => t('euler.lecture'),
        attribute: 'action',
      })[0]!;
      // The same matrix read the other way, replayed: the teapot takes other poses to the same place.
      const other = button('twin', '');
      other.addEventListener('click', () => {
        kit.input({ order: twinOrder(kit.state.order) });
        playSteps(kit, 0);
      });
      buttons.reset.addEventListener('click', () => goToStep(kit, 0));
      buttons.prev.addEventListener('click', () => goToStep(kit, Math.max(0, kit.state.step - 1)));
      buttons.next.addEventListener('click', () => {
        const from = Math.floor(progressOf(kit.state));
        if (from < 3) playSteps(kit, from, from + 1);
      });
      buttons.play.addEventListener('click', () => playSteps(kit, 0));
      root.append(
        status,
        el('div', { className: 'panel-row' }, ...Object.values(buttons)),
        el('p', { className: 'hint', text: t('euler.step.ghosts') }),
        el('div', { className: 'panel-row' }, other),
        el('div', { className: 'panel-row' }, lecture),
        el('p', { className: 'hint', text: t('euler.lectureHint') }),
      );
      return (model, state) => {
        if (state.step === 0) status.textContent = t('euler.step.none');
        else {
          const axis = model.sequence[state.step - 1]!;
          const extrinsic = isExtrinsic(state.order);
          const label = extrinsic ? axis : axis.toUpperCase() + ['', '′', '″'][state.step - 1];
          const angle = fmtDeg(model.anglesDeg[axis]);
          status.textContent = t(extrinsic ? 'euler.step.world' : 'euler.step.body', {
            n: state.step,
            axis: label,
            angle,
          });
        }
        other.textContent = t('euler.reading.switch', { order: twinOrder(state.order) });
        buttons.prev.disabled = state.step === 0;
        buttons.next.disabled = progressOf(state) >= 3;
      };
    },
    // The axis through model.sequence (the order), its angle through model.anglesDeg; Next through the progress.
    { reads: ['step', 'order', 'x', 'y', 'z', 'progress'] },
  );
}

/** Beside the views: what they show (each column at its axis's tip) and whether they orbit together. */
export function viewSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section('primary', null, (root) => {
    root.classList.add('euler-view-options');
    kit.checkbox(root, 'columns', t('euler.view.columns'), { hint: t('euler.view.columnsHint') });
    kit.checkbox(root, 'link', t('euler.view.link'));
  });
}

/** The concatenated matrix, factor by factor. */
export function matrixSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('euler.matrix'),
    (root) => {
      const formula = el('div', { className: 'formula euler-matrix', 'data-formula': 'main' });
      root.append(formula, el('p', { className: 'hint', text: t('euler.matrixHint') }));
      return (model) => renderTex(formula, eulerProductTex(model.factors, model.matrix, { showFactors: true }));
    },
    // The factors and their product, from the angles in the order.
    { reads: ['x', 'y', 'z', 'order'] },
  );
}

/** The same angles in a second order, and whether the matrices differ. */
export function compareSection(kit: EulerKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('euler.compare'),
    (root) => {
      kit.choice(root, 'compare', t('euler.compareOrder'), orderChoices);
      const formula = el('div', { className: 'formula euler-compare-matrix', 'data-formula': 'compare' });
      const note = el('p', { className: 'compare-note' });
      root.append(formula, note);
      return (model) => {
        renderTex(formula, eulerProductTex(model.compareFactors, model.compareMatrix, { showFactors: true }));
        note.textContent = t(model.differs ? 'euler.compare.differs' : 'euler.compare.same');
      };
    },
    // The comparison matrix from the angles in the compared order; whether it differs, against the order's too.
    { reads: ['x', 'y', 'z', 'compare', 'order'] },
  );
}
