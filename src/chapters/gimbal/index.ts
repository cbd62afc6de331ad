/**
 * Chapter "Gimbal lock": a physical gimbal of three nested rings in any of
 * the 12 orders (the outermost ring is the leftmost matrix factor), the
 * matrix with live numbers, and — when the middle angle reaches ±90° — a lock
 * badge, the one axis the outer and inner rings now share, the axis no ring
 * turns about, the jump in Euler angles a small turn about it would take,
 * and the matrix in its collapsed form, which depends only on the sum or the
 * difference of the outer two angles (the lecture's derivation). A quaternion
 * drives the same teapot smoothly through the lock, for contrast.
 */
import { defineChapter } from '../../app/chapter';
import { EULER_ANGLE_RANGE, enumParam, numberParam, type StateOf } from '../../app/params';
import type { I18nKey } from '../../i18n';
import { EULER_ORDERS, lockInfo, twinOrder, type EulerAngles, type EulerOrder, type LockCombination } from '../../math/euler';
import type { Mat3 } from '../../math/matrix';
import type { Quat, Vec3 } from '../../math/quaternion';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { matrixTex, renderTex } from '../../ui/formula';
import { createLayout, panelSection } from '../../ui/layout';
import { createSegmented } from '../../ui/segmented';
import { createSliders, eulerAngleSliderSpecs } from '../../ui/slider';
import { createPathChart } from './chart';
import {
  GREEK,
  GREEK_TEX,
  NEAR_LOCK_DEGREES,
  PROBE_DEGREES,
  SLERP_SPAN_DEGREES,
  collapsedForm,
  dragTurn,
  innerAxisOf,
  jumpForTurn,
  largestStep,
  lockStatus,
  orientation,
  orientationQuat,
  pathAt,
  readBack,
  rigAxes,
  ringAngles,
  ringAxes,
  round2,
  samplePath,
  slerpPath,
  wrapDegrees,
  type Axis,
  type CollapsedForm,
  type SymbolicEntry,
} from './model';
import { createGimbalScene } from './scene';

const VIEWS = ['both', 'rig', 'quat'] as const;
const DRIVES = ['euler', 'quat'] as const;
/** How fast "Drive into lock" turns the middle ring (degrees per second). */
const DRIVE_SPEED = 50;
/** How far and how fast the "Turn α / Turn γ" buttons turn one outer ring. */
const TURN_DEGREES = 30;
const TURN_SECONDS = 0.9;
/** Seconds the slerp takes from t = 0 to 1. */
const SLERP_SECONDS = 4;
/** Samples of the path in the chart (every 0.5° of the quaternion's turn). */
const CHART_SAMPLES = 181;
const AXES = ['x', 'y', 'z'] as const;

const params = [
  enumParam('order', EULER_ORDERS, 'XYZ'),
  numberParam('x', { default: 30, ...EULER_ANGLE_RANGE }),
  numberParam('y', { default: 45, ...EULER_ANGLE_RANGE }),
  numberParam('z', { default: 20, ...EULER_ANGLE_RANGE }),
  /** Who drives the rig: the Euler angles (sliders), or the quaternion along the slerp at `t`. */
  enumParam('drive', DRIVES, 'euler'),
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
  enumParam('view', VIEWS, 'both'),
] as const;
type GimbalState = StateOf<typeof params>;

