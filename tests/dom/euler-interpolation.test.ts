// @vitest-environment happy-dom
/**
 * The Euler-interpolation chapter mounted in a DOM, without a browser: the three methods' numbers at t (the table,
 * the captions, the notes, the typeset formulas and data-state) for the detour halfway; slerp's constant angular
 * speed; every method at each key; the wrap, gimbal-lock and half-turn pairs; typed key angles, refused and kept;
 * the order and the methods shown in the URL; Play on a faked clock; and the URL reopening the view. What needs a
 * browser (axis letters clear of the captions in presenter mode, the views a method left out hides by CSS) is
 * e2e/euler-interpolation.spec.ts.
 */
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { anglesToRadians, eulerToQuat } from '../../src/math/euler';
import { dot, negate } from '../../src/math/quaternion';
import { fmt, fmtQuat } from '../../src/ui/format';
import type { Material, Mesh, Object3D } from 'three';
import { PATH_RENDER_ORDER } from '../../src/chapters/euler-interpolation/scene';
import { viewportsIn } from '../../src/scene/viewports';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';
import { f4 } from '../helpers/lecture';
import { urlParams } from '../helpers/chapter-url';
import { hiddenByAttribute, labelled, moveRange, setChecked } from '../helpers/dom-controls';
import { fakePlayClock, frames, passInBackground } from '../helpers/play-clock';

type Q = [number, number, number, number];
interface MethodState {
  q: Q | null;
  off: number | null;
  speed: number | null;
}
interface State {
  t: number;
  order: string;
  from: { x: number; y: number; z: number };
  to: { x: number; y: number; z: number };
  show: string[];
  playing: boolean;
  keys: { p: Q; q: Q; flipped: boolean; theta: number };
  euler: MethodState & { angles: { x: number; y: number; z: number } };
  slerp: MethodState;
  matrix: MethodState & { det: number; correction: number | null };
  speeds: { euler: (number | null)[]; slerp: number[]; matrix: (number | null)[] };
  preset: string | null;
}

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});
// The chapter's modules (three.js, KaTeX) load once here, with real timers: fake ones hold a dynamic import up.
beforeAll(async () => (await mountForTest('euler-interpolation')).dispose(), 60_000);

const m = () => mounted!;
/** Opens the chapter from `query` (the default: the detour at t = ½), its first frame drawn. */
async function open(query = '') {
  mounted = await mountForTest('euler-interpolation', query);
  await m().frame();
}
const text = (selector: string) => m().find(selector).textContent ?? '';
const texts = (selector: string) => [...m().root.querySelectorAll(selector)].map((e) => e.textContent);
const readout = (name: string) => text(`[data-readout="${name}"]`);
const cells = (method: string) => texts(`.ei-table tr[data-method="${method}"] td`);
const caption = (method: string) => text(`.viewport-view[data-view="${method}"] .ei-caption-detail`);
const tRange = () => m().find<HTMLInputElement>('input[type="range"][data-key="t"]');
const keyField = (key: 'from' | 'to', axis: 'x' | 'y' | 'z') =>
  m().find<HTMLInputElement>(`[data-keyframe="${key}"] input.number-field[data-key="${axis}"]`);
const fieldError = (key: 'from' | 'to', axis: 'x' | 'y' | 'z') =>
  text(`[data-keyframe="${key}"] .slider-field[data-field="${axis}"] .field-error`);
/** The URL's parameters after the last change, as the shell writes them (what e2e's hashParams read). */
const url = async () => urlParams('euler-interpolation', m().changes.at(-1)!);
/** Moves the t slider as a drag (or a key on it) does, and waits for the frame that draws it. */
async function setT(value: number) {
  moveRange(tRange(), value);
  await m().frame();
}
/** The state as published in the last frame drawn (with the clock faked, frames are drawn by `frames`). */
const published = () => JSON.parse(m().root.dataset.state!) as State;
const playButton = () => m().find('button[data-action="play"]');
/** A text file's sentence with each {placeholder} as “anything”: the sentence shown, whatever its numbers. */
const pattern = (template: string) =>
  new RegExp(
    `^${template
      .split(/\{\w+\}/)
      .map((part) => part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'))
      .join('.+')}$`,
  );

/** The same orientation: q = ±r, componentwise to the 4 decimals shown. */
function expectSameRotation(q: readonly number[] | null, r: readonly number[]) {
  expect(q).not.toBeNull();
  const diff = (sign: number) => Math.max(...q!.map((c, i) => Math.abs(c - sign * r[i]!)));
  expect(Math.min(diff(1), diff(-1)), `${JSON.stringify(q)} vs ±${JSON.stringify(r)}`).toBeLessThanOrEqual(1e-4);
}

