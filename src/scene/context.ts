/**
 * The canvas a viewport draws on and the WebGL renderer behind it: one of its own, or one borrowed from the host
 * around the viewport (rendererHost.ts). Taking makes or borrows it; giving back frees an own renderer with its
 * context, or returns a borrowed one unharmed. Either way the viewport is left with a bare canvas, since a canvas
 * keeps its context for good.
 */
import type { Camera, Scene, WebGLRenderer } from 'three';
import { el } from '../ui/dom';
import { createRenderer, disposeTree, forgetRenderer, keepLinePrograms } from './renderer';
import { rendererHostFor, type RendererHost } from './rendererHost';

export interface CanvasContext {
  /** The canvas in the viewport now (a bare one while no renderer is held). */
  readonly canvas: HTMLCanvasElement;
  /** Whether the renderer held is a host's. */
  readonly lent: boolean;
  /** Makes or borrows the renderer on the canvas; null where WebGL is missing. */
  take(): WebGLRenderer | null;
  /**
   * Gives the renderer back, without a "lost" event to the viewport. `leaving`: for good — a host frees `scenes` once
   * it has drawn again (their programs may serve the next chapter); an own renderer's scenes are the viewport's to free.
   */
  give(scenes: readonly Scene[], leaving: boolean): void;
  /**
   * The viewport drew a frame (a host frees what the last chapter left). After the first, when the page is idle,
   * the renderer compiles both palettes' line programs for scenes lit as `like`'s, and the viewport says
   * `data-lines="kept"` (see keepLinePrograms).
   */
  drew(like: { readonly scene: Scene; readonly camera: Camera }): void;
}

/** Runs `callback` when the page is idle (soon, where the browser cannot say). */
function idle(callback: () => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(callback);
  else setTimeout(callback, 50);
}

/** The context of the viewport `element`, whose canvas it appends; `lost`/`restored` are told of the context. */
export function createCanvasContext(
  element: HTMLElement,
  events: { readonly lost: () => void; readonly restored: () => void },
): CanvasContext {
  const bareCanvas = () => el('canvas', { className: 'viewport-canvas', 'aria-hidden': 'true' });
  let canvas = bareCanvas();
  element.append(canvas);
  let renderer: WebGLRenderer | null = null;
  /** The host whose renderer is borrowed (null: an own one, or none). */
  let host: RendererHost | null = null;
  /** The renderer whose line programs were asked for. */
  let kept: WebGLRenderer | null = null;

  const replaceCanvas = (next: HTMLCanvasElement) => {
    canvas.replaceWith(next);
    canvas = next;
  };

  return {
    get canvas() {
      return canvas;
    },
    get lent() {
      return host !== null;
    },
    take() {
      host = rendererHostFor(element);
      const lent = host?.borrow(createRenderer) ?? null;
      if (lent) {
        lent.canvas.className = canvas.className;
        lent.canvas.setAttribute('aria-hidden', 'true');
        replaceCanvas(lent.canvas);
        renderer = lent.renderer;
      } else {
        host = null;
        renderer = createRenderer(canvas);
      }
      canvas.addEventListener('webglcontextlost', events.lost);
      canvas.addEventListener('webglcontextrestored', events.restored);
      return renderer;
    },
    give(scenes, leaving) {
      canvas.removeEventListener('webglcontextlost', events.lost);
      canvas.removeEventListener('webglcontextrestored', events.restored);
      if (!renderer) return;
      if (!host) {
        renderer.dispose();
        if (!renderer.getContext().isContextLost()) renderer.forceContextLoss();
      }
      renderer = null;
      replaceCanvas(bareCanvas());
      // A host that freed the renderer with it (an embed's, scrolled away) leaves the scenes to forget it, as an own one.
      const freed = host ? host.giveBack(leaving ? () => scenes.forEach(disposeTree) : undefined) : true;
      if (freed) for (const scene of scenes) forgetRenderer(scene);
      host = null;
    },
    drew(like) {
      host?.drew();
      if (!renderer || kept === renderer) return;
      const drawn = (kept = renderer);
      idle(() => {
        if (renderer === drawn)
          void keepLinePrograms(drawn, like.scene, like.camera).then(() => (element.dataset.lines = 'kept'));
      });
    },
  };
}
