/** The keyframe chapters' track math: sampling several channels, the Catmull–Rom tangents, stepping, and key edits. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { sampleScalarTrack } from '../../src/math/interpolate';
import {
  catmullRomTangents,
  channel,
  evenlySpaced,
  hermiteWeights,
  indexAtOrBefore,
  insertKey,
  moveKeyTime,
  removeKey,
  sampleChannels,
  stepTime,
} from '../../src/math/keyframes';

const times = [0, 0.25, 1];
const keys = [
  [-7, -4, 0],
  [-1, 3, 90],
  [7, -1, -45],
];
const t01 = fc.double({ min: 0, max: 1, noNaN: true });
/** 2 to 6 keys of 3 channels at strictly increasing times from 0 to 1. */
const track = fc
  .array(
    fc.tuple(
      fc.double({ min: -10, max: 10, noNaN: true }),
      fc.double({ min: -10, max: 10, noNaN: true }),
      fc.double({ min: -720, max: 720, noNaN: true }),
    ),
    { minLength: 2, maxLength: 6 },
  )
  .chain((values) =>
    fc
      .array(fc.double({ min: 0.05, max: 1, noNaN: true }), {
        minLength: values.length - 1,
        maxLength: values.length - 1,
      })
      .map((gaps) => {
        const total = gaps.reduce((a, b) => a + b, 0);
        let sum = 0;
        const ts = [0, ...gaps.map((g) => (sum += g) / total)];
        ts[ts.length - 1] = 1;
        return { times: ts, keys: values.map((v) => [...v]) };
      }),
  );

describe('sampleChannels', () => {
  it('gives each key at its time, and the end keys outside the track', () => {
    times.forEach((time, i) => expect(sampleChannels({ times, keys, interpolation: 'linear' }, time)).toEqual(keys[i]));
    expect(sampleChannels({ times, keys, interpolation: 'cubic' }, 0.25)).toEqual(keys[1]);
    expect(sampleChannels({ times, keys, interpolation: 'linear' }, -1)).toEqual(keys[0]);
    expect(sampleChannels({ times, keys, interpolation: 'linear' }, 2)).toEqual(keys[2]);
  });

  it('between keys is the lecture’s (1 − u)·k_i + u·k_{i+1} with u the segment’s own parameter', () => {
    // t = 0.125 is half way through the first segment: θ is half way from 0° to 90°.
    expect(sampleChannels({ times, keys, interpolation: 'linear' }, 0.125)).toEqual([-4, -0.5, 45]);
    // t = 0.625 is half way through the second one (0.25 to 1).
    expect(sampleChannels({ times, keys, interpolation: 'linear' }, 0.625)).toEqual([3, 1, 22.5]);
  });

  it('is every channel sampled on its own', () => {
    fc.assert(
      fc.property(track, t01, fc.constantFrom('linear' as const, 'cubic' as const), (tr, t, interpolation) => {
        const sample = sampleChannels({ ...tr, interpolation }, t);
        sample.forEach((v, c) =>
          expect(v).toBe(sampleScalarTrack({ times: tr.times, values: channel(tr.keys, c), interpolation }, t)),
        );
      }),
    );
  });

  it('refuses keys of different lengths', () => {
    expect(() => sampleChannels({ times: [0, 1], keys: [[1, 2], [3]], interpolation: 'linear' }, 0.5)).toThrow(
      RangeError,
    );
  });
});

describe('catmullRomTangents and hermiteWeights', () => {
  it('take tangents from the neighbouring keys, one-sided at the ends', () => {
    expect(catmullRomTangents(times, [0, 90, -45])).toEqual([360, -45 / 1, -180]);
  });

  it('weigh p_i, h·m_i, p_{i+1}, h·m_{i+1}: the key at u = 0 and the next at u = 1', () => {
    expect(hermiteWeights(0)).toEqual([1, 0, 0, 0]);
    expect(hermiteWeights(1)).toEqual([0, 0, 1, 0]);
    expect(hermiteWeights(0.5)).toEqual([0.5, 0.125, 0.5, -0.125]);
  });

  it('rebuild the cubic track of interpolate.ts in Hermite form', () => {
    fc.assert(
      fc.property(track, t01, (tr, t) => {
        const values = channel(tr.keys, 2);
        const m = catmullRomTangents(tr.times, values);
        const i = Math.min(indexAtOrBefore(tr.times, t), tr.times.length - 2);
        const h = tr.times[i + 1]! - tr.times[i]!;
        const u = (t - tr.times[i]!) / h;
        const [h00, h10, h01, h11] = hermiteWeights(u);
        const hermiteForm = h00 * values[i]! + h10 * h * m[i]! + h01 * values[i + 1]! + h11 * h * m[i + 1]!;
        expect(hermiteForm).toBeCloseTo(sampleScalarTrack({ times: tr.times, values, interpolation: 'cubic' }, t), 9);
      }),
    );
  });
});

