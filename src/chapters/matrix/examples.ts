/** The chapter's examples: the lecture's rotation, and the half turn about (1, 2, 2) and a turn just short of it. */
import { anglesToRadians, eulerToQuat } from '../../math/euler';
import { normalize, quat, type Quat } from '../../math/quaternion';

/** The lecture's Euler example Rz(−45°) Ry(60°) Rx(45°) (order xyz), in degrees. */
export const LECTURE_EULER = { x: 45, y: 60, z: -45 } as const;

/** The axis of the two half-turn examples: (1, 2, 2), length 3, so u = (1/3, 2/3, 2/3). */
export const HALF_TURN_AXIS = { x: 1, y: 2, z: 2 } as const;
/**
 * The angle of the "near 180°" example. Its true 4q_w² ≈ 1.2·10⁻⁷ is below
 * the rounding of its matrix written with 6 decimals, so from that matrix the
 * lecture's method gives nonsense while the robust method is right.
 */
export const NEAR_HALF_TURN_DEGREES = 179.98;

/** Exactly 180° about (1, 2, 2): q_w = 0, so the lecture's method divides 0 by 0. */
export function halfTurnQuat(): Quat {
  return normalize(quat(HALF_TURN_AXIS.x, HALF_TURN_AXIS.y, HALF_TURN_AXIS.z, 0));
}

/** The lecture's Euler example as a quaternion: the default, so the chapter opens on a familiar rotation. */
export const LECTURE_Q: Quat = eulerToQuat(anglesToRadians(LECTURE_EULER), 'xyz');
