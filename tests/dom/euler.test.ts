// @vitest-environment happy-dom
/**
 * The Euler chapter mounted in a DOM, without a browser: the lecture's matrix to the digit, in data-state and in
 * the typeset formula; a typed angle moving it and the URL; ← / → stepping the pose; the checks of
 * e2e/euler.spec.ts that need no browser: the factors and readings, typed angles, the two orders, the step-through
 * and its replays (played at once on fake timers), the lecture example, a reload, malformed parameters and play=1.
 */
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { poseAfter } from '../../src/chapters/euler/model';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';
import { f4, SLIDE_EULER_QUERY, SLIDE_MATRIX } from '../helpers/lecture';
import { reloadQuery, urlParams } from '../helpers/chapter-url';
import { button, choose as chooseIn } from '../helpers/dom-controls';
import { fakePlayClock } from '../helpers/play-clock';

/** The slide's Rz(−45°) Ry(60°) Rx(45°), to the 4 decimals the page shows. */
const SLIDE = SLIDE_MATRIX;
const LECTURE = SLIDE_EULER_QUERY;

interface EulerState {
  matrix: number[];
  pose: number[];
  order: string;
  x: number;
  y: number;
  step: number;
}

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});
// The chapter's modules (three.js, KaTeX) load once here, with real timers: fake ones hold a dynamic import up.
beforeAll(async () => (await mountForTest('euler')).dispose(), 60_000);

