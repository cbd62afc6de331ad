import { describe, expect, it } from 'vitest';
import { EULER_ORDERS, eulerToMatrix } from '../../src/math/euler';
import { factorAxes, orientation, poseAfter, readings, sequence, toRadians } from '../../src/chapters/euler/model';

const close = (a: readonly number[], b: readonly number[], eps = 1e-12) => a.every((v, i) => Math.abs(v - b[i]!) < eps);
const lecture = { x: 45, y: 60, z: -45 };

describe('euler chapter model', () => {
  it('multiplies the factors as DESIGN says: xyz → Rz·Ry·Rx, XYZ → Rx·Ry·Rz', () => {
    expect(factorAxes('xyz')).toEqual(['z', 'y', 'x']);
    expect(factorAxes('XYZ')).toEqual(['x', 'y', 'z']);
    expect(factorAxes('yxz')).toEqual(['z', 'x', 'y']);
    expect(sequence('ZYX')).toEqual(['z', 'y', 'x']);
  });

  it('states both readings of an order', () => {
    expect(readings('xyz')).toEqual({ fixed: ['x', 'y', 'z'], body: ['Z', 'Y′', 'X″'] });
    expect(readings('ZYX')).toEqual({ fixed: ['x', 'y', 'z'], body: ['Z', 'Y′', 'X″'] });
    expect(readings('yxz')).toEqual({ fixed: ['y', 'x', 'z'], body: ['Z', 'X′', 'Y″'] });
  });

  it('shows the lecture matrix for order xyz, x = 45, y = 60, z = −45', () => {
    const r2 = Math.SQRT2, r3 = Math.sqrt(3);
    const slide = [r2 / 4, (2 + r3) / 4, (-2 + r3) / 4, -r2 / 4, (2 - r3) / 4, (-2 - r3) / 4, -r3 / 2, r2 / 4, r2 / 4];
    expect(close(orientation(lecture, 'xyz'), slide)).toBe(true);
  });

  it('ends every step-through at the concatenated matrix, in every order', () => {
    for (const order of EULER_ORDERS) {
      expect(close(poseAfter(lecture, order, 3), eulerToMatrix(toRadians(lecture), order)), order).toBe(true);
    }
  });

  it('passes through different poses in the two readings of one matrix', () => {
    // xyz first turns about the fixed x axis; its twin ZYX first about Z.
    expect(close(poseAfter(lecture, 'xyz', 1), poseAfter(lecture, 'ZYX', 1))).toBe(false);
    expect(close(poseAfter(lecture, 'xyz', 3), poseAfter(lecture, 'ZYX', 3))).toBe(true);
  });

  it('interpolates a step: half of the first rotation is the rotation by half the angle', () => {
    const half = poseAfter(lecture, 'xyz', 0, 0.5);
    expect(close(half, poseAfter({ x: 22.5, y: 0, z: 0 }, 'xyz', 1))).toBe(true);
    expect(close(poseAfter(lecture, 'xyz', 0), [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(true);
  });
});
