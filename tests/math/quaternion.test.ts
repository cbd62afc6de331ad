import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { applyMat3, mapMatrix, multiplyMat4, type Mat3 } from '../../src/math/matrix';
import {
  IDENTITY,
  SLERP_LINEAR_THRESHOLD,
  angleBetween,
  conjugate,
  dot,
  exp,
  fromAxisAngle,
  fromRotationMatrix,
  inverse,
  leftMultiplyMatrix,
  lerp,
  log,
  multiply,
  negate,
  nlerp,
  nlerpOrNull,
  norm,
  normalize,
  perpendicular,
  pow,
  quat,
  rightMultiplyMatrix,
  rotateVector,
  rotationMatrixBranch,
  slerp,
  slerpDetails,
  toAxisAngle,
  toMatrix4,
  towards,
  type Quat,
} from '../../src/math/quaternion';
import {
  angle,
  anyQuat,
  axis,
  expectMatClose,
  expectQuatClose,
  expectSameRotation,
  expectVecClose,
  quatDiff,
  unitQuat,
  upper3,
  vec3,
} from './helpers';

const RUNS = { numRuns: 300 };

/** Apply a row-major 4×4 to the column (x, y, z, w). */
function apply4(m: readonly number[], q: Quat): Quat {
  const v = [q.x, q.y, q.z, q.w];
  const r = [0, 1, 2, 3].map(
    (i) => m[4 * i]! * v[0]! + m[4 * i + 1]! * v[1]! + m[4 * i + 2]! * v[2]! + m[4 * i + 3]! * v[3]!,
  );
  return { x: r[0]!, y: r[1]!, z: r[2]!, w: r[3]! };
}

/** slerp as p (p* q′)^t, an independent formula for checking: q′ = ±q on p's side. */
function slerpByPow(p: Quat, q: Quat, t: number): Quat {
  const q1 = dot(p, q) < 0 ? negate(q) : q;
  return multiply(p, pow(multiply(conjugate(p), q1), t));
}

describe('construction and algebra', () => {
  it('quat stores what it is given, norm included', () => {
    const q = quat(1, 2, 3, 4);
    expect(q).toEqual({ x: 1, y: 2, z: 3, w: 4 });
    expect(norm(q)).toBeCloseTo(Math.sqrt(30), 14);
    expect(IDENTITY).toEqual({ x: 0, y: 0, z: 0, w: 1 });
  });

  it('the basis obeys i² = j² = k² = −1, ij = k, ji = −k, jk = i, ki = j', () => {
    const i = quat(1, 0, 0, 0),
      j = quat(0, 1, 0, 0),
      k = quat(0, 0, 1, 0),
      minus1 = quat(0, 0, 0, -1);
    // Tolerance 0: exact, but +0 and −0 count as equal.
    for (const u of [i, j, k]) expectQuatClose(multiply(u, u), minus1, 0);
    expectQuatClose(multiply(i, j), k, 0);
    expectQuatClose(multiply(j, i), negate(k), 0);
    expectQuatClose(multiply(j, k), i, 0);
    expectQuatClose(multiply(k, j), negate(i), 0);
    expectQuatClose(multiply(k, i), j, 0);
    expectQuatClose(multiply(i, k), negate(j), 0);
  });

  it('|pq| = |p||q|', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        expect(norm(multiply(p, q))).toBeCloseTo(norm(p) * norm(q), 12);
      }),
      RUNS,
    );
  });

  it('unit quaternions stay unit under multiply', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        expect(Math.abs(norm(multiply(p, q)) - 1)).toBeLessThan(1e-15 * 8);
      }),
      RUNS,
    );
  });

  it('(pq)* = q* p*', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        expectQuatClose(conjugate(multiply(p, q)), multiply(conjugate(q), conjugate(p)), 1e-14);
      }),
      RUNS,
    );
  });

  it('M_q · p = N_p · q = pq (eqs. 11.27, 11.28)', () => {
    fc.assert(
      fc.property(anyQuat(), anyQuat(), (p, q) => {
        const pq = multiply(p, q);
        expectQuatClose(apply4(rightMultiplyMatrix(q), p), pq, 1e-14);
        expectQuatClose(apply4(leftMultiplyMatrix(p), q), pq, 1e-14);
      }),
      RUNS,
    );
  });

  it('M_{q*} N_q is the lecture 4×4 rotation matrix of a unit q (eq. 11.29)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        expectMatClose(multiplyMat4(rightMultiplyMatrix(conjugate(q)), leftMultiplyMatrix(q)), toMatrix4(q), 1e-15 * 8);
      }),
      RUNS,
    );
  });

  it('normalize gives norm 1 and keeps the direction; inverse is a two-sided inverse', () => {
    fc.assert(
      fc.property(anyQuat(), (q) => {
        const u = normalize(q);
        expect(norm(u)).toBeCloseTo(1, 15);
        expect(dot(u, q)).toBeCloseTo(norm(q), 13);
        expectQuatClose(multiply(q, inverse(q)), IDENTITY, 1e-14);
        expectQuatClose(multiply(inverse(q), q), IDENTITY, 1e-14);
      }),
      RUNS,
    );
  });

  it('normalize and inverse work for tiny and huge quaternions, where ‖q‖² under- or overflows', () => {
    expectQuatClose(normalize(quat(3e-200, 0, 0, 4e-200)), { x: 0.6, y: 0, z: 0, w: 0.8 }, 2.3e-16);
    expectQuatClose(normalize(quat(0, 3e200, 4e200, 0)), { x: 0, y: 0.6, z: 0.8, w: 0 }, 2.3e-16);
    expectQuatClose(inverse(quat(0, 0, 0, 1e-200)), { x: 0, y: 0, z: 0, w: 1e200 }, 1e185);
    expect(toAxisAngle(quat(1e-300, 0, 0, 1e-300)).angle).toBeCloseTo(Math.PI / 2, 15);
  });

  it('inverse equals conjugate for a unit quaternion', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => expectQuatClose(inverse(q), conjugate(q), 1e-15)),
      RUNS,
    );
  });
});

