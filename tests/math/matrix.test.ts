import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY3,
  IDENTITY4,
  ROTATION_TOLERANCE,
  applyMat3,
  checkRotation,
  determinantMat3,
  mapMatrix,
  mat3FromArray,
  mat3FromMat4,
  mat4FromArray,
  mat4FromMat3,
  matrixEntry,
  multiplyMat3,
  multiplyMat4,
  rotationX,
  rotationY,
  rotationZ,
  transposeMat3,
  type Mat3,
  type Mat4,
} from '../../src/math/matrix';
import { fromAxisAngle, rotateVector, toMatrix4 } from '../../src/math/quaternion';
import { angle, expectMatClose, expectVecClose, unitQuat, upper3, vec3 } from './helpers';

const RUNS = { numRuns: 200 };
const mat3 = fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 9, maxLength: 9 }).map(mat3FromArray);
const mat4 = fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 16, maxLength: 16 }).map(mat4FromArray);

describe('matrix basics', () => {
  it('rotationX/Y/Z are the lecture matrices and match the axis quaternions', () => {
    expectMatClose(rotationZ(Math.PI / 2), [0, -1, 0, 1, 0, 0, 0, 0, 1], 1e-16);
    expectMatClose(rotationX(Math.PI / 2), [1, 0, 0, 0, 0, -1, 0, 1, 0], 1e-16);
    expectMatClose(rotationY(Math.PI / 2), [0, 0, 1, 0, 1, 0, -1, 0, 0], 1e-16);
    fc.assert(
      fc.property(angle(), (a) => {
        expectMatClose(rotationX(a), upper3(toMatrix4(fromAxisAngle({ x: 1, y: 0, z: 0 }, a))), 1e-15);
        expectMatClose(rotationY(a), upper3(toMatrix4(fromAxisAngle({ x: 0, y: 1, z: 0 }, a))), 1e-15);
        expectMatClose(rotationZ(a), upper3(toMatrix4(fromAxisAngle({ x: 0, y: 0, z: 1 }, a))), 1e-15);
      }),
      RUNS,
    );
  });

  it('multiply is row-by-column, associative, with the identities as units', () => {
    expect(multiplyMat3([1, 2, 3, 4, 5, 6, 7, 8, 9], [9, 8, 7, 6, 5, 4, 3, 2, 1])).toEqual([
      30, 24, 18, 84, 69, 54, 138, 114, 90,
    ]);
    fc.assert(
      fc.property(mat3, mat3, mat3, (a, b, c) => {
        expectMatClose(multiplyMat3(multiplyMat3(a, b), c), multiplyMat3(a, multiplyMat3(b, c)), 1e-12);
        // Tolerance 0: exact, with +0 and −0 equal.
        expectMatClose(multiplyMat3(a, IDENTITY3), a, 0);
        expectMatClose(multiplyMat3(IDENTITY3, a), a, 0);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(mat4, (a) => {
        expectMatClose(multiplyMat4(a, IDENTITY4), a, 0);
        expectMatClose(multiplyMat4(IDENTITY4, a), a, 0);
      }),
      RUNS,
    );
  });

  it('applyMat3 acts on columns: (AB)v = A(Bv)', () => {
    expectVecClose(applyMat3([1, 2, 3, 4, 5, 6, 7, 8, 9], { x: 1, y: 0, z: -1 }), { x: -2, y: -2, z: -2 }, 0);
    fc.assert(
      fc.property(mat3, mat3, vec3(), (a, b, v) => {
        expectVecClose(applyMat3(multiplyMat3(a, b), v), applyMat3(a, applyMat3(b, v)), 1e-12);
      }),
      RUNS,
    );
  });

  it('transpose: (AB)ᵀ = BᵀAᵀ, and the transpose of a rotation is its inverse', () => {
    expect(transposeMat3([1, 2, 3, 4, 5, 6, 7, 8, 9])).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9]);
    fc.assert(
      fc.property(mat3, mat3, (a, b) => {
        expectMatClose(transposeMat3(multiplyMat3(a, b)), multiplyMat3(transposeMat3(b), transposeMat3(a)), 1e-13);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = upper3(toMatrix4(q));
        expectMatClose(multiplyMat3(m, transposeMat3(m)), IDENTITY3, 4e-15); // a few ulps
      }),
      RUNS,
    );
  });

  it('determinant: det(AB) = det A det B; +1 for rotations, −1 for a reflection', () => {
    expect(determinantMat3([2, 0, 0, 0, 3, 0, 0, 0, 4])).toBe(24);
    expect(determinantMat3([-1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(-1);
    fc.assert(
      fc.property(mat3, mat3, (a, b) => {
        expect(determinantMat3(multiplyMat3(a, b))).toBeCloseTo(determinantMat3(a) * determinantMat3(b), 9);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(unitQuat(), (q) => {
        expect(determinantMat3(upper3(toMatrix4(q)))).toBeCloseTo(1, 14);
      }),
      RUNS,
    );
  });

  it('matrixEntry reads row i, column j of a Mat3 and a Mat4 alike', () => {
    const m3: Mat3 = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    const m4 = mat4FromMat3(m3);
    for (let i = 0; i < 3; i++)
      for (let j = 0; j < 3; j++) {
        expect(matrixEntry(m3, i, j)).toBe(3 * i + j + 1);
        expect(matrixEntry(m4, i, j)).toBe(3 * i + j + 1);
      }
  });

  it('mat3FromMat4 and mat4FromMat3 are inverse on rotations, and the Mat4 acts on (v, 1) as the Mat3 on v', () => {
    fc.assert(
      fc.property(unitQuat(), vec3(), (q, v) => {
        const m4 = toMatrix4(q);
        const m3 = mat3FromMat4(m4);
        expect(mat4FromMat3(m3)).toEqual(m4);
        expectVecClose(applyMat3(m3, v), rotateVector(q, v), 1e-13);
      }),
      RUNS,
    );
  });
});

describe('checkRotation', () => {
  it('accepts rotations, Mat3 or Mat4, with errors at rounding level', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        for (const m of [toMatrix4(q), upper3(toMatrix4(q))]) {
          const c = checkRotation(m);
          expect(c).toMatchObject({ ok: true });
          expect(c.orthonormalError).toBeLessThan(4e-15); // a few ulps
          expect(c.determinant).toBeCloseTo(1, 14);
        }
      }),
      RUNS,
    );
  });

  it('says how far a typed matrix is off', () => {
    expect(checkRotation([2, 0, 0, 0, 2, 0, 0, 0, 2])).toEqual({ ok: false, orthonormalError: 3, determinant: 8 });
    expect(checkRotation([-1, 0, 0, 0, 1, 0, 0, 0, 1])).toEqual({ ok: false, orthonormalError: 0, determinant: -1 });
    expect(checkRotation([1, 0.1, 0, 0, 1, 0, 0, 0, 1]).orthonormalError).toBeCloseTo(0.1, 15);
    const shear = checkRotation([1, 0.1, 0, 0, 1, 0, 0, 0, 1]);
    expect(shear.ok).toBe(false);
    expect(shear.determinant).toBe(1); // a shear keeps the determinant: orthonormality is what catches it
    // A Mat4 with a translation or a projection row is not a rotation.
    expect(checkRotation([1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toMatchObject({
      ok: false,
      orthonormalError: 2,
    });
    expect(checkRotation([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1]).ok).toBe(false);
  });

  it('accepts a rotation written with 6 decimals (the URL precision), rejects 3 decimals, honours a given tolerance', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = upper3(toMatrix4(q));
        expect(checkRotation(mapMatrix(m, (v) => Number(v.toFixed(6))))).toMatchObject({ ok: true });
      }),
      RUNS,
    );
    const m = mapMatrix(upper3(toMatrix4(fromAxisAngle({ x: 1, y: 2, z: 3 }, 1))), (v) => Number(v.toFixed(3)));
    const c = checkRotation(m);
    expect(c.orthonormalError).toBeGreaterThan(ROTATION_TOLERANCE);
    expect(c.ok).toBe(false);
    expect(checkRotation(m, 1e-2)).toMatchObject({ ok: true });
  });

  it.each([
    ['NaN entry', () => checkRotation([1, 0, 0, 0, 1, 0, 0, 0, NaN]), /entry 8 .*NaN/],
    ['Infinity entry', () => checkRotation([Infinity, 0, 0, 0, 1, 0, 0, 0, 1]), /entry 0 .*Infinity/],
    // Wrong sizes are type errors (see 'Mat3 and Mat4 are distinct types'); the casts stand for untyped (JavaScript) callers.
    ['wrong length', () => checkRotation([1, 0, 0] as readonly number[] as Mat3), /9 or 16 numbers.*got 3/],
    ['bad tolerance', () => checkRotation(IDENTITY3, NaN), /tolerance is NaN/],
    ['mat3FromMat4 of a Mat3', () => mat3FromMat4(IDENTITY3 as readonly number[] as Mat4), /16 numbers.*got 9/],
    ['mat4FromMat3 of a Mat4', () => mat4FromMat3(IDENTITY4 as readonly number[] as Mat3), /9 numbers.*got 16/],
    ['mat3FromArray of 8 numbers', () => mat3FromArray([1, 0, 0, 0, 1, 0, 0, 0]), /mat3FromArray: .*9 numbers.*got 8/],
    ['mat4FromArray of a Mat3', () => mat4FromArray(IDENTITY3), /mat4FromArray: .*16 numbers.*got 9/],
  ])('%s throws a RangeError', (_name, fn, message) => {
    expect(fn).toThrow(RangeError);
    expect(fn).toThrow(message);
  });
});

