// @vitest-environment happy-dom
/**
 * The gimbal chapter mounted in a DOM, without a browser: the lecture's numbers in and out of lock, in every order,
 * in Korean and embedded; its animations (drive into lock, the turns, the slerp, play=1) played in fake time, and
 * how a student's input stops them. What needs the browser (the rig's labels as drawn, the slider's keys, dragging
 * the quaternion view, the embed's layout) stays in e2e/gimbal.spec.ts.
 */
import { describe, expect, it } from 'vitest';
import { oneMountAtATime, stateNow, type TestMount } from './mount';
import { texEntries } from './tex';
import { urlParams } from '../helpers/chapter-url';
import { countAnimationFrames, fakePlayClock, frames, passInBackground } from '../helpers/play-clock';

const LOCK = 'order=XYZ&x=30&y=90&z=20';
// The lecture's R at β = 90° with α + γ = 50°: [[0, 0, 1], [sin 50°, cos 50°, 0], [−cos 50°, sin 50°, 0]].
const COLLAPSED_50 = ['0.0000', '0.0000', '1.0000', '0.7660', '0.6428', '0.0000', '-0.6428', '0.7660', '0.0000'];
// The same with α + γ = 80°.
const COLLAPSED_80 = ['0.0000', '0.0000', '1.0000', '0.9848', '0.1736', '0.0000', '-0.1736', '0.9848', '0.0000'];
const BADGE = '.gimbal-badge';
const COLLAPSED = '[data-formula="collapsed"]';
const MATRIX = '[data-formula="matrix"]';

interface GimbalState {
  order: string;
  x: number;
  y: number;
  z: number;
  t: number;
  drive: string;
  view: string;
  lock: string;
  playing: boolean;
}

const mount = oneMountAtATime('gimbal');
const state = (m: TestMount) => stateNow<GimbalState>(m);
const entries = (m: TestMount, formula: string) => texEntries(m.find(`${formula} .katex-html`), 'm-entry');
const texts = (m: TestMount, selector: string) => [...m.root.querySelectorAll(selector)].map((e) => e.textContent);
/** The button whose text is `name` (as getByRole('button', { name }) finds it). */
function button(m: TestMount, name: string): HTMLButtonElement {
  const found = [...m.root.querySelectorAll('button')].find((b) => b.textContent === name);
  if (!found) throw new Error(`no button “${name}”: ${texts(m, 'button').join(' | ')}`);
  return found;
}
/** Moves a slider (named by its label) to `value`, as dragging it does: one input event. */
function moveSlider(m: TestMount, label: string, value: number): void {
  const range = m.find<HTMLInputElement>(`input[type="range"][aria-label="${label}"]`);
  range.value = String(value);
  range.dispatchEvent(new Event('input', { bubbles: true }));
}
/** Picks a choice of a segmented control by its label, as clicking the label does. */
function choose(m: TestMount, control: string, label: string): void {
  const segment = [...m.root.querySelectorAll(`[data-control="${control}"] label`)].find(
    (l) => l.textContent === label,
  );
  if (!segment) throw new Error(`no choice “${label}” in ${control}`);
  segment.querySelector('input')!.click();
}
/** The hash's parameters as the shell would write them after the last change. */
const hash = (m: TestMount) => urlParams('gimbal', m.changes.at(-1) ?? {});