describe('rotation', () => {
  it('fromAxisAngle is (sin(θ/2)·u, cos(θ/2)) and ignores the axis length', () => {
    const q = fromAxisAngle({ x: 0, y: 0, z: 5 }, Math.PI / 2);
    expectQuatClose(q, { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 }, 2.3e-16); // 1 ulp
  });

  it('rotation about u by θ equals rotation about −u by −θ', () => {
    fc.assert(
      fc.property(axis(), angle(), (u, th) => {
        expectQuatClose(fromAxisAngle(u, th), fromAxisAngle({ x: -u.x, y: -u.y, z: -u.z }, -th), 1e-15);
      }),
      RUNS,
    );
  });

  it('rotateVector rotates z by 90° about x onto −y, and keeps lengths', () => {
    expectVecClose(
      rotateVector(fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI / 2), { x: 0, y: 0, z: 1 }),
      { x: 0, y: -1, z: 0 },
      1e-15,
    );
    fc.assert(
      fc.property(unitQuat(), vec3(), (q, v) => {
        const r = rotateVector(q, v);
        expect(Math.hypot(r.x, r.y, r.z)).toBeCloseTo(Math.hypot(v.x, v.y, v.z), 12);
      }),
      RUNS,
    );
  });

  it('rotateVector is the imaginary part of q (v, 0) q* for any q, unit or not', () => {
    fc.assert(
      fc.property(anyQuat(), vec3(), (q, v) => {
        const full = multiply(multiply(q, { ...v, w: 0 }), conjugate(q));
        expectVecClose(rotateVector(q, v), full, 1e-12);
        expect(Math.abs(full.w)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('rotateVector agrees with the matrix toMatrix4(q)', () => {
    fc.assert(
      fc.property(unitQuat(), vec3(), (q, v) => {
        expectVecClose(rotateVector(q, v), applyMat3(upper3(toMatrix4(q)), v), 1e-13);
      }),
      RUNS,
    );
  });

  it('composition: rotating by q then r is rotating by rq', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), vec3(), (q, r, v) => {
        expectVecClose(rotateVector(multiply(r, q), v), rotateVector(r, rotateVector(q, v)), 1e-12);
      }),
      RUNS,
    );
  });

  it('toAxisAngle inverts fromAxisAngle, angle in [0, 2π], axis unit', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const { axis: u, angle: th } = toAxisAngle(q);
        expect(th).toBeGreaterThanOrEqual(0);
        expect(th).toBeLessThanOrEqual(2 * Math.PI);
        expect(Math.hypot(u.x, u.y, u.z)).toBeCloseTo(1, 15);
        expectQuatClose(fromAxisAngle(u, th), q, 1e-14);
      }),
      RUNS,
    );
  });

  it('toAxisAngle of identity is axis (1,0,0), angle 0; of −1 is angle 2π', () => {
    expect(toAxisAngle(IDENTITY)).toEqual({ axis: { x: 1, y: 0, z: 0 }, angle: 0 });
    expect(toAxisAngle(quat(0, 0, 0, -1))).toEqual({ axis: { x: 1, y: 0, z: 0 }, angle: 2 * Math.PI });
    const half = toAxisAngle(fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI));
    expect(half.angle).toBeCloseTo(Math.PI, 15);
    expectVecClose(half.axis, { x: 0, y: 1, z: 0 }, 1e-15);
  });

  it('angleBetween is the rotation angle between orientations, in [0, π], same for q and −q', () => {
    fc.assert(
      fc.property(unitQuat(), axis(), fc.double({ min: 0, max: Math.PI, noNaN: true }), (p, u, th) => {
        const q = multiply(fromAxisAngle(u, th), p);
        expect(angleBetween(p, q)).toBeCloseTo(th, 12);
        expect(angleBetween(p, negate(q))).toBeCloseTo(th, 12);
      }),
      RUNS,
    );
  });

  it('angleBetween keeps its digits for tiny angles, where 2·acos(|p·q|) gives 0', () => {
    const p = normalize(quat(0.1, 0.2, 0.3, 0.9));
    const q = multiply(fromAxisAngle({ x: 1, y: 2, z: 3 }, 1e-9), p);
    expect(angleBetween(p, q) / 1e-9).toBeCloseTo(1, 6);
    // The acos form has only ~8 digits left here.
    expect(Math.abs((2 * Math.acos(Math.min(1, Math.abs(dot(p, q))))) / 1e-9 - 1)).toBeGreaterThan(1e-3);
  });
});

