/** The 2D keyframe chapter's model, and the shared track edits it makes through src/ui/timeline. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';
import {
  keyframes2dModel,
  keysSpec,
  params,
  publishKeyframes2d,
  type Keyframes2dState,
} from '../../src/chapters/keyframes-2d/model';
import { sampleChannels } from '../../src/math/keyframes';
import {
  addKeyBlock,
  addKeyPatch,
  keyTimePatch,
  keyValuePatch,
  removeKeyPatch,
  timesForState,
  trackTime,
} from '../../src/app/track';

const DEFAULTS = parseParams(params, new URLSearchParams()).state;
const state = (patch: Partial<Keyframes2dState> = {}): Keyframes2dState => ({ ...DEFAULTS, ...patch });

describe('the in-between at t', () => {
  it('is halfway between the keys at the segment’s midpoint: p and θ by the lecture’s formulas', () => {
    // Three evenly spaced keys: t = 0.25 is u = ½ of the segment k₀ → k₁.
    const model = keyframes2dModel(state({ t: 0.25 }));
    expect(model.segment).toEqual({ index: 0, u: 0.5 });
    expect(model.now).toEqual({ x: -4, y: -0.5, angleDeg: 45 });
    // The second segment, from 90° to −45°, halfway at t = 0.75.
    expect(keyframes2dModel(state({ t: 0.75 })).now.angleDeg).toBe(22.5);
  });

  it('takes u from the key times: t = 0.625 between keys at 0.25 and 1 is u = ½', () => {
    const model = keyframes2dModel(state({ times: [0, 0.25, 1], t: 0.625 }));
    expect(model.segment).toEqual({ index: 1, u: 0.5 });
    expect(model.now.angleDeg).toBe(22.5);
  });

  it('reads t as the URL writes it: 0.3333 is the key at 1/3', () => {
    const four = state({
      keys: [
        [0, 0, 0],
        [3, 0, 30],
        [6, 0, 60],
        [9, 0, 90],
      ],
      t: 0.3333,
    });
    expect(keyframes2dModel(four).segment).toEqual({ index: 1, u: 0 });
    expect(keyframes2dModel(four).now).toEqual({ x: 3, y: 0, angleDeg: 30 });
    expect(trackTime([0, 1 / 3, 1], 0.33335)).toBe(1 / 3);
    expect(trackTime([0, 1 / 3, 1], 0.3334)).toBe(0.3334);
  });

  it('at a key, makes the segment that starts there current, with u = 0, and gives that key; at t = 1 the last key', () => {
    const atKey = keyframes2dModel(state({ t: 0.5 }));
    expect(atKey.segment).toEqual({ index: 1, u: 0 });
    expect(atKey.now).toEqual(atKey.keys[1]);
    const end = keyframes2dModel(state({ t: 1 }));
    expect(end.segment).toEqual({ index: 1, u: 1 });
    expect(end.now).toEqual(end.keys[2]);
  });

  it('is (1 − u)·k_i + u·k_{i+1} at every t, and the track sampled there', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const model = keyframes2dModel(state({ t }));
        const { index, u } = model.segment;
        const a = model.keys[index]!,
          b = model.keys[index + 1]!;
        expect(model.now.angleDeg).toBeCloseTo((1 - u) * a.angleDeg + u * b.angleDeg, 9);
        const sampled = sampleChannels(
          { times: model.times, keys: DEFAULTS.keys, interpolation: 'linear' },
          trackTime(model.times, t),
        );
        expect(
          [model.now.x, model.now.y, model.now.angleDeg]
            .map((v, c) => v - sampled[c]!)
            .every((d) => Math.abs(d) < 1e-9),
        ).toBe(true);
      }),
    );
  });
});

describe('the in-between frames', () => {
  it('are at k/(fps·duration), plus t = 1: 61 at 30 fps for 2 s', () => {
    const model = keyframes2dModel(state({ t: 0.5 }));
    expect(model.frames.times).toHaveLength(61);
    expect(model.frame).toBe(30);
    expect(model.onFrame).toBe(true);
    expect(model.seconds).toBe(1);
    expect(model.frames.poses[30]).toEqual(model.keys[1]);
  });

  it('count the frame at or before t, a t rounded to 4 decimals included', () => {
    const model = keyframes2dModel(state({ t: 0.0167 }));
    expect(model.frame).toBe(1);
    expect(model.onFrame).toBe(true);
    const between = keyframes2dModel(state({ t: 0.02 }));
    expect(between.frame).toBe(1);
    expect(between.onFrame).toBe(false);
    expect(keyframes2dModel(state({ fps: 3, duration: 0.5 })).frames.times).toEqual([0, 1 / 1.5, 1]);
  });

  it('keep their poses while only t changes, and thin out the onion skin past 120 frames', () => {
    const a = keyframes2dModel(state({ t: 0.1 }));
    expect(keyframes2dModel(state({ t: 0.9 })).frames).toBe(a.frames);
    expect(a.frames.stride).toBe(1);
    expect(keyframes2dModel(state({ fps: 120, duration: 20 })).frames.stride).toBe(Math.ceil(2401 / 120));
  });
});

describe('track edits', () => {
  it('add a key at t with the value there, so the motion stays; it becomes the chosen key', () => {
    const s = state({ t: 0.25 });
    const model = keyframes2dModel(s);
    const patch = addKeyPatch(s, [model.now.x, model.now.y, model.now.angleDeg], keysSpec)!;
    expect(patch).toEqual({
      keys: [
        [-7, -4, 0],
        [-4, -0.5, 45],
        [-1, 3, 90],
        [7, -1, -45],
      ],
      times: [0, 0.25, 0.5, 1],
      key: 1,
    });
    const after = keyframes2dModel(state({ ...patch, t: 0.6 }));
    expect(after.now).toEqual(keyframes2dModel(state({ t: 0.6 })).now);
  });

  it('refuse a key at a key, or a ninth one', () => {
    expect(addKeyBlock(state({ t: 0.5 }), keysSpec)).toBe('atKey');
    expect(addKeyPatch(state({ t: 0.5 }), [0, 0, 0], keysSpec)).toBeNull();
    const eight = Array.from({ length: 8 }, (_, i) => [i, 0, 0]);
    expect(addKeyBlock(state({ keys: eight, t: 0.1 }), keysSpec)).toBe('full');
    expect(addKeyBlock(state({ t: 0.1 }), keysSpec)).toBeNull();
  });

  it('remove the chosen key, keeping at least two, and keep the times even when they were', () => {
    expect(removeKeyPatch(state({ key: 1 }), keysSpec)).toEqual({
      keys: [
        [-7, -4, 0],
        [7, -1, -45],
      ],
      times: null,
      key: 1,
    });
    expect(
      removeKeyPatch(
        state({
          key: 0,
          times: [0, 0.2, 0.6, 1],
          keys: [
            [0, 0, 0],
            [1, 0, 0],
            [2, 0, 0],
            [3, 0, 0],
          ],
        }),
        keysSpec,
      ),
    ).toEqual({
      keys: [
        [1, 0, 0],
        [2, 0, 0],
        [3, 0, 0],
      ],
      // Stretched back onto [0, 1], the three keys left are at 0, ½ and 1: evenly spaced.
      times: null,
      key: 0,
    });
    expect(
      removeKeyPatch(
        state({
          keys: [
            [0, 0, 0],
            [1, 1, 1],
          ],
        }),
        keysSpec,
      ),
    ).toBeNull();
  });

  it('move a key in time with the URL’s 4 decimals, and set a value with its own', () => {
    expect(keyTimePatch(state(), 1, 0.333333)).toEqual({ times: [0, 0.3333, 1] });
    expect(keyTimePatch(state(), 1, 0.5)).toEqual({ times: null });
    expect(keyValuePatch(state(), 2, 2, 12.3456, keysSpec).keys[2]).toEqual([7, -1, 12.35]);
    expect(timesForState([0, 0.00001, 1])).toBeNull();
  });

  it('publishes the segment, u, p(t) and θ(t)', () => {
    expect(publishKeyframes2d(keyframes2dModel(state({ t: 0.25 })))).toMatchObject({
      segment: 0,
      u: 0.5,
      p: [-4, -0.5],
      theta: 45,
      frame: 15,
      frames: 61,
    });
  });
});
