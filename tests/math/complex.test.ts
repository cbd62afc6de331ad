import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  complex,
  complexAbs,
  complexArg,
  complexConjugate,
  complexMultiply,
  fromAngle,
  rotatePoint,
  toMatrix2,
} from '../../src/math/complex';
import { angle } from './helpers';

const RUNS = { numRuns: 200 };
const part = fc.double({ min: -10, max: 10, noNaN: true });

describe('complex numbers and 2D rotation', () => {
  it('i² = −1 and the product is (ac − bd) + (ad + bc)i', () => {
    expect(complexMultiply(complex(0, 1), complex(0, 1))).toEqual({ re: -1, im: 0 });
    expect(complexMultiply(complex(1, 2), complex(3, 4))).toEqual({ re: -5, im: 10 });
  });

  it('fromAngle is cos θ + i sin θ, unit, with argument θ', () => {
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), (th) => {
        const q = fromAngle(th);
        expect(q).toEqual({ re: Math.cos(th), im: Math.sin(th) });
        expect(complexAbs(q)).toBeCloseTo(1, 15);
        expect(complexArg(q)).toBeCloseTo(th, 14);
      }),
      RUNS,
    );
  });

  it('the lecture: pq = (x cos θ − y sin θ) + (x sin θ + y cos θ)i, the rotated point, = the 2×2 matrix times (x, y)', () => {
    fc.assert(
      fc.property(part, part, angle(), (x, y, th) => {
        const c = Math.cos(th),
          s = Math.sin(th);
        const p = rotatePoint({ x, y }, th);
        expect(p.x).toBeCloseTo(x * c - y * s, 13);
        expect(p.y).toBeCloseTo(x * s + y * c, 13);
        const m = toMatrix2(fromAngle(th));
        expect(m).toEqual([c, -s, s, c]);
        expect(m[0]! * x + m[1]! * y).toBeCloseTo(p.x, 13);
        expect(m[2]! * x + m[3]! * y).toBeCloseTo(p.y, 13);
      }),
      RUNS,
    );
  });

  it('rotations compose by multiplication and the conjugate undoes one; |ab| = |a||b|', () => {
    fc.assert(
      fc.property(angle(), angle(), part, part, (a, b, x, y) => {
        const ab = complexMultiply(fromAngle(a), fromAngle(b));
        expect(ab.re).toBeCloseTo(Math.cos(a + b), 14);
        expect(ab.im).toBeCloseTo(Math.sin(a + b), 14);
        const back = complexMultiply(complexMultiply({ re: x, im: y }, fromAngle(a)), complexConjugate(fromAngle(a)));
        expect(back.re).toBeCloseTo(x, 13);
        expect(back.im).toBeCloseTo(y, 13);
        expect(complexAbs(complexMultiply({ re: x, im: y }, { re: y, im: a }))).toBeCloseTo(
          Math.hypot(x, y) * Math.hypot(y, a),
          11,
        );
      }),
      RUNS,
    );
  });

  it('bad input throws a RangeError naming it', () => {
    expect(() => complex(NaN, 0)).toThrow(/c\.re is NaN/);
    expect(() => fromAngle(Infinity)).toThrow(RangeError);
    expect(() => rotatePoint({ x: 1, y: 0 }, NaN)).toThrow(/theta is NaN/);
  });
});
