/**
 * Where the gimbal chapter's two cameras start. A ring seen edge-on is a
 * line that seems to vanish, so the rig's camera is chosen against the
 * ring planes of the lecture's poses: β driven from 45° to 90° at α = 30°,
 * γ = 20° (order XYZ), then in lock every pose the "Turn α / Turn γ" buttons
 * reach from there, 30° at a time. In lock the outer and middle rings share
 * the plane with normal (0, −sin α, cos α) and the inner ring's normal is
 * (0, cos(α + γ), sin(α + γ)); seen from above the yz plane at 20°, the first
 * is edge-on at about α = 70° and the second at α + γ = 160°, about 10° from any pose
 * on those 30° steps. The tests check every ring stays at least that far from
 * edge-on. The quaternion view looks from the same side, so that its teapot
 * and the rig's are seen alike.
 */

/** The rig view's camera (scene units; the rig is about 4 across). */
export const RIG_CAMERA = [2.1, 2.28, 6.27] as const;
/** The quaternion view's camera: the rig's direction, a little nearer (its teapot and axes are smaller than the rig). */
export const QUAT_CAMERA = [1.91, 2.08, 5.71] as const;