describe('matrix conversion', () => {
  it('q and −q give one matrix', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => expectMatClose(toMatrix4(q), toMatrix4(negate(q)), 0)),
      RUNS,
    );
  });

  it('matrix → quaternion → matrix round trip; w ≥ 0; Mat3 and Mat4 alike', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m4 = toMatrix4(q);
        const back = fromRotationMatrix(m4);
        expect(back.w).toBeGreaterThanOrEqual(0);
        expectSameRotation(back, q, 1e-13);
        expectMatClose(toMatrix4(back), m4, 1e-14);
        expectQuatClose(fromRotationMatrix(upper3(m4)), back, 0);
      }),
      RUNS,
    );
  });

  it('180° rotations about x, y, z and oblique axes come back right (q_w = 0)', () => {
    const axes = [
      { x: 1, y: 0, z: 0 },
      { x: 0, y: 1, z: 0 },
      { x: 0, y: 0, z: 1 },
      { x: 1, y: 1, z: 0 },
      { x: 1, y: -1, z: 1 },
      { x: -2, y: 0.5, z: 3 },
      { x: 1e-3, y: 0, z: 1 },
    ];
    for (const u of axes) {
      const q = fromAxisAngle(u, Math.PI);
      const back = fromRotationMatrix(toMatrix4(q));
      expectSameRotation(back, q, 1e-15);
      expect(norm(back)).toBeCloseTo(1, 15);
    }
    expect(rotationMatrixBranch(toMatrix4(fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI)))).toBe('x');
    expect(rotationMatrixBranch(toMatrix4(fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI)))).toBe('y');
    expect(rotationMatrixBranch(toMatrix4(fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI)))).toBe('z');
    expect(rotationMatrixBranch(toMatrix4(IDENTITY))).toBe('w');
  });

  it('near 180° (q_w = 1e-9) the result is accurate, where the trace method divides by ~0', () => {
    const q = normalize(quat(0.3, -0.5, 0.8, 1e-9));
    const back = fromRotationMatrix(toMatrix4(q));
    expectQuatClose(back, q, 1e-15);
  });

  it('the branch root is the largest component, so no division is by less than 1/2', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const b = rotationMatrixBranch(toMatrix4(q));
        const abs = { x: Math.abs(q.x), y: Math.abs(q.y), z: Math.abs(q.z), w: Math.abs(q.w) };
        expect(abs[b]).toBeCloseTo(Math.max(abs.x, abs.y, abs.z, abs.w), 12);
      }),
      RUNS,
    );
  });

  it('a slightly off typed rotation (6 decimals) is accepted and gives a unit quaternion', () => {
    const m = mapMatrix(upper3(toMatrix4(normalize(quat(0.3, 0.1, -0.4, 0.8)))), (v) => Number(v.toFixed(6)));
    const q = fromRotationMatrix(m);
    expect(norm(q)).toBeCloseTo(1, 15);
  });
});

