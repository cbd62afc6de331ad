/**
 * When the chapter's formulas are typeset. Typesetting is by far the costliest redraw (KaTeX builds the formula's
 * DOM, and the page is laid out again), so it is kept to the formulas a student can see:
 *
 * - A formula in sight is typeset at once; while an animation plays, at most every PLAYING_TYPESET_MS, all of them
 *   in the same frame (their numbers agree), since numbers that change sixty times a second cannot be read anyway.
 * - A formula out of sight (below the fold, in a hidden view, or not yet laid out at mount, which keeps typesetting
 *   off the first frame's path) is typeset when it comes near, or once the page is idle with nothing playing, so
 *   that the whole page is soon complete for find-in-page, printing and screen readers.
 * - When the animation stops or is held on a frame, the formulas in sight are typeset with their last TeX at once:
 *   the page ends on the final numbers. Printing typesets them all first.
 *
 * A formula held back carries `data-tex-pending` (tools that capture the whole page wait for none).
 */
import { addTexGate } from '../ui/texGates';

export const PLAYING_TYPESET_MS = 500;
/** How near the viewport a formula is typeset as if in sight (a scroll of this much finds it ready). */
const NEAR = '200px 0px';

export interface ChapterTexGate {
  /** Called at the start of each redraw: opens the gate for this frame while playing, or lets it all through. */
  frame(now: number): void;
  dispose(): void;
}

interface Idle {
  request(callback: () => void): number;
  cancel(handle: number): void;
}

/** requestIdleCallback where the browser has it (not every Safari does), else a short timeout. */
const idle: Idle =
  typeof requestIdleCallback === 'function'
    ? {
        request: (callback) => requestIdleCallback(callback, { timeout: 1000 }),
        cancel: (handle) => cancelIdleCallback(handle),
      }
    : { request: (callback) => window.setTimeout(callback, 50), cancel: (handle) => window.clearTimeout(handle) };

/** A gate over the formulas under `root`; `playing()` says whether an animation is playing (not held). */
export function createTexGate(root: Element, playing: () => boolean): ChapterTexGate {
  const held = new Map<Element, () => void>();
  /** What the observer said of each formula: true in sight (or near), false out of it; absent until it said. */
  const sight = new Map<Element, boolean>();
  let open = true;
  let openedAt = -Infinity;
  let idleHandle: number | null = null;

  const hold = (target: HTMLElement, run: () => void) => {
    held.set(target, run);
    target.dataset.texPending = '';
  };
  const typeset = (target: Element) => {
    const run = held.get(target);
    held.delete(target);
    delete (target as HTMLElement).dataset.texPending;
    run?.();
  };
  const typesetAll = () => {
    for (const target of [...held.keys()]) typeset(target);
  };
  const typesetInSight = () => {
    for (const target of [...held.keys()]) if (sight.get(target)) typeset(target);
  };
  const whenIdle = () => {
    if (idleHandle !== null || held.size === 0 || playing()) return;
    idleHandle = idle.request(() => {
      idleHandle = null;
      if (!playing()) typesetAll();
    });
  };
  const observer = new IntersectionObserver(
    (entries) => {
      for (const { target, isIntersecting } of entries) {
        sight.set(target, isIntersecting);
        if (isIntersecting) typeset(target);
      }
      whenIdle();
    },
    { rootMargin: NEAR },
  );

  const remove = addTexGate({
    root,
    admit(target, run) {
      if (!sight.has(target)) observer.observe(target);
      if (sight.get(target) === true && (open || !playing())) {
        held.delete(target);
        delete target.dataset.texPending;
        return true;
      }
      hold(target, run);
      whenIdle();
      return false;
    },
    drop(target) {
      held.delete(target);
      delete target.dataset.texPending;
    },
  });
  window.addEventListener('beforeprint', typesetAll);

  return {
    frame(now) {
      if (!playing()) {
        open = true;
        openedAt = -Infinity;
        typesetInSight();
        whenIdle();
        return;
      }
      open = now - openedAt >= PLAYING_TYPESET_MS;
      if (open) openedAt = now;
    },
    dispose() {
      remove();
      window.removeEventListener('beforeprint', typesetAll);
      observer.disconnect();
      if (idleHandle !== null) idle.cancel(idleHandle);
      held.clear();
    },
  };
}
