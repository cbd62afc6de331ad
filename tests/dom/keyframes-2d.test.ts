// @vitest-environment happy-dom
/**
 * The 2D keyframe chapter mounted in a DOM, without a browser: the lecture's p(t) and θ(t) with the segment's own u
 * at the midpoint, stepping by key and by frame, a key in at t and out again, typed key values, Play at 2 fps (on a
 * faked clock) and a malformed track. Dragging in the plane and on the timeline is e2e/keyframes-2d.spec.ts.
 */
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { mountForTest, type TestMount } from './mount';
import { urlParams } from '../helpers/chapter-url';
import { button, choose, press, settle } from '../helpers/dom-controls';
import { fakePlayClock } from '../helpers/play-clock';
import type { Kf2dState } from '../helpers/states';

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});
// The chapter's modules (KaTeX) load once here, with real timers: fake ones hold a dynamic import up.
beforeAll(async () => (await mountForTest('keyframes-2d')).dispose(), 60_000);

/** The data-state after the next frame (with the fake clock too). */
async function state(m: TestMount): Promise<Kf2dState> {
  await settle();
  return JSON.parse(m.root.dataset.state ?? 'null') as Kf2dState;
}
const readout = (m: TestMount, name: string) => m.find(`[data-readout="${name}"]`).textContent;
const url = (m: TestMount) => urlParams('keyframes-2d', m.changes.at(-1) ?? {});
const error = (m: TestMount, field: string) => m.find(`[data-field="${field}"] .field-error`).textContent;