describe('slerp', () => {
  it('t = 0 gives p exactly, t = 1 gives q (or −q on the shortest arc)', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.boolean(), (p, q, shortest) => {
        const s0 = slerp(p, q, 0, { shortest });
        expect(s0).toStrictEqual(p);
        const s1 = slerp(p, q, 1, { shortest });
        expectQuatClose(s1, shortest && dot(p, q) < 0 ? negate(q) : q, 1e-12);
      }),
      RUNS,
    );
  });

  it('is symmetric at t = ½: slerp(p, q, ½) is slerp(q, p, ½) as a rotation', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        expectSameRotation(slerp(p, q, 0.5), slerp(q, p, 0.5), 1e-13);
      }),
      RUNS,
    );
  });

  it('moves at constant angular speed: equal t steps give equal angles, also beyond [0, 1]', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        const total = angleBetween(p, q);
        const n = 8;
        for (let k = -2; k < n + 2; k++) {
          const a = slerp(p, q, k / n),
            b = slerp(p, q, (k + 1) / n);
          expect(angleBetween(a, b)).toBeCloseTo(total / n, 11);
        }
      }),
      RUNS,
    );
  });

  it('stays on the unit sphere for any t', () => {
    fc.assert(
      fc.property(
        unitQuat(),
        unitQuat(),
        fc.double({ min: -3, max: 4, noNaN: true }),
        fc.boolean(),
        (p, q, t, shortest) => {
          expect(norm(slerp(p, q, t, { shortest }))).toBeCloseTo(1, 12);
        },
      ),
      RUNS,
    );
  });

  it('equals p (p* q′)^t for t inside and outside [0, 1]', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: -2, max: 3, noNaN: true }), (p, q, t) => {
        expectQuatClose(slerp(p, q, t), slerpByPow(p, q, t), 1e-12);
      }),
      RUNS,
    );
  });

  it('p·q < 0: shortest flips q and reports it; the long way does not', () => {
    const p = IDENTITY;
    const q = negate(fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI / 3)); // w < 0, 60° rotation
    const d = slerpDetails(p, q, 0.5);
    expect(d.flipped).toBe(true);
    expect(d.phi).toBeCloseTo(Math.PI / 6, 15);
    expect(angleBetween(d.result, fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI / 6))).toBeLessThan(1e-15);
    const long = slerpDetails(p, q, 0.5, { shortest: false });
    expect(long.flipped).toBe(false);
    expect(long.phi).toBeCloseTo(Math.PI - Math.PI / 6, 15);
    // The long way from 0° reaches 60° as −300°: halfway is −150° about z.
    expect(angleBetween(long.result, fromAxisAngle({ x: 0, y: 0, z: 1 }, (-5 * Math.PI) / 6))).toBeLessThan(1e-14);
  });

  it('reports l1 = sin(φ(1−t))/sin φ, l2 = sin(φt)/sin φ and s = l1 p + l2 q′', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: -1, max: 2, noNaN: true }), (p, q, t) => {
        const d = slerpDetails(p, q, t);
        fc.pre(!d.linearFallback);
        const q1 = d.flipped ? negate(q) : q;
        expect(Math.cos(d.phi)).toBeCloseTo(dot(p, q1), 14);
        expect(d.l1).toBeCloseTo(Math.sin(d.phi * (1 - t)) / Math.sin(d.phi), 12);
        expect(d.l2).toBeCloseTo(Math.sin(d.phi * t) / Math.sin(d.phi), 12);
        if (t !== 0) {
          expectQuatClose(
            d.result,
            {
              x: d.l1 * p.x + d.l2 * q1.x,
              y: d.l1 * p.y + d.l2 * q1.y,
              z: d.l1 * p.z + d.l2 * q1.z,
              w: d.l1 * p.w + d.l2 * q1.w,
            },
            0,
          );
        }
      }),
      RUNS,
    );
  });

  it('the long way: s = l1 p + l2 q as reported, on the unit sphere even when q is nearly −p', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: -1, max: 2, noNaN: true }), (p, q, t) => {
        const d = slerpDetails(p, q, t, { shortest: false });
        fc.pre(Math.sin(d.phi) > 1e-3);
        expectQuatClose(
          d.result,
          {
            x: d.l1 * p.x + d.l2 * q.x,
            y: d.l1 * p.y + d.l2 * q.y,
            z: d.l1 * p.z + d.l2 * q.z,
            w: d.l1 * p.w + d.l2 * q.w,
          },
          1e-12,
        );
      }),
      RUNS,
    );
    const p = quat(1, 0, 0, 0),
      q = quat(-1, 0, -1e-170, 0);
    for (const t of [-1e-29, 0.3, 0.5, 1]) expect(norm(slerp(p, q, t, { shortest: false }))).toBeCloseTo(1, 15);
    // The circle through p and (0, 0, −1, 0), the only direction q leaves p by.
    expectQuatClose(slerp(p, q, 0.5, { shortest: false }), quat(0, 0, -1, 0), 1e-15);
  });

  it('p ≈ q (1e-9 apart): exact φ, unit result, constant speed — no jump at the fallback', () => {
    const p = normalize(quat(0.2, -0.4, 0.1, 0.9));
    const q = multiply(fromAxisAngle({ x: 1, y: 1, z: 0 }, 2e-9), p); // φ = 1e-9 on the 4D sphere
    const d = slerpDetails(p, q, 0.3);
    expect(d.phi / 1e-9).toBeCloseTo(1, 6);
    expect(d.linearFallback).toBe(true);
    expect(norm(d.result)).toBeCloseTo(1, 15);
    for (const t of [-1, 0.25, 0.5, 0.75, 2]) {
      expect(angleBetween(p, slerp(p, q, t)) / (Math.abs(t) * 2e-9)).toBeCloseTo(1, 5);
      expectQuatClose(slerp(p, q, t), slerpByPow(p, q, t), 1e-15);
    }
  });

  it('just outside the fallback, slerp is accurate too (three.js nlerps here)', () => {
    for (const phi of [1e-3, 1e-5, 1.5e-6, 1e-6]) {
      const p = normalize(quat(0.5, 0.1, -0.3, 0.8));
      const q = multiply(fromAxisAngle({ x: 0, y: 1, z: 2 }, 2 * phi), p);
      const d = slerpDetails(p, q, 0.3);
      expect(d.linearFallback).toBe(dot(p, q) > SLERP_LINEAR_THRESHOLD);
      expect(d.phi / phi).toBeCloseTo(1, 9);
      for (const t of [0.1, 0.3, 0.5, 0.8, 1.7]) expectQuatClose(slerp(p, q, t), slerpByPow(p, q, t), 2e-16 * 4);
    }
  });

  it('slerp and slerpDetails agree everywhere, across the switch between acos and the half-chord at cos φ = 0.9', () => {
    fc.assert(
      fc.property(
        unitQuat(),
        unitQuat(),
        fc.double({ min: -1, max: 2, noNaN: true }),
        fc.boolean(),
        (p, q, t, shortest) => {
          expectQuatClose(slerp(p, q, t, { shortest }), slerpDetails(p, q, t, { shortest }).result, 1e-14);
        },
      ),
      RUNS,
    );
    const p = normalize(quat(0.3, -0.1, 0.2, 0.9));
    for (const d of [-1e-12, 0, 1e-12]) {
      const phi = Math.acos(0.9) + d;
      const q = multiply(fromAxisAngle({ x: 1, y: 1, z: 1 }, 2 * phi), p);
      for (const t of [0.3, 0.7]) {
        expectQuatClose(slerp(p, q, t), slerpByPow(p, q, t), 1e-15);
        expectQuatClose(slerp(p, q, t), slerpDetails(p, q, t).result, 1e-15);
      }
    }
  });

  it('p = −q: the shortest way stays at p; the long way is a half circle through perpendicular(p)', () => {
    const p = normalize(quat(0.1, 0.7, -0.2, 0.4));
    const q = negate(p);
    for (const t of [0, 0.3, 1]) expectQuatClose(slerp(p, q, t), p, 1e-15);
    const half = slerpDetails(p, q, 0.5, { shortest: false });
    expect(half.antipodal).toBe(true);
    expect(half.phi).toBeCloseTo(Math.PI, 15);
    expectQuatClose(half.result, perpendicular(p), 1e-15);
    expect(dot(perpendicular(p), p)).toBe(0);
    expectQuatClose(slerp(p, q, 1, { shortest: false }), q, 1e-15);
    for (const t of [0.1, 0.6, 1.3]) expect(norm(slerp(p, q, t, { shortest: false }))).toBeCloseTo(1, 15);
  });

  it('p = q: every t gives p', () => {
    const p = normalize(quat(1, 2, 3, 4));
    for (const t of [-1, 0, 0.5, 1, 3]) expectQuatClose(slerp(p, p, t), p, 2.3e-16); // 1 ulp
  });
});

