/** Shared generators and comparisons for the math tests. */
import fc from 'fast-check';
import * as THREE from 'three';
import { expect } from 'vitest';
import { mat4FromArray, type Mat3, type Mat4 } from '../../src/math/matrix';
import type { Quat, Vec3 } from '../../src/math/quaternion';

/** Radians per degree. */
export const DEG = Math.PI / 180;

/** Any finite angle a user could reasonably type, in radians. */
export const angle = (max = 2 * Math.PI) => fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true });

/** A vector with components in [−r, r]. */
export const vec3 = (r = 10): fc.Arbitrary<Vec3> =>
  fc
    .tuple(
      fc.double({ min: -r, max: r, noNaN: true }),
      fc.double({ min: -r, max: r, noNaN: true }),
      fc.double({ min: -r, max: r, noNaN: true }),
    )
    .map(([x, y, z]) => ({ x, y, z }));

/** A direction: a vector of length ≥ 0.1 (so normalizing it is well conditioned). */
export const axis = (): fc.Arbitrary<Vec3> => vec3(1).filter((v) => Math.hypot(v.x, v.y, v.z) > 0.1);

/** Any quaternion with components in [−r, r] and norm ≥ 0.1. */
export const anyQuat = (r = 2): fc.Arbitrary<Quat> =>
  fc
    .tuple(
      ...([0, 1, 2, 3].map(() => fc.double({ min: -r, max: r, noNaN: true })) as [
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
        fc.Arbitrary<number>,
      ]),
    )
    .map(([x, y, z, w]) => ({ x, y, z, w }))
    .filter((q) => Math.hypot(q.x, q.y, q.z, q.w) > 0.1);

/** A unit quaternion, uniform enough over S³ for property tests. */
export const unitQuat = (): fc.Arbitrary<Quat> =>
  anyQuat(1).map((q) => {
    const n = Math.hypot(q.x, q.y, q.z, q.w);
    return { x: q.x / n, y: q.y / n, z: q.z / n, w: q.w / n };
  });

/** Seeded uniform random numbers, for the loops over hundreds of inputs against three.js. */
export function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    // mulberry32
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A uniformly random unit quaternion (Shoemake's method) from a seeded generator. */
export function randomUnitQuat(r: () => number): Quat {
  const u1 = r(),
    u2 = 2 * Math.PI * r(),
    u3 = 2 * Math.PI * r();
  const a = Math.sqrt(1 - u1),
    b = Math.sqrt(u1);
  return { x: a * Math.sin(u2), y: a * Math.cos(u2), z: b * Math.sin(u3), w: b * Math.cos(u3) };
}

/** Largest componentwise difference of two quaternions. */
export function quatDiff(a: Quat, b: Quat): number {
  return Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z), Math.abs(a.w - b.w));
}

/** Largest componentwise difference, taking q and −q as the same rotation. */
export function rotationDiff(a: Quat, b: Quat): number {
  return Math.min(quatDiff(a, b), quatDiff(a, { x: -b.x, y: -b.y, z: -b.z, w: -b.w }));
}

export function expectQuatClose(a: Quat, b: Quat, tol = 1e-12): void {
  expect(quatDiff(a, b), `${JSON.stringify(a)} vs ${JSON.stringify(b)}`).toBeLessThanOrEqual(tol);
}

/** Same rotation: a = ±b componentwise. */
export function expectSameRotation(a: Quat, b: Quat, tol = 1e-12): void {
  expect(rotationDiff(a, b), `${JSON.stringify(a)} vs ±${JSON.stringify(b)}`).toBeLessThanOrEqual(tol);
}

export function expectVecClose(a: Vec3, b: Vec3, tol = 1e-12): void {
  const d = Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y), Math.abs(a.z - b.z));
  expect(d, `${JSON.stringify(a)} vs ${JSON.stringify(b)}`).toBeLessThanOrEqual(tol);
}

export function matDiff(a: readonly number[], b: readonly number[]): number {
  expect(a.length).toBe(b.length);
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i]! - b[i]!));
  return d;
}

export function expectMatClose(a: readonly number[], b: readonly number[], tol = 1e-12): void {
  expect(matDiff(a, b), `${JSON.stringify(a)} vs ${JSON.stringify(b)}`).toBeLessThanOrEqual(tol);
}

/** three.js Matrix4 → our row-major Mat4 (three.js stores columns). */
export function fromThreeMatrix4(m: THREE.Matrix4): Mat4 {
  const e = m.elements;
  const out: number[] = [];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) out.push(e[4 * j + i]!);
  return mat4FromArray(out);
}

/** Our row-major Mat3 → three.js Matrix4 with it as the rotation block (Matrix4.set takes rows). */
export function toThreeMatrix4(m: Mat3): THREE.Matrix4 {
  return new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
}

export const toThree = (q: Quat) => new THREE.Quaternion(q.x, q.y, q.z, q.w);
export const fromThree = (q: THREE.Quaternion): Quat => ({ x: q.x, y: q.y, z: q.z, w: q.w });

/** The upper-left 3×3 of a Mat4. */
export function upper3(m: Mat4): Mat3 {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}
