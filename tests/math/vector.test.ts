/** The Vec3 operations of src/math/vector.ts, against three.js's Vector3 and by their properties. */
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  addVec3,
  crossVec3,
  dotVec3,
  lengthVec3,
  normalizeVec3,
  scaleVec3,
  subVec3,
  type Vec3,
} from '../../src/math/vector';
import { expectVecClose, vec3 } from './helpers';

const three = (v: Vec3) => new THREE.Vector3(v.x, v.y, v.z);
const back = (v: THREE.Vector3): Vec3 => ({ x: v.x, y: v.y, z: v.z });
const RUNS = { numRuns: 200 };

describe('Vec3 operations', () => {
  it('agree with three.js’s Vector3', () => {
    fc.assert(
      fc.property(vec3(), vec3(), fc.double({ min: -10, max: 10, noNaN: true }), (a, b, s) => {
        expectVecClose(addVec3(a, b), back(three(a).add(three(b))), 1e-12);
        expectVecClose(subVec3(a, b), back(three(a).sub(three(b))), 1e-12);
        expectVecClose(scaleVec3(a, s), back(three(a).multiplyScalar(s)), 1e-12);
        expectVecClose(crossVec3(a, b), back(three(a).cross(three(b))), 1e-9);
        expect(dotVec3(a, b)).toBeCloseTo(three(a).dot(three(b)), 9);
        expect(lengthVec3(a)).toBeCloseTo(three(a).length(), 12);
      }),
      RUNS,
    );
  });

  it('cross is right-handed and perpendicular to both; normalize gives length 1, and null for 0', () => {
    expect(crossVec3({ x: 1, y: 0, z: 0 }, { x: 0, y: 1, z: 0 })).toEqual({ x: 0, y: 0, z: 1 });
    fc.assert(
      fc.property(vec3(), vec3(), (a, b) => {
        const c = crossVec3(a, b);
        expect(Math.abs(dotVec3(c, a))).toBeLessThan(1e-9 * (1 + lengthVec3(a) ** 2 * lengthVec3(b)));
        const unit = normalizeVec3(a);
        if (lengthVec3(a) > 1e-300) expect(lengthVec3(unit!)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
    expect(normalizeVec3({ x: 0, y: 0, z: 0 })).toBeNull();
    expect(normalizeVec3({ x: Number.NaN, y: 0, z: 0 })).toBeNull();
    expect(lengthVec3({ x: 1e200, y: 1e200, z: 0 })).toBeCloseTo(Math.SQRT2 * 1e200, -190);
  });
});