describe('lerp and nlerp', () => {
  it('lerp is the unnormalized chord with the same hemisphere rule; nlerp is it normalized', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), fc.double({ min: 0, max: 1, noNaN: true }), (p, q, t) => {
        const q1 = dot(p, q) < 0 ? negate(q) : q;
        const l = lerp(p, q, t);
        expectQuatClose(
          l,
          {
            x: (1 - t) * p.x + t * q1.x,
            y: (1 - t) * p.y + t * q1.y,
            z: (1 - t) * p.z + t * q1.z,
            w: (1 - t) * p.w + t * q1.w,
          },
          1e-15,
        );
        expectQuatClose(nlerp(p, q, t), normalize(l), 1e-15);
        // nlerp lies on slerp's arc: same great circle, same side.
        const s = slerp(p, q, t);
        expect(angleBetween(nlerp(p, q, t), p)).toBeLessThanOrEqual(angleBetween(p, q1) + 1e-12);
        expect(quatDiff(normalize(lerp(p, q, 0.5)), slerp(p, q, 0.5))).toBeLessThan(1e-12);
        void s;
      }),
      RUNS,
    );
  });

  it('nlerp of p = −q the long way at ½ has no direction: RangeError', () => {
    const p = normalize(quat(1, 0, 0, 1));
    expect(() => nlerp(p, negate(p), 0.5, { shortest: false })).toThrow(RangeError);
  });
});

