/**
 * 3D vectors and angle units, shared by every part of `src/math`. A vector is a
 * plain immutable `{ x, y, z }`; it is also the imaginary part q_v of a
 * quaternion (lecture: q = (q_v, q_w)).
 *
 * @module
 */

/** A 3D vector; also the imaginary part q_v of a quaternion. */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/**
 * Degrees to radians: `degToRad(180)` is π. The URL and the UI speak degrees;
 * every function in `src/math` takes radians.
 */
export function degToRad(degrees: number): number {
  return (degrees * Math.PI) / 180;
}

/** Radians to degrees: `radToDeg(Math.PI)` is 180. */
export function radToDeg(radians: number): number {
  return (radians * 180) / Math.PI;
}

/** a + b. */
export function addVec3(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x + b.x, y: a.y + b.y, z: a.z + b.z };
}

/** a − b. */
export function subVec3(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x - b.x, y: a.y - b.y, z: a.z - b.z };
}

/** s·v. */
export function scaleVec3(v: Vec3, s: number): Vec3 {
  return { x: v.x * s, y: v.y * s, z: v.z * s };
}

/** The dot product a·b. */
export function dotVec3(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/** The cross product a × b (right-handed: x × y = z), the vector part of the lecture's product of pure quaternions. */
export function crossVec3(a: Vec3, b: Vec3): Vec3 {
  return { x: a.y * b.z - a.z * b.y, y: a.z * b.x - a.x * b.z, z: a.x * b.y - a.y * b.x };
}

/** |v|, the length (computed with hypot, so that it neither overflows nor underflows). */
export function lengthVec3(v: Vec3): number {
  return Math.hypot(v.x, v.y, v.z);
}

/** v / |v|; null for the zero vector (or a non-finite one), which has no direction. */
export function normalizeVec3(v: Vec3): Vec3 | null {
  const length = lengthVec3(v);
  return length > 0 && Number.isFinite(length) ? scaleVec3(v, 1 / length) : null;
}
