import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseParams, serializeParams } from '../../src/app/params';
import { QUAT_COMPONENTS, QUAT_UNITS, unitQuaternion } from '../../src/math/algebra';
import { conjugate, multiply, norm, normalize, quat, type Quat } from '../../src/math/quaternion';
import {
  algebraModel,
  DEFAULT_P,
  DEFAULT_Q,
  params,
  productEquation,
  UNIT_TOLERANCE,
  type AlgebraState,
} from '../../src/chapters/algebra/model';
import { quatDiff } from '../math/helpers';

const state = (over: Partial<AlgebraState> = {}): AlgebraState => ({
  p: DEFAULT_P,
  q: DEFAULT_Q,
  a: 'i',
  b: 'j',
  ...over,
});

/** Any quaternion the chapter accepts: components in [−1000, 1000], zero included. */
const generalQuat = (): fc.Arbitrary<Quat> =>
  fc
    .tuple(
      ...([0, 1, 2, 3].map(() => fc.double({ min: -1000, max: 1000, noNaN: true })) as [
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
      ]),
    )
    .map(([x, y, z, w]) => ({ x, y, z, w }));
const unit = fc.constantFrom(...QUAT_UNITS);

describe('the table and the chosen cell', () => {
  it('shows the lecture’s products: ij = k, ji = −k, jk = i, kj = −i, ki = j, ik = −j, i² = j² = k² = −1', () => {
    const shown = (a: AlgebraState['a'], b: AlgebraState['b']) => productEquation(a, b);
    expect([
      shown('i', 'j'),
      shown('j', 'i'),
      shown('j', 'k'),
      shown('k', 'j'),
      shown('k', 'i'),
      shown('i', 'k'),
    ]).toEqual(['ij = k', 'ji = −k', 'jk = i', 'kj = −i', 'ki = j', 'ik = −j']);
    expect([shown('i', 'i'), shown('j', 'j'), shown('k', 'k')]).toEqual(['i² = −1', 'j² = −1', 'k² = −1']);
    expect([shown('1', 'k'), shown('k', '1'), shown('1', '1')]).toEqual(['1·k = k', 'k·1 = k', '1·1 = 1']);
  });

  it('has its rows a and columns b in the lecture’s order i, j, k, 1', () => {
    const { table } = algebraModel(state());
    expect(table.map((row) => row.map((c) => `${c.sign < 0 ? '-' : ''}${c.unit}`))).toEqual([
      ['-1', 'k', '-j', 'i'],
      ['-k', '-1', 'i', 'j'],
      ['j', '-i', '-1', 'k'],
      ['i', 'j', 'k', '1'],
    ]);
  });

  it('links the chosen cell to its term of pq: ab is the term p_a q_b, fed to the unit ab with its sign', () => {
    fc.assert(
      fc.property(unit, unit, generalQuat(), generalQuat(), (a, b, p, q) => {
        const { cell } = algebraModel(state({ a, b, p, q }));
        const ab = multiply(unitQuaternion(a), unitQuaternion(b));
        const c = cell.term.feeds;
        expect(ab[c]).toBe(cell.term.sign);
        expect(cell.term.value).toBe(cell.term.sign * (p[cell.term.a] * q[cell.term.b]));
        expect(unitQuaternion(a)[cell.term.a]).toBe(1);
        expect(unitQuaternion(b)[cell.term.b]).toBe(1);
      }),
    );
  });

  it('with "use a and b as p and q", pq is the cell’s product in numbers', () => {
    for (const a of QUAT_UNITS) {
      for (const b of QUAT_UNITS) {
        const m = algebraModel(state({ a, b, p: unitQuaternion(a), q: unitQuaternion(b) }));
        const expected = unitQuaternion(m.cell.product.unit);
        for (const c of QUAT_COMPONENTS) expect(m.pq[c] + 0).toBe(m.cell.product.sign * expected[c] + 0);
        // Of the sixteen terms only the chosen one is not zero.
        expect(m.terms.filter((t) => t.value !== 0)).toEqual([m.cell.term]);
      }
    }
  });
});

describe('pq and qp', () => {
  it('by hand for the default p = (1, 2, 0, 1), q = (0, 1, 1, 2): pq = (4, 4, 2, 0), qp = (0, 6, 0, 0)', () => {
    const m = algebraModel(state());
    expect(m.pq).toEqual({ x: 4, y: 4, z: 2, w: 0 });
    expect(m.qp).toEqual({ x: 0, y: 6, z: 0, w: 0 });
    expect(m.commutator).toEqual({ x: 4, y: -2, z: 2, w: 0 });
    expect(m.differing).toEqual(['x', 'y', 'z']);
    expect(m.norms).toEqual({ p: Math.sqrt(6), q: Math.sqrt(6), pq: 6, qp: 6 });
  });

  it('pq − qp = (2 p_v × q_v, 0): the real parts always agree', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const m = algebraModel(state({ p, q }));
        const cross = { x: p.y * q.z - p.z * q.y, y: p.z * q.x - p.x * q.z, z: p.x * q.y - p.y * q.x };
        const size = Math.max(1, norm(p) * norm(q));
        expect(m.commutator.w).toBe(0);
        for (const c of ['x', 'y', 'z'] as const)
          expect(Math.abs(m.commutator[c] - 2 * cross[c])).toBeLessThanOrEqual(1e-12 * size);
        expect(m.differing).not.toContain('w');
      }),
    );
  });

  it('commute when the vector parts are parallel, or one is zero', () => {
    expect(algebraModel(state({ p: quat(1, 2, 3, 4), q: quat(-2, -4, -6, 7) })).differing).toEqual([]);
    expect(algebraModel(state({ p: quat(0, 0, 0, 5), q: quat(1, 2, 3, 4) })).differing).toEqual([]);
    expect(algebraModel(state({ p: quat(0, 0, 0, 0), q: quat(1, 2, 3, 4) })).differing).toEqual([]);
    expect(algebraModel(state({ p: quat(1, 0, 0, 0), q: quat(0, 1, 0, 0) })).differing).toEqual(['z']);
  });

  it('the matrices give pq both ways: M_q p (11.27) and N_p q (11.28)', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const m = algebraModel(state({ p, q }));
        expect(quatDiff(m.matrices.mp, m.pq)).toBe(0);
        expect(m.matrices.difference).toBeLessThanOrEqual(1e-12 * Math.max(1, norm(p) * norm(q)));
      }),
    );
  });
});