describe('keyframes-2d in a DOM', () => {
  it('θ(t) is halfway between its keys at the segment’s midpoint, with u and the formulas’ numbers; stepping by key and by frame', async () => {
    mounted = await mountForTest('keyframes-2d', 't=0.25');
    const m = mounted;
    expect(await state(m)).toMatchObject({ segment: 0, u: 0.5, theta: 45, frame: 15 });
    expect(readout(m, 'theta')).toBe('45.00°');
    expect(readout(m, 'p')).toBe('(-4.0000, -0.5000)');
    expect(readout(m, 'segment')).toBe(m.text('keyframes-2d.where', { from: 'k₀', to: 'k₁', u: '0.5000' }));
    expect(m.find('[data-formula="u"] .u-entry').textContent).toBe('0.5000');
    expect([...m.root.querySelectorAll('[data-formula="p"] .katex-html .p-entry')].at(-1)?.textContent).toBe('−0.5000');

    // At a key, the segment that starts there is current.
    await press(m.root, 'next-key', 'Next key');
    expect(await state(m)).toMatchObject({ t: 0.5, segment: 1, u: 0, theta: 90, p: [-1, 3] });
    expect(readout(m, 'segment')).toBe(m.text('keyframes-2d.where', { from: 'k₁', to: 'k₂', u: '0.0000' }));
    expect((await url(m)).get('t')).toBe('0.5');

    // One in-between frame on: 31/60 of the track.
    await press(m.root, 'next-step', 'Next frame');
    expect((await state(m)).t).toBe(0.5167);
    expect(readout(m, 'frame')).toBe(m.text('keyframes-2d.onFrame', { frame: 31, last: 60, seconds: '1.03' }));
    await press(m.root, 'prev-key', 'Previous key');
    expect((await state(m)).t).toBe(0.5);
  });

  it('a key goes in at the current t without changing the motion, and comes out again; the times follow in the URL', async () => {
    mounted = await mountForTest('keyframes-2d', 't=0.25');
    const m = mounted;
    await press(m.root, 'add-key', 'Add a key at t');
    const added = await state(m);
    expect(added.keys).toHaveLength(4);
    expect(added.keys[1]).toEqual([-4, -0.5, 45]);
    expect(added).toMatchObject({ key: 1, times: [0, 0.25, 0.5, 1], theta: 45, segment: 1, u: 0 });
    expect((await url(m)).get('times')).toBe('0,0.25,0.5,1');
    // t is on the new key now: no second key there.
    expect(button(m.root, 'add-key', 'Add a key at t').disabled).toBe(true);
    expect(m.find('.track-why').textContent).toBe(m.text('keyframes-2d.atKey'));

    await press(m.root, 'remove-key', 'Remove k₁');
    const removed = await state(m);
    expect(removed.keys).toHaveLength(3);
    expect(removed.times).toBeNull();
    expect((await url(m)).has('times')).toBe(false);
    expect(readout(m, 'theta')).toBe('45.00°');
  });

  it('typed key values: a bad one gets a message and the last good one stays; a good one is used', async () => {
    mounted = await mountForTest('keyframes-2d', 't=0.75');
    const m = mounted;
    const kept = (value: string) => m.text('field.keptValue', { value });
    await choose(m.root, 'keyframes-2d-key', 'k₂');
    expect((await state(m)).key).toBe(2);
    const angle = m.find<HTMLInputElement>('input.number-field[data-key="key-angle"]');
    expect(angle.value).toBe('-45.00');
    await m.type(angle, 'abc');
    expect(error(m, 'key-angle')).toBe(`${m.text('field.invalidNumber')} ${kept('-45.00')}`);
    expect((await state(m)).keys[2]![2]).toBe(-45);
    await m.type(angle, '900');
    expect(error(m, 'key-angle')).toBe(`${m.text('field.outOfRange', { min: -720, max: 720 })} ${kept('-45.00')}`);
    await m.type(angle, '450');
    expect((await state(m)).keys[2]![2]).toBe(450);
    // Half way from 90° to 450°: the shape makes a full turn in between, and is at 270° here.
    expect(readout(m, 'theta')).toBe('270.00°');
    // The inner key's time: only between its neighbours.
    await choose(m.root, 'keyframes-2d-key', 'k₁');
    const time = m.find<HTMLInputElement>('input.number-field[data-key="key-time"]');
    await m.type(time, '1.2');
    expect(error(m, 'key-time')).toBe(`${m.text('field.outOfRange', { min: 0.0001, max: 0.9999 })} ${kept('0.5000')}`);
    await m.type(time, '0.6');
    expect((await url(m)).get('times')).toBe('0,0.6,1');
  });

  it('played at 2 fps, t only ever shows the in-between frames, and ends at 1', async () => {
    mounted = await mountForTest('keyframes-2d', 'duration=4');
    const m = mounted;
    await m.type('input.number-field[data-key="fps"]', '2');
    // Typed with real frames (typing waits for one); played on the fake clock.
    fakePlayClock();
    expect((await state(m)).frames).toBe(9);
    expect(readout(m, 'count')).toBe(
      m.text('keyframes-2d.count', { fps: '2.00', duration: '4.00', frames: 9, keys: 3, between: 6 }),
    );
    // Every t the chapter shows while it plays, collected as it publishes them.
    const seen: number[] = [];
    const observer = new MutationObserver(() => seen.push((JSON.parse(m.root.dataset.state!) as Kf2dState).t));
    observer.observe(m.root, { attributes: true, attributeFilter: ['data-state'] });
    await press(m.root, 'play', 'Play');
    expect((await state(m)).playing).toBe(true);
    await vi.advanceTimersByTimeAsync(5000);
    expect(await state(m)).toMatchObject({ playing: false, t: 1 });
    observer.disconnect();
    const frames = [0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1];
    expect(new Set(seen.filter((t) => !frames.includes(t)))).toEqual(new Set());
    expect(
      seen.some((t) => t > 0 && t < 1),
      'an in-between frame was shown on the way',
    ).toBe(true);
  });

  it('a wrong times list falls back to even spacing with a notice; too many keys are cut to 8', async () => {
    const nine = Array.from({ length: 9 }, (_, i) => `${i - 4},0,${10 * i}`).join(';');
    mounted = await mountForTest('keyframes-2d', `keys=${nine}&times=0,0.7,0.6`);
    const m = mounted;
    expect(m.notices).toHaveLength(2);
    const times = m.notices.find((n) => n.name === 'times')!;
    expect(m.text(`notice.${times.kind}`, { name: times.name, value: times.value, used: times.used })).toContain(
      '“times” could not use “0,0.7,0.6”; showing 0,0.1429,0.2857',
    );
    const now = await state(m);
    expect(now.keys).toHaveLength(8);
    expect(now.times).toBeNull();
    expect(readout(m, 'spacing')).toBe(
      m.text('keyframes-2d.spacing.even', {
        times: ['0.0000', '0.1429', '0.2857', '0.4286', '0.5714', '0.7143', '0.8571', '1.0000'].join(', '),
      }),
    );
    expect(button(m.root, 'add-key', 'Add a key at t').disabled).toBe(true);
  });
});
