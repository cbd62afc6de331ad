/**
 * The gimbal chapter's sections: each builds its elements once and returns
 * how it redraws from the model. The animations are `play.ts`, the formulas
 * `tex.ts`, the chart `chart.ts`.
 */
import { EULER_ORDERS, isExtrinsic, twinOrder } from '../../math/euler';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat, fmtSignedDeg, fmtVec } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { eulerAngleSliderSpecs } from '../../ui/slider';
import { createPathChart } from './chart';
import {
  GREEK,
  NEAR_LOCK_DEGREES,
  POSE_KEYS,
  PROBE_DEGREES,
  SLERP_SPAN_DEGREES,
  TURN_DEGREES,
  lockCombination,
  type GimbalKit,
} from './model';
import { driveIntoLock, playSlerp, turnRing } from './play';
import type { GimbalScene } from './scene';
import { collapsedTex, collapsedValueText, comboLabel, productTex } from './tex';

const AXES = ['x', 'y', 'z'] as const;
const RING_KEYS = ['gimbal.ring.0', 'gimbal.ring.1', 'gimbal.ring.2'] as const;
const orderChoices = EULER_ORDERS.map((o) => ({ value: o, label: o }));
/** "α (x)": an angle's letter and its axis, as the tables head their rows and columns. */
const angleName = (axis: (typeof AXES)[number]) => `${GREEK[axis]} (${axis})`;

const button = (action: string, primary = false, text = '') =>
  el('button', { type: 'button', className: primary ? 'button primary' : 'button', 'data-action': action, text });

/** Stops what is playing where it is, and redraws (the buttons' Stop label goes). */
const stop = (kit: GimbalKit) => kit.input({});

/** A table of one header row and rows headed by their first cell; rebuilt only when its text changes. */
function tableSetter(table: HTMLTableElement, name: string) {
  table.dataset.table = name;
  let shown = '';
  return (head: readonly string[], rows: readonly (readonly string[])[], caption?: string) => {
    const text = JSON.stringify([head, rows, caption]);
    if (text === shown) return;
    shown = text;
    const thead = el('thead', {}, el('tr', {}, ...head.map((h) => el('th', { scope: 'col', text: h }))));
    const tbody = el(
      'tbody',
      {},
      ...rows.map((row) =>
        el('tr', {}, el('th', { scope: 'row', text: row[0] ?? '' }), ...row.slice(1).map((c) => el('td', { text: c }))),
      ),
    );
    table.replaceChildren(...(caption === undefined ? [] : [el('caption', { text: caption })]), thead, tbody);
  };
}

/** Typesets into `target`, only when the TeX changed. */
function texSetter(target: HTMLElement) {
  let shown = '';
  return (tex: string) => {
    if (tex !== shown) renderTex(target, tex);
    shown = tex;
  };
}

/** The badge over the rig: gimbal lock, or how near it is (each scene made puts it in its rig view). */
export function lockBadge(kit: GimbalKit): HTMLElement {
  const { t } = kit;
  const badge = el('p', { className: 'gimbal-badge', role: 'status', 'aria-live': 'polite', 'data-lock': 'free' });
  kit.draw(
    ({ status, axes }) => {
      badge.dataset.lock = status.state;
      badge.hidden = status.state === 'free';
      const target = status.sign === 1 ? '90°' : '−90°';
      const text =
        status.state === 'locked'
          ? t('gimbal.badge.locked')
          : status.state === 'near'
            ? t('gimbal.badge.near', { angle: GREEK[axes[1]], off: fmtDeg(status.distance), target })
            : '';
      // A live region: written only when it says something new, so that it is not announced again on every redraw.
      if (badge.textContent !== text) badge.textContent = text;
    },
    // model.status from the pose shown; model.axes from order.
    POSE_KEYS,
  );
  return badge;
}

/** Beside the view (kept short, so that it stays in sight with the view): drive the middle ring into lock, and turn either outer ring. */
export function lockSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('gimbal.lock'),
    (root) => {
      const drive = button('drive', true);
      drive.addEventListener('click', () => (kit.player.playing === 'drive' ? stop(kit) : driveIntoLock(kit)));
      const outer = button('turn-outer');
      const inner = button('turn-inner');
      outer.addEventListener('click', () => turnRing(kit, 'left'));
      inner.addEventListener('click', () => turnRing(kit, 'right'));
      const hint = el('p', { className: 'hint', 'data-text': 'turn' });
      root.append(el('div', { className: 'panel-row' }, drive, outer, inner), hint);
      return (model, state) => {
        const [left, middle, right] = model.axes;
        const playing = kit.player.playing;
        drive.textContent = playing === 'drive' ? t('gimbal.stop') : t('gimbal.drive', { angle: GREEK[middle] });
        drive.disabled = playing !== 'drive' && state.drive === 'euler' && state[middle] === 90;
        outer.textContent = t('gimbal.turn', { angle: GREEK[left], delta: fmtSignedDeg(TURN_DEGREES, 0) });
        inner.textContent = t('gimbal.turn', { angle: GREEK[right], delta: fmtSignedDeg(model.innerTurn, 0) });
        outer.disabled = inner.disabled = playing === 'turn';
        hint.textContent = t(model.status.state === 'locked' ? 'gimbal.turn.same' : 'gimbal.turn.different');
      };
    },
    // What plays (kit.player.playing), state.drive and the middle angle; innerTurn and status from the pose shown.
    { reads: [...POSE_KEYS, 'playing'] },
  );
}

