/**
 * The step-through: the three rotations shown one at a time, each animated
 * about its axis by the chapter's player (at once with reduced motion).
 */
import type { EulerKit } from './model';

/** Seconds one of the three rotations takes when stepping. */
const STEP_SECONDS = 0.9;

/** The slide's Rz(−45°) Ry(60°) Rx(45°): order xyz with x = 45°, y = 60°, z = −45°. */
export const LECTURE_EXAMPLE = { order: 'xyz', x: 45, y: 60, z: -45 } as const;

/** Shows the pose after `step` rotations (kept within 0 to 3), leaving faint copies on the way. */
export function goToStep(kit: EulerKit, step: number): void {
  kit.input({ step: Math.min(3, Math.max(0, step)), trail: true });
}

/** Animates the rotations from `from` to `to` (whole steps), one about its axis at a time. */
export function playSteps(kit: EulerKit, from: number, to = 3): void {
  kit.input({ step: from, trail: true });
  kit.player.play(
    'steps',
    (to - from) * STEP_SECONDS,
    (p) => {
      const progress = from + (to - from) * p;
      // At the end the pose is the step's again (progress null).
      kit.update({ progress: p >= 1 ? null : progress, step: Math.floor(progress + 1e-9) });
    },
    // Stopped part way (the student moved something): the pose is the last whole step's. With reduced motion a
    // press shows the next rotation done.
    { onStop: () => kit.update({ progress: null }), reducedStep: STEP_SECONDS },
  );
}
