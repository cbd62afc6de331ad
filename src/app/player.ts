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
  /**
   * With reduced motion, how many seconds of the animation one press shows: it moves that far and holds (the next
   * press goes on from there). Absent, reduced motion shows the end at once (a transition, not a lesson).
   */
  readonly reducedStep?: number;
}

/** The speeds a student may play at (the kit's ½×, 1×, 2×). */
export const PLAY_SPEEDS = [0.5, 1, 2] as const;
export type PlaySpeed = (typeof PLAY_SPEEDS)[number];

/** How much of an animation one frame step shows, in seconds at 1×. */
export const FRAME_SECONDS = 1 / 30;

export interface Player {
  /**
   * Plays `step` from p = 0 to p = 1 over `seconds`, stopping whatever was
   * playing. With reduced motion, or when `seconds` ≤ 0, it calls step(1) at
   * once (or moves `reducedStep` and holds). `name` says what is playing (e.g. "steps"), for the chapter's buttons.
   */
  play(name: string, seconds: number, step: PlayStep, options?: PlayOptions): void;
  /** Stops where it is (the chapter's state stays as the last step left it). */
  stop(): void;
  /** What is playing, or null (also while an animation is held on a frame). */
  readonly playing: string | null;
}

interface Running {
  readonly name: string;
  /** When p = 0 would have been, at the speed now (ms). */
  start: number;
  readonly duration: number;
  readonly step: PlayStep;
  readonly onStop?: () => void;
  /** Held on a frame at this progress (a frame step, or reduced motion), or null while it plays. */
  held: number | null;
}

export interface PlayerHost {
  /** Milliseconds, the clock `tick` is given (performance.now and requestAnimationFrame's time). */
  now(): number;
  /** Asks for frames: `tick` is called on each until it returns false. */
  wake(): void;
  readonly reducedMotion: boolean;
  /** Told whenever what plays changes (a name, or null once stopped, held or at the end): the runtime keeps it in the state. */
  changed?(playing: string | null): void;
}

export class ChapterPlayer implements Player {
  private running: Running | null = null;
  private told: string | null = null;
  private speedNow: PlaySpeed = 1;
  /** The next play starts held at its first frame (a frame step with nothing playing). */
  private startHeld = false;

  constructor(private readonly host: PlayerHost) {}

  get playing(): string | null {
    return this.running && this.running.held === null ? this.running.name : null;
  }

  /** Whether an animation is held on a frame (Play goes on from it). */
  get held(): boolean {
    return this.running?.held != null;
  }

  /** Plays at `speed` from now on; an animation under way goes on from where it is. */
  setSpeed(speed: PlaySpeed): void {
    const running = this.running;
    if (running && running.held === null) {
      const now = this.host.now();
      const progress = this.progressAt(running, now);
      running.start = now - (progress * running.duration) / speed;
    }
    this.speedNow = speed;
  }

  play(name: string, seconds: number, step: PlayStep, options: PlayOptions = {}): void {
    this.stop();
    const startHeld = this.startHeld;
    this.startHeld = false;
    const reducedStep = this.host.reducedMotion ? options.reducedStep : undefined;
    if (!(seconds > 0) || (this.host.reducedMotion && !startHeld && reducedStep === undefined)) {
      step(1);
      return;
    }
    const held = startHeld || reducedStep !== undefined;
    const now = this.host.now();
    this.running = { name, start: now, duration: seconds * 1000, step, onStop: options.onStop, held: held ? 0 : null };
    this.tell();
    step(0);
    if (!held) this.host.wake();
    else if (!startHeld && reducedStep !== undefined) this.advance(reducedStep / this.speedNow);
  }

  /**
   * One frame on: the animation playing or held moves `seconds` of its own time on (at the speed), and holds. With
   * nothing playing, `start` is called to start the chapter's animation, which is then held at its first frame
   * moved on by one. Returns whether there was an animation to move.
   */
  frame(start?: () => void, seconds = FRAME_SECONDS): boolean {
    if (!this.running && start) {
      this.startHeld = true;
      start();
      this.startHeld = false;
    }
    if (!this.running) return false;
    this.advance(seconds);
    return true;
  }

  /** Goes on playing an animation held on a frame; false when none is held. */
  resume(): boolean {
    const running = this.running;
    if (!running || running.held === null || this.host.reducedMotion) return false;
    running.start = this.host.now() - (running.held * running.duration) / this.speedNow;
    running.held = null;
    this.tell();
    this.host.wake();
    return true;
  }

  stop(): void {
    const running = this.running;
    this.running = null;
    if (!running) return;
    this.tell();
    running.onStop?.();
  }

  /** Advances to `time` (ms); returns true while the animation wants more frames. */
  tick(time: number): boolean {
    const running = this.running;
    if (!running || running.held !== null) return false;
    const progress = this.progressAt(running, time);
    if (progress >= 1) {
      this.running = null;
      this.tell();
    }
    running.step(progress);
    return this.running === running;
  }

  private progressAt(running: Running, time: number): number {
    return Math.min(1, Math.max(0, ((time - running.start) * this.speedNow) / running.duration));
  }

  /** Moves the animation `seconds` (of its time at 1×, times the speed) on from where it is, and holds it there. */
  private advance(seconds: number): void {
    const running = this.running!;
    const from = running.held ?? this.progressAt(running, this.host.now());
    const progress = Math.min(1, from + (seconds * 1000 * this.speedNow) / running.duration);
    if (progress >= 1) this.running = null;
    else running.held = progress;
    this.tell();
    running.step(progress);
  }

  /** Tells the host what plays, when that changed. */
  private tell(): void {
    const playing = this.playing;
    if (playing === this.told) return;
    this.told = playing;
    this.host.changed?.(playing);
  }
}
