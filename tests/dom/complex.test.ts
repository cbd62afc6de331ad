// @vitest-environment happy-dom
/**
 * The complex chapter mounted in a DOM, without a browser (moved here from e2e/complex.spec.ts): the numbers it
 * shows after its fields, toggles, examples and Play, its messages, and the URL. Dragging p and q with the mouse
 * (through the figure's layout on the screen) stays in the e2e spec.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { f4 } from '../helpers/lecture';
import { hiddenByAttribute, labelled } from '../helpers/dom-controls';
import { fakePlayClock, frames, passInBackground } from '../helpers/play-clock';
import { mountedUrl } from '../helpers/mounted-url';
import { mountForTest, type MountOptionsForTest, type TestMount } from './mount';
import { texEntries } from './tex';

interface ComplexState {
  p: number[];
  angle: number;
  r: number | null;
  t: number;
  q: number[];
  pq: number[];
  matrixResult: number[];
  length: number;
  extent: number;
  ratio: number | null;
  bridgeTurned: number[];
  playing: boolean;
}

let mounted: TestMount | null = null;
let opened = '';
afterEach(() => {
  vi.useRealTimers();
  mounted?.dispose();
  mounted = null;
});

async function open(query: string, options: MountOptionsForTest = {}): Promise<TestMount> {
  opened = query;
  mounted = await mountForTest('complex', query, options);
  await mounted.frame();
  return mounted;
}

/** The URL's chapter parameters by now, as the shell writes them. */
const url = (m: TestMount) => mountedUrl('complex', opened, m.changes);
const readout = (m: TestMount, name: string) => m.find(`[data-readout="${name}"]`);
const fieldError = (m: TestMount, key: string) => m.find(`.slider-field[data-field="${key}"] .field-error`).textContent;
const field = (key: string) => `input.number-field[data-key="${key}"]`;
const entries = (m: TestMount, cls = 'm-entry') => texEntries(m.find('[data-formula="matrix"] .katex-html'), cls);
const count = (m: TestMount, selector: string) => m.root.querySelectorAll(selector).length;
const points = (m: TestMount, selector: string) => m.find(selector).getAttribute('points');

/** pq as the product formula writes it: its real part, and its imaginary part with the sign written before it. */
function productParts(m: TestMount): string[] {
  const formula = m.find('[data-formula="product"] .katex-html');
  const re = formula.querySelector('.pq-re')!.textContent.replace('\u2212', '-');
  const im = formula.querySelector('.pq-im')!;
  const negative = im.classList.contains('neg');
  return [re, `${negative ? '-' : ''}${im.textContent}`];
}

/** The button reading `label` (as the browser test found it by its name). */
function button(m: TestMount, label: string): HTMLButtonElement {
  const found = [...m.root.querySelectorAll<HTMLButtonElement>('button')].find((b) => b.textContent === label);
  if (!found) throw new Error(`no button reads “${label}”`);
  return found;
}