describe('gimbal in a DOM: the lecture’s case in lock', () => {
  it('shows the lock badge and the collapsed matrix with sin 50° and cos 50°, the jump table and the blocked axis', async () => {
    const m = await mount(LOCK);
    const badge = m.find(BADGE);
    expect(badge.hidden).toBe(false);
    expect(badge.textContent).toBe('Gimbal lock');
    expect(entries(m, COLLAPSED)).toEqual(COLLAPSED_50);
    // The full product gives the same numbers, after the lecture's R = Rx(α) Ry(β) Rz(γ) = Rx(30.00°) Ry(90.00°) Rz(20.00°).
    expect(entries(m, MATRIX)).toEqual(COLLAPSED_50);
    expect(m.find(`${MATRIX} .katex-mathml annotation`).textContent).toContain(
      'R &= R_x(\\alpha)\\,R_y(\\beta)\\,R_z(\\gamma) \\\\ &= R_x(30.00^\\circ)\\,R_y(90.00^\\circ)\\,R_z(20.00^\\circ)',
    );
    expect(m.find('.gimbal-collapsed-value').textContent).toBe(
      'α + γ = 30.00° + 20.00° = 50.00°; sin(α + γ) = sin(50.00°) = 0.7660; cos(α + γ) = cos(50.00°) = 0.6428',
    );
    // Symbolically, the lecture's last line: sin(α+γ) and cos(α+γ) entries.
    expect(m.find(`${COLLAPSED} .katex-mathml`).textContent).toContain('sin');
    expect(m.find('[data-text="lock"]').textContent).toBe(
      m.text('gimbal.lock.text', { outer: 'x', inner: 'z', a: 'α', c: 'γ', combo: 'α + γ', value: '50.00°' }),
    );
    expect(m.find('[data-text="lock"]').textContent).toContain('α + γ = 50.00°');
    // The turn no ring can make: 1° about the blocked axis needs a 90° jump of α and γ.
    const rows = [...m.root.querySelectorAll('[data-table="jump"] tbody tr')].map((row) =>
      [...row.querySelectorAll('th, td')].map((cell) => cell.textContent),
    );
    expect(rows).toEqual([
      ['α (x)', '30.00°', '-60.00°', '-90.00°'],
      ['β (y)', '90.00°', '89.00°', '-1.00°'],
      ['γ (z)', '20.00°', '110.00°', '+90.00°'],
    ]);
    expect(m.find('[data-text="blocked"]').textContent).toBe(
      m.text('gimbal.blocked', { axis: '(0.0000, -0.5000, 0.8660)', probe: '1°', least: '90.00°' }),
    );
    expect(await m.state<GimbalState>()).toMatchObject({ lock: 'locked', playing: false });
  });

  it('moving β away from 90° removes the badge: near lock at 89°, free at 60°', async () => {
    const m = await mount(LOCK);
    // (The slider's ← key, which the browser turns into this input event, is e2e's.)
    moveSlider(m, 'β, about y', 89);
    await m.frame();
    expect(m.find<HTMLInputElement>('input.number-field[data-key="y"]').value).toBe('89.00');
    const badge = m.find(BADGE);
    expect(badge.textContent).toBe(m.text('gimbal.badge.near', { angle: 'β', off: '1.00°', target: '90°' }));
    expect(badge.dataset.lock).toBe('near');
    expect(m.find(COLLAPSED).hidden).toBe(true);
    expect((await hash(m)).get('y')).toBe('89');

    await m.type('input.number-field[data-key="y"]', '60');
    expect(badge.hidden).toBe(true);
    expect(m.find('[data-status="lock"]').textContent).toBe(
      m.text('gimbal.status.free', { angle: 'β', off: '30.00°' }),
    );
    expect(m.find('[data-text="collapsedHint"]').textContent).toBe(
      m.text('gimbal.collapsed.waiting', { angle: 'β', comboPlus: 'α + γ', comboMinus: 'α − γ' }),
    );
    expect((await m.state<GimbalState>()).lock).toBe('free');
    expect((await hash(m)).get('y')).toBe('60');
  });

  it('a bad typed angle or t keeps the last good one, with a message', async () => {
    const m = await mount(LOCK);
    await m.type('input.number-field[data-key="x"]', 'ninety');
    expect(m.find('[data-field="x"] .field-error').textContent).toBe(
      `${m.text('field.invalidNumber')} ${m.text('field.keptValue', { value: '30.00' })}`,
    );
    await m.type('input.number-field[data-key="t"]', '2');
    expect(m.find('[data-field="t"] .field-error').textContent).toBe(
      `${m.text('field.outOfRange', { min: 0, max: 1 })} ${m.text('field.keptValue', { value: '0.0000' })}`,
    );
    expect(await m.state<GimbalState>()).toMatchObject({ x: 30, t: 0, drive: 'euler' });
    expect(entries(m, MATRIX)).toEqual(COLLAPSED_50);
  });

  it('the quaternion view’s legend says what its red rings and teal line are, for the order’s axes; “Turn α” keeps the lock', async () => {
    const m = await mount(LOCK);
    await m.state();
    const legend = '[data-view="quat"] [data-text="legend"]';
    expect(m.find(`${legend} .gimbal-key-lock`).textContent).toBe(
      m.text('gimbal.scene.legendLock', { inner: 'Z', outer: 'x' }),
    );
    expect(m.find(`${legend} .gimbal-key-trace`).textContent).toBe(m.text('gimbal.scene.legendTrace', { inner: 'Z' }));
    // "Turn α by +30°" keeps the lock while the outer ring turns (the shared line's label, drawn by WebGL, is e2e's).
    fakePlayClock();
    button(m, 'Turn α by +30°').click();
    await passInBackground(1000);
    expect(state(m)).toMatchObject({ x: 60, lock: 'locked', playing: false });
    // In YXZ the outermost ring turns about y and the innermost about z: the legend follows.
    choose(m, 'gimbal-order', 'YXZ');
    await frames();
    expect(m.find(`${legend} .gimbal-key-lock`).textContent).toBe(
      m.text('gimbal.scene.legendLock', { inner: 'Z', outer: 'y' }),
    );
  });
});