describe('euler-interpolation in a DOM', () => {
  it('the detour at t = ½: slerp’s 45° turn about y, the Euler lerp 33.68° off it, the blend at det ½', async () => {
    await open();
    expect(text('.ei-table caption')).toBe(m().text('euler-interpolation.readout.caption', { t: '0.5000' }));
    expect(text('.ei-table caption')).toContain('t = 0.5000');
    expect(cells('slerp')).toEqual(['(0.0000, 0.3827, 0.0000, 0.9239)', '0.00°', '90.00°']);
    expect(cells('euler')[1]).toBe('33.68°');
    // The blend's nearest rotation is slerp's pose halfway, read with w ≥ 0; the blend itself has det ½.
    const matrix = cells('matrix');
    expect(matrix.slice(0, 2)).toEqual(['(0.0000, 0.3827, 0.0000, 0.9239)', '0.00°']);
    expect(matrix).toHaveLength(3);
    expect(matrix[2]).toMatch(/°$/);
    expect(caption('matrix')).toBe('det M = 0.5000');
    expect(caption('euler')).toBe(m().text('euler-interpolation.caption.off', { angle: '33.68°' }));
    expect(readout('matrix-note')).toBe(m().text('euler-interpolation.readout.nearest', { det: '0.5000' }));
    expect(readout('matrix-note')).toContain('det M = 0.5000');
    // Squashed across y, the axis of the turn from p to q, but still square: the columns stay perpendicular.
    expect(readout('matrix-shape')).toBe(
      m().text('euler-interpolation.shape.perpendicular', {
        lengths: '0.7071, 1.0000, 0.7071',
        axis: 'y',
        shrink: '0.7071',
      }),
    );
    expect(readout('matrix-shape')).toContain('to lengths 0.7071, 1.0000, 0.7071');
    expect(text('[data-formula="matrix"] .det-entry')).toBe('0.5000');
    // The lerped angles halfway, typeset: (45°, 45°, 45°) between (0, 0, 0) and (90°, 90°, 90°).
    expect(texts('[data-formula="euler"] .katex-html .a-entry')).toEqual([
      '0.00',
      '0.00',
      '0.00',
      '90.00',
      '90.00',
      '90.00',
      '45.00',
      '45.00',
      '45.00',
    ]);
    // M(½) = (I + Ry(90°))/2, entry by entry.
    expect(texEntries(m().find('[data-formula="matrix"] .katex-html'), 'm-entry')).toEqual([
      '0.5000',
      '0.0000',
      '0.5000',
      '0.0000',
      '1.0000',
      '0.0000',
      '-0.5000',
      '0.0000',
      '0.5000',
    ]);
    const now = await m().state<State>();
    expect(now.matrix.det).toBe(0.5);
    expect(now.euler.off).toBeCloseTo(33.68, 2);
    expect(now.keys.theta).toBe(90);
    expect(now.preset).toBe('detour');
    expect(m().find('button[data-preset="detour"]').getAttribute('aria-pressed')).toBe('true');
    expect(m().root.querySelectorAll('.katex-error')).toHaveLength(0);
  });

  it('slerp’s angular speed is constant to 1e-6 across the samples; the Euler lerp’s and the blend’s are not', async () => {
    await open();
    const { speeds, keys } = await m().state<State>();
    expect(speeds.slerp).toHaveLength(100);
    const spread = (values: readonly (number | null)[]) =>
      Math.max(...values.map(Number)) - Math.min(...values.map(Number));
    expect(spread(speeds.slerp)).toBeLessThan(1e-6);
    expect(speeds.slerp[0]).toBeCloseTo(keys.theta, 6);
    expect(spread(speeds.euler)).toBeGreaterThan(50);
    expect(spread(speeds.matrix)).toBeGreaterThan(20);
    // Moving t moves the dot along slerp's flat line, and the readout keeps saying θ per unit of t.
    await setT(0);
    expect(readout('speeds')).toMatch(pattern(m().text('euler-interpolation.plots.now')));
    expect(readout('speeds')).toContain('at t = 0.0000');
    expect(readout('speeds')).toContain('slerp 90.00°');
    expect(cells('slerp')[2]).toBe('90.00°');
    expect((await m().state<State>()).slerp.speed).toBe(90);
  });

  it('at each key every method shows that key’s orientation, and det M = 1', async () => {
    await open();
    // Home on the slider: t = 0.
    await setT(0);
    expect((await m().state<State>()).t).toBe(0);
    expect((await url()).get('t')).toBe('0');
    let now = await m().state<State>();
    for (const method of ['euler', 'slerp', 'matrix'] as const) expectSameRotation(now[method].q, now.keys.p);
    expect(now.matrix.det).toBe(1);
    expect(caption('matrix')).toBe('det M = 1.0000');
    // End: t = 1.
    await setT(1);
    now = await m().state<State>();
    expect(now.t).toBe(1);
    for (const method of ['euler', 'slerp', 'matrix'] as const) expectSameRotation(now[method].q, now.keys.q);
    expect(now.matrix.det).toBe(1);
    // Between the keys the blend is no rotation: its determinant is below 1, lowest in the middle. (PageDown from
    // the end: a tenth of the range, as Chromium steps a range.)
    await setT(0.9);
    const between = await m().state<State>();
    expect(between.t).toBeLessThan(1);
    expect(between.matrix.det).toBeLessThan(1);
    expect(between.matrix.det).toBeGreaterThan(0.5);
  });

  it('170° → −170°: the Euler lerp turns 340° the long way, half a turn from slerp halfway; slerp flips q and says so', async () => {
    await open();
    await m().click('button[data-preset="wrap"]');
    expect(m().find('button[data-preset="wrap"]').textContent).toBe('Wrapping: 170° → −170°');
    const params = await url();
    expect(params.get('from')).toBe('0,40,170');
    expect(params.get('to')).toBe('0,40,-170');
    expect(cells('euler')[1]).toBe('180.00°');
    expect(cells('euler')[2]).toBe('340.00°');
    expect(cells('slerp')[2]).toBe('20.00°');
    expect(readout('apart')).toBe(m().text('euler-interpolation.keys.apart', { theta: '20.00°' }));
    expect(readout('apart')).toContain('20.00° apart');
    const sign = m().find('[data-readout="sign"]');
    expect(sign.dataset.flipped).toBe('true');
    const p = eulerToQuat(anglesToRadians({ x: 0, y: 40, z: 170 }), 'xyz');
    const q = eulerToQuat(anglesToRadians({ x: 0, y: 40, z: -170 }), 'xyz');
    expect(sign.textContent).toBe(
      m().text('euler-interpolation.keys.flipped', { dot: fmt(dot(p, q)), q: fmtQuat(negate(q)) }),
    );
    expect(sign.textContent).toContain('slerp heads for −q');

    // The spout's 20° path lies behind the teapot: every view draws it over the body, and p and q are named outward
    // from the body's middle, past their dots, not on its lid.
    for (const view of viewportsIn(m().root)[0]!.views) {
      const marks: Object3D[] = [];
      const labels: Object3D[] = [];
      view.scene.traverse((o) => {
        if ((o as Mesh).material && o.renderOrder === PATH_RENDER_ORDER) marks.push(o);
        if ((o as { element?: HTMLElement }).element?.classList.contains('ei-label')) labels.push(o);
      });
      expect(marks.length, view.id).toBeGreaterThan(2);
      for (const mark of marks) expect(((mark as Mesh).material as Material).depthTest, view.id).toBe(false);
      expect(labels, view.id).toHaveLength(2);
      for (const label of labels) {
        const siblings = label.parent!.children;
        const dot = siblings[siblings.indexOf(label) - 1]!;
        expect(label.position.length(), view.id).toBeCloseTo(dot.position.length() + 0.2, 9);
        expect(label.position.clone().normalize().dot(dot.position.clone().normalize()), view.id).toBeCloseTo(1, 9);
      }
    }
    expect(text('[data-formula="slerp"] .katex-mathml annotation')).toContain('(-\\mathbf q)');
    // The turn from p to q is about a tilted axis here, so the blend's columns are out of square too.
    const shape = m().find('[data-readout="matrix-shape"]');
    expect(shape.dataset.shape).toBe('oblique');
    expect(shape.textContent).toMatch(pattern(m().text('euler-interpolation.shape.oblique')));
    expect(shape.textContent).toContain('no longer perpendicular');
    // The sign is the lesson here: at t = 1 slerp shows −q, the Euler lerp q itself — one orientation.
    await setT(1);
    const now = await m().state<State>();
    expect(now.t).toBe(1);
    expect(now.keys.flipped).toBe(true);
    expect(now.slerp.q).toEqual(now.keys.q.map((c) => (c === 0 ? 0 : -c)));
    expect(now.euler.q).toEqual(now.keys.q);
    expect(now.matrix.q![3]).toBeGreaterThanOrEqual(0);
  });

  it('across gimbal lock and half a turn apart: the Euler lerp swings 180° off; the blend collapses to “—”', async () => {
    await open();
    await m().click('button[data-preset="gimbal"]');
    expect(m().find('button[data-preset="gimbal"]').textContent).toBe('Across gimbal lock');
    expect((await url()).get('to')).toBe('180,80,-150');
    expect(cells('euler')[1]).toBe('180.00°');
    expect(readout('preset')).toBe(m().text('euler-interpolation.preset.gimbal.hint'));
    expect(readout('preset')).toContain('(180°, 80°, −150°)');
    await m().click('button[data-preset="half"]');
    expect(m().find('button[data-preset="half"]').textContent).toBe('Half a turn apart');
    expect((await url()).get('to')).toBe('0,180,0');
    expect(cells('matrix')).toEqual(['—', '—', '—']);
    expect(caption('matrix')).toBe(m().text('euler-interpolation.caption.collapsed', { det: '0.0000' }));
    expect(caption('matrix')).toBe('det M = 0.0000: collapsed');
    expect(readout('matrix-note')).toBe(m().text('euler-interpolation.readout.collapsed', { det: '0.0000' }));
    expect(hiddenByAttribute(m().find('[data-readout="matrix-shape"]'))).toBe(true);
    expect(hiddenByAttribute(m().find('[data-formula="nearest"]'))).toBe(true);
    // Here the lerped angles are a plain turn about y: the Euler lerp is slerp.
    expect(cells('euler')[1]).toBe('0.00°');
    expect((await m().state<State>()).matrix.q).toBeNull();
    // One arrow key later (the slider's step, 0.01) the blend is a rotation again, squashed to det = (1 − 2t)².
    expect(tRange().step).toBe('0.01');
    await setT(0.51);
    const later = await m().state<State>();
    expect(later.matrix.q).not.toBeNull();
    expect(later.matrix.det).toBeCloseTo((1 - 2 * 0.51) ** 2, 9);
  });

  it('typing a key’s angle moves that key and the URL; a bad entry is refused and the last good value stays', async () => {
    await open();
    await m().type(keyField('to', 'x'), '45');
    expect((await url()).get('to')).toBe('45,90,90');
    expect(readout('key-q')).not.toBe('q = (0.0000, 0.7071, 0.0000, 0.7071)');
    expect((await m().state<State>()).preset).toBeNull();
    expect(m().find('button[data-preset="detour"]').getAttribute('aria-pressed')).toBe('false');
    expect(readout('preset')).toBe(m().text('euler-interpolation.preset.none'));
    expect(readout('preset')).toContain('Your own keys');
    // The halfway angles follow: x is lerped from 0 to 45.
    expect(texts('[data-formula="euler"] .katex-html .a-entry')[6]).toBe('22.50');
    await m().type(keyField('to', 'x'), 'abc');
    expect(fieldError('to', 'x')).toBe(
      `${m().text('field.invalidNumber')} ${m().text('field.keptValue', { value: '45.00' })}`,
    );
    expect(fieldError('to', 'x')).toBe('Type a number. Kept 45.00.');
    // The good prefix 20 is applied on the way to 200; the refusal puts 0 back.
    let atPrefix: number | null = null;
    await m().type(keyField('from', 'z'), '200', async (typed) => {
      if (typed === '20') atPrefix = (await m().state<State>()).from.z;
    });
    expect(atPrefix).toBe(20);
    expect(fieldError('from', 'z')).toBe(
      `${m().text('field.outOfRange', { min: '-180', max: '180' })} ${m().text('field.keptValue', { value: '0.00' })}`,
    );
    expect(fieldError('from', 'z')).toBe('Use a value from -180 to 180. Kept 0.00.');
    const now = await m().state<State>();
    expect(now.from).toEqual({ x: 0, y: 0, z: 0 });
    expect(now.to).toEqual({ x: 45, y: 90, z: 90 });
  });

  it('the order and the methods shown are in the URL; a method left out leaves the views, the table and the plots', async () => {
    await open();
    const xyz = [...m().root.querySelectorAll<HTMLElement>('.segment')].find((s) => s.textContent === 'XYZ')!;
    setChecked(xyz.querySelector('input')!, true);
    await m().frame();
    expect((await url()).get('order')).toBe('XYZ');
    // In XYZ, (90°, 90°, 90°) is another orientation: Rx·Ry·Rz.
    expect(cells('slerp')[0]).not.toBe('(0.0000, 0.3827, 0.0000, 0.9239)');
    const view = (method: string) => m().find(`.viewport-view[data-view="${method}"]`);
    expect(view('matrix').dataset.off).toBe('false');
    setChecked(labelled(m().root, m().text('euler-interpolation.method.matrix')), false);
    await m().frame();
    expect((await url()).get('show')).toBe('euler,slerp');
    // data-off="true" is what hides a view (its CSS is checked in e2e).
    expect(view('matrix').dataset.off).toBe('true');
    expect(view('euler').dataset.off).toBe('false');
    expect(hiddenByAttribute(m().find('.ei-table tr[data-method="matrix"]'))).toBe(true);
    expect(hiddenByAttribute(m().find('[data-plot="det"]'))).toBe(true);
    expect(m().root.querySelectorAll('[data-plot="speed"] .curve-matrix')).toHaveLength(0);
    expect(m().root.querySelectorAll('[data-plot="speed"] polyline.curve-euler').length).toBeGreaterThan(0);
    for (const method of ['euler', 'slerp'])
      setChecked(labelled(m().root, m().text(`euler-interpolation.method.${method}`)), false);
    await m().frame();
    expect(hiddenByAttribute(m().find('.ei-empty'))).toBe(false);
    expect(text('.ei-empty')).toBe(m().text('euler-interpolation.empty'));
    expect((await url()).get('show')).toBe('');
    setChecked(labelled(m().root, m().text('euler-interpolation.method.slerp')), true);
    await m().frame();
    expect(hiddenByAttribute(m().find('.ei-empty'))).toBe(true);
    expect(view('slerp').dataset.off).toBe('false');
    expect(hiddenByAttribute(view('slerp'))).toBe(false);
  });

  it('Play runs t to 1, and a change of t by hand stops it', async () => {
    fakePlayClock();
    mounted = await mountForTest('euler-interpolation', 't=0');
    await frames();
    // What the page says and shows at one moment: whether it plays, and what the button offers.
    const snapshot = () => ({ playing: published().playing, label: playButton().textContent });
    playButton().click();
    await frames();
    expect(snapshot()).toEqual({ playing: true, label: m().text('euler-interpolation.pause') });
    expect(snapshot().label).toBe('Pause');
    // 4 s for the whole range.
    await passInBackground(4500);
    expect(published().t).toBe(1);
    expect(snapshot()).toEqual({ playing: false, label: m().text('euler-interpolation.play') });
    expect(snapshot().label).toBe('Play');
    // From the end it starts over; the slider stops it where it is.
    playButton().click();
    await frames();
    expect(published().playing).toBe(true);
    moveRange(tRange(), 0);
    await frames();
    expect(snapshot()).toEqual({ playing: false, label: 'Play' });
    expect(published().t).toBe(0);
  });

  it('the URL reopens the view: order, keys, t and the methods shown', async () => {
    await open('order=zyx&from=10,20,30&to=-40,50,60&t=0.25&show=slerp,matrix');
    const now = await m().state<State>();
    expect(now).toMatchObject({
      order: 'zyx',
      from: { x: 10, y: 20, z: 30 },
      to: { x: -40, y: 50, z: 60 },
      t: 0.25,
      show: ['slerp', 'matrix'],
    });
    expect(keyField('to', 'x').value).toBe('-40.00');
    expect(m().find<HTMLInputElement>('input.number-field[data-key="t"]').value).toBe('0.2500');
    expect(hiddenByAttribute(m().find('.ei-table tr[data-method="euler"]'))).toBe(true);
    expect(labelled<HTMLInputElement>(m().root, m().text('euler-interpolation.method.euler')).checked).toBe(false);
    // The table's quaternion is the state's, to the digit.
    const q = now.slerp.q!.map((c) => f4(c).replace(/^-0\.0000$/, '0.0000'));
    expect(cells('slerp')[0]).toBe(`(${q.join(', ')})`);
    // A change, then a reload from the URL the shell writes: the same view.
    await setT(0.75);
    const query = (await url()).toString();
    m().dispose();
    await open(query);
    expect(await m().state<State>()).toMatchObject({
      order: 'zyx',
      from: { x: 10, y: 20, z: 30 },
      to: { x: -40, y: 50, z: 60 },
      t: 0.75,
      show: ['slerp', 'matrix'],
    });
  });
});
