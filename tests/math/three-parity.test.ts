/**
 * src/math against three.js 0.187 on hundreds of seeded random inputs.
 * Where q and −q mean the same rotation, both are accepted.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  eulerToMatrix,
  eulerToQuat,
  quatToEuler,
  twinOrder,
  type EulerOrder,
} from '../../src/math/euler';
import {
  angleBetween,
  fromAxisAngle,
  fromRotationMatrix,
  multiply,
  rotateVector,
  slerp,
  toMatrix4,
} from '../../src/math/quaternion';
import {
  expectMatClose,
  expectQuatClose,
  expectSameRotation,
  expectVecClose,
  fromThree,
  fromThreeMatrix4,
  randomUnitQuat,
  rng,
  toThree,
  toThreeMatrix4,
  upper3,
} from './helpers';

const N = 500;

/** The three.js Euler order that means the same as ours: uppercase as is, lowercase via its reversed twin. */
function threeOrder(order: EulerOrder): THREE.EulerOrder {
  return (order === order.toUpperCase() ? order : twinOrder(order)) as THREE.EulerOrder;
}

describe('quaternion ops match three.js', () => {
  it('multiply = multiplyQuaternions', () => {
    const r = rng(1);
    for (let n = 0; n < N; n++) {
      // Non-unit inputs too: the product is bilinear, nothing may normalize.
      const p = randomUnitQuat(r),
        q = randomUnitQuat(r),
        s = 0.5 + 2 * r();
      const ps = { x: p.x * s, y: p.y * s, z: p.z * s, w: p.w * s };
      expectQuatClose(
        multiply(ps, q),
        fromThree(new THREE.Quaternion().multiplyQuaternions(toThree(ps), toThree(q))),
        1e-14,
      );
    }
  });

  it('fromAxisAngle = setFromAxisAngle (three.js wants a unit axis)', () => {
    const r = rng(2);
    for (let n = 0; n < N; n++) {
      const a = new THREE.Vector3(r() - 0.5, r() - 0.5, r() - 0.5);
      const len = a.length();
      const angle = (r() - 0.5) * 8 * Math.PI;
      const ours = fromAxisAngle({ x: a.x * 3, y: a.y * 3, z: a.z * 3 }, angle);
      expectQuatClose(ours, fromThree(new THREE.Quaternion().setFromAxisAngle(a.divideScalar(len), angle)), 1e-14);
    }
  });

  it('rotateVector = Vector3.applyQuaternion', () => {
    const r = rng(3);
    for (let n = 0; n < N; n++) {
      const q = randomUnitQuat(r);
      const v = { x: 10 * (r() - 0.5), y: 10 * (r() - 0.5), z: 10 * (r() - 0.5) };
      const t = new THREE.Vector3(v.x, v.y, v.z).applyQuaternion(toThree(q));
      expectVecClose(rotateVector(q, v), t, 1e-13);
    }
  });

  it('slerp = slerpQuaternions, for inputs where three.js uses true slerp (p·q′ < 0.9995)', () => {
    const r = rng(4);
    let compared = 0;
    for (let n = 0; n < N; n++) {
      const p = randomUnitQuat(r),
        q = randomUnitQuat(r);
      const d = Math.abs(p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w);
      // Above 0.9995 three.js switches to nlerp, which is off slerp by up to ~1e-7:
      // that band is tested against exact slerp in quaternion.test.ts instead.
      if (d >= 0.9995) continue;
      compared++;
      for (const t of [0, 0.25, 0.5, 0.9, 1]) {
        const tq = new THREE.Quaternion().slerpQuaternions(toThree(p), toThree(q), t);
        // Both take the shortest arc, so the results agree componentwise, not just up to sign.
        expectQuatClose(slerp(p, q, t), fromThree(tq), 1e-12);
      }
    }
    expect(compared).toBeGreaterThan(N * 0.9);
  });

  it('angleBetween = angleTo', () => {
    const r = rng(5);
    for (let n = 0; n < N; n++) {
      const p = randomUnitQuat(r),
        q = randomUnitQuat(r);
      // three.js's acos form is accurate to ~1e-8 only near 0 and π; random pairs are well inside.
      expect(angleBetween(p, q)).toBeCloseTo(toThree(p).angleTo(toThree(q)), 10);
    }
  });

  it('toMatrix4 = makeRotationFromQuaternion (row-major vs column-major handled)', () => {
    const r = rng(6);
    for (let n = 0; n < N; n++) {
      const q = randomUnitQuat(r);
      expectMatClose(toMatrix4(q), fromThreeMatrix4(new THREE.Matrix4().makeRotationFromQuaternion(toThree(q))), 1e-15);
    }
  });

  it('fromRotationMatrix = setFromRotationMatrix, as rotations, including 180° turns', () => {
    const r = rng(7);
    const cases = Array.from({ length: N }, () => randomUnitQuat(r));
    // Half turns about the axes and oblique axes: q_w = 0, where the trace method fails.
    for (const a of [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
      [1, 1, 0],
      [1, -2, 3],
      [-1, -1, -1],
    ] as const) {
      cases.push(fromAxisAngle({ x: a[0], y: a[1], z: a[2] }, Math.PI));
    }
    for (const q of cases) {
      const m = upper3(toMatrix4(q));
      const ours = fromRotationMatrix(m);
      const theirs = fromThree(new THREE.Quaternion().setFromRotationMatrix(toThreeMatrix4(m)));
      expectSameRotation(ours, theirs, 1e-12);
      expectSameRotation(ours, q, 1e-12);
    }
  });
});

describe('Euler angles match three.js in all 12 orders', () => {
  for (const order of EULER_ORDERS) {
    const tOrder = threeOrder(order);
    it(`${order} (three.js '${tOrder}'): setFromEuler, makeRotationFromEuler, setFromRotationMatrix`, () => {
      const r = rng(100 + EULER_ORDERS.indexOf(order));
      for (let n = 0; n < 300; n++) {
        const a = { x: (r() - 0.5) * 2 * Math.PI, y: (r() - 0.5) * 2 * Math.PI, z: (r() - 0.5) * 2 * Math.PI };
        const e = new THREE.Euler(a.x, a.y, a.z, tOrder);
        const q = eulerToQuat(a, order);
        // Same formula, same sign: no ± needed.
        expectQuatClose(q, fromThree(new THREE.Quaternion().setFromEuler(e)), 1e-15);
        const m = eulerToMatrix(a, order);
        expectMatClose(m, upper3(fromThreeMatrix4(new THREE.Matrix4().makeRotationFromEuler(e))), 1e-15);

        // Back to angles: where three.js is not in lock, both decompositions give the same angles.
        const back = quatToEuler(q, order);
        const te = new THREE.Euler().setFromQuaternion(toThree(q), tOrder);
        if (!back.gimbalLock) {
          expect(back.angles.x).toBeCloseTo(te.x, 9);
          expect(back.angles.y).toBeCloseTo(te.y, 9);
          expect(back.angles.z).toBeCloseTo(te.z, 9);
        }
      }
    });
  }
});
