// @vitest-environment happy-dom
/**
 * The 3D keyframe chapter mounted in a DOM, without a browser: the six channels at t, linear against Catmull–Rom, the
 * N samples on the timeline, the graphs and the teapots, a key in and out by the buttons, typed values, the Euler
 * order, and Play and Pause (on a faked clock). Dragging a key's dot on a graph is e2e/keyframes-3d.spec.ts.
 */
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';
import { urlParams } from '../helpers/chapter-url';
import { choose, press, settle } from '../helpers/dom-controls';
import { fakePlayClock } from '../helpers/play-clock';
import type { Kf3dState } from '../helpers/states';

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});
// The chapter's modules (three.js, KaTeX) load once here, with real timers: fake ones hold a dynamic import up.
beforeAll(async () => (await mountForTest('keyframes-3d')).dispose(), 60_000);

/** The data-state after the next frame (with the fake clock too). */
async function state(m: TestMount): Promise<Kf3dState> {
  await settle();
  return JSON.parse(m.root.dataset.state ?? 'null') as Kf3dState;
}
const readout = (m: TestMount, name: string) => m.find(`[data-readout="${name}"]`).textContent;
const url = (m: TestMount) => urlParams('keyframes-3d', m.changes.at(-1) ?? {});
const error = (m: TestMount, field: string) => m.find(`[data-field="${field}"] .field-error`).textContent;
const curveOf = (m: TestMount, channel: string) =>
  m.find(`svg.kf3d-graph[data-channel="${channel}"] .graph-curve`).getAttribute('points');
const count = (m: TestMount, selector: string) => m.root.querySelectorAll(selector).length;
const texts = (m: TestMount, selector: string) => [...m.root.querySelectorAll(selector)].map((e) => e.textContent);
/** The stepper's button for `action`, checked to be named `label` (its aria-label). */
async function stepperButton(m: TestMount, action: string, label: string) {
  const found = m.find<HTMLButtonElement>(`button[data-action="${action}"]`);
  expect(found.getAttribute('aria-label')).toBe(label);
  found.click();
  await settle();
}

