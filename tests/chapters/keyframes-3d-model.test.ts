/** The 3D keyframe chapter's model: the six channels, the seven samples, linear against Catmull–Rom, the pose at t. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';
import {
  CURVE_SAMPLES,
  keyframes3dModel,
  params,
  publishKeyframes3d,
  type Keyframes3dState,
} from '../../src/chapters/keyframes-3d/model';
import { anglesToRadians, eulerToMatrix } from '../../src/math/euler';
import { sampleChannels } from '../../src/math/keyframes';
import { trackTime } from '../../src/app/track';

const DEFAULTS = parseParams(params, new URLSearchParams()).state;
const state = (patch: Partial<Keyframes3dState> = {}): Keyframes3dState => ({ ...DEFAULTS, ...patch });
const close = (a: readonly number[], b: readonly number[], digits = 9) =>
  a.forEach((v, i) => expect(v).toBeCloseTo(b[i]!, digits));

describe('the lecture’s seven teapots', () => {
  it('sample the six graphs at i/6, both ends included, and the ends are the first and last keys', () => {
    const { curves } = keyframes3dModel(state());
    expect(curves.sampleTimes).toEqual([0, 1 / 6, 2 / 6, 3 / 6, 4 / 6, 5 / 6, 1]);
    expect(curves.samples[0]!.values).toEqual(DEFAULTS.keys[0]);
    expect(curves.samples[6]!.values).toEqual(DEFAULTS.keys[3]);
    // Four evenly spaced keys: samples 2 and 4 fall on k₁ and k₂.
    expect(curves.samples[2]!.values).toEqual(DEFAULTS.keys[1]);
    expect(curves.samples[4]!.values).toEqual(DEFAULTS.keys[2]);
    expect(curves.curve).toHaveLength(CURVE_SAMPLES);
  });

  it('take N samples when asked, and keep the curves while only t changes', () => {
    expect(keyframes3dModel(state({ samples: 2 })).curves.sampleTimes).toEqual([0, 1]);
    expect(keyframes3dModel(state({ samples: 30 })).curves.samples).toHaveLength(30);
    const a = keyframes3dModel(state({ t: 0.2 }));
    expect(keyframes3dModel(state({ t: 0.7, key: 2 })).curves).toBe(a.curves);
  });
});

describe('the pose at t', () => {
  it('is halfway between the keys in the middle of a segment, channel by channel (linear)', () => {
    const model = keyframes3dModel(state({ times: [0, 0.25, 0.5, 1], t: 0.125 }));
    expect(model.segment).toEqual({ index: 0, u: 0.5 });
    close(model.now.values, [-2, 0.75, 0.25, 0, 30, 15]);
    expect(model.now.position).toEqual({ x: -2, y: 0.75, z: 0.25 });
  });

  it('turns the teapot by the interpolated angles combined in the order', () => {
    const model = keyframes3dModel(state({ t: 0.4, order: 'ZXY' }));
    const [, , , ax, ay, az] = model.now.values;
    close(model.now.rotation, eulerToMatrix(anglesToRadians({ x: ax!, y: ay!, z: az! }), 'ZXY'), 12);
    // The order changes the rotation, not the angles.
    expect(keyframes3dModel(state({ t: 0.4 })).now.values).toEqual(model.now.values);
    expect(keyframes3dModel(state({ t: 0.4 })).now.rotation).not.toEqual(model.now.rotation);
  });

  it('at a key, makes the segment that starts there current and gives that key', () => {
    const model = keyframes3dModel(state({ times: [0, 0.25, 0.5, 1], t: 0.5 }));
    expect(model.segment).toEqual({ index: 2, u: 0 });
    expect(model.now.values).toEqual(DEFAULTS.keys[2]);
    expect(model.onSample).toBe(true);
    expect(model.sample).toBe(3);
    // A key at 1/3, with t as the URL writes it (0.3333), is still that key.
    const third = keyframes3dModel(state({ t: 0.3333, interp: 'cubic' }));
    expect(third.segment).toEqual({ index: 1, u: 0 });
    expect(third.now.values).toEqual(DEFAULTS.keys[1]);
  });
});

describe('higher-order interpolation', () => {
  it('still passes through every key, but bends between them', () => {
    const linear = keyframes3dModel(state({ t: 0.125, times: [0, 0.25, 0.5, 1] }));
    const cubic = keyframes3dModel(state({ t: 0.125, times: [0, 0.25, 0.5, 1], interp: 'cubic' }));
    expect(cubic.now.values).not.toEqual(linear.now.values);
    [0, 0.25, 0.5, 1].forEach((t, i) =>
      expect(keyframes3dModel(state({ t, times: [0, 0.25, 0.5, 1], interp: 'cubic' })).now.values).toEqual(
        DEFAULTS.keys[i],
      ),
    );
    // Both the graphs and the teapots change.
    expect(cubic.curves.samples[1]!.values).not.toEqual(linear.curves.samples[1]!.values);
  });

  it('is the Hermite form with Catmull–Rom tangents the formula shows', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const model = keyframes3dModel(state({ t, interp: 'cubic' }));
        if (model.form.kind !== 'cubic') throw new Error('cubic expected');
        const {
          from,
          to,
          h,
          tangentFrom,
          tangentTo,
          weights: [w0, w1, w2, w3],
        } = model.form;
        const hermite = from.map((a, c) => w0 * a + w1 * h * tangentFrom[c]! + w2 * to[c]! + w3 * h * tangentTo[c]!);
        close(hermite, model.now.values, 9);
        close(
          model.now.values,
          sampleChannels(
            { times: model.times, keys: DEFAULTS.keys, interpolation: 'cubic' },
            trackTime(model.times, t),
          ),
          12,
        );
      }),
    );
  });

  it('takes its tangents from the neighbouring keys: m₁ = (p₂ − p₀)/(t₂ − t₀)', () => {
    const model = keyframes3dModel(state({ t: 0.5, interp: 'cubic' }));
    if (model.form.kind !== 'cubic') throw new Error('cubic expected');
    // Segment k₁ → k₂ (t = ½ is inside it): the tangent at k₁ spans k₀ to k₂, two thirds of the track.
    close(model.form.tangentFrom, [
      (1 - -3) / (2 / 3),
      (-0.5 - 0) / (2 / 3),
      (-0.5 - 0) / (2 / 3),
      45 * 1.5,
      120 * 1.5,
      0,
    ]);
  });
});

it('publishes the segment, u, the pose and the samples', () => {
  const published = publishKeyframes3d(keyframes3dModel(state({ t: 0.5 })));
  expect(published).toMatchObject({ segment: 1, keyTimes: [0, 1 / 3, 2 / 3, 1] });
  expect(published.u).toBeCloseTo(0.5, 12);
  expect(published.samplePoses).toHaveLength(7);
});
