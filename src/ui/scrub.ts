/**
 * A figure scrubbed anywhere on it (the slerp circle, the warm-up figure), which sets `touch-action: pan-y`.
 * A mouse or pen scrubs from the press. A finger scrubs once it has moved more sideways than up or down, or where
 * it lifts after a tap: a swipe that starts on the figure scrolls the page and moves nothing (the browser sends a
 * move or two before it cancels the pointer for the scroll, so waiting for the cancel is not enough).
 */

/** How far a finger moves (px) before its direction tells a scrub from a scroll. */
const TOUCH_SLOP = 6;

/** Calls `scrub` with each pointer event that moves the figure's value; returns a function that stops listening. */
export function scrubbable(target: Element, scrub: (event: PointerEvent) => void): () => void {
  let pointer: number | null = null;
  // A finger down, not yet known to be a scrub rather than a scroll, and where it went down.
  let undecided = false;
  let downAt = { x: 0, y: 0 };
  const release = () => {
    pointer = null;
    undecided = false;
  };
  const start = (event: PointerEvent) => {
    undecided = false;
    target.setPointerCapture?.(event.pointerId);
    scrub(event);
  };
  const onDown = (event: PointerEvent) => {
    if (event.button > 0 || pointer !== null) return;
    pointer = event.pointerId;
    if (event.pointerType === 'touch') {
      undecided = true;
      downAt = { x: event.clientX, y: event.clientY };
      return;
    }
    event.preventDefault();
    start(event);
  };
  const onMove = (event: PointerEvent) => {
    if (event.pointerId !== pointer) return;
    if (!undecided) return scrub(event);
    const dx = Math.abs(event.clientX - downAt.x);
    const dy = Math.abs(event.clientY - downAt.y);
    if (Math.max(dx, dy) < TOUCH_SLOP) return;
    if (dx >= dy) start(event);
    else release();
  };
  const onUp = (event: PointerEvent) => {
    if (event.pointerId !== pointer) return;
    if (undecided) scrub(event);
    release();
  };
  const onCancel = (event: PointerEvent) => {
    if (event.pointerId === pointer) release();
  };
  const listeners = [
    ['pointerdown', onDown],
    ['pointermove', onMove],
    ['pointerup', onUp],
    ['pointercancel', onCancel],
  ] as const;
  for (const [type, listener] of listeners) target.addEventListener(type, listener as EventListener);
  return () => {
    for (const [type, listener] of listeners) target.removeEventListener(type, listener as EventListener);
  };
}
