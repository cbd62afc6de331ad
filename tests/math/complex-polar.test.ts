import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyMat2,
  complexAbs,
  complexArg,
  complexMultiply,
  fromAngle,
  fromPolar,
  rotatePoint,
  toMatrix2,
} from '../../src/math/complex';
import { angle } from './helpers';

const RUNS = { numRuns: 200 };
const part = fc.double({ min: -10, max: 10, noNaN: true });
const length = fc.double({ min: 0.01, max: 5, noNaN: true });

describe('fromPolar: a complex number of any length at angle θ', () => {
  it('is length·(cos θ + i sin θ): fromAngle at length 1, |c| = length, arg c = θ', () => {
    fc.assert(
      fc.property(length, fc.double({ min: -3, max: 3, noNaN: true }), (r, th) => {
        const c = fromPolar(r, th);
        expect(c).toEqual({ re: r * Math.cos(th), im: r * Math.sin(th) });
        expect(complexAbs(c)).toBeCloseTo(r, 13);
        expect(complexArg(c)).toBeCloseTo(th, 12);
      }),
      RUNS,
    );
    expect(fromPolar(1, 0.7)).toEqual(fromAngle(0.7));
    expect(fromPolar(2, Math.PI / 2).re).toBeCloseTo(0, 15);
    expect(fromPolar(2, Math.PI / 2).im).toBe(2);
  });

  it('multiplying by it turns by θ and scales by its length', () => {
    fc.assert(
      fc.property(part, part, length, angle(), (x, y, r, th) => {
        const p = { re: x, im: y };
        const pq = complexMultiply(p, fromPolar(r, th));
        expect(complexAbs(pq)).toBeCloseTo(r * complexAbs(p), 11);
        const turned = rotatePoint({ x, y }, th);
        expect(pq.re).toBeCloseTo(r * turned.x, 11);
        expect(pq.im).toBeCloseTo(r * turned.y, 11);
      }),
      RUNS,
    );
  });

  it('refuses a length or angle that is not a number', () => {
    expect(() => fromPolar(NaN, 0)).toThrow(/fromPolar: length is NaN/);
    expect(() => fromPolar(1, Infinity)).toThrow(RangeError);
  });
});

describe('applyMat2: the 2×2 matrix times (x, y)', () => {
  it('is row times column, as the lecture writes it', () => {
    expect(applyMat2([1, 2, 3, 4], { x: 5, y: 6 })).toEqual({ x: 17, y: 39 });
    expect(applyMat2([1, 0, 0, 1], { x: -2, y: 7 })).toEqual({ x: -2, y: 7 });
  });

  it('with toMatrix2(q) gives the product pq, for any q (on the unit circle or off it)', () => {
    fc.assert(
      fc.property(part, part, part, part, (x, y, a, b) => {
        const byMatrix = applyMat2(toMatrix2({ re: a, im: b }), { x, y });
        const byProduct = complexMultiply({ re: x, im: y }, { re: a, im: b });
        expect(byMatrix.x).toBeCloseTo(byProduct.re, 12);
        expect(byMatrix.y).toBeCloseTo(byProduct.im, 12);
      }),
      RUNS,
    );
  });

  it('the lecture: the rotation matrix of 90° takes (1, 0) to (0, 1) and (x, y) to (−y, x)', () => {
    const m = toMatrix2(fromAngle(Math.PI / 2));
    const turned = applyMat2(m, { x: 1, y: 0 });
    expect(turned.x).toBeCloseTo(0, 15);
    expect(turned.y).toBe(1);
    const p = applyMat2(m, { x: 3, y: -2 });
    expect(p.x).toBeCloseTo(2, 15);
    expect(p.y).toBeCloseTo(3, 15);
  });
});