export default defineChapter({
  id: 'gimbal',
  title: 'chapter.gimbal.title',
  params,
  mount(host, ctx) {
    const { t } = ctx;
    let state: GimbalState = ctx.state;
    let stopAnimation: (() => void) | null = null;
    let playing: 'drive' | 'turn' | 'slerp' | null = null;

    const layout = createLayout(host, {
      id: 'gimbal',
      title: t('chapter.gimbal.title'),
      intro: [t('gimbal.intro1'), t('gimbal.intro2')],
      embed: ctx.embed,
      t,
      views: VIEWS.map((v) => ({ value: v, label: t(`gimbal.view.${v}`) })),
      view: state.view,
      onView: (view) => update({ view }),
    });

    const scene = createGimbalScene(t, onDrag);
    layout.stage.append(scene.element);
    const badge = el('p', { className: 'gimbal-badge', role: 'status', 'aria-live': 'polite', 'data-lock': 'free' });
    scene.rigElement.append(badge);

    // The rig: order and which ring is which.
    const rigSection = panelSection(t('gimbal.rig'));
    const orderChoice = createSegmented(t('gimbal.order'), EULER_ORDERS.map((o) => ({ value: o, label: o })), state.order, (order) => userUpdate({ order }), 'gimbal-order');
    const ringList = el('ol', { className: 'gimbal-rings' });
    const extrinsicNote = el('p', { className: 'hint', 'data-note': 'extrinsic' });
    rigSection.append(orderChoice.element, ringList, extrinsicNote);

    // Angles
    const angleSection = panelSection(t('gimbal.angles'));
    const sliderSpecs = eulerAngleSliderSpecs((key) => t(`gimbal.angle.${key}`));
    const sliders = createSliders(angleSection, sliderSpecs, state, (key, value) => userUpdate({ [key]: value, drive: 'euler' }), t);
    const driveButton = el('button', { type: 'button', className: 'button primary', 'data-action': 'drive' });
    driveButton.addEventListener('click', () => (playing === 'drive' ? finishAnimation() : driveIntoLock()));
    const lockStatusLine = el('p', { className: 'gimbal-status', 'data-status': 'lock' });
    angleSection.append(el('div', { className: 'panel-row' }, driveButton), lockStatusLine);

    // In lock: the same motion from two rings, and the turn no ring makes.
    const lockSection = panelSection(t('gimbal.lock'));
    const lockText = el('p', { 'data-text': 'lock' });
    const turnButtons = {
      left: el('button', { type: 'button', className: 'button', 'data-action': 'turn-outer' }),
      right: el('button', { type: 'button', className: 'button', 'data-action': 'turn-inner' }),
    };
    turnButtons.left.addEventListener('click', () => turn('left'));
    turnButtons.right.addEventListener('click', () => turn('right'));
    const turnHint = el('p', { className: 'hint', 'data-text': 'turn' });
    const blockedText = el('p', { 'data-text': 'blocked' });
    const jumpTable = el('table', { className: 'gimbal-table gimbal-jump' });
    lockSection.append(lockText, el('div', { className: 'panel-row' }, turnButtons.left, turnButtons.right), turnHint, blockedText, jumpTable);

    // The quaternion, for contrast.
    const quatSection = panelSection(t('gimbal.quat'));
    const slerpButton = el('button', { type: 'button', className: 'button primary', 'data-action': 'slerp' });
    slerpButton.addEventListener('click', () => (playing === 'slerp' ? finishAnimation() : playSlerp()));
    const eulerButton = el('button', { type: 'button', className: 'button', text: t('gimbal.quat.back'), 'data-action': 'euler' });
    eulerButton.addEventListener('click', () => userUpdate({ drive: 'euler' }));
    const tBox = el('div', { className: 'gimbal-t' });
    const tSliders = createSliders(tBox, [{ key: 't', label: t('gimbal.quat.t'), min: 0, max: 1, step: 0.005, decimals: 4 }], { t: state.t }, (_key, value) => userUpdate({ t: value, drive: 'quat' }), t);
    const driveLine = el('p', { className: 'gimbal-status', 'data-status': 'drive' });
    const quatTable = el('table', { className: 'gimbal-table gimbal-quat' });
    const readTable = el('table', { className: 'gimbal-table gimbal-readback' });
    quatSection.append(el('div', { className: 'panel-row' }, slerpButton, eulerButton), tBox, driveLine, quatTable, readTable, el('p', { className: 'hint', text: t('gimbal.quat.dragHint') }));

    // Figures: the matrix, its collapsed form, and the chart along the slerp.
    const matrixSection = panelSection(t('gimbal.matrix'));
    const matrixFormula = el('div', { className: 'formula gimbal-matrix', 'data-formula': 'matrix' });
    matrixSection.append(matrixFormula, el('p', { className: 'hint', text: t('gimbal.matrixHint') }));
    const collapsedSection = panelSection(t('gimbal.collapsed'));
    const collapsedFormula = el('div', { className: 'formula gimbal-collapsed', 'data-formula': 'collapsed' });
    const collapsedValue = el('p', { className: 'gimbal-collapsed-value', 'data-text': 'collapsed' });
    const collapsedHint = el('p', { className: 'hint', 'data-text': 'collapsedHint' });
    collapsedSection.append(collapsedFormula, collapsedValue, collapsedHint);
    const chartSection = panelSection(t('gimbal.chart'));
    const chart = createPathChart(t);
    const chartNote = el('p', { className: 'hint', 'data-text': 'chart' });
    chartSection.append(chart.element, chartNote);

    layout.panel.append(rigSection, angleSection, lockSection, quatSection);
    layout.figures.append(matrixSection, collapsedSection, chartSection);
    layout.prose.append(el('h2', { text: t('gimbal.prose.heading') }), ...(['gimbal.prose1', 'gimbal.prose2', 'gimbal.prose3', 'gimbal.prose4'] as const).map((k) => el('p', { text: t(k) })));

    function update(patch: Partial<GimbalState>) {
      state = { ...state, ...patch };
      ctx.setState(patch);
      redraw();
    }
    /** A change the student made: it stops whatever was playing. */
    function userUpdate(patch: Partial<GimbalState>) {
      finishAnimation();
      update(patch);
    }

    function finishAnimation() {
      stopAnimation?.();
      stopAnimation = null;
      playing = null;
    }

    /** Runs `step(progress 0…1)` over `seconds`, or jumps to the end when motion is reduced. */
    function run(kind: 'drive' | 'turn' | 'slerp', seconds: number, step: (p: number) => void) {
      finishAnimation();
      if (ctx.reducedMotion || seconds <= 0) {
        step(1);
        return;
      }
      playing = kind;
      let elapsed = 0;
      step(0);
      stopAnimation = scene.animate((dt) => {
        elapsed += dt;
        const p = Math.min(1, elapsed / seconds);
        if (p >= 1) {
          stopAnimation = null;
          playing = null;
        }
        step(p);
        return p < 1;
      });
      redraw();
    }

    /** Animates the middle angle to +90°. */
    function driveIntoLock() {
      const middle = rigAxes(state.order)[1];
      const from = state[middle];
      const seconds = Math.abs(90 - from) / DRIVE_SPEED;
      update({ drive: 'euler' });
      run('drive', seconds, (p) => update({ [middle]: p >= 1 ? 90 : round2(from + (90 - from) * ease(p)) }));
    }

    /** Turns the outer (left) or inner (right) ring; in lock both give the same motion of the teapot. */
    function turn(which: 'left' | 'right') {
      const [left, , right] = rigAxes(state.order);
      const axis = which === 'left' ? left : right;
      const delta = turnDelta(which);
      const from = state[axis];
      update({ drive: 'euler' });
      run('turn', TURN_SECONDS, (p) => update({ [axis]: round2(wrapDegrees(from + delta * ease(p))) }));
    }

    /** +30° for the outer ring; for the inner ring the sign that gives the same motion in lock (− where the difference survives). */
    function turnDelta(which: 'left' | 'right'): number {
      if (which === 'left') return TURN_DEGREES;
      return lockCombination(state.order, lockStatus(shownAngles(), state.order).sign) === 'sum' ? TURN_DEGREES : -TURN_DEGREES;
    }

    function playSlerp() {
      const from = state.t >= 1 ? 0 : state.t;
      update({ drive: 'quat', t: from });
      run('slerp', SLERP_SECONDS * (1 - from), (p) => update({ t: p >= 1 ? 1 : Math.round((from + (1 - from) * p) * 10000) / 10000 }));
    }

    function onDrag(axis: Vec3, angle: number) {
      const turned = dragTurn(shownQuat(), axis, angle, state.order);
      if (!turned) return;
      userUpdate({ ...turned.angles, drive: 'euler' });
    }

    const path = () => slerpPath(anglesOf(state), state.order);
    function shownQuat(): Quat {
      return state.drive === 'quat' ? pathAt(path(), state.t) : orientationQuat(anglesOf(state), state.order);
    }
    /** The angles the rig shows: the sliders', or those read back from the quaternion when it drives. */
    function shownAngles(): EulerAngles {
      return state.drive === 'quat' ? readBack(pathAt(path(), state.t), state.order).angles : anglesOf(state);
    }

    function redraw() {
      const order = state.order;
      const angles = shownAngles();
      const q = shownQuat();
      const matrix = orientation(angles, order);
      const status = lockStatus(angles, order);
      const form = collapsedForm(angles, order);
      const axesNow = ringAxes(angles, order);
      const [left, middle, right] = rigAxes(order);
      const slerp = path();
      const samples = samplePath(slerp, order, CHART_SAMPLES);
      const letter = (a: Axis) => GREEK[a];

      scene.update({
        order,
        rings: ringAngles(angles, order).map((d) => (d * Math.PI) / 180) as [number, number, number],
        quat: q,
        locked: status.state === 'locked',
        lostAxis: axesNow.outer,
        blockedAxis: axesNow.blocked,
        trace: samples.map((s) => innerAxisOf(s.q, order)),
        view: state.view,
        rigCaption: t(state.drive === 'quat' ? 'gimbal.view.rigCaptionQuat' : 'gimbal.view.rigCaption', { order: rigOrder(order) }),
        quatCaption: t('gimbal.view.quatCaption', { q: quatText(q) }),
      });
      sliders.set(anglesOf(state));
      tSliders.set({ t: state.t });
      orderChoice.set(order);
      layout.setView(state.view);

      // Badge and status.
      badge.dataset.lock = status.state;
      badge.hidden = status.state === 'free';
      const off = fmtDeg(status.distance);
      const target = status.sign === 1 ? '90°' : '−90°';
      badge.textContent = status.state === 'locked' ? t('gimbal.badge.locked') : status.state === 'near' ? t('gimbal.badge.near', { angle: letter(middle), off, target }) : '';
      lockStatusLine.dataset.lock = status.state;
      lockStatusLine.textContent =
        status.state === 'locked'
          ? t('gimbal.status.locked', { angle: letter(middle), value: fmtDeg(status.middleDegrees) })
          : status.state === 'near'
            ? t('gimbal.status.near', { angle: letter(middle), off, target, near: NEAR_LOCK_DEGREES })
            : t('gimbal.status.free', { angle: letter(middle), off });
      driveButton.textContent = playing === 'drive' ? t('gimbal.stop') : t('gimbal.drive', { angle: letter(middle) });
      driveButton.disabled = playing !== 'drive' && state.drive === 'euler' && state[middle] === 90;

      // Rings, outermost first.
      ringList.replaceChildren(
        ...([left, middle, right] as const).map((axis, i) =>
          el('li', { className: `axis-${axis}`, 'data-ring': i, text: t(`gimbal.ring.${i}` as I18nKey, { axis, angle: letter(axis), value: fmtDeg(angles[axis]) }) }),
        ),
      );
      extrinsicNote.hidden = order !== order.toLowerCase();
      extrinsicNote.textContent = order === order.toLowerCase() ? t('gimbal.extrinsic', { order, twin: twinOrder(order), product: `R${left}·R${middle}·R${right}` }) : '';

      // Lock section.
      const combination = lockCombination(order, status.sign);
      const comboText = comboLabel(left, right, combination);
      lockText.textContent =
        status.state === 'locked'
          ? t('gimbal.lock.text', { outer: left, inner: right, a: letter(left), c: letter(right), combo: comboText, value: fmtDeg(form!.degrees) })
          : t('gimbal.lock.notYet', { outer: left, inner: right, angle: letter(middle) });
      const innerDelta = turnDelta('right');
      turnButtons.left.textContent = t('gimbal.turn', { angle: letter(left), delta: signed(TURN_DEGREES) });
      turnButtons.right.textContent = t('gimbal.turn', { angle: letter(right), delta: signed(innerDelta) });
      turnButtons.left.disabled = turnButtons.right.disabled = playing === 'turn';
      turnHint.textContent = status.state === 'locked' ? t('gimbal.turn.same') : t('gimbal.turn.different');
      blockedText.hidden = jumpTable.hidden = status.state !== 'locked';
      let jump: ReturnType<typeof jumpForTurn> | null = null;
      if (status.state === 'locked') {
        jump = jumpForTurn(angles, order);
        blockedText.textContent = t('gimbal.blocked', { axis: vecText(jump.axis), probe: fmtDeg(PROBE_DEGREES, 0), least: fmtDeg(jump.leastOuterChange) });
        fillTable(jumpTable, [t('gimbal.table.angle'), t('gimbal.table.now'), t('gimbal.table.after'), t('gimbal.table.change')], AXES.map((a) => [`${GREEK[a]} (${a})`, fmtDeg(angles[a]), fmtDeg(jump!.after[a]), signedDeg(jump!.change[a])]), 'jump');
      }

      // Quaternion section.
      const back = readBack(q, order);
      slerpButton.textContent = playing === 'slerp' ? t('gimbal.stop') : t('gimbal.quat.slerp');
      eulerButton.disabled = state.drive === 'euler';
      driveLine.textContent = t(state.drive === 'quat' ? 'gimbal.quat.driving' : 'gimbal.quat.idle', { span: SLERP_SPAN_DEGREES, closest: fmtDeg(slerp.closest) });
      fillTable(quatTable, ['', 'x', 'y', 'z', 'w'], [[t('gimbal.quat.q'), fmt(q.x), fmt(q.y), fmt(q.z), fmt(q.w)]], 'quat');
      fillTable(readTable, ['', ...AXES.map((a) => `${GREEK[a]} (${a})`)], [[t('gimbal.quat.euler'), ...AXES.map((a) => fmtDeg(back.angles[a]))]], 'readback');
      const scipy = back.gimbalLock && order === order.toLowerCase() ? ` ${t('gimbal.quat.scipy', { angle: letter(left) })}` : '';
      readTable.prepend(el('caption', { text: t(back.gimbalLock ? 'gimbal.quat.readBackLocked' : 'gimbal.quat.readBack') + scipy }));

      // Figures.
      renderTex(matrixFormula, productTex(angles, order, matrix));
      collapsedFormula.hidden = collapsedValue.hidden = form === null;
      if (form) {
        renderTex(collapsedFormula, collapsedTex(form, order));
        collapsedValue.textContent = valueText(form, angles);
      }
      collapsedHint.textContent = form ? t('gimbal.collapsed.hint', { combo: comboText }) : t('gimbal.collapsed.waiting', { angle: letter(middle), comboPlus: comboLabel(left, right, lockCombination(order, 1)), comboMinus: comboLabel(left, right, lockCombination(order, -1)) });
      chart.update(samples, state.drive === 'quat' ? state.t : null);
      const steps = largestStep(samples, order);
      chartNote.textContent = t('gimbal.chart.note', { euler: fmtDeg(steps.euler), quat: fmtDeg(steps.quaternion) });

      layout.setDataState({
        ...state,
        shown: angles,
        lock: status.state,
        middle,
        matrix: matrix.map((v) => Number(fmt(v))),
        collapsed: form ? { combination: form.combination, sign: form.sign, degrees: form.degrees, matrix: form.matrix.map((v) => Number(fmt(v))) } : null,
        quat: { x: Number(fmt(q.x)), y: Number(fmt(q.y)), z: Number(fmt(q.z)), w: Number(fmt(q.w)) },
        readBack: back.angles,
        jump: jump ? { after: jump.after, change: jump.change, leastOuterChange: jump.leastOuterChange } : null,
        largestStep: steps,
      });
    }

    redraw();
    if (ctx.play) {
      if (state.drive === 'quat') playSlerp();
      else if (lockStatus(anglesOf(state), state.order).state !== 'locked') driveIntoLock();
    }

    return () => {
      finishAnimation();
      scene.dispose();
      layout.root.remove();
    };
  },
});