describe('conjugate and magnitude', () => {
  it('(pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖, the two sides computed apart, for any p and q', () => {
    fc.assert(
      fc.property(generalQuat(), generalQuat(), (p, q) => {
        const m = algebraModel(state({ p, q }));
        const size = Math.max(1, norm(p) * norm(q));
        expect(m.conjugateCheck.pqConjugate).toEqual(conjugate(multiply(p, q)));
        expect(m.conjugateCheck.reversed).toEqual(multiply(conjugate(q), conjugate(p)));
        expect(m.conjugateCheck.difference).toBeLessThanOrEqual(1e-12 * size);
        expect(m.normCheck.difference).toBeLessThanOrEqual(1e-12 * size);
      }),
    );
  });

  it('p*q* keeps the order and differs from (pq)* by exactly as much as pq differs from qp', () => {
    const m = algebraModel(state());
    // (pq)* = (−4, −4, −2, 0); p*q* = (qp)* = (0, −6, 0, 0).
    expect(m.conjugateCheck.pqConjugate).toEqual({ x: -4, y: -4, z: -2, w: 0 });
    expect(m.conjugateCheck.sameOrder).toEqual({ x: 0, y: -6, z: 0, w: 0 });
    expect(m.conjugateCheck.sameOrderHolds).toBe(false);
    expect(algebraModel(state({ p: quat(1, 2, 3, 4), q: quat(2, 4, 6, 1) })).conjugateCheck.sameOrderHolds).toBe(true);
  });

  it('tells a unit quaternion (to the 4 decimals shown), and the zero quaternion, which cannot be normalized', () => {
    expect(algebraModel(state({ p: quat(0, 0, 0.6, 0.8) })).p.unit).toBe(true);
    expect(algebraModel(state()).p.unit).toBe(false);
    expect(algebraModel(state({ q: quat(0, 0, 0, 1 + UNIT_TOLERANCE / 2) })).q.unit).toBe(true);
    expect(algebraModel(state({ q: quat(0, 0, 0, 1 + 2 * UNIT_TOLERANCE) })).q.unit).toBe(false);
    const zero = algebraModel(state({ q: quat(0, 0, 0, 0) }));
    expect([zero.q.zero, zero.q.unit, zero.q.norm]).toEqual([true, false, 0]);
    expect(zero.scale).toBeGreaterThan(0);
  });

  it('a normalized q, written to a link with 6 decimals and read back, is still a unit quaternion', () => {
    fc.assert(
      fc.property(
        generalQuat().filter((q) => norm(q) > 1e-3),
        (q) => {
          const written = serializeParams(params, state({ q: normalize(q) }));
          const { state: back } = parseParams(params, new URLSearchParams(written));
          expect(algebraModel(back).q.unit).toBe(true);
        },
      ),
    );
  });

  it('a product of unit quaternions is a unit quaternion', () => {
    const m = algebraModel(state({ p: normalize(DEFAULT_P), q: normalize(DEFAULT_Q) }));
    expect([m.p.unit, m.q.unit]).toEqual([true, true]);
    expect(m.norms.pq).toBeCloseTo(1, 14);
  });
});

describe('the URL', () => {
  it('keeps p and q as typed (not normalized), clamps to [−1000, 1000], and takes the zero quaternion', () => {
    const read = (query: string) => parseParams(params, new URLSearchParams(query));
    expect(read('p=1,2,3,4').state.p).toEqual({ x: 1, y: 2, z: 3, w: 4 });
    expect(read('q=0,0,0,0')).toEqual({
      state: expect.objectContaining({ q: { x: 0, y: 0, z: 0, w: 0 } }) as unknown,
      notices: [],
    });
    const clamped = read('p=5000,-2000,1,2');
    expect(clamped.state.p).toEqual({ x: 1000, y: -1000, z: 1, w: 2 });
    expect(clamped.notices.map((n) => n.kind)).toEqual(['clamped']);
    expect(read('a=j&b=i').state).toEqual(expect.objectContaining({ a: 'j', b: 'i' }));
    expect(read('a=x').notices.map((n) => n.name)).toEqual(['a']);
  });
});
