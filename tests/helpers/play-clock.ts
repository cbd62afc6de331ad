/**
 * Playing a chapter's animation in a DOM test without waiting for it. The runtime's player keeps a wall clock
 * (performance.now, and requestAnimationFrame's time), so where an animation is depends only on the time passed:
 * with that clock faked, time passes at once with the page in the background (no frame drawn on the way, as in a
 * hidden tab), and the page shown again draws one frame at the new time — the frame a browser would draw then.
 * (A faked frame every 16 ms would redraw a whole chapter hundreds of times for a few seconds of Play.)
 */
import { vi } from 'vitest';

/** The clocks the runtime's frames and player read, faked. */
export function fakePlayClock(): void {
  vi.useFakeTimers({
    toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance', 'setTimeout', 'clearTimeout', 'Date'],
  });
}

/** Draws the frames due in the next `ms` (one frame at least: a change is drawn in the next frame). */
export async function frames(ms = 20): Promise<void> {
  await vi.advanceTimersByTimeAsync(ms);
}

/** Lets `ms` pass with the page hidden (nothing drawn, the clock running), then shows it again and draws a frame. */
export async function passInBackground(ms: number): Promise<void> {
  let hidden = true;
  Object.defineProperty(document, 'hidden', { configurable: true, get: () => hidden });
  document.dispatchEvent(new Event('visibilitychange'));
  await vi.advanceTimersByTimeAsync(ms);
  hidden = false;
  document.dispatchEvent(new Event('visibilitychange'));
  Reflect.deleteProperty(document, 'hidden');
  await frames();
}

/** Counts requestAnimationFrame calls over `ms` of the faked clock, as e2e's countAnimationFrames does in a page. */
export async function countAnimationFrames(ms: number): Promise<number> {
  const spy = vi.spyOn(globalThis, 'requestAnimationFrame');
  await vi.advanceTimersByTimeAsync(ms);
  const count = spy.mock.calls.length;
  spy.mockRestore();
  return count;
}

/** Draws frames until `work` (a mounted chapter's `type` or `click`, which wait for a frame) is done. */
export async function whileDrawing<T>(work: Promise<T>): Promise<T> {
  let done = false;
  const settled = work.finally(() => (done = true));
  while (!done) await frames();
  return settled;
}
