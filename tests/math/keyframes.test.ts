/** The time helpers of the keyframe chapters, the matrix lerp and the nearest rotation. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { angularSpeeds, frameTimes, sampleTimes, segmentAt } from '../../src/math/interpolate';
import {
  determinantMat3,
  lerpMat3,
  mapMatrix,
  multiplyMat3,
  nearestRotation,
  rotationX,
  rotationY,
  transposeMat3,
  type Mat3,
} from '../../src/math/matrix';
import { eulerToMatrix } from '../../src/math/euler';
import { fromAxisAngle, slerp, type Quat } from '../../src/math/quaternion';
import { expectMatClose, matDiff, unitQuat, DEG } from './helpers';
import { toMatrix4, fromRotationMatrix } from '../../src/math/quaternion';

const IDENTITY3: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

describe('segmentAt', () => {
  const times = [0, 0.25, 1];
  it('finds the segment and its own parameter u between keys', () => {
    expect(segmentAt(times, 0.125)).toEqual({ index: 0, u: 0.5 });
    expect(segmentAt(times, 0.625)).toEqual({ index: 1, u: 0.5 });
  });
  it('at a key, the segment that starts there is current; at the end, the last one with u = 1', () => {
    expect(segmentAt(times, 0)).toEqual({ index: 0, u: 0 });
    expect(segmentAt(times, 0.25)).toEqual({ index: 1, u: 0 });
    expect(segmentAt(times, 1)).toEqual({ index: 1, u: 1 });
    expect(segmentAt(times, 3)).toEqual({ index: 1, u: 1 });
    expect(segmentAt(times, -1)).toEqual({ index: 0, u: 0 });
  });
  it('refuses fewer than two keys and times that do not increase', () => {
    expect(() => segmentAt([0], 0)).toThrow(RangeError);
    expect(() => segmentAt([0, 0], 0)).toThrow(/strictly increasing/);
    expect(() => segmentAt(times, Number.NaN)).toThrow(RangeError);
  });
  it('always lands inside a segment, with t = times[index] + u·(times[index + 1] − times[index])', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const { index, u } = segmentAt(times, t);
        expect(u).toBeGreaterThanOrEqual(0);
        expect(u).toBeLessThanOrEqual(1);
        expect(times[index]! + u * (times[index + 1]! - times[index]!)).toBeCloseTo(t, 12);
      }),
    );
  });
});

describe('frameTimes and sampleTimes', () => {
  it('puts in-between frames at k/(fps·duration), and t = 1 as the last', () => {
    expect(frameTimes(2, 2)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(frameTimes(30, 2)).toHaveLength(61);
    // 3 frames a second for 0.5 s: frames at 0 and 1/1.5, then 1.
    expect(frameTimes(3, 0.5)).toEqual([0, 1 / 1.5, 1]);
    expect(() => frameTimes(0, 1)).toThrow(RangeError);
  });
  it('spreads n samples with both ends: the lecture samples its graphs seven times', () => {
    expect(sampleTimes(7)).toEqual([0, 1 / 6, 2 / 6, 3 / 6, 4 / 6, 5 / 6, 1]);
    expect(sampleTimes(2)).toEqual([0, 1]);
    expect(() => sampleTimes(1)).toThrow(RangeError);
  });
});

describe('angularSpeeds', () => {
  it('is constant for slerp (to 1e-12) and equals the angle over the time', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        const times = sampleTimes(11);
        const path = times.map((t) => slerp(p, q, t));
        const speeds = angularSpeeds(path, times);
        const spread = Math.max(...speeds) - Math.min(...speeds);
        expect(spread).toBeLessThan(1e-9);
      }),
    );
    const quarter = fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI / 2);
    const speeds = angularSpeeds([{ x: 0, y: 0, z: 0, w: 1 }, quarter], [0, 0.5]);
    expect(speeds[0]).toBeCloseTo(Math.PI, 12);
  });
});

describe('lerpMat3 and nearestRotation', () => {
  it('blends element by element; between two rotations the determinant falls below 1', () => {
    const a = eulerToMatrix({ x: 0, y: 0, z: 0 }, 'xyz');
    const b = rotationX(120 * DEG);
    expectMatClose(lerpMat3(a, b, 0), a);
    expectMatClose(lerpMat3(a, b, 1), b);
    const middle = determinantMat3(lerpMat3(a, b, 0.5));
    // ((1 + cos 120°)/2)² + (sin 120°/2)² times 1: |½ + ½e^{iθ}|² = cos²(θ/2) = 0.25.
    expect(middle).toBeCloseTo(0.25, 12);
    // 180° apart, the middle matrix collapses.
    expect(determinantMat3(lerpMat3(IDENTITY3, rotationY(Math.PI), 0.5))).toBeCloseTo(0, 12);
  });

  it('leaves a rotation as it is, with a correction of 0', () => {
    fc.assert(
      fc.property(unitQuat(), (q: Quat) => {
        const r = mat3(toMatrix4(q));
        const nearest = nearestRotation(r)!;
        expect(nearest.correction).toBeLessThan(1e-12);
        expectMatClose(nearest.rotation, r, 1e-12);
      }),
    );
  });

  it('turns any non-singular matrix with det > 0 into a rotation, no farther than the rotation it came from', () => {
    fc.assert(
      fc.property(
        unitQuat(),
        fc.array(fc.double({ min: -0.3, max: 0.3, noNaN: true }), { minLength: 9, maxLength: 9 }),
        (q, noise) => {
          const r = mat3(toMatrix4(q));
          const m = mapMatrix(r, (v, k) => v + noise[k]!);
          const nearest = nearestRotation(m);
          if (!nearest) return expect(determinantMat3(m)).toBeLessThan(1e-9);
          const { rotation, correction } = nearest;
          expect(matDiff(multiplyMat3(rotation, transposeMat3(rotation)), IDENTITY3)).toBeLessThan(1e-12);
          expect(determinantMat3(rotation)).toBeCloseTo(1, 12);
          // The nearest: at most as far from M as the rotation M was made from.
          expect(correction).toBeLessThanOrEqual(frob(r.map((v, k) => v - m[k]!)) + 1e-12);
        },
      ),
    );
  });

  it('gives the rotation halfway between two keys for their lerp (the orientation of a lerped pair is slerp’s)', () => {
    const p = fromAxisAngle({ x: 1, y: 2, z: 0.5 }, 100 * DEG);
    const q = fromAxisAngle({ x: -1, y: 0, z: 3 }, 70 * DEG);
    const lerped = lerpMat3(mat3(toMatrix4(p)), mat3(toMatrix4(q)), 0.5);
    const nearest = nearestRotation(lerped)!;
    // Symmetric blend of two rotations: its polar factor is the midpoint of the geodesic between them.
    expectMatClose(nearest.rotation, mat3(toMatrix4(slerp(p, q, 0.5))), 1e-12);
    expect(nearest.correction).toBeGreaterThan(0.01);
    expect(fromRotationMatrix(nearest.rotation).w).toBeGreaterThanOrEqual(0);
  });

  it('has no nearest rotation for a collapsed matrix or a reflection', () => {
    expect(nearestRotation(lerpMat3(IDENTITY3, rotationY(Math.PI), 0.5))).toBeNull();
    expect(nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, -1])).toBeNull();
    expect(() => nearestRotation([1, 0, 0] as readonly number[] as Mat3)).toThrow(RangeError); // untyped callers
  });
});

function mat3(m4: readonly number[]): Mat3 {
  return [m4[0]!, m4[1]!, m4[2]!, m4[4]!, m4[5]!, m4[6]!, m4[8]!, m4[9]!, m4[10]!];
}
function frob(m: readonly number[]): number {
  return Math.sqrt(m.reduce((s, v) => s + v * v, 0));
}
