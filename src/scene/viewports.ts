/**
 * The live viewports, found from the page as `camerasIn` finds their cameras: the DOM tests read a chapter's scenes
 * through it (tests/dom/reads.test.ts compares them with a full redraw). Nothing in the app needs more than its own.
 */
import type { Viewport } from './viewport';

const byElement = new WeakMap<Element, Viewport>();

/** Makes `viewport` findable under its element's ancestors; returns it. */
export function registerViewport(viewport: Viewport): Viewport {
  byElement.set(viewport.element, viewport);
  return viewport;
}

/** The viewports under `root` that are live, in document order. */
export function viewportsIn(root: ParentNode): Viewport[] {
  return [...root.querySelectorAll('.viewport')].flatMap((element) => {
    const viewport = byElement.get(element);
    return viewport ? [viewport] : [];
  });
}