/** With the fake clock: `ms` of frames played, then the data-state they left. */
async function playFor<T = EulerState>(m: TestMount, ms: number): Promise<T> {
  await vi.advanceTimersByTimeAsync(ms);
  return JSON.parse(m.root.dataset.state ?? 'null') as T;
}
const MAIN = '[data-formula="main"] .katex-html';
const COMPARE = '[data-formula="compare"] .katex-html';
const entries = (m: TestMount, formula: string, cls = 'm-entry') => texEntries(m.find(formula), cls);
/** The URL's chapter parameters after the last change, as the shell writes them. */
const url = (m: TestMount) => urlParams('euler', m.changes.at(-1) ?? {});
const choose = (m: TestMount, control: string, text: string) => chooseIn(m.root, control, text);
describe('euler in a DOM', () => {
  it('shows the lecture’s Rz(−45°) Ry(60°) Rx(45°) in data-state and in the formula, factor by factor', async () => {
    mounted = await mountForTest('euler', LECTURE);
    expect((await mounted.state<EulerState>()).matrix.map(f4)).toEqual(SLIDE);
    const formula = mounted.find('[data-formula="main"] .katex-html');
    // The three factors, then their product: the last nine entries are the slide's matrix.
    expect(texEntries(formula, 'm-entry').slice(-9)).toEqual(SLIDE);
  });

  it('follows a typed angle, key by key, into the matrix and the URL; a bad one keeps the last good value', async () => {
    mounted = await mountForTest('euler', LECTURE);
    await mounted.type('input.number-field[data-key="x"]', '30');
    expect((await mounted.state<EulerState>()).x).toBe(30);
    expect(mounted.changes.at(-1)).toMatchObject({ x: 30 });
    await mounted.type('input.number-field[data-key="y"]', 'abc');
    expect(mounted.find('[data-field="y"] .field-error').textContent).toBe('Type a number. Kept 60.00.');
  });

  it('steps the pose with ← / → (the step is its one source)', async () => {
    mounted = await mountForTest('euler', LECTURE);
    mounted.chapter.step(-1);
    const state = await mounted.state<EulerState>();
    expect(state.step).toBe(2);
    expect(state.pose.map(f4)).toEqual(poseAfter({ x: 45, y: 60, z: -45 }, 'xyz', 2).map(f4));
    expect(mounted.find('.step-status').textContent).toBe(
      mounted.text('euler.step.world', { n: 2, angle: '60.00°', axis: 'y' }),
    );
  });
  it('shows the slide’s matrix whole, Rz(−45°) then Ry(60°) as its first factors, and both readings of xyz', async () => {
    mounted = await mountForTest('euler', LECTURE);
    expect(entries(mounted, MAIN)).toEqual(SLIDE);
    // Rz(−45°) first on the left, then Ry(60°), then Rx(45°).
    const factors = entries(mounted, MAIN, 'f-entry');
    expect(factors.slice(0, 9)).toEqual([
      '0.7071',
      '0.7071',
      '0.0000',
      '-0.7071',
      '0.7071',
      '0.0000',
      '0.0000',
      '0.0000',
      '1.0000',
    ]);
    expect(factors.slice(9, 18)).toEqual([
      '0.5000',
      '0.0000',
      '0.8660',
      '0.0000',
      '1.0000',
      '0.0000',
      '-0.8660',
      '0.0000',
      '0.5000',
    ]);
    expect(mounted.find('[data-reading="fixed"]').textContent).toBe(
      mounted.text('euler.reading.fixed', { a: 'x', b: 'y', c: 'z' }),
    );
    expect(mounted.find('[data-reading="body"]').textContent).toBe(
      mounted.text('euler.reading.body', { a: 'Z', b: 'Y′', c: 'X″' }),
    );
  });

  it('a changed angle is in the URL, and a reload (a mount from that URL) keeps it and its matrix', async () => {
    mounted = await mountForTest('euler', LECTURE);
    await mounted.type('input.number-field[data-key="x"]', '46');
    expect((await mounted.state<EulerState>()).x).toBe(46);
    const after = entries(mounted, MAIN);
    expect(after).not.toEqual(SLIDE);
    expect((await url(mounted)).get('x')).toBe('46');
    const query = await reloadQuery('euler', mounted.changes.at(-1)!);
    mounted.dispose();
    mounted = await mountForTest('euler', query);
    expect((await mounted.state<EulerState>()).x).toBe(46);
    expect(entries(mounted, MAIN)).toEqual(after);
  });

  it('a bad typed angle gets a message and the last good value stays; a good one, typed key by key, applies', async () => {
    mounted = await mountForTest('euler', LECTURE);
    const m = mounted;
    const kept = (value: string) => m.text('field.keptValue', { value });
    const error = () => m.find('[data-field="y"] .field-error').textContent;
    const field = 'input.number-field[data-key="y"]';
    await m.type(field, 'abc');
    expect(error()).toBe(`${m.text('field.invalidNumber')} ${kept('60.00')}`);
    await m.type(field, '500');
    expect(error()).toBe(`${m.text('field.outOfRange', { min: -180, max: 180 })} ${kept('60.00')}`);
    // ("5" and "50" on the way to "500" were good and applied: the state is back in the next frame.)
    expect((await m.state<EulerState>()).y).toBe(60);
    expect(entries(m, MAIN)).toEqual(SLIDE);
    // The lecture's own minus sign, and the digits all arrive (typing used to turn "45" into "4.00").
    const x = m.find<HTMLInputElement>('input.number-field[data-key="x"]');
    await m.type(x, '−45');
    x.blur();
    expect(x.value).toBe('-45.00');
    expect((await m.state<EulerState>()).x).toBe(-45);
    await m.type(field, '30');
    expect(error()).toBe('');
    expect((await m.state<EulerState>()).y).toBe(30);
    // An exact form applies; π is for radians, and this field says it is in degrees.
    await m.type(field, '135/2');
    expect((await m.state<EulerState>()).y).toBe(67.5);
    expect(m.find<HTMLInputElement>(field).value).toBe('67.50');
    await m.type(field, 'π/4');
    expect(error()).toBe(`${m.text('field.piDegrees')} ${kept('67.50')}`);
    expect((await m.state<EulerState>()).y).toBe(67.5);
  });

  it('the order matters: the second teapot’s yxz has another matrix, and its ZYX has the slide’s', async () => {
    mounted = await mountForTest('euler', LECTURE);
    expect(entries(mounted, COMPARE)).not.toEqual(SLIDE);
    expect(mounted.find('.compare-note').textContent).toBe(mounted.text('euler.compare.differs'));
    // ZYX is the same matrix as xyz, read about the body axes.
    await choose(mounted, 'euler-compare', 'ZYX');
    expect(entries(mounted, COMPARE)).toEqual(SLIDE);
    expect(mounted.find('.compare-note').textContent).toBe(mounted.text('euler.compare.same'));
    expect((await url(mounted)).get('compare')).toBe('ZYX');
  });

  it('changing the order changes the matrix; reading it the other way replays the turns to the same matrix', async () => {
    fakePlayClock();
    mounted = await mountForTest('euler', LECTURE);
    await choose(mounted, 'euler-order', 'XYZ');
    expect((await url(mounted)).get('order')).toBe('XYZ');
    expect(entries(mounted, MAIN)).not.toEqual(SLIDE);
    await choose(mounted, 'euler-order', 'xyz');
    button(mounted.root, 'twin', 'Read it the other way (ZYX)').click();
    const replaying = await playFor(mounted, 16);
    expect(replaying.order).toBe('ZYX');
    expect(replaying.step).toBeLessThan(3);
    // It replays the three turns about the body axes; they end at the same matrix.
    expect((await playFor(mounted, 3000)).step).toBe(3);
    expect(entries(mounted, MAIN)).toEqual(SLIDE);
  });

  it('steps through the rotations one at a time; a reload keeps the step', async () => {
    fakePlayClock();
    mounted = await mountForTest('euler', LECTURE);
    let m = mounted;
    const status = () => m.find('.step-status').textContent;
    const world = (n: number, angle: string, axis: string) => m.text('euler.step.world', { n, angle, axis });
    button(m.root, 'reset', 'Start over').click();
    await playFor(m, 16);
    expect(status()).toBe(m.text('euler.step.none'));
    expect((await url(m)).get('step')).toBe('0');
    button(m.root, 'next', 'Next step').click();
    expect((await playFor(m, 1000)).step).toBe(1);
    expect(status()).toBe(world(1, '45.00°', 'x'));
    button(m.root, 'next', 'Next step').click();
    expect((await playFor(m, 1000)).step).toBe(2);
    expect(status()).toBe(world(2, '60.00°', 'y'));
    expect((await url(m)).get('step')).toBe('2');
    const query = await reloadQuery('euler', m.changes.at(-1)!);
    m.dispose();
    mounted = m = await mountForTest('euler', query);
    await playFor(m, 16);
    expect(status()).toBe(world(2, '60.00°', 'y'));
    button(m.root, 'prev', 'Previous step').click();
    await playFor(m, 16);
    expect(status()).toBe(world(1, '45.00°', 'x'));
  });

  it('"Lecture example" is one click away', async () => {
    mounted = await mountForTest('euler', '');
    expect(entries(mounted, MAIN)).not.toEqual(SLIDE);
    button(mounted.root, 'lecture', 'Lecture example').click();
    await mounted.frame();
    expect(entries(mounted, MAIN)).toEqual(SLIDE);
    expect((await url(mounted)).get('z')).toBe('-45');
  });

  it('play=1 replays the three rotations on load and then stops: no more frames are asked for', async () => {
    fakePlayClock();
    mounted = await mountForTest('euler', LECTURE, { play: true });
    expect((await playFor(mounted, 16)).step).toBeLessThan(3);
    const done = await playFor<EulerState & { playing: boolean }>(mounted, 5000);
    expect(done).toMatchObject({ step: 3, playing: false });
    expect(mounted.find('.step-status').textContent).toBe(
      mounted.text('euler.step.world', { n: 3, angle: '-45.00°', axis: 'z' }),
    );
    await playFor(mounted, 500);
    const asked = vi.spyOn(window, 'requestAnimationFrame');
    await vi.advanceTimersByTimeAsync(1500);
    expect(asked).not.toHaveBeenCalled();
    asked.mockRestore();
  });
  it('embedded with view=, the switch names the orders and follows them; the full page marks the view a link names', async () => {
    mounted = await mountForTest('euler', 'view=compare', { embed: true });
    const m = mounted;
    const labels = () => [...m.root.querySelectorAll('.view-switch label')].map((l) => l.textContent);
    expect(labels()).toEqual([m.text('euler.view.both'), 'xyz', 'yxz']);
    await choose(m, 'euler-order', 'XYZ');
    expect(labels()).toEqual([m.text('euler.view.both'), 'XYZ', 'yxz']);
    await choose(m, 'euler-view', m.text('euler.view.both'));
    expect((await url(m)).has('view')).toBe(false);
    await choose(m, 'euler-view', 'yxz');
    expect((await url(m)).get('view')).toBe('compare');
    // "Open the full chapter" keeps the view (tests/dom/shell.test.ts): the full page shows both, the named one marked.
    mounted = await mountForTest('euler', 'view=compare');
    m.dispose();
    expect(mounted.find('.viewport-view[data-view="main"]').closest('[hidden]')).toBeNull();
    expect(mounted.find('.viewport-view[data-view="compare"]').classList).toContain('view-named');
  });
});