describe('complex in a DOM', () => {
  it('opens on p = 2 + i and θ = 45°: pq equals the matrix result to the digit, in the plane, both formulas and the bridge', async () => {
    const m = await open('');
    const pq = [f4(Math.SQRT1_2), f4(3 * Math.SQRT1_2)];
    expect(readout(m, 'pq').textContent).toBe(`pq = ${pq[0]} + ${pq[1]}i`);
    expect(readout(m, 'q').textContent).toBe('q = 0.7071 + 0.7071i');
    expect(productParts(m)).toEqual(pq);
    expect(entries(m, 'mv-entry')).toEqual(pq);
    // The rotation matrix of 45°, entry by entry, and (x, y) it multiplies.
    expect(entries(m)).toEqual(['0.7071', '-0.7071', '0.7071', '0.7071']);
    expect(entries(m, 'p-entry')).toEqual(['2.0000', '1.0000']);
    const now = await m.state<ComplexState>();
    expect(now.pq).toEqual(now.matrixResult);
    expect(now.pq).toEqual(pq.map(Number));
    // The plane draws pq where the numbers say.
    expect(m.find('.dot-pq').getAttribute('data-x')).toBe(pq[0]);
    expect(m.find('.dot-pq').getAttribute('data-y')).toBe(pq[1]);
    // Same triangles, same angle at 0 and same ratio.
    expect(readout(m, 'angle').textContent).toBe(m.text('complex.triangles.angle', { one: '45.00°', two: '45.00°' }));
    expect(readout(m, 'ratio').textContent).toContain(
      m.text('complex.triangles.ratio', { ratio: '1.0000', length: '1.0000' }),
    );
    // The bridge: 45° about z is (0, 0, sin 22.5°, cos 22.5°), and it takes (2, 1, 0) to (x′, y′, 0).
    expect(
      [...m.root.querySelectorAll('[data-formula="bridge"] .katex-html .b-entry')].map((e) => e.textContent),
    ).toEqual(['0.0000', '0.0000', '0.3827', '0.9239', ...pq, '0.0000']);
    const link = [...m.root.querySelectorAll('a')].find((a) => a.textContent === m.text('complex.bridge.link'));
    expect(link?.getAttribute('href')).toBe('#/rotation?axis=0,0,1&angle=45&p=2,1,0&lang=en');
    expect(count(m, '.katex-error')).toBe(0);
  });

  it('typing p and θ moves pq, the formulas and the URL; text, empty, NaN and out-of-range values get a message and keep the last good state', async () => {
    const m = await open('');
    await m.type(field('px'), '1');
    await m.type(field('py'), '0');
    await m.type(field('angle'), '90');
    // (1 + 0i)(cos 90° + sin 90° i) = i.
    expect(readout(m, 'pq').textContent).toBe('pq = 0.0000 + 1.0000i');
    expect(productParts(m)).toEqual(['0.0000', '1.0000']);
    expect(entries(m, 'mv-entry')).toEqual(['0.0000', '1.0000']);
    let now = await url(m);
    expect([now.get('p'), now.get('angle')]).toEqual(['1,0', '90']);

    // 3 − 4i turned by −120°: the imaginary part comes out negative, and both ways still agree.
    await m.type(field('px'), '3');
    await m.type(field('py'), '-4');
    await m.type(field('angle'), '\u2212120');
    const c = Math.cos((-120 * Math.PI) / 180),
      s = Math.sin((-120 * Math.PI) / 180);
    const expected = [f4(3 * c + 4 * s), f4(3 * s - 4 * c)];
    expect(Number(expected[1])).toBeLessThan(0);
    expect(readout(m, 'pq').textContent).toBe(`pq = ${expected[0]} - ${expected[1]!.slice(1)}i`);
    expect(productParts(m)).toEqual(expected);
    expect(entries(m, 'mv-entry')).toEqual(expected);
    now = await url(m);
    expect([now.get('p'), now.get('angle')]).toEqual(['3,-4', '-120']);
    // A negative angle is written in parentheses: cos(−120°), not cos −120°; and half of it in the bridge.
    const tex = (name: string) => m.find(`[data-formula="${name}"] annotation`).textContent;
    expect(tex('product')).toContain('(\\cos (-120.00^\\circ) + \\sin (-120.00^\\circ)\\, i)');
    expect(tex('bridge')).toContain('\\sin (-60.00^\\circ),\\ \\cos (-60.00^\\circ)');

    const kept = (value: string) => m.text('field.keptValue', { value });
    for (const [typed, message] of [
      ['abc', `${m.text('field.invalidNumber')} ${kept('3.0000')}`],
      ['', `${m.text('field.invalidNumber')} ${kept('3.0000')}`],
      ['NaN', `${m.text('field.invalidNumber')} ${kept('3.0000')}`],
      ['12', `${m.text('field.outOfRange', { min: -10, max: 10 })} ${kept('3.0000')}`],
    ]) {
      await m.type(field('px'), typed!);
      expect(fieldError(m, 'px'), `x = "${typed}"`).toBe(message);
      // ("1" on the way to "12" was good and applied: the state is back in the next frame.)
      expect((await m.state<ComplexState>()).p, `x = "${typed}"`).toEqual([3, -4]);
    }
    await m.type(field('angle'), '1000');
    expect(fieldError(m, 'angle')).toBe(`${m.text('field.outOfRange', { min: -720, max: 720 })} ${kept('-120.00')}`);
    // While typed, "100" was a good angle and applied; the refused "1000" goes back to -120 in the next frame's state.
    const held = await m.state<ComplexState>();
    expect(held.angle).toBe(-120);
    expect(held.pq).toEqual(expected.map(Number));
    // The URL catches up with the kept state.
    now = await url(m);
    expect([now.get('p'), now.get('angle')]).toEqual(['3,-4', '-120']);
    // A good value clears the message.
    await m.type(field('px'), '2.5');
    expect(fieldError(m, 'px')).toBe('');
    expect((await m.state<ComplexState>()).p).toEqual([2.5, -4]);
  });

  it('the construction: its slider carries (0, 1, q) onto (0, p, pq), and Play animates it to the end', async () => {
    const m = await open('');
    expect(count(m, '.tri-between')).toBe(0);
    await m.type(field('t'), '0');
    // At 0 the moving triangle sits on (0, 1, q).
    expect(count(m, '.tri-between')).toBe(1);
    expect(points(m, '.tri-between')).toBe(points(m, '.tri-start'));
    expect((await url(m)).get('t')).toBe('0');
    await m.type(field('t'), '0.5');
    expect((await url(m)).get('t')).toBe('0.5');
    const halfway = points(m, '.tri-between');
    expect(halfway).not.toBe(points(m, '.tri-start'));
    expect(halfway).not.toBe(points(m, '.tri-end'));

    // From 0 it plays for the whole 3 s.
    await m.type(field('t'), '0');
    expect((await m.state<ComplexState>()).t).toBe(0);
    fakePlayClock();
    const state = () => JSON.parse(m.root.dataset.state!) as ComplexState;
    const play = button(m, m.text('complex.construct.play'));
    play.click();
    await frames();
    expect(state().playing).toBe(true);
    expect(play.textContent).toBe(m.text('complex.construct.stop'));
    expect(play.getAttribute('aria-pressed')).toBe('true');
    expect(state().t).toBeLessThan(1);
    // It comes to rest at (0, p, pq).
    await passInBackground(3000);
    expect(state().t).toBe(1);
    expect(state().playing).toBe(false);
    expect(count(m, '.tri-between')).toBe(0);
    expect(play.textContent).toBe(m.text('complex.construct.play'));
    expect(play.getAttribute('aria-pressed')).toBe('false');
    expect((await url(m)).get('t')).toBeNull();

    // Played from the end it starts over, and Stop leaves the triangle where it is.
    play.click();
    await frames(200);
    expect(play.textContent).toBe(m.text('complex.construct.stop'));
    play.click();
    await frames();
    expect(state().playing).toBe(false);
    expect(state().t).toBeLessThan(1);
    expect(count(m, '.tri-between')).toBe(1);
    expect(play.textContent).toBe(m.text('complex.construct.play'));
  });

  it('q off the unit circle: the toggle gives r, which scales pq; an impossible r gets a message; the examples set q', async () => {
    const m = await open('p=1,0&angle=90');
    const length = m.find('.slider-field[data-field="r"]');
    expect(hiddenByAttribute(length)).toBe(true);
    const free = labelled(m.root, m.text('complex.q.free'));
    free.click();
    await m.frame();
    expect(hiddenByAttribute(length)).toBe(false);
    expect((await url(m)).get('r')).toBe('1');
    await m.type(field('r'), '2');
    expect(readout(m, 'pq').textContent).toBe('pq = 0.0000 + 2.0000i');
    expect(readout(m, 'turn').textContent).toBe('θ = 90.00°, |q| = 2.0000');
    // r times the rotation matrix, and the matrix of q that it makes.
    expect(entries(m, 'r-entry')).toEqual(['0.0000', '-1.0000', '1.0000', '0.0000']);
    expect(entries(m)).toEqual(['0.0000', '-2.0000', '2.0000', '0.0000']);
    expect(productParts(m)).toEqual(['0.0000', '2.0000']);
    expect(readout(m, 'ratio').textContent).toContain(
      m.text('complex.triangles.ratio', { ratio: '2.0000', length: '2.0000' }),
    );
    expect(readout(m, 'bridge-scaled').textContent).toContain('r = 2.0000');

    for (const typed of ['0', '-1', '7']) {
      await m.type(field('r'), typed);
      expect(fieldError(m, 'r'), `r = ${typed}`).toBe(
        `${m.text('field.outOfRange', { min: 0.01, max: 5 })} ${m.text('field.keptValue', { value: '2.0000' })}`,
      );
    }
    expect((await m.state<ComplexState>()).length).toBe(2);

    // The example 1 + i: 45° and length √2; the example i: back on the unit circle.
    await m.click('[data-example="one-plus-i"]');
    expect(m.find('[data-example="one-plus-i"]').textContent).toBe('q = 1 + i');
    expect(readout(m, 'q').textContent).toBe('q = 1.0000 + 1.0000i');
    expect((await url(m)).get('r')).toBe('1.414214');
    expect(m.find('[data-example="i"]').textContent).toBe('q = i');
    await m.click('[data-example="i"]');
    expect((await url(m)).get('r')).toBeNull();
    expect(free.checked).toBe(false);
    expect(hiddenByAttribute(length)).toBe(true);
    expect(readout(m, 'pq').textContent).toBe('pq = 0.0000 + 1.0000i');
  });

  it('a turn of more than a full turn says which turn it ends on, and both computations use θ as given; p = 0 has no triangle', async () => {
    const m = await open('p=0,1&angle=400');
    expect(readout(m, 'wrapped').textContent).toBe(
      m.text('complex.triangles.wrapped', { angle: '400.00°', turn: '40.00°' }),
    );
    expect(readout(m, 'angle').textContent).toContain('from 1 to q it is 40.00°, from p to pq it is 40.00°');
    const c = Math.cos((400 * Math.PI) / 180),
      s = Math.sin((400 * Math.PI) / 180);
    const expected = [f4(-s), f4(c)];
    expect(productParts(m)).toEqual(expected);
    expect(entries(m, 'mv-entry')).toEqual(expected);
    // p = 0: no triangle (0, p, pq) to speak of.
    await m.type(field('py'), '0');
    expect(readout(m, 'map').textContent).toBe(m.text('complex.triangles.zero'));
    expect(hiddenByAttribute(readout(m, 'angle'))).toBe(true);
  });

  it('with reduced motion, the construction button moves the triangle a quarter of the way per press, without animating; Space’s Play does the same', async () => {
    const m = await open('', { reducedMotion: true });
    const step = button(m, m.text('complex.construct.step'));
    const state = () => m.state<ComplexState>();
    step.click();
    expect((await state()).t).toBe(0);
    step.click();
    expect((await state()).t).toBe(0.25);
    expect((await state()).playing).toBe(false);
    expect(count(m, '.tri-between')).toBe(1);
    expect((await url(m)).get('t')).toBe('0.25');
    // Space is the same Play (src/app/classroom.ts calls playPause; its key is tests/app/keys.test.ts): another
    // quarter, not the end.
    m.chapter.playPause();
    expect((await state()).t).toBe(0.5);
    expect((await state()).playing).toBe(false);
  });
});
