/**
 * The construction: the triangle (0, 1, q) carried onto (0, p, pq) by the
 * chapter's player, t from where it is (from 0 when it rests at 1) to 1. With
 * reduced motion the same button moves it a quarter of the way per press
 * instead: no animation at all, so not the player.
 */
import { roundShown } from '../../ui/format';
import type { ComplexKit } from './model';

/** Seconds from t = 0 to t = 1. */
export const PLAY_SECONDS = 3;
/** With reduced motion, a press moves t by this much. */
export const REDUCED_STEP = 0.25;

/** Eases in and out: 0 → 0, 1 → 1. */
const ease = (p: number) => 0.5 - 0.5 * Math.cos(Math.PI * p);

/** Plays t to 1; t keeps the 4 decimals the URL writes. */
export function playConstruction(kit: ComplexKit): void {
  const from = kit.state.t >= 1 ? 0 : kit.state.t;
  kit.player.play(
    'construct',
    (1 - from) * PLAY_SECONDS,
    (p) => kit.update({ t: p >= 1 ? 1 : roundShown(from + (1 - from) * ease(p)) }),
    {
      // Stopped part way: the triangle stays where it is; the redraw shows Play again.
      onStop: () => kit.update({}),
    },
  );
}

/** What the button does: stop what plays, else play (or step a quarter, with reduced motion). */
export function pressPlay(kit: ComplexKit): void {
  const { t } = kit.state;
  if (kit.player.playing) kit.player.stop();
  else if (kit.reducedMotion) kit.input({ t: t >= 1 ? 0 : Math.min(1, roundShown(t + REDUCED_STEP)) });
  else playConstruction(kit);
}
