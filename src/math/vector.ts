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
