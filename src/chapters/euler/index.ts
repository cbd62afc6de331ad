/**
 * Chapter "Euler transforms": a teapot turned by three angles in any of the 12
 * orders, the concatenated matrix as the product of its factors, a step-by-step
 * replay of the three rotations in either reading, and a second teapot with the
 * same angles in another order.
 */
import { defineChapter } from '../../app/chapter';
import { EULER_ANGLE_RANGE, enumParam, numberParam, type StateOf } from '../../app/params';
import { EULER_ORDERS, twinOrder, type EulerOrder } from '../../math/euler';
import type { Mat3 } from '../../math/matrix';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { matrixTex, renderTex } from '../../ui/formula';
import { createLayout, panelSection } from '../../ui/layout';
import { createSegmented } from '../../ui/segmented';
import { createSliders, eulerAngleSliderSpecs } from '../../ui/slider';
import { createEulerScene } from './scene';
import { factors, isExtrinsic, orientation, poseAfter, readings, sequence } from './model';

const VIEWS = ['both', 'main', 'compare'] as const;
/** Seconds one of the three rotations takes when stepping. */
const STEP_SECONDS = 0.9;

const params = [
  enumParam('order', EULER_ORDERS, 'xyz'),
  numberParam('x', { default: 30, ...EULER_ANGLE_RANGE }),
  numberParam('y', { default: 40, ...EULER_ANGLE_RANGE }),
  numberParam('z', { default: 60, ...EULER_ANGLE_RANGE }),
  enumParam('compare', EULER_ORDERS, 'yxz'),
  numberParam('step', { default: 3, min: 0, max: 3, decimals: 0, integer: true }),
  enumParam('view', VIEWS, 'both'),
] as const;
type EulerState = StateOf<typeof params>;

const LECTURE_EXAMPLE = { order: 'xyz', x: 45, y: 60, z: -45 } as const;