describe('gimbal in a DOM: the animations, in fake time', () => {
  it('“Drive into lock” turns β to 90°; then turning α or turning γ gives the same matrix', async () => {
    fakePlayClock();
    let m = await mount('x=30&y=60&z=20');
    await frames();
    expect(m.find(BADGE).hidden).toBe(true);
    // 30° at 50°/s: 0.6 s.
    button(m, 'Drive into lock (β → 90°)').click();
    await passInBackground(300);
    expect(state(m).playing).toBe(true);
    await passInBackground(1000);
    expect(state(m).y).toBe(90);
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    expect(entries(m, COLLAPSED)).toEqual(COLLAPSED_50);
    expect((await hash(m)).get('y')).toBe('90');
    expect(button(m, 'Drive into lock (β → 90°)').disabled).toBe(true);
    expect(state(m).playing).toBe(false);

    button(m, 'Turn α by +30°').click();
    await passInBackground(1500);
    expect(state(m)).toMatchObject({ x: 60, playing: false });
    expect(entries(m, COLLAPSED)).toEqual(COLLAPSED_80);
    const viaAlpha = entries(m, MATRIX);

    m = await mount(LOCK);
    await frames();
    button(m, 'Turn γ by +30°').click();
    await passInBackground(1500);
    expect(state(m)).toMatchObject({ z: 50, playing: false });
    expect(entries(m, MATRIX)).toEqual(viaAlpha);
    expect(m.find('.gimbal-collapsed-value').textContent).toContain('sin(α + γ) = sin(80.00°) = 0.9848');
  });

  it('a playing drive shows Stop; Stop leaves β where it is, and a slider moved while the slerp plays stops it', async () => {
    fakePlayClock();
    const m = await mount('x=30&y=-90&z=20');
    await frames();
    // 180° at 50°/s: 3.6 s, time enough to stop it part way.
    const drive = button(m, 'Drive into lock (β → 90°)');
    drive.click();
    await passInBackground(1000);
    expect(drive.textContent).toBe('Stop');
    expect(state(m).playing).toBe(true);
    expect(state(m).y).toBeGreaterThan(-80);
    drive.click();
    await frames();
    expect(state(m).playing).toBe(false);
    expect(drive.textContent).toBe('Drive into lock (β → 90°)');
    expect(drive.disabled).toBe(false);
    const stopped = state(m).y;
    expect(stopped).toBeLessThan(90);
    await frames(300);
    expect(state(m).y).toBe(stopped);
    expect((await hash(m)).get('y')).toBe(String(stopped));

    // The slerp plays with the quaternion driving; a student's slider hands the rig back to the Euler angles.
    const slerp = button(m, 'Slerp through this pose');
    slerp.click();
    await passInBackground(500);
    expect(state(m).playing).toBe(true);
    expect(state(m).drive).toBe('quat');
    expect(slerp.textContent).toBe('Stop');
    // (The slider's → key, which the browser turns into this input event, is e2e's.)
    moveSlider(m, 'α, about x', 31);
    await frames();
    expect(state(m)).toMatchObject({ playing: false, drive: 'euler', x: 31 });
    expect(slerp.textContent).toBe('Slerp through this pose');
    const t = state(m).t;
    expect(t).toBeGreaterThan(0);
    expect(t).toBeLessThan(1);
    await frames(300);
    expect(state(m).t).toBe(t);
  });

  it('the quaternion slerps smoothly through the lock while the Euler angles read back jump; played, it ends at t = 1', async () => {
    const m = await mount(`${LOCK}&drive=quat&t=0.49`);
    const readBack = () => texts(m, '[data-table="readback"] tbody td');
    expect(readBack()).toEqual(['120.00°', '89.10°', '-70.00°']);
    expect(m.find(BADGE).dataset.lock).toBe('near');
    const caption = '.viewport-view[data-view="rig"] .view-caption';
    expect(m.find(caption).textContent).toBe('XYZ · read back from q');
    await m.type('input.number-field[data-key="t"]', '0.5');
    expect(readBack()).toEqual(['50.00°', '90.00°', '0.00°']);
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    await m.type('input.number-field[data-key="t"]', '0.51');
    expect(readBack()).toEqual(['-60.00°', '89.10°', '110.00°']);
    // The chart's samples: the quaternion's step is constant, the outer Euler angles' is not.
    expect(m.find('[data-text="chart"]').textContent).toBe(
      m.text('gimbal.chart.note', { quat: '0.50°', euler: '110.00°' }),
    );
    expect((await hash(m)).get('t')).toBe('0.51');

    // Played from there, it ends at t = 1 with the quaternion driving: 4 s × 0.49.
    await m.state();
    fakePlayClock();
    button(m, 'Slerp through this pose').click();
    await passInBackground(1000);
    expect(state(m).playing).toBe(true);
    await passInBackground(1500);
    expect(state(m)).toMatchObject({ t: 1, drive: 'quat', playing: false });
    expect(readBack()).toEqual(['-60.00°', '45.00°', '110.00°']);
    m.find('button[data-action="euler"]').click();
    await frames();
    expect(m.find('button[data-action="euler"]').textContent).toBe('Back to the Euler angles');
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    expect(m.find(caption).textContent).toBe('XYZ · Euler angles');
    expect((await hash(m)).get('drive')).toBe(null);
  });

  it('play=1 drives into lock and stops; then no frames', async () => {
    fakePlayClock();
    const m = await mount('x=30&y=80&z=20', { play: true });
    await frames();
    expect(state(m).playing).toBe(true);
    // The count sees the animation's frames, so that its 0 below means none.
    expect(await countAnimationFrames(50)).toBeGreaterThan(0);
    // 10° at 50°/s: 0.2 s.
    await passInBackground(500);
    expect(state(m)).toMatchObject({ y: 90, playing: false });
    await frames(300);
    expect(await countAnimationFrames(1500)).toBe(0);
  });
});

