/**
 * The rotation chapter's animations, played by the chapter's player (at once
 * with reduced motion; anything the student changes stops them where they
 * are): p turning from 0° to θ along its circle, and two full turns from 0° to
 * 720°, in which q goes round its circle only once — through −1 at 360°,
 * where the teapot is back at the start.
 */
import { roundShown } from '../../ui/format';
import type { RotationKit } from './model';

/** Degrees per second: a quarter turn takes about 0.9 s. */
const SPEED = 100;
const MIN_SECONDS = 0.6;

/** Animates θ from `from` to `to`, the URL following (angles with their 2 decimals). */
function turn(kit: RotationKit, name: string, from: number, to: number): void {
  kit.input({ angle: from });
  const seconds = Math.max(MIN_SECONDS, Math.abs(to - from) / SPEED);
  kit.player.play(name, seconds, (p) => kit.update({ angle: p >= 1 ? to : roundShown(from + (to - from) * p, 2) }));
}

/** p from where it starts to p′: θ from 0 to its value (a full turn when θ is 0). */
export function playSweep(kit: RotationKit): void {
  const target = kit.state.angle === 0 ? 360 : kit.state.angle;
  turn(kit, 'sweep', 0, target);
}

/** Two full turns: the teapot comes back twice, q once. */
export function playTwoTurns(kit: RotationKit): void {
  turn(kit, 'twice', 0, 720);
}
