/**
 * Play: t runs to 1 by the chapter's player, at the pace of t from 0 to 1 in
 * PLAY_SECONDS, and every teapot and spout tip moves along its path. With
 * reduced motion the same button steps t by REDUCED_STEP a press instead.
 */
import { roundShown } from '../../ui/format';
import type { EulerInterpolationKit } from './model';

/** Seconds that Play takes from t = 0 to t = 1 (less from a t already on the way). */
export const PLAY_SECONDS = 4;
/** With reduced motion, Play steps t by this much instead of animating. */
export const REDUCED_STEP = 0.1;

/** Runs t from where it is (from 0 when it is at 1 already) to 1, keeping the 4 decimals the URL writes. */
export function playT(kit: EulerInterpolationKit): void {
  const from = kit.state.t >= 1 ? 0 : kit.state.t;
  kit.player.play('t', (1 - from) * PLAY_SECONDS, (p) => kit.update({ t: roundShown(from + (1 - from) * p) }), {
    // Paused part way: t stays where it is, and the redraw shows Play again.
    onStop: () => kit.update({}),
  });
}

/** What the Play button does: pause what plays, else play (or one step of t, back to 0 after 1, with reduced motion). */
export function pressPlay(kit: EulerInterpolationKit): void {
  const { t } = kit.state;
  if (kit.player.playing) kit.player.stop();
  else if (kit.reducedMotion) kit.input({ t: t >= 1 ? 0 : roundShown(Math.min(1, t + REDUCED_STEP)) });
  else playT(kit);
}