describe('keyframes-3d in a DOM', () => {
  it('the pose at t is read off the six graphs; Catmull–Rom changes the graphs, the samples and the pose, and keeps the keys', async () => {
    mounted = await mountForTest('keyframes-3d', 'times=0,0.25,0.5,1&t=0.125');
    const m = mounted;
    const linear = await state(m);
    expect(readout(m, 'segment')).toBe(m.text('keyframes-3d.where', { from: 'k₀', to: 'k₁', u: '0.5000' }));
    expect(readout(m, 'position')).toBe('(-2.0000, 0.7500, 0.2500)');
    expect(readout(m, 'angles')).toBe('(0.00°, 30.00°, 15.00°)');
    expect(texts(m, '[data-formula="position"] .katex-html .p-entry').at(-1)).toBe('0.2500');
    const linearCurve = curveOf(m, 'y');

    await choose(m.root, 'keyframes-3d-interp', 'Catmull–Rom');
    expect((await url(m)).get('interp')).toBe('cubic');
    const cubic = await state(m);
    expect(cubic.now).not.toEqual(linear.now);
    expect(cubic.samplePoses[1]).not.toEqual(linear.samplePoses[1]);
    expect(curveOf(m, 'y')).not.toBe(linearCurve);
    expect(texts(m, '[data-formula="weights"] .w-entry')).toEqual(
      ['0.5000', '0.1250', '0.5000', '-0.1250'].map((v) => v.replace('-', '−')),
    );
    // The keys stay where they are: at a key the pose is that key.
    await press(m.root, 'next-key', 'Next key');
    const atKey = await state(m);
    expect(atKey.t).toBe(0.25);
    expect(atKey.now).toEqual(linear.keys[1]);
    expect(readout(m, 'position')).toBe('(-1.0000, 1.5000, 0.5000)');
  });

  it('a reload of t=0.1667 is the second sample itself, as the step left it', async () => {
    mounted = await mountForTest('keyframes-3d', 't=0.1667');
    const reloaded = await state(mounted);
    expect(reloaded.now).toEqual(reloaded.samplePoses[1]);
    expect(readout(mounted, 'segment')).toBe(mounted.text('keyframes-3d.where', { from: 'k₀', to: 'k₁', u: '0.5000' }));
  });

  it('N samples: on the timeline, on every graph and as the teapots; stepping goes from sample to sample', async () => {
    mounted = await mountForTest('keyframes-3d', '');
    const m = mounted;
    expect(count(m, '.timeline-sample')).toBe(7);
    expect(count(m, 'svg.kf3d-graph[data-channel="ax"] .graph-sample')).toBe(7);
    // Each key on the timeline takes a finger: its target is 44 px across (the timeline is drawn in CSS pixels).
    const targets = [...m.root.querySelectorAll('.timeline svg:not([viewBox]) .timeline-key-target')];
    expect(targets).toHaveLength(4);
    for (const target of targets) expect(2 * Number(target.getAttribute('r'))).toBeGreaterThanOrEqual(44);
    await press(m.root, 'next-step', 'Next sample');
    expect((await state(m)).t).toBe(0.1667);
    expect(readout(m, 'sample')).toBe(m.text('keyframes-3d.onSample', { n: 2, count: 7 }));
    // The URL writes 1/6 as 0.1667, but the pose is the sample's own: halfway from k₀ to k₁, exactly the second teapot.
    const onSample = await state(m);
    expect(readout(m, 'segment')).toBe(m.text('keyframes-3d.where', { from: 'k₀', to: 'k₁', u: '0.5000' }));
    expect(onSample.now).toEqual(onSample.samplePoses[1]);

    await stepperButton(m, 'samples-more', 'One sample more');
    expect((await url(m)).get('samples')).toBe('8');
    expect(count(m, '.timeline-sample')).toBe(8);
    expect(count(m, 'svg.kf3d-graph[data-channel="z"] .graph-sample')).toBe(8);
    expect((await state(m)).samplePoses).toHaveLength(8);
    expect(texts(m, '.viewport-view .view-caption')).toEqual([
      m.text('keyframes-3d.scene.caption', { samples: 8, interp: 'Linear', order: 'xyz' }),
    ]);

    const kept = m.text('field.keptValue', { value: 8 });
    const field = m.find<HTMLInputElement>('input.stepper-field[data-key="samples"]');
    await m.type(field, '7.5');
    expect(error(m, 'samples')).toBe(`${m.text('keyframes-3d.samples.whole')} ${kept}`);
    await m.type(field, '31');
    expect(error(m, 'samples')).toBe(`${m.text('field.outOfRange', { min: 2, max: 30 })} ${kept}`);
    await m.type(field, '30');
    expect((await state(m)).samples).toBe(30);
    await press(m.root, 'lecture-samples', 'Seven, as in the lecture');
    expect((await url(m)).has('samples')).toBe(false);
  });

  it('a key in at t and out again, by the buttons; typed values are checked', async () => {
    mounted = await mountForTest('keyframes-3d', 't=0.1');
    const m = mounted;
    const before = await state(m);
    await press(m.root, 'add-key', 'Add a key at t');
    const added = await state(m);
    expect(added.keys).toHaveLength(5);
    expect(added.keys[1]).toEqual(before.now.map((v) => Math.round(v * 100) / 100));
    expect(added).toMatchObject({ key: 1, times: [0, 0.1, 0.3333, 0.6667, 1] });
    const k4 = [...m.root.querySelectorAll('[data-control="keyframes-3d-key"] label')].find(
      (l) => l.textContent === 'k₄',
    );
    expect(k4?.closest('[hidden]')).toBeNull();

    const angle = m.find<HTMLInputElement>('input.number-field[data-key="key-az"]');
    await m.type(angle, '200');
    expect(error(m, 'key-az')).toBe(
      `${m.text('field.outOfRange', { min: -180, max: 180 })} ${m.text('field.keptValue', { value: added.keys[1]![5]!.toFixed(2) })}`,
    );
    await m.type(angle, '-90');
    expect((await state(m)).keys[1]![5]).toBe(-90);
    expect(readout(m, 'angles')).toContain('-90.00°)');

    await press(m.root, 'remove-key', 'Remove k₁');
    const removed = await state(m);
    expect(removed.keys).toHaveLength(4);
    expect(removed.times).toBeNull();
  });

  it('the order turns the teapot differently from the same angles; Play runs t and Pause holds it', async () => {
    mounted = await mountForTest('keyframes-3d', 't=0.4');
    const m = mounted;
    const rotation = () => texEntries(m.find('[data-formula="rotation"] .katex-html'), 'm-entry');
    const xyz = rotation();
    // ZYX is xyz read about the body's axes, the same matrix; XYZ is not.
    await choose(m.root, 'keyframes-3d-order', 'ZYX');
    expect((await state(m)).order).toBe('ZYX');
    expect(rotation()).toEqual(xyz);
    await choose(m.root, 'keyframes-3d-order', 'XYZ');
    expect((await state(m)).order).toBe('XYZ');
    expect(rotation()).not.toEqual(xyz);
    expect(readout(m, 'angles')).toBe('(9.00°, 72.00°, 24.00°)');

    // From the start, Play takes five seconds over the track.
    fakePlayClock();
    await press(m.root, 'prev-key', 'Previous key');
    await press(m.root, 'prev-key', 'Previous key');
    expect((await state(m)).t).toBe(0);
    await press(m.root, 'play', 'Play');
    expect((await state(m)).playing).toBe(true);
    await vi.advanceTimersByTimeAsync(250);
    await press(m.root, 'play', 'Pause');
    const paused = await state(m);
    expect(paused.playing).toBe(false);
    const held = paused.t;
    expect(held).toBeGreaterThan(0);
    expect(held).toBeLessThan(1);
    expect((await url(m)).get('t')).toBe(String(held));
    // Held: time goes on, t does not.
    await vi.advanceTimersByTimeAsync(1000);
    expect((await state(m)).t).toBe(held);
  });
});
