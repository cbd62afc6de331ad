/** The lecture's own numbers (quaternion-lecture.txt), checked to 1e-12. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { eulerToMatrix } from '../../src/math/euler';
import { multiplyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../src/math/matrix';
import { fromRotationMatrix, toMatrix4 } from '../../src/math/quaternion';
import { DEG, angle, expectMatClose, expectSameRotation, unitQuat } from './helpers';

const S2 = Math.SQRT2,
  S3 = Math.sqrt(3);

describe('Euler transforms', () => {
  // The slide's three factors and their product.
  const rz: Mat3 = [S2 / 2, S2 / 2, 0, -S2 / 2, S2 / 2, 0, 0, 0, 1];
  const ry: Mat3 = [1 / 2, 0, S3 / 2, 0, 1, 0, -S3 / 2, 0, 1 / 2];
  const rx: Mat3 = [1, 0, 0, 0, S2 / 2, -S2 / 2, 0, S2 / 2, S2 / 2];
  const product: Mat3 = [
    S2 / 4,
    (2 + S3) / 4,
    (-2 + S3) / 4,
    -S2 / 4,
    (2 - S3) / 4,
    (-2 - S3) / 4,
    -S3 / 2,
    S2 / 4,
    S2 / 4,
  ];

  it('the factors are Rz(−45°), Ry(60°), Rx(45°)', () => {
    expectMatClose(rotationZ(-45 * DEG), rz, 1e-15);
    expectMatClose(rotationY(60 * DEG), ry, 1e-15);
    expectMatClose(rotationX(45 * DEG), rx, 1e-15);
  });

  it('Rz(−45°) Ry(60°) Rx(45°) is the slide matrix (√2/4, (2+√3)/4, …)', () => {
    expectMatClose(multiplyMat3(multiplyMat3(rz, ry), rx), product, 1e-12);
    // It is order=xyz with x = 45°, y = 60°, z = −45° (DESIGN), i.e. three.js 'ZYX'.
    const a = { x: 45 * DEG, y: 60 * DEG, z: -45 * DEG };
    expectMatClose(eulerToMatrix(a, 'xyz'), product, 1e-12);
    expectMatClose(eulerToMatrix(a, 'ZYX'), product, 1e-12);
  });

  it('the order matters: y, x, z gives a different orientation', () => {
    const a = { x: 45 * DEG, y: 60 * DEG, z: -45 * DEG };
    const d = eulerToMatrix(a, 'yxz').map((v, i) => Math.abs(v - product[i]!));
    expect(Math.max(...d)).toBeGreaterThan(0.1);
  });
});

describe('quaternion and matrix', () => {
  it('the 4×4 trace is 4q_w² (the sum of all diagonal elements)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = toMatrix4(q);
        expect(m[0] + m[5] + m[10] + m[15]).toBeCloseTo(4 * q.w * q.w, 14);
      }),
    );
  });

  it('m21 − m12 = 4 q_w q_z, and likewise for q_x and q_y (1-based, as the slide)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = toMatrix4(q);
        const at = (i: number, j: number) => m[4 * (i - 1) + (j - 1)]!;
        expect(at(2, 1) - at(1, 2)).toBeCloseTo(4 * q.w * q.z, 14);
        expect(at(3, 2) - at(2, 3)).toBeCloseTo(4 * q.w * q.x, 14);
        expect(at(1, 3) - at(3, 1)).toBeCloseTo(4 * q.w * q.y, 14);
      }),
    );
  });

  it('the trace method recovers q (where q_w is not small), as fromRotationMatrix does', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        fc.pre(Math.abs(q.w) > 0.3);
        const m = toMatrix4(q);
        const at = (i: number, j: number) => m[4 * (i - 1) + (j - 1)]!;
        const w = Math.sqrt(m[0] + m[5] + m[10] + m[15]) / 2;
        const lecture = {
          x: (at(3, 2) - at(2, 3)) / (4 * w),
          y: (at(1, 3) - at(3, 1)) / (4 * w),
          z: (at(2, 1) - at(1, 2)) / (4 * w),
          w,
        };
        expectSameRotation(lecture, q, 1e-13);
        expectSameRotation(fromRotationMatrix(m), lecture, 1e-13);
      }),
    );
  });
});

describe('gimbal lock (the Wikipedia example on the slide)', () => {
  it('at β = π/2, Rx(α)Ry(β)Rz(γ) depends only on α + γ', () => {
    fc.assert(
      fc.property(angle(Math.PI), angle(Math.PI), angle(Math.PI), (al, ga, d) => {
        const m = (a: number, g: number) =>
          multiplyMat3(multiplyMat3(rotationX(a), rotationY(Math.PI / 2)), rotationZ(g));
        const s = Math.sin(al + ga),
          c = Math.cos(al + ga);
        expectMatClose(m(al, ga), [0, 0, 1, s, c, 0, -c, s, 0], 1e-15 * 4);
        expectMatClose(m(al + d, ga - d), m(al, ga), 1e-14);
      }),
    );
  });
});
