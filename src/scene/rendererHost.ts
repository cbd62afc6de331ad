/**
 * A renderer owned by a host (the shell's full page; the coming lecture tour), lent to the viewport of the chapter
 * it shows. Chapters mounted one after another in it — a language switched, presenter mode, the next slide — draw
 * with one WebGL context, and the shader programs of the chapter that left are kept until the next one has drawn,
 * so that its materials that match find them compiled.
 *
 * A viewport asks `rendererHostFor(its element)` when it is first on screen: the nearest ancestor given a host by
 * `provideRendererHost`. Without one (a test page) it makes and frees a renderer of its own. An embed's host (one of
 * many embeds in a deck) keeps the renderer only from one viewport to the next one made in its place (presenter
 * mode): a viewport scrolled away gives the context back for good, as its own renderer would.
 */
// Types only: the shell holds the host, and the table of contents must not load three.js (the viewport brings it).
import type { WebGLRenderer } from 'three';

export interface Lent {
  readonly renderer: WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
}

export interface RendererHost {
  /**
   * The renderer and its canvas for one viewport at a time, made by `make` the first time (null: lent already, or
   * WebGL is missing).
   */
  borrow(make: (canvas: HTMLCanvasElement) => WebGLRenderer | null): Lent | null;
  /**
   * Given back by the viewport that borrowed it, with how to free its scenes when it leaves for good: that is done
   * only after the renderer next draws for another viewport (or at `release`), so that the programs the next
   * chapter shares are not compiled again. Returns whether the renderer was freed with it (an embed's host, given it
   * back by a viewport scrolled away): the scenes it drew are then the viewport's to forget.
   */
  giveBack(free?: () => void): boolean;
  /**
   * Whether a viewport made under the host now takes the renderer at once, before it is first reported on screen:
   * always on the full page (it shows its chapter's view as it opens); in an embed, only in place of a viewport that
   * held it and left (presenter mode).
   */
  readonly takesAtOnce: boolean;
  /** Told by a borrower that it drew a frame: what was retired before it can go now. */
  drew(): void;
  /** Frees the context (the page shows no 3D view for now, e.g. the table of contents). */
  release(): void;
}

const hosts = new WeakMap<Element, RendererHost>();

/** Makes `element` the host of the renderer of every viewport inside it. */
export function provideRendererHost(element: Element, host: RendererHost): void {
  hosts.set(element, host);
}

/** The host of the nearest ancestor that has one, or null. */
export function rendererHostFor(element: Element): RendererHost | null {
  for (let at: Element | null = element; at; at = at.parentElement) {
    const host = hosts.get(at);
    if (host) return host;
  }
  return null;
}

export interface RendererHostOptions {
  /**
   * Kept while no viewport borrows it (the full page: one context for the page). False for an embed: kept only
   * from a viewport that left to the next one made in its place.
   */
  readonly keepWhileAway?: boolean;
}

export function createRendererHost({ keepWhileAway = true }: RendererHostOptions = {}): RendererHost {
  let lent: (Lent & { out: boolean }) | null = null;
  /** How to free the scenes given back, run once the renderer has drawn something newer. */
  const retired: (() => void)[] = [];

  const freeRetired = () => {
    for (const free of retired.splice(0)) free();
  };

  const host: RendererHost = {
    borrow(make) {
      if (lent?.out) return null;
      if (!lent || lent.renderer.getContext().isContextLost()) {
        const canvas = document.createElement('canvas');
        const renderer = make(canvas);
        if (!renderer) return null;
        lent = { renderer, canvas, out: false };
      }
      lent.out = true;
      return lent;
    },
    giveBack(free) {
      if (!lent) return false;
      lent.out = false;
      lent.canvas.remove();
      if (free) retired.push(free);
      else if (!keepWhileAway) {
        host.release();
        return true;
      }
      return false;
    },
    get takesAtOnce() {
      return keepWhileAway || (lent !== null && !lent.out && retired.length > 0);
    },
    drew() {
      if (retired.length > 0) freeRetired();
    },
    release() {
      freeRetired();
      if (!lent || lent.out) return;
      lent.renderer.dispose();
      if (!lent.renderer.getContext().isContextLost()) lent.renderer.forceContextLoss();
      lent = null;
    },
  };
  return host;
}
