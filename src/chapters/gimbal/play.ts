/**
 * The gimbal chapter's animations, each played by the chapter's player (at
 * once with reduced motion; any change the student makes stops it where it
 * is): driving the middle ring into lock, turning one outer ring, and the
 * quaternion's slerp through the pose.
 */
import { factorAxes } from '../../math/euler';
import { roundShown } from '../../ui/format';
import { TURN_DEGREES, round2, wrapDegrees, type GimbalKit } from './model';

/** How fast "Drive into lock" turns the middle ring (degrees per second). */
const DRIVE_SPEED = 50;
/** Seconds the "Turn α / Turn γ" buttons take for their turn. */
const TURN_SECONDS = 0.9;
/** Seconds the slerp takes from t = 0 to 1. */
const SLERP_SECONDS = 4;
/** With reduced motion, one press of the slerp's Play moves t by a tenth and holds, as a played t does elsewhere. */
const REDUCED_STEP_SECONDS = SLERP_SECONDS / 10;

/** Eases in and out: 0 → 0, 1 → 1. */
const ease = (p: number) => 0.5 - 0.5 * Math.cos(Math.PI * p);

/** Animates the middle angle to +90°, with the Euler angles driving. */
export function driveIntoLock(kit: GimbalKit): void {
  const middle = factorAxes(kit.state.order)[1];
  const from = kit.state[middle];
  kit.input({ drive: 'euler' });
  kit.player.play('drive', Math.abs(90 - from) / DRIVE_SPEED, (p) =>
    kit.update({ [middle]: p >= 1 ? 90 : round2(from + (90 - from) * ease(p)) }),
  );
}

/** Turns the outer (left) or inner (right) ring; in lock both give the same motion of the teapot. */
export function turnRing(kit: GimbalKit, which: 'left' | 'right'): void {
  const [left, , right] = kit.model.axes;
  const axis = which === 'left' ? left : right;
  // +30° for the outer ring; for the inner ring the sign that gives the same motion in lock (− where the difference survives).
  const delta = which === 'left' ? TURN_DEGREES : kit.model.innerTurn;
  const from = kit.state[axis];
  kit.input({ drive: 'euler' });
  kit.player.play('turn', TURN_SECONDS, (p) => kit.update({ [axis]: round2(wrapDegrees(from + delta * ease(p))) }));
}

/** Plays the slerp from t (from 0 when it is at the end) to 1, with the quaternion driving. */
export function playSlerp(kit: GimbalKit): void {
  const from = kit.state.t >= 1 ? 0 : kit.state.t;
  kit.input({ drive: 'quat', t: from });
  kit.player.play(
    'slerp',
    SLERP_SECONDS * (1 - from),
    (p) => kit.update({ t: p >= 1 ? 1 : roundShown(from + (1 - from) * p, 4) }),
    { reducedStep: REDUCED_STEP_SECONDS },
  );
}

/** What play=1 does: the slerp when the quaternion drives, else the drive into lock (unless it is there already). */
export function autoplay(kit: GimbalKit): void {
  if (kit.state.drive === 'quat') playSlerp(kit);
  else if (kit.model.status.state !== 'locked') driveIntoLock(kit);
}
