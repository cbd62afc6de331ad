import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { eulerToQuat, quatToEuler } from '../../src/math/euler';
import {
  catmullRom,
  hermite,
  lerpScalar,
  lerpVec3,
  sampleQuatTrack,
  sampleScalarTrack,
  sampleVec3Track,
  squad,
  squadControlPoint,
  type QuatTrack,
  type ScalarInterpolation,
} from '../../src/math/interpolate';
import {
  angleBetween,
  conjugate,
  dot,
  fromAxisAngle,
  log,
  multiply,
  negate,
  nlerp,
  slerp,
  type Quat,
} from '../../src/math/quaternion';
import { DEG, expectQuatClose, expectSameRotation, expectVecClose, unitQuat } from './helpers';

const RUNS = { numRuns: 200 };
const num = fc.double({ min: -100, max: 100, noNaN: true });

/** Strictly increasing, unevenly spaced times. */
const timesArb = (n: number) =>
  fc
    .array(fc.double({ min: 0.05, max: 3, noNaN: true }), { minLength: n, maxLength: n })
    .map((gaps) => gaps.reduce<number[]>((acc, g) => [...acc, (acc[acc.length - 1] ?? -1) + g], []));

describe('lerp (the lecture: p(t) = (1 − t)p₀ + t p₁, θ(t) = (1 − t)θ₀ + tθ₁)', () => {
  it('is exact at the ends and linear between', () => {
    fc.assert(
      fc.property(num, num, fc.double({ min: -2, max: 3, noNaN: true }), (a, b, t) => {
        expect(lerpScalar(a, b, 0) === a).toBe(true); // exact (+0 and −0 alike)
        expect(lerpScalar(a, b, 1) === b).toBe(true);
        expect(lerpScalar(a, b, t)).toBeCloseTo(a + (b - a) * t, 9);
      }),
      RUNS,
    );
    expectVecClose(lerpVec3({ x: 0, y: 2, z: -4 }, { x: 10, y: 0, z: 4 }, 0.25), { x: 2.5, y: 1.5, z: -2 }, 0);
  });
});