describe('Mat3 and Mat4 are distinct types', () => {
  // Type-level checks: tsc type-checks tests/ (tsconfig.json includes it) and fails
  // when a line marked as an expected error below stops being one. At run time they only build arrays.
  it('refuses a Mat4 where a Mat3 is expected, and the other way round', () => {
    const m3: Mat3 = IDENTITY3;
    const m4: Mat4 = IDENTITY4;
    // @ts-expect-error a Mat4 (16 numbers) is not a Mat3
    const wrong3: Mat3 = m4;
    // @ts-expect-error a Mat3 (9 numbers) is not a Mat4
    const wrong4: Mat4 = m3;
    // @ts-expect-error a Mat4 passed to a Mat3 function
    determinantMat3(IDENTITY4);
    // @ts-expect-error a Mat3 passed to a Mat4 function
    multiplyMat4(IDENTITY3, IDENTITY3);
    // @ts-expect-error an array of unknown length is not a Mat3 (mat3FromArray checks one)
    const unchecked: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1].map((v) => v);
    // @ts-expect-error 8 numbers are not a Mat3
    const short: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0];
    expect([wrong3.length, wrong4.length, unchecked.length, short.length]).toEqual([16, 9, 9, 8]);
  });

  it('mapMatrix keeps the size; mat3FromArray and mat4FromArray return the numbers as given', () => {
    const doubled: Mat3 = mapMatrix(IDENTITY3, (v) => 2 * v);
    const shifted: Mat4 = mapMatrix(IDENTITY4, (v, k) => v + k);
    expect(doubled).toEqual([2, 0, 0, 0, 2, 0, 0, 0, 2]);
    expect(shifted[15]).toBe(16);
    const entries = [1, 2, 3, 4, 5, 6, 7, 8, 9];
    expect(mat3FromArray(entries)).toBe(entries);
    expect(mat4FromArray([...IDENTITY4])).toEqual(IDENTITY4);
  });
});
