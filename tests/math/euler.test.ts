import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  GIMBAL_LOCK_THRESHOLD,
  collapsedAngle,
  eulerToMatrix,
  eulerToQuat,
  isEulerOrder,
  lockInfo,
  matrixToEuler,
  quatToEuler,
  twinOrder,
  type EulerAngles,
  type EulerOrder,
} from '../../src/math/euler';
import { multiplyMat3, rotationX, rotationY, rotationZ, type Mat3 } from '../../src/math/matrix';
import { angleBetween, fromRotationMatrix, negate, toMatrix4, type Quat } from '../../src/math/quaternion';
import { angle, expectMatClose, expectSameRotation, matDiff, unitQuat, upper3 } from './helpers';

const RUNS = { numRuns: 200 };
const R = { x: rotationX, y: rotationY, z: rotationZ } as const;
const orderArb = fc.constantFrom(...EULER_ORDERS);
const anglesArb = fc.record({ x: angle(Math.PI), y: angle(Math.PI), z: angle(Math.PI) });

/** The angle of an axis in an angles object. */
const of = (a: EulerAngles, axis: 'x' | 'y' | 'z') => a[axis];
/** Angles with the middle axis of `order` set to `middle`, the outer ones to `left` and `right`. */
function withLock(order: EulerOrder, left: number, middle: number, right: number): EulerAngles {
  const {
    middle: m,
    outer: [l, r],
  } = lockInfo(order);
  return { [l]: left, [m]: middle, [r]: right } as unknown as EulerAngles;
}
/** Wrap to (−π, π]. */
const wrap = (a: number) => Math.atan2(Math.sin(a), Math.cos(a));
/** Rotation distance between two matrices (via their quaternions). */
const matrixAngle = (a: Mat3, b: Mat3) => angleBetween(fromRotationMatrix(a), fromRotationMatrix(b));

describe('the order convention', () => {
  it('lowercase is extrinsic: xyz = Rz·Ry·Rx; uppercase is intrinsic: XYZ = Rx·Ry·Rz; all 12 spelled out', () => {
    fc.assert(
      fc.property(anglesArb, (a) => {
        for (const order of EULER_ORDERS) {
          const letters = [...order.toLowerCase()] as ('x' | 'y' | 'z')[];
          const factors = order === order.toUpperCase() ? letters : [...letters].reverse();
          const expected = multiplyMat3(
            multiplyMat3(R[factors[0]!](of(a, factors[0]!)), R[factors[1]!](of(a, factors[1]!))),
            R[factors[2]!](of(a, factors[2]!)),
          );
          expectMatClose(eulerToMatrix(a, order), expected, 1e-15);
        }
      }),
      RUNS,
    );
  });

  it('xyz ≡ ZYX, and every lowercase order equals its reversed uppercase twin', () => {
    expect(twinOrder('xyz')).toBe('ZYX');
    expect(twinOrder('ZYX')).toBe('xyz');
    expect(twinOrder('XZY')).toBe('yzx');
    fc.assert(
      fc.property(anglesArb, orderArb, (a, order) => {
        expect(twinOrder(twinOrder(order))).toBe(order);
        expect(eulerToMatrix(a, order)).toEqual(eulerToMatrix(a, twinOrder(order)));
      }),
      RUNS,
    );
  });

  it('isEulerOrder accepts exactly the 12 strings (case-sensitive)', () => {
    for (const o of EULER_ORDERS) expect(isEulerOrder(o)).toBe(true);
    for (const o of ['xyx', 'XYz', 'xy', '', 'zyxz', 'ZYX ', 'toString', '__proto__', 'constructor'])
      expect(isEulerOrder(o)).toBe(false);
    expect(() => eulerToQuat({ x: 0, y: 0, z: 0 }, '__proto__' as EulerOrder)).toThrow(/unknown Euler order/);
    expect(() => eulerToMatrix({ x: 0, y: 0, z: 0 }, 'toString' as EulerOrder)).toThrow(/unknown Euler order/);
  });

  it('eulerToQuat is the product of the axis quaternions: its matrix is eulerToMatrix', () => {
    fc.assert(
      fc.property(anglesArb, orderArb, (a, order) => {
        expectMatClose(upper3(toMatrix4(eulerToQuat(a, order))), eulerToMatrix(a, order), 1e-15 * 4);
      }),
      RUNS,
    );
  });
});

