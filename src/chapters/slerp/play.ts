/**
 * Play: t runs to 1 by the chapter's player, at the pace of t from 0 to 1 in
 * PLAY_SECONDS. With reduced motion the same button steps t by 0.1 a press
 * instead: no animation at all, so not the player.
 */
import { roundShown } from '../../ui/format';
import type { SlerpKit } from './model';

/** Seconds that Play takes from t = 0 to t = 1 (less from a t already on the way). */
export const PLAY_SECONDS = 4;
/** With reduced motion, Play steps t by this much instead of animating. */
export const REDUCED_STEP = 0.1;

/** Runs t from where it is (from 0 when it is at 1 already) to 1. t keeps the 4 decimals the URL writes. */
export function playT(kit: SlerpKit): void {
  const from = kit.state.t >= 1 ? 0 : kit.state.t;
  kit.player.play('t', (1 - from) * PLAY_SECONDS, (p) => kit.update({ t: roundShown(from + (1 - from) * p) }), {
    // Paused or stopped part way: t stays where it is; the redraw shows Play again.
    onStop: () => kit.update({}),
  });
}

/** One step of t (reduced motion), back to 0 after 1. */
export function stepT(kit: SlerpKit): void {
  const { t } = kit.state;
  kit.input({ t: t >= 1 ? 0 : roundShown(Math.min(1, t + REDUCED_STEP)) });
}

/** What the Play button does: pause what plays, else play (or step, with reduced motion). */
export function pressPlay(kit: SlerpKit): void {
  if (kit.player.playing) kit.player.stop();
  else if (kit.reducedMotion) stepT(kit);
  else playT(kit);
}