describe('gimbal in a DOM: the other lock, the other orders', () => {
  it('at β = −90° the difference survives, and the inner ring’s button turns the other way', async () => {
    const m = await mount('order=XYZ&x=30&y=-90&z=20');
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    expect(m.find('.gimbal-collapsed-value').textContent).toBe(
      'α − γ = 30.00° − 20.00° = 10.00°; sin(α − γ) = sin(10.00°) = 0.1736; cos(α − γ) = cos(10.00°) = 0.9848',
    );
    expect(entries(m, COLLAPSED)).toEqual([
      '0.0000',
      '0.0000',
      '-1.0000',
      '-0.1736',
      '0.9848',
      '0.0000',
      '0.9848',
      '0.1736',
      '0.0000',
    ]);
    await m.state();
    fakePlayClock();
    button(m, 'Turn γ by -30°').click();
    await passInBackground(1500);
    expect(state(m)).toMatchObject({ z: -10, playing: false });
    // α − γ went up by 30°, as turning α by +30° would have done.
    expect(m.find('.gimbal-collapsed-value').textContent).toContain('α − γ = 30.00° − (-10.00°) = 40.00°');
  });

  it('every order: in YXZ the angle about x locks and β − γ survives; xyz is built as ZYX', async () => {
    let m = await mount('order=YXZ&x=90&y=70&z=20');
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    expect(m.find('[data-ring="0"]').textContent).toBe(
      m.text('gimbal.ring.0', { axis: 'y', angle: 'β', value: '70.00°' }),
    );
    expect(m.find('[data-ring="1"]').textContent).toBe(
      m.text('gimbal.ring.1', { axis: 'x', angle: 'α', value: '90.00°' }),
    );
    expect(m.find('.gimbal-collapsed-value').textContent).toContain(
      'β − γ = 70.00° − 20.00° = 50.00°; sin(β − γ) = sin(50.00°) = 0.7660',
    );
    expect(button(m, 'Drive into lock (α → 90°)').disabled).toBe(true);
    // y = 90 locks XYZ but not YXZ.
    choose(m, 'gimbal-order', 'XYZ');
    await m.frame();
    expect(m.find(BADGE).hidden).toBe(true);
    expect((await hash(m)).get('order')).toBe(null);
    choose(m, 'gimbal-order', 'xyz');
    await m.frame();
    expect(m.find('[data-ring="0"]').textContent).toBe(
      m.text('gimbal.ring.0', { axis: 'z', angle: 'γ', value: '20.00°' }),
    );
    expect(m.find('[data-note="extrinsic"]').textContent).toBe(
      m.text('gimbal.extrinsic', { order: 'xyz', twin: 'ZYX', product: 'Rz·Ry·Rx' }),
    );
    expect((await hash(m)).get('order')).toBe('xyz');

    // In lock, a lowercase order's read-back says where SciPy's rule differs.
    m = await mount('order=xyz&x=10&y=-90&z=40');
    expect(m.find(BADGE).textContent).toBe('Gimbal lock');
    expect(m.find('[data-table="readback"] caption').textContent).toBe(
      `${m.text('gimbal.quat.readBackLocked')} ${m.text('gimbal.quat.scipy', { angle: 'γ' })}`,
    );
    expect(texts(m, '[data-table="readback"] tbody td')).toEqual(['0.00°', '-90.00°', '50.00°']);
  });

  it('Korean: the badge, the headings and the same numbers', async () => {
    const m = await mount(LOCK, { lang: 'ko' });
    expect(m.find(BADGE).textContent).toBe('짐벌 락');
    const headings = texts(m, 'h2');
    expect(headings).toContain('락에서 단순해진 행렬');
    expect(headings).toContain('자유도 하나가 사라지는 이유');
    expect(button(m, '락으로 보내기 (β → 90°)').disabled).toBe(true);
    expect(entries(m, COLLAPSED)).toEqual(COLLAPSED_50);
    expect(m.find('.gimbal-collapsed-value').textContent).toContain('sin(α + γ) = sin(50.00°) = 0.7660');
    const lock = m.find('[data-text="lock"]').textContent;
    expect(lock).toBe(
      m.text('gimbal.lock.text', { outer: 'x', inner: 'z', a: 'α', c: 'γ', combo: 'α + γ', value: '50.00°' }),
    );
    expect(lock).toContain('α + γ = 50.00°');
  });
});