describe('back to angles', () => {
  it('Euler → quaternion → Euler reproduces the rotation in every order', () => {
    fc.assert(
      fc.property(anglesArb, orderArb, (a, order) => {
        const q = eulerToQuat(a, order);
        const { angles, gimbalLock } = quatToEuler(q, order);
        // Inside the lock band no angles with the right one 0 can be exact (see EulerResult).
        const tol = gimbalLock ? 2 * Math.acos(GIMBAL_LOCK_THRESHOLD) : 1e-12;
        expect(angleBetween(eulerToQuat(angles, order), q)).toBeLessThanOrEqual(tol);
      }),
      { numRuns: 2000 },
    );
  });

  it('unit quaternion → Euler → quaternion round trip, q and −q alike', () => {
    fc.assert(
      fc.property(unitQuat(), orderArb, (q, order) => {
        const r = quatToEuler(q, order);
        fc.pre(!r.gimbalLock);
        expectSameRotation(eulerToQuat(r.angles, order), q, 1e-12);
        expect(quatToEuler(negate(q), order)).toEqual(r);
      }),
      RUNS,
    );
  });

  it('outer angles in [−π, π], middle in [−π/2, π/2]; away from lock the angles themselves come back', () => {
    fc.assert(
      fc.property(anglesArb, orderArb, (a, order) => {
        const {
          middle,
          outer: [l, r],
        } = lockInfo(order);
        fc.pre(Math.abs(Math.cos(of(a, middle))) > 1e-3);
        const back = quatToEuler(eulerToQuat(a, order), order).angles;
        expect(Math.abs(of(back, middle))).toBeLessThanOrEqual(Math.PI / 2);
        expect(Math.abs(of(back, l))).toBeLessThanOrEqual(Math.PI);
        expect(Math.abs(of(back, r))).toBeLessThanOrEqual(Math.PI);
        if (Math.abs(of(a, middle)) < Math.PI / 2) {
          for (const axis of ['x', 'y', 'z'] as const) expect(wrap(of(back, axis) - of(a, axis))).toBeCloseTo(0, 9);
        }
      }),
      RUNS,
    );
  });

  it('matrixToEuler agrees with quatToEuler, for Mat3 and Mat4', () => {
    fc.assert(
      fc.property(anglesArb, orderArb, (a, order) => {
        const m = eulerToMatrix(a, order);
        const fromM = matrixToEuler(m, order);
        const fromQ = quatToEuler(fromRotationMatrix(m), order);
        expect(fromM.gimbalLock).toBe(fromQ.gimbalLock);
        expect(matrixAngle(eulerToMatrix(fromM.angles, order), eulerToMatrix(fromQ.angles, order))).toBeLessThan(1e-6);
        expect(matrixToEuler(toMatrix4(eulerToQuat(a, order)), order).gimbalLock).toBe(fromM.gimbalLock);
      }),
      RUNS,
    );
  });

  it('quatToEuler normalizes its input: 3q gives the angles of q', () => {
    const q = eulerToQuat({ x: 0.3, y: -0.2, z: 1.1 }, 'YZX');
    const big: Quat = { x: 3 * q.x, y: 3 * q.y, z: 3 * q.z, w: 3 * q.w };
    const a = quatToEuler(big, 'YZX').angles;
    expect(a.x).toBeCloseTo(0.3, 14);
    expect(a.y).toBeCloseTo(-0.2, 14);
    expect(a.z).toBeCloseTo(1.1, 14);
  });
});

