import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  applyMat4,
  productTerms,
  QUAT_COMPONENTS,
  QUAT_UNITS,
  sumTerms,
  unitProduct,
  unitQuaternion,
  type QuatUnit,
} from '../../src/math/algebra';
import type { Mat4 } from '../../src/math/matrix';
import { leftMultiplyMatrix, multiply, rightMultiplyMatrix, type Quat } from '../../src/math/quaternion';
import { quatDiff } from '../math/helpers';

/** Any quaternion the algebra chapter accepts: components in [−1000, 1000], zero included. */
const generalQuat = (r = 1000): fc.Arbitrary<Quat> =>
  fc
    .tuple(
      ...([0, 1, 2, 3].map(() => fc.double({ min: -r, max: r, noNaN: true })) as [
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
      ]),
    )
    .map(([x, y, z, w]) => ({ x, y, z, w }));

const product = (a: QuatUnit, b: QuatUnit) => {
  const { sign, unit } = unitProduct(a, b);
  return `${sign < 0 ? '-' : ''}${unit}`;
};

describe('the units 1, i, j, k', () => {
  it('multiply as the lecture’s slide says: i² = j² = k² = −1, ij = k, ji = −k, jk = i, kj = −i, ki = j, ik = −j', () => {
    expect([product('i', 'i'), product('j', 'j'), product('k', 'k')]).toEqual(['-1', '-1', '-1']);
    expect([product('i', 'j'), product('j', 'i')]).toEqual(['k', '-k']);
    expect([product('j', 'k'), product('k', 'j')]).toEqual(['i', '-i']);
    expect([product('k', 'i'), product('i', 'k')]).toEqual(['j', '-j']);
    for (const u of QUAT_UNITS) expect([product('1', u), product(u, '1')]).toEqual([u, u]);
  });

  it('give + with the arrows of i → j → k → i and − against them', () => {
    expect(unitProduct('i', 'j').rule).toBe('forward');
    expect(unitProduct('k', 'i').rule).toBe('forward');
    expect(unitProduct('j', 'i').rule).toBe('backward');
    expect(unitProduct('i', 'k').rule).toBe('backward');
    expect(unitProduct('j', 'j').rule).toBe('square');
    expect(unitProduct('1', 'k').rule).toBe('identity');
  });

  it('make ijk = (ij)k = i(jk) = −1', () => {
    const ij = unitProduct('i', 'j');
    const ijk = unitProduct(ij.unit, 'k');
    expect(ij.sign * ijk.sign).toBe(-1);
    expect(ijk.unit).toBe('1');
    const jk = unitProduct('j', 'k');
    const iJk = unitProduct('i', jk.unit);
    expect([jk.sign * iJk.sign, iJk.unit]).toEqual([-1, '1']);
  });

  it('multiply as their quaternions do under the Hamilton product (eq. 11.8), all 16 pairs', () => {
    for (const a of QUAT_UNITS) {
      for (const b of QUAT_UNITS) {
        const { sign, unit } = unitProduct(a, b);
        const expected = unitQuaternion(unit);
        const got = multiply(unitQuaternion(a), unitQuaternion(b));
        for (const c of QUAT_COMPONENTS) expect(got[c], `${a}${b} ${c}`).toBe(sign * expected[c] + 0);
      }
    }
  });

  it('are the quaternions (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0) and (0, 0, 0, 1)', () => {
    expect(QUAT_UNITS.map(unitQuaternion)).toEqual([
      { x: 1, y: 0, z: 0, w: 0 },
      { x: 0, y: 1, z: 0, w: 0 },
      { x: 0, y: 0, z: 1, w: 0 },
      { x: 0, y: 0, z: 0, w: 1 },
    ]);
  });
});

describe('the 16 terms of pq (eq. 11.8)', () => {
  it('use every pair p_a q_b once, four terms per component', () => {
    const terms = productTerms({ x: 1, y: 2, z: 3, w: 4 }, { x: 5, y: 6, z: 7, w: 8 });
    expect(terms).toHaveLength(16);
    expect(new Set(terms.map((t) => t.a + t.b)).size).toBe(16);
    for (const c of QUAT_COMPONENTS) expect(terms.filter((t) => t.feeds === c)).toHaveLength(4);
  });

  it('are the lecture’s lines, sign by sign, in its order', () => {
    const line = (feeds: string) =>
      productTerms({ x: 1, y: 1, z: 1, w: 1 }, { x: 1, y: 1, z: 1, w: 1 })
        .filter((t) => t.feeds === feeds)
        .map((t) => `${t.sign < 0 ? '-' : '+'}p${t.a}q${t.b}`)
        .join(' ');
    // (p_x q_w + p_y q_z − p_z q_y + p_w q_x) i + (−p_x q_z + p_y q_w + p_z q_x + p_w q_y) j + …
    expect(line('x')).toBe('+pxqw +pyqz -pzqy +pwqx');
    expect(line('y')).toBe('-pxqz +pyqw +pzqx +pwqy');
    expect(line('z')).toBe('+pxqy -pyqx +pzqw +pwqz');
    expect(line('w')).toBe('-pxqx -pyqy -pzqz +pwqw');
  });

  it('add up to multiply(p, q) to the last bit, for any p and q', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const sum = sumTerms(productTerms(p, q));
        const pq = multiply(p, q);
        for (const c of QUAT_COMPONENTS) expect(Object.is(sum[c], pq[c]), `${c}: ${sum[c]} vs ${pq[c]}`).toBe(true);
      }),
    );
  });

  it('each are ±p_a q_b', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        for (const t of productTerms(p, q)) expect(t.value).toBe(t.sign * (p[t.a] * q[t.b]));
      }),
    );
  });

  it('of the zero quaternion are all zero, and so is pq', () => {
    const zero = { x: 0, y: 0, z: 0, w: 0 };
    const terms = productTerms(zero, { x: 3, y: -4, z: 5, w: 6 });
    expect(terms.every((t) => t.value === 0)).toBe(true);
    expect(quatDiff(sumTerms(terms), zero)).toBe(0);
  });
});

describe('pq as a matrix times a column', () => {
  it('M_q p (eq. 11.27) is pq to the last bit', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const mp = applyMat4(rightMultiplyMatrix(q), p);
        const pq = multiply(p, q);
        for (const c of QUAT_COMPONENTS) expect(Object.is(mp[c], pq[c]), c).toBe(true);
      }),
    );
  });

  it('N_p q (eq. 11.28) is pq, up to the rounding of a different order of sums', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const nq = applyMat4(leftMultiplyMatrix(p), q);
        const scale = Math.max(1, Math.hypot(p.x, p.y, p.z, p.w) * Math.hypot(q.x, q.y, q.z, q.w));
        expect(quatDiff(nq, multiply(p, q))).toBeLessThanOrEqual(4 * Number.EPSILON * scale);
      }),
    );
  });

  it('reads the column in the order x, y, z, w', () => {
    const m: Mat4 = [1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    expect(applyMat4(m, { x: 1, y: 10, z: 100, w: 1000 })).toEqual({ x: 4321, y: 10, z: 100, w: 1000 });
  });
});
