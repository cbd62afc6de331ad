/**
 * Runs `task` at most once per `intervalMs`, always with the latest data, and
 * once more after the last call (trailing), so the URL ends up exact without
 * rewriting history on every slider tick.
 */
export interface Throttled {
  schedule(): void;
  /** Runs a pending task now. */
  flush(): void;
  cancel(): void;
}

export interface Clock {
  now(): number;
  setTimeout(fn: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

const realClock: Clock = {
  now: () => performance.now(),
  setTimeout: (fn, ms) => setTimeout(fn, ms),
  clearTimeout: (handle) => clearTimeout(handle as ReturnType<typeof setTimeout>),
};

export function throttle(task: () => void, intervalMs: number, clock: Clock = realClock): Throttled {
  let lastRun = -Infinity;
  let timer: unknown = null;
  const run = () => {
    timer = null;
    lastRun = clock.now();
    task();
  };
  return {
    schedule() {
      if (timer !== null) return;
      const wait = lastRun + intervalMs - clock.now();
      if (wait <= 0) run();
      else timer = clock.setTimeout(run, wait);
    },
    flush() {
      if (timer === null) return;
      clock.clearTimeout(timer);
      run();
    },
    cancel() {
      if (timer !== null) clock.clearTimeout(timer);
      timer = null;
    },
  };
}