export default defineChapter({
  id: 'euler',
  title: 'chapter.euler.title',
  params,
  mount(host, ctx) {
    const { t } = ctx;
    let state: EulerState = ctx.state;
    /** Rotations shown so far, fractional while one is animating (0…3). */
    let progress = state.step;
    let stopAnimation: (() => void) | null = null;
    /** Faint teapots at the poses on the way appear once the student steps, not on a first look. */
    let trail = false;

    const layout = createLayout(host, {
      id: 'euler',
      title: t('chapter.euler.title'),
      intro: [t('euler.intro1'), t('euler.intro2')],
      embed: ctx.embed,
      t,
      views: VIEWS.map((v) => ({ value: v, label: v === 'both' ? t('euler.view.both') : v === 'main' ? state.order : state.compare })),
      view: state.view,
      onView: (view) => update({ view }),
    });

    const scene = createEulerScene(t);
    layout.stage.append(scene.element);

    // Angles
    const angleSection = panelSection(t('euler.angles'));
    const sliderSpecs = eulerAngleSliderSpecs((key) => t(`euler.angle.${key}`));
    const sliders = createSliders(angleSection, sliderSpecs, state, (key, value) => update({ [key]: value }), t);
    const lectureButton = el('button', { type: 'button', className: 'button', text: t('euler.lecture'), 'data-action': 'lecture' });
    lectureButton.addEventListener('click', () => {
      finishAnimation();
      update({ ...LECTURE_EXAMPLE, step: 3 });
      progress = 3;
      redraw();
    });
    angleSection.append(el('div', { className: 'panel-row' }, lectureButton), el('p', { className: 'hint', text: t('euler.lectureHint') }));

    // Order and its two readings
    const orderSection = panelSection(t('euler.order'));
    const orderChoice = createSegmented(t('euler.order'), EULER_ORDERS.map((o) => ({ value: o, label: o })), state.order, (order) => update({ order }), 'euler-order');
    orderChoice.element.querySelector('legend')?.classList.add('visually-hidden');
    const fixedReading = el('p', { className: 'reading', 'data-reading': 'fixed' });
    const bodyReading = el('p', { className: 'reading', 'data-reading': 'body' });
    const sameNote = el('p', { className: 'hint' });
    const switchReading = el('button', { type: 'button', className: 'button', 'data-action': 'twin' });
    switchReading.addEventListener('click', () => {
      update({ order: twinOrder(state.order), step: 0 });
      progress = 0;
      redraw();
      playFrom(0);
    });
    orderSection.append(orderChoice.element, el('p', { className: 'hint', text: t('euler.orderHint') }), fixedReading, bodyReading, sameNote, switchReading);

    // Steps
    const stepSection = panelSection(t('euler.steps'));
    const stepStatus = el('p', { className: 'step-status', 'aria-live': 'polite' });
    const buttons = {
      reset: el('button', { type: 'button', className: 'button', text: t('euler.step.reset'), 'data-action': 'reset' }),
      prev: el('button', { type: 'button', className: 'button', text: t('euler.step.prev'), 'data-action': 'prev' }),
      next: el('button', { type: 'button', className: 'button primary', text: t('euler.step.next'), 'data-action': 'next' }),
      play: el('button', { type: 'button', className: 'button', text: t('euler.step.play'), 'data-action': 'play' }),
    };
    buttons.reset.addEventListener('click', () => goTo(0));
    buttons.prev.addEventListener('click', () => goTo(Math.max(0, state.step - 1)));
    buttons.next.addEventListener('click', () => {
      const from = Math.floor(progress);
      if (from < 3) playFrom(from, from + 1);
    });
    buttons.play.addEventListener('click', () => playFrom(0));
    stepSection.append(stepStatus, el('div', { className: 'panel-row' }, ...Object.values(buttons)), el('p', { className: 'hint', text: t('euler.step.ghosts') }));

    // Matrix
    const matrixSection = panelSection(t('euler.matrix'));
    const matrixFormula = el('div', { className: 'formula euler-matrix', 'data-formula': 'main' });
    matrixSection.append(matrixFormula, el('p', { className: 'hint', text: t('euler.matrixHint') }));

    // Comparison
    const compareSection = panelSection(t('euler.compare'));
    const compareChoice = createSegmented(t('euler.compareOrder'), EULER_ORDERS.map((o) => ({ value: o, label: o })), state.compare, (compare) => update({ compare }), 'euler-compare');
    const compareFormula = el('div', { className: 'formula euler-compare-matrix', 'data-formula': 'compare' });
    const compareNote = el('p', { className: 'compare-note' });
    compareSection.append(compareChoice.element, compareFormula, compareNote);

    layout.panel.append(angleSection, orderSection, stepSection);
    layout.figures.append(matrixSection, compareSection);
    layout.prose.append(el('h2', { text: t('euler.prose.heading') }), ...(['euler.prose1', 'euler.prose2', 'euler.prose3'] as const).map((k) => el('p', { text: t(k) })));

    function update(patch: Partial<EulerState>) {
      state = { ...state, ...patch };
      ctx.setState(patch);
      redraw();
    }

    function goTo(step: number) {
      finishAnimation();
      trail = true;
      progress = step;
      update({ step });
    }

    /** Animates the rotations from `from` to `to` (whole steps), one about its axis at a time. */
    function playFrom(from: number, to = 3) {
      finishAnimation();
      if (ctx.reducedMotion) {
        goTo(to);
        return;
      }
      trail = true;
      progress = from;
      update({ step: from });
      stopAnimation = scene.animate((dt) => {
        progress = Math.min(to, progress + dt / STEP_SECONDS);
        const reached = Math.floor(progress + 1e-9);
        if (reached !== state.step) update({ step: reached });
        else redraw();
        if (progress >= to) {
          stopAnimation = null;
          return false;
        }
        return true;
      });
    }

    function finishAnimation() {
      stopAnimation?.();
      stopAnimation = null;
      progress = state.step;
    }

    function redraw() {
      const angles = { x: state.x, y: state.y, z: state.z };
      const completed = Math.min(3, Math.floor(progress + 1e-9));
      const pose = poseAfter(angles, state.order, completed, progress - completed);
      const ghosts: Mat3[] = [];
      if (trail) for (let k = 1; k < Math.min(progress, 3); k++) ghosts.push(poseAfter(angles, state.order, k));
      const matrix = orientation(angles, state.order);
      const compareMatrix = orientation(angles, state.compare);

      scene.update({ pose, ghosts, bodyAxes: !isExtrinsic(state.order), compare: compareMatrix, order: state.order, compareOrder: state.compare, view: state.view });
      sliders.set(angles);
      orderChoice.set(state.order);
      compareChoice.set(state.compare);
      layout.setView(state.view);

      const { fixed, body } = readings(state.order);
      fixedReading.textContent = t('euler.reading.fixed', { a: fixed[0]!, b: fixed[1]!, c: fixed[2]! });
      bodyReading.textContent = t('euler.reading.body', { a: body[0]!, b: body[1]!, c: body[2]! });
      fixedReading.classList.toggle('current', isExtrinsic(state.order));
      bodyReading.classList.toggle('current', !isExtrinsic(state.order));
      const product = factors(angles, state.order).map((f) => `R${f.axis}`).join('·');
      sameNote.textContent = t('euler.reading.same', { product });
      switchReading.textContent = t('euler.reading.switch', { order: twinOrder(state.order) });

      const axes = sequence(state.order);
      if (state.step === 0) stepStatus.textContent = t('euler.step.none');
      else {
        const axis = axes[state.step - 1]!;
        const label = isExtrinsic(state.order) ? axis : axis.toUpperCase() + ['', '′', '″'][state.step - 1];
        stepStatus.textContent = t(isExtrinsic(state.order) ? 'euler.step.world' : 'euler.step.body', { n: state.step, axis: label, angle: fmtDeg(angles[axis]) });
      }
      buttons.prev.disabled = state.step === 0;
      buttons.next.disabled = progress >= 3;

      renderTex(matrixFormula, productTex(angles, state.order, matrix));
      renderTex(compareFormula, productTex(angles, state.compare, compareMatrix));
      const differs = matrix.some((v, i) => Math.abs(v - compareMatrix[i]!) > 1e-9);
      compareNote.textContent = t(differs ? 'euler.compare.differs' : 'euler.compare.same');

      layout.setDataState({ ...state, matrix: matrix.map((v) => Number(fmt(v))), compareMatrix: compareMatrix.map((v) => Number(fmt(v))) });
    }

    redraw();
    if (ctx.play && state.step === 3) playFrom(0);
    else if (ctx.play) playFrom(state.step);

    return () => {
      finishAnimation();
      scene.dispose();
      layout.root.remove();
    };
  },
});


/** "R_z(−45°) R_y(60°) R_x(45°) = (factor)(factor)(factor) = (M)" with live numbers. */
function productTex(angles: { x: number; y: number; z: number }, order: EulerOrder, matrix: Mat3): string {
  const fs = factors(angles, order);
  const names = fs.map((f) => `R_${f.axis}(${fmt(f.degrees, 2)}^\\circ)`).join('\\,');
  const mats = fs.map((f) => matrixTex(f.matrix, { rows: 3, cols: 3, className: 'f-entry' })).join('');
  return `\\begin{aligned} & ${names} \\\\ &= ${mats} \\\\ &= ${matrixTex(matrix, { rows: 3, cols: 3 })} \\end{aligned}`;
}