describe('number tracks', () => {
  const track = (interpolation: ScalarInterpolation) => ({ times: [0, 1, 3], values: [10, 20, 0], interpolation });

  it('step holds each key until the next; linear interpolates; all hold their end values outside the keys', () => {
    expect(sampleScalarTrack(track('step'), 0.99)).toBe(10);
    expect(sampleScalarTrack(track('step'), 1)).toBe(20);
    expect(sampleScalarTrack(track('step'), 2.9)).toBe(20);
    expect(sampleScalarTrack(track('linear'), 0.5)).toBe(15);
    expect(sampleScalarTrack(track('linear'), 2)).toBe(10);
    for (const mode of ['step', 'linear', 'cubic'] as const) {
      expect(sampleScalarTrack(track(mode), -5)).toBe(10);
      expect(sampleScalarTrack(track(mode), 3)).toBe(0);
      expect(sampleScalarTrack(track(mode), 99)).toBe(0);
      expect(sampleScalarTrack({ times: [2], values: [7], interpolation: mode }, 0)).toBe(7);
    }
  });

  it('every mode passes through every key', () => {
    fc.assert(
      fc.property(
        timesArb(5),
        fc.array(num, { minLength: 5, maxLength: 5 }),
        fc.constantFrom<ScalarInterpolation>('step', 'linear', 'cubic'),
        (times, values, interpolation) => {
          times.forEach((t, i) => expect(sampleScalarTrack({ times, values, interpolation }, t)).toBe(values[i]));
        },
      ),
      RUNS,
    );
  });

  it('Catmull–Rom with interval-scaled tangents reproduces linear motion exactly, even for uneven keys', () => {
    fc.assert(
      fc.property(timesArb(6), num, num, fc.double({ min: 0, max: 1, noNaN: true }), (times, a, b, f) => {
        const values = times.map((t) => a * t + b);
        const time = times[0]! + f * (times[5]! - times[0]!);
        expect(catmullRom(times, values, time)).toBeCloseTo(a * time + b, 9);
      }),
      RUNS,
    );
  });

  it('Catmull–Rom is C¹: the slope is continuous at inner keys and equals (p₊ − p₋)/(t₊ − t₋) there', () => {
    fc.assert(
      fc.property(timesArb(4), fc.array(num, { minLength: 4, maxLength: 4 }), (times, values) => {
        const f = (t: number) => catmullRom(times, values, t);
        // Second-order one-sided differences, from the left and from the right of each key.
        const e = 1e-6;
        const slopeRight = (t: number) => (-3 * f(t) + 4 * f(t + e) - f(t + 2 * e)) / (2 * e);
        const slopeLeft = (t: number) => (3 * f(t) - 4 * f(t - e) + f(t - 2 * e)) / (2 * e);
        const close = (a: number, b: number) => expect(Math.abs(a - b)).toBeLessThan(1e-5 * (1 + Math.abs(b)));
        for (const i of [1, 2]) {
          const t = times[i]!;
          const expected = (values[i + 1]! - values[i - 1]!) / (times[i + 1]! - times[i - 1]!);
          close(slopeLeft(t), expected);
          close(slopeRight(t), expected);
        }
        // One-sided at the ends.
        close(slopeRight(times[0]!), (values[1]! - values[0]!) / (times[1]! - times[0]!));
        close(slopeLeft(times[3]!), (values[3]! - values[2]!) / (times[3]! - times[2]!));
      }),
      RUNS,
    );
  });

  it('hermite is the cubic with the given end values and tangents', () => {
    expect(hermite(1, 0, 5, 0, 0)).toBe(1);
    expect(hermite(1, 0, 5, 0, 1)).toBe(5);
    expect(hermite(0, 1, 1, 1, 0.3)).toBeCloseTo(0.3, 15); // p(u) = u
    expect(hermite(0, 0, 0, 1, 0.5)).toBeCloseTo(-0.125, 15); // u³ − u²
  });

  it('vector tracks are number tracks per component', () => {
    fc.assert(
      fc.property(
        timesArb(4),
        fc.array(fc.tuple(num, num, num), { minLength: 4, maxLength: 4 }),
        fc.double({ min: -1, max: 12, noNaN: true }),
        fc.constantFrom<ScalarInterpolation>('step', 'linear', 'cubic'),
        (times, vs, time, interpolation) => {
          const values = vs.map(([x, y, z]) => ({ x, y, z }));
          const v = sampleVec3Track({ times, values, interpolation }, time);
          for (const [c, i] of [
            ['x', 0],
            ['y', 1],
            ['z', 2],
          ] as const) {
            expect(v[c]).toBeCloseTo(
              sampleScalarTrack({ times, values: vs.map((p) => p[i]), interpolation }, time),
              10,
            );
          }
        },
      ),
      RUNS,
    );
  });

  it.each([
    ['no keys', () => sampleScalarTrack({ times: [], values: [], interpolation: 'linear' }, 0), /at least one key/],
    [
      'lengths differ',
      () => sampleScalarTrack({ times: [0, 1], values: [1], interpolation: 'linear' }, 0),
      /2 times but 1 values/,
    ],
    [
      'times repeat',
      () => sampleScalarTrack({ times: [0, 1, 1], values: [1, 2, 3], interpolation: 'linear' }, 0),
      /strictly increasing.*times\[2\] = 1 follows 1/,
    ],
    [
      'times decrease',
      () =>
        sampleVec3Track(
          {
            times: [1, 0],
            values: [
              { x: 0, y: 0, z: 0 },
              { x: 0, y: 0, z: 0 },
            ],
            interpolation: 'cubic',
          },
          0,
        ),
      /strictly increasing/,
    ],
    [
      'NaN time key',
      () => sampleScalarTrack({ times: [0, NaN], values: [1, 2], interpolation: 'linear' }, 0),
      /times\[1\] is NaN/,
    ],
    [
      'NaN sample time',
      () => sampleScalarTrack({ times: [0, 1], values: [1, 2], interpolation: 'linear' }, NaN),
      /time is NaN/,
    ],
    [
      'Infinity value',
      () => sampleScalarTrack({ times: [0, 1], values: [1, Infinity], interpolation: 'linear' }, 0),
      /values\[1\] is Infinity/,
    ],
    [
      'NaN vector',
      () => sampleVec3Track({ times: [0], values: [{ x: 0, y: NaN, z: 0 }], interpolation: 'linear' }, 0),
      /values\[0\]\.y is NaN/,
    ],
    [
      'unknown mode',
      () => sampleScalarTrack({ times: [0, 1], values: [1, 2], interpolation: 'quadratic' as ScalarInterpolation }, 0),
      /unknown interpolation "quadratic"/,
    ],
  ])('%s: RangeError', (_name, fn, message) => {
    expect(fn).toThrow(RangeError);
    expect(fn).toThrow(message);
  });
});

