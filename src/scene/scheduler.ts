/**
 * Render on demand: a frame is requested only when something changed (input,
 * a running animation, the camera moving), and never while the view is
 * paused (page hidden, or scrolled out of view). Kept free of three.js and of
 * the DOM so that its logic is unit-tested in Node.
 */
export interface FrameSource {
  request(callback: (time: number) => void): number;
  cancel(handle: number): void;
}

/** Draws one frame; returns true while an animation wants another frame. */
export type DrawFrame = (time: number) => boolean;

export class RenderScheduler {
  private pending: number | null = null;
  private dirty = false;
  private active = true;
  private stopped = false;

  constructor(
    private readonly draw: DrawFrame,
    private readonly frames: FrameSource,
  ) {}

  /** Something changed: draw once, on the next frame, if the view is active. */
  request(): void {
    if (this.stopped) return;
    this.dirty = true;
    if (this.active && this.pending === null) this.pending = this.frames.request(this.frame);
  }

  /** Pause or resume. A change that arrived while paused is drawn on resume. */
  setActive(active: boolean): void {
    if (this.stopped || active === this.active) return;
    this.active = active;
    if (!active && this.pending !== null) {
      this.frames.cancel(this.pending);
      this.pending = null;
    } else if (active && this.dirty) {
      this.pending = this.frames.request(this.frame);
    }
  }

  get isActive(): boolean {
    return this.active;
  }

  get hasPendingFrame(): boolean {
    return this.pending !== null;
  }

  /** Stops for good: no frame is requested after this. */
  stop(): void {
    this.stopped = true;
    if (this.pending !== null) this.frames.cancel(this.pending);
    this.pending = null;
  }

  private readonly frame = (time: number): void => {
    this.pending = null;
    if (!this.active || this.stopped) return;
    this.dirty = false;
    if (this.draw(time)) this.request();
  };
}