describe('stepping along a track', () => {
  const frames = [0, 0.25, 0.5, 0.75, 1];
  it('finds the entry at or before t, within a tolerance for a rounded t', () => {
    expect(indexAtOrBefore(frames, 0.6)).toBe(2);
    expect(indexAtOrBefore(frames, 0.5)).toBe(2);
    expect(indexAtOrBefore(frames, -1)).toBe(0);
    // Frame 1 of 30 a second is at 0.03333…, which the URL writes as 0.0333: still that frame.
    expect(indexAtOrBefore([0, 1 / 30, 2 / 30], 0.0333)).toBe(0);
    expect(indexAtOrBefore([0, 1 / 30, 2 / 30], 0.0333, 5e-5)).toBe(1);
    expect(indexAtOrBefore([0, 1 / 30, 2 / 30], 0.0332, 5e-5)).toBe(0);
  });

  it('steps to the next entry strictly after t, or the one strictly before', () => {
    expect(stepTime(frames, 0.5, 1)).toBe(0.75);
    expect(stepTime(frames, 0.5, -1)).toBe(0.25);
    expect(stepTime(frames, 0.6, -1)).toBe(0.5);
    expect(stepTime(frames, 1, 1)).toBeNull();
    expect(stepTime(frames, 0, -1)).toBeNull();
    // A t rounded to 4 decimals is on the frame 1/3 = 0.33333…
    expect(stepTime([0, 1 / 3, 2 / 3, 1], 0.3333, 1, 5e-5)).toBeCloseTo(2 / 3, 12);
  });
});

describe('key edits', () => {
  it('puts a new key in at t, in time order, but not on a key or outside (0, 1)', () => {
    expect(insertKey(['a', 'b', 'c'], times, 0.5, 'new')).toEqual({
      keys: ['a', 'b', 'new', 'c'],
      times: [0, 0.25, 0.5, 1],
      index: 2,
    });
    expect(insertKey(['a', 'b', 'c'], times, 0.1, 'new')?.index).toBe(1);
    expect(insertKey(['a', 'b', 'c'], times, 0.25, 'new')).toBeNull();
    expect(insertKey(['a', 'b', 'c'], times, 0.25004, 'new', 5e-5)).toBeNull();
    expect(insertKey(['a', 'b', 'c'], times, 0, 'new')).toBeNull();
    expect(insertKey(['a', 'b', 'c'], times, 1, 'new')).toBeNull();
  });

  it('leaves a linear track as it was when the new key is the track’s own value at t', () => {
    fc.assert(
      fc.property(track, fc.double({ min: 0.01, max: 0.99, noNaN: true }), t01, (tr, at, probe) => {
        const value = sampleChannels({ ...tr, interpolation: 'linear' }, at);
        const inserted = insertKey(tr.keys, tr.times, at, value, 1e-9);
        if (!inserted) return;
        const before = sampleChannels({ ...tr, interpolation: 'linear' }, probe);
        const after = sampleChannels({ times: inserted.times, keys: inserted.keys, interpolation: 'linear' }, probe);
        after.forEach((v, c) => expect(v).toBeCloseTo(before[c]!, 6));
      }),
    );
  });

  it('takes a key out, stretching the times back onto [0, 1] when it was an end key', () => {
    expect(removeKey(['a', 'b', 'c'], times, 1)).toEqual({ keys: ['a', 'c'], times: [0, 1] });
    expect(removeKey(['a', 'b', 'c', 'd'], [0, 0.25, 0.5, 1], 0)).toEqual({
      keys: ['b', 'c', 'd'],
      times: [0, 1 / 3, 1],
    });
    expect(removeKey(['a', 'b', 'c', 'd'], [0, 0.5, 0.75, 1], 3)).toEqual({
      keys: ['a', 'b', 'c'],
      times: [0, 0.5 / 0.75, 1],
    });
    expect(removeKey(['a', 'b'], [0, 1], 0)).toBeNull();
    expect(removeKey(['a', 'b', 'c'], times, 3)).toBeNull();
    expect(removeKey(['a', 'b', 'c'], times, 1, 3)).toBeNull();
  });

  it('moves an inner key in time between its neighbours, never an end key', () => {
    expect(moveKeyTime(times, 1, 0.6, 0.01)).toEqual([0, 0.6, 1]);
    expect(moveKeyTime(times, 1, 2, 0.01)).toEqual([0, 0.99, 1]);
    expect(moveKeyTime(times, 1, -2, 0.01)).toEqual([0, 0.01, 1]);
    expect(moveKeyTime(times, 0, 0.5, 0.01)).toEqual(times);
    expect(moveKeyTime(times, 2, 0.5, 0.01)).toEqual(times);
    expect(moveKeyTime(times, 1, Number.NaN, 0.01)).toEqual(times);
  });

  it('knows evenly spaced times', () => {
    expect(evenlySpaced([0, 0.5, 1])).toBe(true);
    expect(evenlySpaced([0, 1 / 3, 2 / 3, 1])).toBe(true);
    expect(evenlySpaced(times)).toBe(false);
    expect(evenlySpaced([0])).toBe(false);
  });
});