describe('orientation tracks', () => {
  const keysArb = fc.array(unitQuat(), { minLength: 2, maxLength: 5 });

  it('slerp and nlerp modes are slerp/nlerp between neighbouring keys; ends held', () => {
    fc.assert(
      fc.property(keysArb, fc.double({ min: 0, max: 1, noNaN: true }), (values, f) => {
        const times = values.map((_, i) => i * 2);
        const time = f * times[times.length - 1]!;
        const k = Math.min(Math.floor(time / 2), values.length - 2);
        const u = time / 2 - k;
        for (const [mode, fn] of [
          ['slerp', slerp],
          ['nlerp', nlerp],
        ] as const) {
          const s = sampleQuatTrack({ times, values, interpolation: mode }, time);
          expectSameRotation(s, fn(values[k]!, values[k + 1]!, u), 1e-12);
          expectSameRotation(sampleQuatTrack({ times, values, interpolation: mode }, -1), values[0]!, 0);
          expectSameRotation(
            sampleQuatTrack({ times, values, interpolation: mode }, 100),
            values[values.length - 1]!,
            0,
          );
        }
      }),
      RUNS,
    );
  });

  it('keys are aligned to one hemisphere, so the sampled path is continuous on S³ across keys', () => {
    const a = fromAxisAngle({ x: 0, y: 0, z: 1 }, 0);
    const b = negate(fromAxisAngle({ x: 0, y: 0, z: 1 }, 60 * DEG)); // the same rotation as +b, on the far side
    const c = fromAxisAngle({ x: 0, y: 0, z: 1 }, 120 * DEG);
    for (const interpolation of ['slerp', 'nlerp', 'squad'] as const) {
      const track: QuatTrack = { times: [0, 1, 2], values: [a, b, c], interpolation };
      const before = sampleQuatTrack(track, 1 - 1e-9),
        at = sampleQuatTrack(track, 1),
        after = sampleQuatTrack(track, 1 + 1e-9);
      expect(dot(before, at)).toBeGreaterThan(1 - 1e-12);
      expect(dot(at, after)).toBeGreaterThan(1 - 1e-12);
      expectSameRotation(at, b, 1e-15);
    }
  });

  it('squad passes through every key and is C¹ in the segment parameter: for even keys, smooth in time', () => {
    fc.assert(
      fc.property(fc.array(unitQuat(), { minLength: 4, maxLength: 4 }), fc.boolean(), (values, even) => {
        const times = even ? [0, 1, 2, 3] : [0, 1, 2.5, 3];
        const track: QuatTrack = { times, values, interpolation: 'squad' };
        times.forEach((t, i) => expectSameRotation(sampleQuatTrack(track, t), values[i]!, 1e-12));
        // Body angular velocity ω ≈ 2·log(q(t)* q(t + e))/e, from either side of an inner key.
        const e = 1e-6;
        const omega = (t0: number) => {
          const q0 = sampleQuatTrack(track, t0),
            q1 = sampleQuatTrack(track, t0 + e);
          const l = log(multiply(conjugate(q0), dot(q0, q1) < 0 ? negate(q1) : q1));
          return { x: (2 * l.x) / e, y: (2 * l.y) / e, z: (2 * l.z) / e };
        };
        for (const i of [1, 2]) {
          // Shoemake's control points ignore time: per unit of u the velocities agree, so
          // per unit time they differ by the ratio of the two intervals (1 for even keys).
          const hl = times[i]! - times[i - 1]!,
            hr = times[i + 1]! - times[i]!;
          const left = omega(times[i]! - e),
            right = omega(times[i]!);
          const scale = 1 + Math.hypot(left.x, left.y, left.z) * hl;
          expectVecClose(
            { x: left.x * hl, y: left.y * hl, z: left.z * hl },
            { x: right.x * hr, y: right.y * hr, z: right.z * hr },
            1e-3 * scale,
          );
        }
      }),
      { numRuns: 100 },
    );
  });

  it('squad(q0, s0, s1, q1, t) is q0 at 0 and q1 at 1; with two keys it stays on their great circle', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (q0, q1a, t) => {
        const q1 = dot(q0, q1a) < 0 ? negate(q1a) : q1a;
        const s0 = squadControlPoint(q0, q0, q1),
          s1 = squadControlPoint(q0, q1, q1);
        expectQuatClose(squad(q0, s0, s1, q1, 0), q0, 1e-15);
        expectQuatClose(squad(q0, s0, s1, q1, 1), q1, 1e-12);
        const s = squad(q0, s0, s1, q1, t);
        // On the circle: the rotation from q0 to s has the axis of the rotation from q0 to q1.
        const r = multiply(conjugate(q0), s),
          r1 = multiply(conjugate(q0), q1);
        const cross = Math.hypot(r.y * r1.z - r.z * r1.y, r.z * r1.x - r.x * r1.z, r.x * r1.y - r.y * r1.x);
        expect(cross).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it("squadControlPoint takes its neighbours on q's hemisphere: −prev, −next give the same point", () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), unitQuat(), (a, b, c) => {
        // At a dot of exactly 0 (keys a half turn apart) both hemispheres are equally near: no rule can be continuous there.
        fc.pre(Math.abs(dot(a, b)) > 1e-9 && Math.abs(dot(b, c)) > 1e-9);
        expectQuatClose(squadControlPoint(negate(a), b, negate(c)), squadControlPoint(a, b, c), 1e-12);
      }),
      RUNS,
    );
  });

  it("euler-lerp lerps the keys' Euler angles — and goes the long way where slerp does not", () => {
    const p = eulerToQuat({ x: 0, y: 0, z: 170 * DEG }, 'XYZ');
    const q = eulerToQuat({ x: 0, y: 0, z: -170 * DEG }, 'XYZ');
    const track: QuatTrack = { times: [0, 1], values: [p, q], interpolation: 'euler-lerp', order: 'XYZ' };
    const mid = sampleQuatTrack(track, 0.5);
    // Angles 170° → −170° pass through 0°: a 340° swing for a 20° change.
    expectSameRotation(mid, eulerToQuat({ x: 0, y: 0, z: 0 }, 'XYZ'), 1e-12);
    expect(angleBetween(slerp(p, q, 0.5), eulerToQuat({ x: 0, y: 0, z: Math.PI }, 'XYZ'))).toBeLessThan(1e-12);
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (a, b, u) => {
        const expected = eulerToQuat(
          {
            x: lerpScalar(quatToEuler(a, 'zxy').angles.x, quatToEuler(b, 'zxy').angles.x, u),
            y: lerpScalar(quatToEuler(a, 'zxy').angles.y, quatToEuler(b, 'zxy').angles.y, u),
            z: lerpScalar(quatToEuler(a, 'zxy').angles.z, quatToEuler(b, 'zxy').angles.z, u),
          },
          'zxy',
        );
        expectSameRotation(
          sampleQuatTrack({ times: [0, 1], values: [a, b], interpolation: 'euler-lerp', order: 'zxy' }, u),
          expected,
          1e-12,
        );
      }),
      RUNS,
    );
  });

  it.each([
    [
      'euler-lerp without an order',
      () => sampleQuatTrack({ times: [0, 1], values: [unit(), unit()], interpolation: 'euler-lerp' }, 0.5),
      /needs the track's order/,
    ],
    [
      'unknown mode',
      () => sampleQuatTrack({ times: [0], values: [unit()], interpolation: 'cubic' as 'slerp' }, 0),
      /unknown interpolation "cubic"/,
    ],
    [
      'NaN key',
      () => sampleQuatTrack({ times: [0], values: [{ x: NaN, y: 0, z: 0, w: 1 }], interpolation: 'slerp' }, 0),
      /values\[0\]\.x is NaN/,
    ],
    [
      'times not increasing',
      () => sampleQuatTrack({ times: [0, 0], values: [unit(), unit()], interpolation: 'slerp' }, 0),
      /strictly increasing/,
    ],
  ])('%s: RangeError', (_name, fn, message) => {
    expect(fn).toThrow(RangeError);
    expect(fn).toThrow(message);
  });
});

function unit(): Quat {
  return { x: 0, y: 0, z: 0, w: 1 };
}