describe('gimbal lock', () => {
  it('lockInfo names the middle and outer factors; cyclic XYZ, YZX, ZXY: sum at +90°, the others: difference', () => {
    expect(lockInfo('XYZ')).toEqual({ middle: 'y', outer: ['x', 'z'], atPlus90: 'sum', atMinus90: 'difference' });
    expect(lockInfo('YZX')).toEqual({ middle: 'z', outer: ['y', 'x'], atPlus90: 'sum', atMinus90: 'difference' });
    expect(lockInfo('ZXY')).toEqual({ middle: 'x', outer: ['z', 'y'], atPlus90: 'sum', atMinus90: 'difference' });
    expect(lockInfo('XZY')).toEqual({ middle: 'z', outer: ['x', 'y'], atPlus90: 'difference', atMinus90: 'sum' });
    expect(lockInfo('YXZ')).toEqual({ middle: 'x', outer: ['y', 'z'], atPlus90: 'difference', atMinus90: 'sum' });
    expect(lockInfo('ZYX')).toEqual({ middle: 'y', outer: ['z', 'x'], atPlus90: 'difference', atMinus90: 'sum' });
    // Lowercase follows its uppercase twin: xyz is Rz·Ry·Rx = ZYX.
    expect(lockInfo('xyz')).toEqual(lockInfo('ZYX'));
    for (const o of EULER_ORDERS) expect(lockInfo(o)).toEqual(lockInfo(twinOrder(o)));
  });

  it('at ±90° the matrix depends only on the combination lockInfo names (difference = left − right)', () => {
    fc.assert(
      fc.property(
        orderArb,
        angle(Math.PI),
        angle(Math.PI),
        fc.double({ min: 0.2, max: 2.9, noNaN: true }),
        fc.constantFrom(1, -1),
        (order, l, r, d, sign) => {
          const info = lockInfo(order);
          const comb = sign > 0 ? info.atPlus90 : info.atMinus90;
          const mid = (sign * Math.PI) / 2;
          const m = eulerToMatrix(withLock(order, l, mid, r), order);
          // Move both outer angles so that the named combination stays: the matrix must not change.
          const same = eulerToMatrix(withLock(order, l + d, mid, comb === 'sum' ? r - d : r + d), order);
          expectMatClose(same, m, 1e-14);
          // Moving them the other way changes it (d is kept away from multiples of π).
          const other = eulerToMatrix(withLock(order, l + d, mid, comb === 'sum' ? r + d : r - d), order);
          expect(matDiff(other, m)).toBeGreaterThan(0.05);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('the lecture: at β = +90°, Rx(α)Ry(β)Rz(γ) = [[0,0,1],[sin(α+γ),cos(α+γ),0],[−cos(α+γ),sin(α+γ),0]]', () => {
    fc.assert(
      fc.property(angle(Math.PI), angle(Math.PI), (al, ga) => {
        const s = Math.sin(al + ga),
          c = Math.cos(al + ga);
        expectMatClose(eulerToMatrix({ x: al, y: Math.PI / 2, z: ga }, 'XYZ'), [0, 0, 1, s, c, 0, -c, s, 0], 1e-15 * 4);
        expect(collapsedAngle({ x: al, y: Math.PI / 2, z: ga }, 'XYZ')).toBe(al + ga);
      }),
      RUNS,
    );
  });

  it('angles exactly ±90° in the middle of every order: lock reported, right angle 0, rotation reproduced exactly', () => {
    fc.assert(
      fc.property(orderArb, angle(Math.PI), angle(Math.PI), fc.constantFrom(1, -1), (order, l, r, sign) => {
        const a = withLock(order, l, (sign * Math.PI) / 2, r);
        const {
          outer: [left, right],
          middle,
        } = lockInfo(order);
        const q = eulerToQuat(a, order);
        for (const res of [quatToEuler(q, order), matrixToEuler(eulerToMatrix(a, order), order)]) {
          expect(res.gimbalLock).toBe(true);
          expect(of(res.angles, right)).toBe(0);
          expect(of(res.angles, middle)).toBeCloseTo((sign * Math.PI) / 2, 7);
          expect(wrap(of(res.angles, left) - collapsedAngle(a, order)!)).toBeCloseTo(0, 7);
          expect(angleBetween(eulerToQuat(res.angles, order), q)).toBeLessThan(1e-12);
          expectMatClose(eulerToMatrix(res.angles, order), eulerToMatrix(a, order), 1e-12);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('inside the threshold band but short of 90°: lock, and the rotation is off by less than 2·acos(threshold)', () => {
    const delta = Math.acos(GIMBAL_LOCK_THRESHOLD);
    for (const order of EULER_ORDERS) {
      for (const off of [0.99 * delta, 0.5 * delta]) {
        for (const right of [Math.PI, -2, 1]) {
          const a = withLock(order, 0.7, Math.PI / 2 - off, right);
          const res = quatToEuler(eulerToQuat(a, order), order);
          expect(res.gimbalLock).toBe(true);
          expect(angleBetween(eulerToQuat(res.angles, order), eulerToQuat(a, order))).toBeLessThan(2 * delta);
        }
      }
      // Just outside the band there is no lock, and the angles are exact up to the
      // problem's conditioning: the outer angles come from entries of size cos β, so
      // rounding (ε ≈ 2.2e-16) is amplified by 1/cos β ≈ 2200.
      const beta = Math.PI / 2 - 1.01 * delta;
      const a = withLock(order, 0.7, beta, 2);
      const res = quatToEuler(eulerToQuat(a, order), order);
      expect(res.gimbalLock).toBe(false);
      expect(angleBetween(eulerToQuat(res.angles, order), eulerToQuat(a, order))).toBeLessThan(
        (10 * 2.2e-16) / Math.cos(beta),
      );
    }
  });

  it('collapsedAngle: null away from lock, left ± right (unwrapped) in lock', () => {
    expect(collapsedAngle({ x: 0.1, y: 1.2, z: 0.3 }, 'XYZ')).toBeNull();
    expect(collapsedAngle({ x: 2, y: -Math.PI / 2, z: 3 }, 'XYZ')).toBe(2 - 3);
    expect(collapsedAngle({ x: 2, y: Math.PI / 2, z: 3 }, 'ZYX')).toBe(3 - 2); // left is z
    expect(collapsedAngle({ x: 2, y: -Math.PI / 2, z: 3 }, 'xyz')).toBe(3 + 2); // xyz = ZYX
    expect(collapsedAngle({ x: 2, y: (3 * Math.PI) / 2, z: 3 }, 'XYZ')).toBe(2 - 3); // sin(270°) = −1
  });
});

describe('bad input', () => {
  it.each([
    ['unknown order', () => eulerToMatrix({ x: 0, y: 0, z: 0 }, 'xyx' as EulerOrder), /unknown Euler order "xyx"/],
    ['unknown order (quat)', () => eulerToQuat({ x: 0, y: 0, z: 0 }, 'XYz' as EulerOrder), /unknown Euler order/],
    ['unknown order (lockInfo)', () => lockInfo('abc' as EulerOrder), /unknown Euler order/],
    ['unknown order (twin)', () => twinOrder('' as EulerOrder), /unknown Euler order/],
    ['NaN angle', () => eulerToQuat({ x: 0, y: NaN, z: 0 }, 'XYZ'), /angles\.y is NaN/],
    ['Infinity angle', () => eulerToMatrix({ x: Infinity, y: 0, z: 0 }, 'xyz'), /angles\.x is Infinity/],
    ['NaN in collapsedAngle', () => collapsedAngle({ x: 0, y: 0, z: NaN }, 'XYZ'), /angles\.z is NaN/],
    ['zero quaternion', () => quatToEuler({ x: 0, y: 0, z: 0, w: 0 }, 'XYZ'), /quaternion is zero/],
    ['not a rotation', () => matrixToEuler([1, 0, 0, 0, 1, 0, 0, 0, 2], 'XYZ'), /matrixToEuler: not a rotation/],
    [
      'wrong length',
      () => matrixToEuler([1, 0, 0, 0, 1, 0, 0, 0] as readonly number[] as Mat3, 'XYZ'),
      /9 or 16 numbers/,
    ],
  ])('%s', (_name, fn, message) => {
    expect(fn).toThrow(RangeError);
    expect(fn).toThrow(message);
  });
});