describe('exp, log, pow', () => {
  it('log of a unit quaternion is (θ/2·u, 0) and exp inverts it', () => {
    fc.assert(
      fc.property(axis(), fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), (u, th) => {
        const q = fromAxisAngle(u, th);
        const l = log(q);
        const n = Math.hypot(u.x, u.y, u.z);
        expect(Math.abs(l.w)).toBeLessThan(1e-15);
        expectVecClose(l, { x: ((u.x / n) * th) / 2, y: ((u.y / n) * th) / 2, z: ((u.z / n) * th) / 2 }, 1e-13);
        expectQuatClose(exp(l), q, 1e-15 * 4);
      }),
      RUNS,
    );
  });

  it('exp(log q) = q for any non-zero q; exp of a small vector keeps its digits', () => {
    fc.assert(
      fc.property(anyQuat(), (q) => expectQuatClose(exp(log(q)), q, 1e-14)),
      RUNS,
    );
    const e = exp({ x: 1e-9, y: 0, z: 0 });
    expect(e.x).toBe(1e-9);
    expect(e.w).toBe(1);
  });

  it('pow(q, s) turns s times as far about the same axis; pow(q, ½)² = q', () => {
    fc.assert(
      fc.property(
        axis(),
        fc.double({ min: 0, max: Math.PI, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (u, th, s) => {
          expectQuatClose(pow(fromAxisAngle(u, th), s), fromAxisAngle(u, s * th), 1e-13);
        },
      ),
      RUNS,
    );
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const r = pow(q, 0.5);
        expectQuatClose(multiply(r, r), q, 1e-14);
      }),
      RUNS,
    );
  });

  it('slerp(1, q, t) = q^t for q_w ≥ 0', () => {
    fc.assert(
      fc.property(unitQuat(), fc.double({ min: -1, max: 2, noNaN: true }), (q0, t) => {
        const q = q0.w < 0 ? negate(q0) : q0;
        expectQuatClose(slerp(IDENTITY, q, t), pow(q, t), 1e-12);
      }),
      RUNS,
    );
  });
});