const anglesOf = (s: { x: number; y: number; z: number }): EulerAngles => ({ x: s.x, y: s.y, z: s.z });
const ease = (p: number) => 0.5 - 0.5 * Math.cos(Math.PI * p);
/** "+30°" / "-30°": an explicit sign on a change, with the same minus as every other number shown. */
const signed = (v: number) => `${v > 0 ? '+' : ''}${v}°`;
const signedDeg = (v: number) => {
  const text = fmtDeg(v);
  return v > 0 && text !== '0.00°' ? `+${text}` : text;
};
const quatText = (q: Quat) => `q = (${fmt(q.x)}, ${fmt(q.y)}, ${fmt(q.z)}, ${fmt(q.w)})`;
const vecText = (v: Vec3) => `(${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)})`;
/** "α + γ" or "β − γ": left first, as lockInfo defines the difference. */
const comboLabel = (left: Axis, right: Axis, combination: 'sum' | 'difference') => `${GREEK[left]} ${combination === 'sum' ? '+' : '−'} ${GREEK[right]}`;
/** What survives in lock for the sign of the middle angle (DESIGN: sum at +90° for XYZ, YZX, ZXY). */
const lockCombination = (order: EulerOrder, sign: 1 | -1): LockCombination => (sign === 1 ? lockInfo(order).atPlus90 : lockInfo(order).atMinus90);
/** The rig's reading of an order: lowercase orders are built as their uppercase twin. */
const rigOrder = (order: EulerOrder) => (order === order.toUpperCase() ? order : twinOrder(order));