describe('gimbal in a DOM: embedded', () => {
  it('view=rig: the rig alone with its badge', async () => {
    const m = await mount(`${LOCK}&view=rig`, { embed: true });
    expect(m.find('.viewport-view[data-view="quat"]').hidden).toBe(true);
    expect(m.find('.viewport-view[data-view="rig"]').hidden).toBe(false);
    expect(m.root.dataset.view).toBe('rig');
    expect(m.root.classList.contains('chapter-gimbal')).toBe(true);
    expect(m.find(BADGE).hidden).toBe(false);
  });

  it('the view switch: the quaternion view alone, then both', async () => {
    const m = await mount('view=quat', { embed: true });
    expect(m.find('.viewport-view[data-view="rig"]').hidden).toBe(true);
    expect(m.find('.viewport-view[data-view="quat"]').hidden).toBe(false);
    choose(m, 'gimbal-view', 'Both');
    await m.frame();
    expect(m.find('.viewport-view[data-view="rig"]').hidden).toBe(false);
    expect(m.find('.viewport-view[data-view="quat"]').hidden).toBe(false);
    expect(m.root.dataset.view).toBe('both');
    expect((await hash(m)).has('view')).toBe(false);
    expect((await m.state<GimbalState>()).view).toBe('both');
  });
});