describe('bad input throws a RangeError that names the problem', () => {
  it.each([
    ['quat(NaN, …)', () => quat(NaN, 0, 0, 1), /q\.x is NaN/],
    ['quat(…, Infinity)', () => quat(0, 0, 0, Infinity), /q\.w is Infinity/],
    ['normalize(0)', () => normalize({ x: 0, y: 0, z: 0, w: 0 }), /quaternion is zero/],
    ['normalize(NaN)', () => normalize({ x: 0, y: NaN, z: 0, w: 1 }), /q\.y is NaN/],
    ['inverse(0)', () => inverse({ x: 0, y: 0, z: 0, w: 0 }), /quaternion is zero/],
    ['toAxisAngle(0)', () => toAxisAngle({ x: 0, y: 0, z: 0, w: 0 }), /quaternion is zero/],
    ['log(0)', () => log({ x: 0, y: 0, z: 0, w: 0 }), /quaternion is zero/],
    ['fromAxisAngle(zero axis)', () => fromAxisAngle({ x: 0, y: 0, z: 0 }, 1), /zero length/],
    ['fromAxisAngle(NaN angle)', () => fromAxisAngle({ x: 1, y: 0, z: 0 }, NaN), /angle is NaN/],
    ['fromAxisAngle(Infinity axis)', () => fromAxisAngle({ x: Infinity, y: 0, z: 0 }, 1), /axis\.x is Infinity/],
    ['pow(q, NaN)', () => pow(IDENTITY, NaN), /s is NaN/],
    [
      'fromRotationMatrix(8 numbers)',
      () => fromRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0] as readonly number[] as Mat3),
      /9 or 16 numbers.*got 8/,
    ],
    ['fromRotationMatrix(NaN entry)', () => fromRotationMatrix([1, 0, 0, 0, NaN, 0, 0, 0, 1]), /entry 4 .* NaN/],
    [
      'fromRotationMatrix(Infinity entry)',
      () => fromRotationMatrix([1, 0, 0, 0, 1, 0, 0, 0, -Infinity]),
      /entry 8 .* -Infinity/,
    ],
    [
      'fromRotationMatrix(NaN in a Mat4 corner)',
      () => fromRotationMatrix([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, NaN]),
      /entry 15 .* NaN/,
    ],
    ['fromRotationMatrix(scaled)', () => fromRotationMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2]), /not a rotation/],
    ['fromRotationMatrix(reflection)', () => fromRotationMatrix([-1, 0, 0, 0, 1, 0, 0, 0, 1]), /determinant -1/],
    [
      'fromRotationMatrix(translation)',
      () => fromRotationMatrix([1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
      /not a rotation/,
    ],
  ])('%s', (_name, fn, message) => {
    expect(fn).toThrow(RangeError);
    expect(fn).toThrow(message);
  });
});

describe('subnormal inputs (found by fast-check)', () => {
  it('normalize, towards and greatCircle-style directions survive components near 5e-324', () => {
    expectQuatClose(normalize(quat(5e-323, 0, 0, 0)), quat(1, 0, 0, 0), 0);
    // q − (p·q)p is (−5e-323, 0, 0, 0) here: its direction is still exact.
    expectQuatClose(towards(quat(0, 0, -1, 0), quat(-5e-323, 0, 1, 0)), quat(-1, 0, 0, 0), 0);
  });
});

describe('nlerpOrNull', () => {
  it('is nlerp where the chord has a direction, and null where it passes through 0 (p = −q the long way, at ½)', () => {
    const p = quat(0, 0, 0, 1);
    const q = quat(0, 0, Math.SQRT1_2, Math.SQRT1_2);
    for (const t of [0, 0.25, 0.5, 1]) expect(nlerpOrNull(p, q, t)).toEqual(nlerp(p, q, t));
    const minusP = quat(0, 0, 0, -1);
    expect(nlerpOrNull(p, minusP, 0.5, { shortest: false })).toBeNull();
    expect(() => nlerp(p, minusP, 0.5, { shortest: false })).toThrow(RangeError);
  });
});
