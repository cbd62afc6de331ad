import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { IDENTITY, dot, negate, norm, perpendicular, quat, slerp, type Quat } from '../../src/math/quaternion';
import {
  DEFAULT_POLE,
  POLE_CANDIDATES,
  choosePole,
  greatCircleBasis,
  stereographicProject,
  stereographicUnproject,
} from '../../src/math/sphere';
import { expectQuatClose, expectVecClose, unitQuat, vec3 } from './helpers';

const RUNS = { numRuns: 300 };
const poles = fc.constantFrom(...POLE_CANDIDATES);

describe('stereographic projection', () => {
  it('from (0,0,0,−1): (x, y, z, w) ↦ (x, y, z)/(1 + w); the identity is the centre', () => {
    expectVecClose(stereographicProject(IDENTITY)!, { x: 0, y: 0, z: 0 }, 0);
    fc.assert(
      fc.property(unitQuat(), (u) => {
        fc.pre(u.w > -0.99);
        const v = stereographicProject(u)!;
        expectVecClose(v, { x: u.x / (1 + u.w), y: u.y / (1 + u.w), z: u.z / (1 + u.w) }, 1e-12);
      }),
      RUNS,
    );
    // The equator w = 0 lands on the unit sphere.
    expectVecClose(stereographicProject(quat(0, 1, 0, 0))!, { x: 0, y: 1, z: 0 }, 0);
  });

  it('is (u − (u·N)N)/(1 − u·N) in an orthonormal basis of N⊥, for any pole', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (u, n) => {
        fc.pre(dot(u, n) < 0.9);
        const v = stereographicProject(u, n)!;
        const un = dot(u, n);
        const w4 = {
          x: (u.x - un * n.x) / (1 - un),
          y: (u.y - un * n.y) / (1 - un),
          z: (u.z - un * n.z) / (1 - un),
          w: (u.w - un * n.w) / (1 - un),
        };
        // An isometry onto N⊥ keeps lengths.
        expect(Math.hypot(v.x, v.y, v.z)).toBeCloseTo(norm(w4), 11);
      }),
      RUNS,
    );
  });

  it('round trip unproject(project(u)) = u to 1e-12, for every candidate pole and any unit pole', () => {
    fc.assert(
      fc.property(unitQuat(), fc.oneof(poles, unitQuat()), (u, n) => {
        fc.pre(dot(u, n) < 0.99);
        expectQuatClose(stereographicUnproject(stereographicProject(u, n)!, n), u, 1e-12);
      }),
      RUNS,
    );
    fc.assert(
      fc.property(vec3(5), fc.oneof(poles, unitQuat()), (v, n) => {
        const u = stereographicUnproject(v, n);
        expect(norm(u)).toBeCloseTo(1, 15);
        expectVecClose(stereographicProject(u, n)!, v, 1e-12 * (1 + v.x * v.x + v.y * v.y + v.z * v.z));
      }),
      RUNS,
    );
  });

  it('the pole itself has no image (null); points next to it go far out, accurately', () => {
    for (const n of POLE_CANDIDATES) expect(stereographicProject(n, n)).toBeNull();
    const near = slerp(DEFAULT_POLE, quat(1, 0, 0, 0), 1e-8); // 1.6e-8 rad from the pole
    const v = stereographicProject(near)!;
    expect(Math.hypot(v.x, v.y, v.z)).toBeGreaterThan(1e7);
    expectQuatClose(stereographicUnproject(v), near, 1e-12);
  });

  it('a non-unit pole is taken as its direction; a zero or non-finite one throws', () => {
    const u = quat(0.5, 0.5, 0.5, 0.5);
    expect(stereographicProject(u, quat(0, 0, 0, -3))).toEqual(stereographicProject(u));
    expect(() => stereographicProject(u, quat(0, 0, 0, 0))).toThrow(RangeError);
    expect(() => stereographicProject(u, { x: NaN, y: 0, z: 0, w: 1 })).toThrow(/pole\.x is NaN/);
    expect(() => stereographicUnproject({ x: 0, y: Infinity, z: 0 })).toThrow(/v\.y is Infinity/);
  });
});