function fillTable(table: HTMLTableElement, head: readonly string[], rows: readonly (readonly string[])[], name: string) {
  table.dataset.table = name;
  const thead = el('thead', {}, el('tr', {}, ...head.map((h) => el('th', { scope: 'col', text: h }))));
  const tbody = el('tbody', {}, ...rows.map((row) => el('tr', {}, el('th', { scope: 'row', text: row[0] ?? '' }), ...row.slice(1).map((c) => el('td', { text: c })))));
  table.replaceChildren(thead, tbody);
}

/** "R = Rx(α) Ry(β) Rz(γ) = Rx(30.00°) Ry(90.00°) Rz(20.00°) = (numbers)", factors in multiplication order. */
function productTex(angles: EulerAngles, order: EulerOrder, matrix: Mat3): string {
  const axes = rigAxes(order);
  const names = axes.map((a) => `R_${a}(${GREEK_TEX[a]})`).join('\\,');
  const values = axes.map((a) => `R_${a}(${fmt(angles[a], 2)}^\\circ)`).join('\\,');
  return `\\begin{aligned} R &= ${names} \\\\ &= ${values} \\\\ &= ${matrixTex(matrix, { rows: 3, cols: 3 })} \\end{aligned}`;
}

function entryTex(entry: SymbolicEntry, phi: string): string {
  if (entry.coef === 0) return '0';
  const sign = entry.coef < 0 ? '-' : '';
  if (entry.term === 'one') return `${sign}1`;
  return `${sign}\\${entry.term}(${phi})`;
}

