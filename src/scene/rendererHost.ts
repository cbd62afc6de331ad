/**
 * A renderer owned by a host (the shell's full page; the coming lecture tour), lent to the viewport of the chapter
 * it shows. Chapters mounted one after another in it — a language switched, presenter mode, the next slide — draw
 * with one WebGL context, and the shader programs of the chapter that left are kept until the next one has drawn,
 * so that its materials that match find them compiled.
 *
 * A viewport asks `rendererHostFor(its element)` when it is first on screen: the nearest ancestor given a host by
 * `provideRendererHost`. Without one (an embed, a test page) it makes and frees a renderer of its own.
 */
import type { Scene, WebGLRenderer } from 'three';
import { createRenderer, disposeTree } from './renderer';

export interface Lent {
  readonly renderer: WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
}

export interface RendererHost {
  /** The renderer and its canvas for one viewport at a time (null: lent already, or WebGL is missing). */
  borrow(): Lent | null;
  /**
   * Given back by the viewport that borrowed it, with its scenes: their GPU resources are freed only after the
   * renderer next draws for another viewport (or at `release`), so that shared programs are not compiled again.
   */
  giveBack(scenes: readonly Scene[]): void;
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

export function createRendererHost(): RendererHost {
  let lent: (Lent & { out: boolean }) | null = null;
  /** Scenes given back, freed once the renderer has drawn something newer. */
  let retired: Scene[] = [];

  const freeRetired = () => {
    for (const scene of retired) disposeTree(scene);
    retired = [];
  };

  return {
    borrow() {
      if (lent?.out) return null;
      if (!lent || lent.renderer.getContext().isContextLost()) {
        const canvas = document.createElement('canvas');
        const renderer = createRenderer(canvas);
        if (!renderer) return null;
        lent = { renderer, canvas, out: false };
      }
      lent.out = true;
      return lent;
    },
    giveBack(scenes) {
      if (!lent) return;
      lent.out = false;
      lent.canvas.remove();
      retired.push(...scenes);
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
}