/** Beside the view: the quaternion's slerp through the pose, and t along it. */
export function slerpSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('gimbal.quat'),
    (root) => {
      const slerp = button('slerp', true);
      slerp.addEventListener('click', () => (kit.player.playing === 'slerp' ? stop(kit) : playSlerp(kit)));
      const back = button('euler', false, t('gimbal.quat.back'));
      back.addEventListener('click', () => kit.input({ drive: 'euler' }));
      const row = el('div', { className: 'panel-row' }, slerp, back);
      const tBox = el('div', { className: 'gimbal-t' });
      kit.sliders(tBox, [{ key: 't', label: t('gimbal.quat.t'), step: 0.005, also: { drive: 'quat' } }]);
      root.append(row, tBox);
      return (_model, state) => {
        slerp.textContent = kit.player.playing === 'slerp' ? t('gimbal.stop') : t('gimbal.quat.slerp');
        back.disabled = state.drive === 'euler';
      };
    },
    // What plays: kit.player.playing.
    { reads: ['playing', 'drive'] },
  );
}

/** The order, which ring is which, and whether the outer and inner rings now turn about one line. */
export function rigSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('gimbal.rig'),
    (root) => {
      kit.choice(root, 'order', t('gimbal.order'), orderChoices);
      const rings = el('ol', { className: 'gimbal-rings' });
      const note = el('p', { className: 'hint', 'data-note': 'extrinsic' });
      const lock = el('p', { 'data-text': 'lock' });
      root.append(rings, note, lock);
      return ({ axes, shown, status, form, combination }, { order }) => {
        const [left, middle, right] = axes;
        rings.replaceChildren(
          ...axes.map((axis, i) =>
            el('li', {
              className: `axis-${axis}`,
              'data-ring': i,
              text: t(RING_KEYS[i]!, { axis, angle: GREEK[axis], value: fmtDeg(shown[axis]) }),
            }),
          ),
        );
        note.hidden = !isExtrinsic(order);
        note.textContent = isExtrinsic(order)
          ? t('gimbal.extrinsic', { order, twin: twinOrder(order), product: `R${left}·R${middle}·R${right}` })
          : '';
        lock.textContent =
          status.state === 'locked'
            ? t('gimbal.lock.text', {
                outer: left,
                inner: right,
                a: GREEK[left],
                c: GREEK[right],
                combo: comboLabel(left, right, combination),
                value: fmtDeg(form!.degrees),
              })
            : t('gimbal.lock.notYet', { outer: left, inner: right, angle: GREEK[middle] });
      };
    },
    // shown, status, form and combination: the pose shown.
    { reads: POSE_KEYS },
  );
}

/** The three angles, how far the middle one is from the lock, and in lock the jump a small turn would take. */
export function angleSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('gimbal.angles'),
    (root) => {
      kit.sliders(
        root,
        eulerAngleSliderSpecs((axis) => t(`gimbal.angle.${axis}`)).map((spec) => ({
          ...spec,
          also: { drive: 'euler' },
        })),
      );
      const status = el('p', { className: 'gimbal-status', 'data-status': 'lock' });
      const blocked = el('p', { 'data-text': 'blocked' });
      const table = el('table', { className: 'gimbal-table gimbal-jump' });
      const setJump = tableSetter(table, 'jump');
      root.append(status, blocked, table);
      return ({ status: lock, axes, shown, jump }) => {
        const angle = GREEK[axes[1]];
        const off = fmtDeg(lock.distance);
        const target = lock.sign === 1 ? '90°' : '−90°';
        status.dataset.lock = lock.state;
        status.textContent =
          lock.state === 'locked'
            ? t('gimbal.status.locked', { angle, value: fmtDeg(lock.middleDegrees) })
            : lock.state === 'near'
              ? t('gimbal.status.near', { angle, off, target, near: NEAR_LOCK_DEGREES })
              : t('gimbal.status.free', { angle, off });
        blocked.hidden = table.hidden = jump === null;
        if (jump) {
          blocked.textContent = t('gimbal.blocked', {
            axis: fmtVec(jump.axis),
            probe: fmtDeg(PROBE_DEGREES, 0),
            least: fmtDeg(jump.leastOuterChange),
          });
          setJump(
            [t('gimbal.table.angle'), t('gimbal.table.now'), t('gimbal.table.after'), t('gimbal.table.change')],
            AXES.map((a) => [angleName(a), fmtDeg(shown[a]), fmtDeg(jump.after[a]), fmtSignedDeg(jump.change[a])]),
          );
        }
      };
    },
    // status, shown and jump: the pose shown.
    { reads: POSE_KEYS },
  );
}