describe('choosePole', () => {
  it('the 24 candidates are unit, distinct, with −w first', () => {
    expect(POLE_CANDIDATES).toHaveLength(24);
    expect(POLE_CANDIDATES[0]).toEqual(DEFAULT_POLE);
    for (const c of POLE_CANDIDATES) expect(norm(c)).toBe(1);
    expect(new Set(POLE_CANDIDATES.map((c) => JSON.stringify(c))).size).toBe(24);
  });

  it('maximizes the smallest distance to ±points among the candidates, deterministically', () => {
    fc.assert(
      fc.property(fc.array(unitQuat(), { minLength: 1, maxLength: 6 }), (pts) => {
        const pole = choosePole(pts);
        const worst = (c: Quat) => Math.max(...pts.map((p) => Math.abs(dot(c, p))));
        for (const c of POLE_CANDIDATES) expect(worst(pole)).toBeLessThanOrEqual(worst(c));
        expect(choosePole(pts)).toBe(pole);
        expect(choosePole(pts.map(negate))).toBe(pole);
        for (const p of pts) expect(stereographicProject(p, pole)).not.toBeNull();
      }),
      RUNS,
    );
  });

  it('for one point the pole is at least 60° away from ±p', () => {
    fc.assert(
      fc.property(unitQuat(), (p) => {
        expect(Math.abs(dot(choosePole([p]), p))).toBeLessThanOrEqual(0.5 + 1e-15);
      }),
      RUNS,
    );
  });

  it('keeps the default pole when it is fine, and moves off a point sitting on it', () => {
    expect(choosePole([])).toBe(DEFAULT_POLE);
    expect(choosePole([IDENTITY, quat(1, 0, 0, 0)])).not.toBe(DEFAULT_POLE); // ±w is taken by the identity
    expect(choosePole([quat(0.6, 0, 0.8, 0)])).toBe(DEFAULT_POLE);
    expect(() => choosePole([quat(0, 0, 0, 1), { x: 0, y: 0, z: NaN, w: 1 }])).toThrow(/points\[1\]\.z is NaN/);
  });
});

describe('greatCircleBasis', () => {
  it('e1 = p, e2 ⟂ p, unit, with q = cos φ e1 + sin φ e2', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        const { e1, e2 } = greatCircleBasis(p, q);
        expect(e1).toBe(p);
        expect(norm(e2)).toBeCloseTo(1, 15);
        expect(Math.abs(dot(e1, e2))).toBeLessThan(1e-15);
        const c = dot(p, q),
          s = dot(q, e2);
        expect(s).toBeGreaterThanOrEqual(-1e-15); // q lies on e2's side (to rounding)
        expectQuatClose(
          { x: c * e1.x + s * e2.x, y: c * e1.y + s * e2.y, z: c * e1.z + s * e2.z, w: c * e1.w + s * e2.w },
          q,
          1e-14,
        );
      }),
      RUNS,
    );
  });

  it('slerp stays on that circle, at θ = tφ', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q0) => {
        const q = dot(p, q0) < 0 ? negate(q0) : q0;
        const { e1, e2 } = greatCircleBasis(p, q);
        const phi = Math.atan2(dot(q, e2), dot(q, e1));
        for (const t of [0.2, 0.5, 1.5]) {
          const s = slerp(p, q, t);
          expectQuatClose(
            s,
            {
              x: Math.cos(t * phi) * e1.x + Math.sin(t * phi) * e2.x,
              y: Math.cos(t * phi) * e1.y + Math.sin(t * phi) * e2.y,
              z: Math.cos(t * phi) * e1.z + Math.sin(t * phi) * e2.z,
              w: Math.cos(t * phi) * e1.w + Math.sin(t * phi) * e2.w,
            },
            1e-12,
          );
        }
      }),
      RUNS,
    );
  });

  it('q = ±p: e2 = perpendicular(p), orthonormal; q ≈ p (1e-12 apart) still gives an accurate e2', () => {
    const p = quat(0.5, -0.5, 0.5, 0.5);
    expect(greatCircleBasis(p, p).e2).toEqual(perpendicular(p));
    expect(greatCircleBasis(p, negate(p)).e2).toEqual(perpendicular(p));
    expect(dot(perpendicular(p), p)).toBe(0);
    const dir = quat(0.5, 0.5, 0.5, -0.5); // ⟂ p
    const q = { x: p.x + 1e-12 * dir.x, y: p.y + 1e-12 * dir.y, z: p.z + 1e-12 * dir.z, w: p.w + 1e-12 * dir.w };
    expectQuatClose(greatCircleBasis(p, q).e2, dir, 1e-4);
  });
});
