/** A view's touches: what a handle inside it keeps from the page's scrolling. */
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** Adds a listener that the viewport removes again on dispose. */
export type Listen = <K extends keyof HTMLElementEventMap>(
  target: HTMLElement,
  type: K,
  listener: (event: HTMLElementEventMap[K]) => void,
  options?: AddEventListenerOptions,
) => void;

/**
 * A handle in a view that takes a touch (an arrow's tip, a gizmo's ring) prevents its pointerdown's default or
 * switches the orbit off, as tipDrag and rotateGizmo do. A pointerdown cannot keep the browser from scrolling
 * (touch-action is decided before it), but the touchstart that follows it can: it is cancelled then, so that the
 * handle is dragged in every direction while the rest of the view still scrolls the page.
 */
export function holdTouchesTakenByHandles(region: HTMLElement, controls: OrbitControls | null, listen: Listen): void {
  let down: { event: PointerEvent; orbiting: boolean } | null = null;
  // Capture, registered first: this runs before any handle's listener on the region and before OrbitControls'.
  listen(
    region,
    'pointerdown',
    (event) => {
      down = event.pointerType === 'touch' ? { event, orbiting: controls?.enabled ?? false } : null;
    },
    { capture: true },
  );
  listen(
    region,
    'touchstart',
    (event) => {
      const taken = down && (down.event.defaultPrevented || (down.orbiting && controls?.enabled === false));
      down = null;
      if (taken && event.cancelable) event.preventDefault();
    },
    { passive: false },
  );
}