/** The matrix as the product of the rings. */
export function matrixSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('gimbal.matrix'),
    (root) => {
      const formula = el('div', { className: 'formula gimbal-matrix', 'data-formula': 'matrix' });
      const setTex = texSetter(formula);
      root.append(formula, el('p', { className: 'hint', text: t('gimbal.matrixHint') }));
      return (model) => setTex(productTex(model.factors, model.matrix));
    },
    // factors and matrix: the pose shown.
    { reads: POSE_KEYS },
  );
}

/** In lock, the matrix that depends on one combination of the outer angles; else what it will depend on. */
export function collapsedSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('gimbal.collapsed'),
    (root) => {
      const formula = el('div', { className: 'formula gimbal-collapsed', 'data-formula': 'collapsed' });
      const setTex = texSetter(formula);
      const value = el('p', { className: 'gimbal-collapsed-value', 'data-text': 'collapsed' });
      const hint = el('p', { className: 'hint', 'data-text': 'collapsedHint' });
      root.append(formula, value, hint);
      return ({ form, axes, shown, combination }, { order }) => {
        const [left, middle, right] = axes;
        formula.hidden = value.hidden = form === null;
        if (form) {
          setTex(collapsedTex(form, order));
          value.textContent = collapsedValueText(form, shown);
        }
        hint.textContent = form
          ? t('gimbal.collapsed.hint', { combo: comboLabel(left, right, combination) })
          : t('gimbal.collapsed.waiting', {
              angle: GREEK[middle],
              comboPlus: comboLabel(left, right, lockCombination(order, 1)),
              comboMinus: comboLabel(left, right, lockCombination(order, -1)),
            });
      };
    },
    // form, shown and combination: the pose shown.
    { reads: POSE_KEYS },
  );
}

/** Along the slerp: what it does, q and the Euler angles read back from it now, and the chart of both from t = 0 to 1. */
export function chartSection(kit: GimbalKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('gimbal.chart'),
    (root) => {
      const driveLine = el('p', { className: 'gimbal-status', 'data-status': 'drive' });
      const quatTable = el('table', { className: 'gimbal-table gimbal-quat' });
      const readTable = el('table', { className: 'gimbal-table gimbal-readback' });
      const setQuat = tableSetter(quatTable, 'quat');
      const setRead = tableSetter(readTable, 'readback');
      const chart = createPathChart(t);
      const note = el('p', { className: 'hint', 'data-text': 'chart' });
      root.append(
        driveLine,
        quatTable,
        readTable,
        chart.element,
        note,
        el('p', { className: 'hint', text: t('gimbal.quat.dragHint') }),
      );
      return ({ quat: q, readBack, axes, samples, largestStep, path }, state) => {
        driveLine.textContent = t(state.drive === 'quat' ? 'gimbal.quat.driving' : 'gimbal.quat.idle', {
          span: SLERP_SPAN_DEGREES,
          closest: fmtDeg(path.closest),
        });
        setQuat(['', 'x', 'y', 'z', 'w'], [[t('gimbal.quat.q'), fmt(q.x), fmt(q.y), fmt(q.z), fmt(q.w)]]);
        const scipy =
          readBack.gimbalLock && isExtrinsic(state.order)
            ? ` ${t('gimbal.quat.scipy', { angle: GREEK[axes[0]] })}`
            : '';
        setRead(
          ['', ...AXES.map(angleName)],
          [[t('gimbal.quat.euler'), ...AXES.map((a) => fmtDeg(readBack.anglesDeg[a]))]],
          t(readBack.gimbalLock ? 'gimbal.quat.readBackLocked' : 'gimbal.quat.readBack') + scipy,
        );
        chart.update(samples, state.drive === 'quat' ? state.t : null);
        note.textContent = t('gimbal.chart.note', {
          euler: fmtDeg(largestStep.euler),
          quat: fmtDeg(largestStep.quaternion),
        });
      };
    },
    // drive, order and t directly; path, samples, largestStep from x, y, z; quat and readBack from all six.
    { reads: POSE_KEYS },
  );
}

/** The two 3D views' draw, from the model: the rig with the angles it shows, and the teapot the quaternion turns. */
export function sceneDraw(
  kit: GimbalKit,
): (scene: GimbalScene, model: GimbalKit['model'], state: GimbalKit['state']) => void {
  const { t } = kit;
  return (scene, model, state) =>
    scene.update({
      order: state.order,
      rings: model.rings,
      quat: model.quat,
      locked: model.status.state === 'locked',
      lostAxis: model.ringAxes.outer,
      blockedAxis: model.ringAxes.blocked,
      trace: model.trace,
      rigCaption: t(state.drive === 'quat' ? 'gimbal.view.rigCaptionQuat' : 'gimbal.view.rigCaption', {
        order: model.rigOrder,
      }),
      quatCaption: t('gimbal.view.quatCaption', { q: `q = ${fmtQuat(model.quat)}` }),
    });
}