/** The lecture's last line for this order and sign, then the same matrix with its live numbers. */
function collapsedTex(form: CollapsedForm, order: EulerOrder): string {
  const phi = `${GREEK_TEX[form.left]} ${form.combination === 'sum' ? '+' : '-'} ${GREEK_TEX[form.right]}`;
  const rows = [0, 1, 2].map((i) => [0, 1, 2].map((j) => entryTex(form.symbolic[3 * i + j]!, phi)).join(' & ')).join(' \\\\ ');
  const [l, m, r] = rigAxes(order);
  // Three lines, so that it fits a phone: the product with the middle angle put in, its symbols, its numbers.
  return `\\begin{aligned} & R_${l}(${GREEK_TEX[l]})\\,R_${m}(${form.sign === 1 ? '' : '-'}90^\\circ)\\,R_${r}(${GREEK_TEX[r]}) \\\\ &= \\begin{pmatrix} ${rows} \\end{pmatrix} \\\\ &= ${matrixTex(form.matrix, { rows: 3, cols: 3 })} \\end{aligned}`;
}

/** "α + γ = 30.00° + 20.00° = 50.00°; sin(α + γ) = sin(50.00°) = 0.7660; cos(α + γ) = cos(50.00°) = 0.6428". */
function valueText(form: CollapsedForm, angles: EulerAngles): string {
  const op = form.combination === 'sum' ? '+' : '−';
  const combo = `${GREEK[form.left]} ${op} ${GREEK[form.right]}`;
  const term = (v: number) => (v < 0 ? `(${fmtDeg(v)})` : fmtDeg(v));
  const phi = fmtDeg(form.degrees);
  return `${combo} = ${term(angles[form.left])} ${op} ${term(angles[form.right])} = ${phi}; sin(${combo}) = sin(${phi}) = ${fmt(form.sin)}; cos(${combo}) = cos(${phi}) = ${fmt(form.cos)}`;
}
