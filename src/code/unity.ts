/**
 * The handedness conversion between this app (right-handed, as three.js and
 * the lecture) and Unity (left-handed). Unity's coordinates are ours with z
 * mirrored, S = diag(1, 1, −1): a point p is S·p there, and a rotation R is
 * S·R·S. As a quaternion that is (x, y, z, w) → (−x, −y, z, w) (conjugation
 * by k, which keeps products: S R₁R₂ S = (S R₁ S)(S R₂ S)); as a turn about
 * an axis, the mirrored axis and the opposite angle, so a turn about x or y
 * changes sign and one about z keeps it. Every map here is its own inverse:
 * the same call reads Unity's numbers back.
 */
import type { Axis } from '../math/euler';
import { mapMatrix, type Mat3, type Mat4 } from '../math/matrix';
import type { Quat, Vec3 } from '../math/quaternion';

/** A point or direction in Unity's coordinates: (x, y, z) → (x, y, −z). */
export function unityVector(v: Vec3): Vec3 {
  return { x: v.x, y: v.y, z: -v.z };
}

/** The same rotation as a Unity quaternion: (x, y, z, w) → (−x, −y, z, w). */
export function unityQuat(q: Quat): Quat {
  return { x: -q.x, y: -q.y, z: q.z, w: q.w };
}

/** A turn of `degrees` about the principal axis `axis`, as Unity turns it: the opposite way about x and y. */
export function unityAngle(axis: Axis, degrees: number): number {
  return axis === 'z' ? degrees : -degrees;
}

/** S·M·S for a row-major matrix of size n (3 or 4): entry (i, j) changes sign when exactly one of i, j is 2 (z). */
function mirrored<M extends Mat3 | Mat4>(m: M, n: 3 | 4): M {
  const sign = (i: number) => (i === 2 ? -1 : 1);
  return mapMatrix(m, (value, index) => value * sign(Math.floor(index / n)) * sign(index % n));
}

/** A rotation matrix (Mat3, row-major) as Unity's. */
export function unityMatrix3(m: Mat3): Mat3 {
  return mirrored(m, 3);
}

/** A 4×4 matrix (Mat4, row-major) as Unity's. */
export function unityMatrix4(m: Mat4): Mat4 {
  return mirrored(m, 4);
}
