/**
 * The one player of a chapter's finite animations (stepping the Euler
 * rotations, playing t, driving a gimbal into lock). It keeps a wall clock, so
 * an animation whose view was scrolled away or hidden is exactly where it
 * should be when the view returns; the runtime only calls `tick` while the
 * view is visible. Kept free of the DOM so that its logic is unit-tested.
 */

/** Called with the progress p from 0 to 1 (linear in time; the chapter eases if it wants). */
export type PlayStep = (progress: number) => void;

export interface PlayOptions {
  /** Called when the animation is stopped before its end (a student's input, another play). */
  readonly onStop?: () => void;
}

export interface Player {
  /**
   * Plays `step` from p = 0 to p = 1 over `seconds`, stopping whatever was
   * playing. With reduced motion, or when `seconds` ≤ 0, it calls step(1) at
   * once. `name` says what is playing (e.g. "steps"), for the chapter's buttons.
   */
  play(name: string, seconds: number, step: PlayStep, options?: PlayOptions): void;
  /** Stops where it is (the chapter's state stays as the last step left it). */
  stop(): void;
  /** What is playing, or null. */
  readonly playing: string | null;
}

interface Running {
  readonly name: string;
  readonly start: number;
  readonly duration: number;
  readonly step: PlayStep;
  readonly onStop?: () => void;
}

export interface PlayerHost {
  /** Milliseconds, the clock `tick` is given (performance.now and requestAnimationFrame's time). */
  now(): number;
  /** Asks for frames: `tick` is called on each until it returns false. */
  wake(): void;
  readonly reducedMotion: boolean;
  /** Told whenever what plays changes (a name, or null once stopped or at the end): the runtime keeps it in the state. */
  changed?(playing: string | null): void;
}

export class ChapterPlayer implements Player {
  private running: Running | null = null;

  constructor(private readonly host: PlayerHost) {}

  get playing(): string | null {
    return this.running?.name ?? null;
  }

  play(name: string, seconds: number, step: PlayStep, options: PlayOptions = {}): void {
    this.stop();
    if (this.host.reducedMotion || !(seconds > 0)) {
      step(1);
      return;
    }
    this.running = { name, start: this.host.now(), duration: seconds * 1000, step, onStop: options.onStop };
    this.host.changed?.(name);
    step(0);
    this.host.wake();
  }

  stop(): void {
    const running = this.running;
    this.running = null;
    if (!running) return;
    this.host.changed?.(null);
    running.onStop?.();
  }

  /** Advances to `time` (ms); returns true while the animation wants more frames. */
  tick(time: number): boolean {
    const running = this.running;
    if (!running) return false;
    const progress = Math.min(1, Math.max(0, (time - running.start) / running.duration));
    if (progress >= 1) {
      this.running = null;
      this.host.changed?.(null);
    }
    running.step(progress);
    return this.running === running;
  }
}
