/**
 * One WebGL renderer for all of a chapter's 3D views (viewport + scissor),
 * with OrbitControls and CSS2D labels per view, render on demand, pausing
 * when hidden or scrolled away, a readable message when WebGL is missing or
 * lost, and a dispose that frees everything (context.ts holds the canvas and
 * its renderer, own or a host's; renderer.ts makes the renderer and frees
 * scenes; orbitLink.ts makes some views' orbits move together).
 *
 * On a phone a vertical swipe over a view scrolls the page; a sideways drag or two fingers orbit (pinching
 * zooms); each orbitable view has a reset button in its corner, and orbits with the keys when focused
 * (orbitKeys.ts). The WebGL context is held only while the viewport is on screen (ContextLease), so that a deck
 * of many embedded chapters stays under the browser's limit; `data-gl` on the element says "live", "released",
 * "lost" or "unavailable". The cameras are known to the shell through cameraHub (`cam=`, the R key).
 */
import { PerspectiveCamera, Scene, TOUCH, Vector2, Vector3, type WebGLRenderer } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Translate } from '../i18n';
import { el, nextId } from '../ui/dom';
import { CameraHome, registerCameras, type CameraPosition } from './cameraHub';
import { ContextLease, RenderScheduler } from './scheduler';
import { addLights } from './objects';
import { holdTouchesTakenByHandles } from './touch';
import { registerViewport } from './viewports';
import { createCanvasContext } from './context';
import { rendererHostFor } from './rendererHost';
import { disposeTree } from './renderer';
import { createResetButton } from './resetButton';
import { orbitWithKeys } from './orbitKeys';
import { presenting } from './palette';
import './viewport.css';

const palette = () => (presenting() ? 'present' : 'light');

/** A view's scene is framed for at least this width/height ratio (see ViewSpec.minAspect). */
const DEFAULT_MIN_ASPECT = 0.75;
/** Off screen this long, a viewport gives its WebGL context back (a quick scroll past keeps it). */
export const RELEASE_DELAY_MS = 1000;
/** A view's regions let the browser take vertical swipes (the page scrolls); sideways drags and two fingers orbit. */
const VIEW_TOUCH_ACTION = 'pan-y';

export interface ViewSpec {
  readonly id: string;
  /** Accessible name of the view region. */
  readonly label: string;
  readonly cameraPosition?: readonly [number, number, number];
  readonly target?: readonly [number, number, number];
  readonly fov?: number;
  /** Orbit the camera by dragging (default true). */
  readonly orbit?: boolean;
  /**
   * Narrower than this width/height ratio, the view widens its field so that
   * what fits at this ratio still fits (a phone, a drawer opened beside it).
   */
  readonly minAspect?: number;
}

export interface View {
  readonly id: string;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  readonly element: HTMLElement;
  readonly controls: OrbitControls | null;
}

export interface Viewport {
  /** The element to place in the chapter's layout. */
  readonly element: HTMLElement;
  readonly views: readonly View[];
  /** False once WebGL turned out not to be available: views exist but nothing is drawn. */
  readonly available: boolean;
  view(id: string): View;
  /**
   * Draw a frame soon (once), e.g. after the state changed: of every view, or only of the view named (its camera
   * moved; the others keep what they show).
   */
  requestRender(viewId?: string): void;
  /** Frames drawn so far (for benchmarks and diagnostics). */
  readonly frameCount: number;
  dispose(): void;
}

/** An orbitable view's camera: where it starts, its reset button, and the gesture going on. */
interface Orbit {
  readonly controls: OrbitControls;
  readonly home: CameraHome;
  readonly reset: HTMLButtonElement;
  /** Where the camera was when the student's drag or wheel began (null: none going on). */
  gestureStart: Vector3 | null;
  /** The browser took the touch (to scroll): the gesture moves nothing. */
  cancelled: boolean;
}

type ViewEntry = View & { labels: CSS2DRenderer; minAspect: number; orbit: Orbit | null };

export function createViewport(specs: readonly ViewSpec[], t: Translate): Viewport {
  // The palette its scenes are made in (presenter mode makes them again: see app/chapterScenes.ts).
  const element = el('div', { className: 'viewport', 'data-gl': 'released', 'data-palette': palette() });
  /** The canvas is always there; it gets its context when the view is first seen (see takeContext). */
  const context = createCanvasContext(element, {
    lost() {
      contextLost = true;
      setGl('lost');
      showMessage(t('webgl.lost'));
    },
    restored() {
      contextLost = false;
      setGl('live');
      showMessage(null);
      redrawView('all');
    },
  });
  const regions = el('div', { className: 'viewport-views' });
  const message = el('p', { className: 'viewport-message', role: 'status', hidden: true });
  element.append(regions, message);

  const showMessage = (text: string | null) => {
    message.hidden = text === null;
    message.textContent = text ?? '';
  };
  const setGl = (state: 'live' | 'released' | 'lost' | 'unavailable') => (element.dataset.gl = state);

  /** What the next frame draws: every view (after a change of state or layout), or only those named. */
  let stale: 'all' | Set<View> = 'all';
  const redrawView = (view: View | 'all') => {
    if (view === 'all') stale = 'all';
    else if (stale !== 'all') stale.add(view);
    scheduler.request();
  };
  const scheduler = new RenderScheduler(() => drawFrame(), {
    request: (cb) => requestAnimationFrame(cb),
    cancel: (handle) => cancelAnimationFrame(handle),
  });

  const cleanups: (() => void)[] = [];
  const listen = <K extends keyof HTMLElementEventMap>(
    target: HTMLElement,
    type: K,
    listener: (event: HTMLElementEventMap[K]) => void,
    options?: AddEventListenerOptions,
  ) => {
    target.addEventListener(type, listener, options);
    cleanups.push(() => target.removeEventListener(type, listener, options));
  };

  /** The cameras' listeners (cameraHub onChange). */
  const cameraListeners = new Set<() => void>();
  const notifyCamera = () => {
    for (const listener of [...cameraListeners]) listener();
  };
  /** The hub is moving a camera (a link, a reset): its followers' changes are the student's too, not the chapter's. */
  let hubMoving = false;

  const views: ViewEntry[] = specs.map((spec) => {
    const region = el('div', {
      className: 'viewport-view',
      role: 'img',
      'aria-label': spec.label,
      'data-view': spec.id,
      id: nextId(`view-${spec.id}`),
    });
    regions.append(region);
    const scene = new Scene();
    addLights(scene);
    const camera = new PerspectiveCamera(spec.fov ?? 40, 1, 0.05, 200);
    camera.position.set(...(spec.cameraPosition ?? [4.2, 3, 5.4]));
    const target = new Vector3(...(spec.target ?? [0, 0, 0]));
    camera.lookAt(target);
    const labels = new CSS2DRenderer();
    labels.domElement.className = 'viewport-labels';
    region.append(labels.domElement);
    let controls: OrbitControls | null = null;
    if (spec.orbit !== false) {
      controls = new OrbitControls(camera, region);
      controls.target.copy(target);
      controls.enablePan = false;
      // Two fingers turn the camera (pinching zooms): a one-finger vertical swipe is the page's, to scroll.
      controls.touches.TWO = TOUCH.DOLLY_ROTATE;
      controls.update();
    }
    // After OrbitControls: connecting wrote `touch-action: none` on the region, the scroll trap on a phone.
    region.style.touchAction = VIEW_TOUCH_ACTION;
    const entry: ViewEntry = {
      id: spec.id,
      scene,
      camera,
      element: region,
      controls,
      labels,
      minAspect: spec.minAspect ?? DEFAULT_MIN_ASPECT,
      orbit: controls ? createOrbit(spec, region, controls) : null,
    };
    holdTouchesTakenByHandles(region, controls, listen);
    return entry;
  });
  const orbitViews = views.filter((view): view is ViewEntry & { orbit: Orbit } => view.orbit !== null);

  function createOrbit(spec: ViewSpec, region: HTMLElement, controls: OrbitControls): Orbit {
    const reset = createResetButton(t('view.resetCamera'), spec.id, region);
    element.insertBefore(reset, message);
    return { controls, home: new CameraHome(offsetOf(controls)), reset, gestureStart: null, cancelled: false };
  }

  /** The camera's offset from its orbit target. */
  function offsetOf(controls: OrbitControls): [number, number, number] {
    const offset = controls.object.position.clone().sub(controls.target);
    return [offset.x, offset.y, offset.z];
  }

  for (const view of orbitViews) {
    const { orbit, element: region } = view;
    const { controls } = orbit;
    controls.addEventListener('start', () => {
      // OrbitControls starts again for a second finger: the gesture began with the first one.
      if (orbit.gestureStart) return;
      orbit.gestureStart = view.camera.position.clone();
      orbit.cancelled = false;
    });
    // Capture: before OrbitControls' own pointercancel listener ends the gesture.
    listen(region, 'pointercancel', () => (orbit.cancelled = orbit.gestureStart !== null), { capture: true });
    controls.addEventListener('end', () => {
      const start = orbit.gestureStart;
      if (!start) return;
      // The browser took the touch to scroll the page, after the first move had already turned the camera a little.
      if (orbit.cancelled) {
        view.camera.position.copy(start);
        controls.update();
      }
      orbit.gestureStart = null;
      const moved = !orbit.cancelled && !view.camera.position.equals(start);
      orbit.cancelled = false;
      if (moved) notifyCamera();
    });
    controls.addEventListener('change', () => {
      redrawView(view);
      cameraChanged(view);
    });
    listen(orbit.reset, 'click', () => {
      if (!orbit.home.isHome(offsetOf(controls))) resetCamera(view);
    });
    orbitWithKeys(region, controls, t('view.orbitKeys'), listen);
    cameraChanged(view);
  }

  /** Keeps the home up to date and shows where the camera is (data-camera, the reset button's state). */
  function cameraChanged(view: ViewEntry & { orbit: Orbit }) {
    const { orbit } = view;
    const offset = offsetOf(orbit.controls);
    const students = hubMoving || orbitViews.some((v) => v.orbit.gestureStart !== null);
    if (students) orbit.home.moved(offset);
    else orbit.home.placed(offset);
    view.element.dataset.camera = view.camera.position
      .toArray()
      .map((v) => (Math.abs(v) < 5e-4 ? 0 : v).toFixed(3))
      .join(',');
    orbit.reset.setAttribute('aria-disabled', String(orbit.home.isHome(offset)));
  }

  function moveCamera(view: ViewEntry & { orbit: Orbit }, position: Vector3) {
    hubMoving = true;
    try {
      view.camera.position.copy(position);
      view.orbit.controls.update();
    } finally {
      hubMoving = false;
    }
  }

  function resetCamera(view: ViewEntry & { orbit: Orbit }) {
    const { controls, home } = view.orbit;
    moveCamera(view, controls.target.clone().add(new Vector3(...home.offset)));
    notifyCamera();
  }

  if (orbitViews.length > 0) {
    const orbitView = (id: string) => {
      const found = orbitViews.find((v) => v.id === id);
      if (!found) throw new RangeError(`No orbitable view "${id}"`);
      return found;
    };
    registerCameras(element, {
      views: orbitViews.map((v) => v.id),
      position: (id) => orbitView(id).camera.position.toArray(),
      setPosition(id, position: CameraPosition | null) {
        const view = orbitViews.find((v) => v.id === id);
        if (!view) return;
        if (position === null) return resetCamera(view);
        if (position.length !== 3 || !position.every(Number.isFinite)) return;
        const at = new Vector3(...position);
        if (at.distanceTo(view.orbit.controls.target) < 1e-6) return;
        moveCamera(view, at);
      },
      isDefault: (id) => {
        const { orbit } = orbitView(id);
        return orbit.home.isHome(offsetOf(orbit.controls));
      },
      onChange(listener) {
        cameraListeners.add(listener);
        return () => cameraListeners.delete(listener);
      },
    });
  }

  // --- The WebGL context: taken while on screen, given back while away (see ContextLease).
  let renderer: WebGLRenderer | null = null;
  let unavailable = false;
  let contextLost = false;

  function takeContext(): boolean {
    renderer = context.take();
    if (!renderer) {
      unavailable = true;
      setGl('unavailable');
      showMessage(t('webgl.unavailable'));
      placeResets();
      return false;
    }
    contextLost = false;
    showMessage(null);
    setGl('live');
    sizeRenderer();
    redrawView('all');
    return true;
  }

  /** Gives the context back; `leaving`: for good, with the scenes (a host frees them once it has drawn again). */
  function giveContext(leaving = false) {
    if (!renderer) return;
    // A deliberate release: no "lost" message.
    context.give(
      views.map((view) => view.scene),
      leaving,
    );
    renderer = null;
    contextLost = false;
    showMessage(null);
    setGl('released');
  }

  const lease = new ContextLease(
    takeContext,
    giveContext,
    { set: (callback, ms) => window.setTimeout(callback, ms), clear: (handle) => window.clearTimeout(handle) },
    RELEASE_DELAY_MS,
  );

  let frameCount = 0;

  function drawFrame(): boolean {
    if (renderer && !contextLost) {
      render(renderer);
      frameCount += 1;
      context.drew(views[0]!);
    }
    return false;
  }

  function render(r: WebGLRenderer) {
    const drawn = stale;
    stale = new Set();
    const canvasRect = context.canvas.getBoundingClientRect();
    r.setClearColor(0x000000, 0);
    // Everything: the whole canvas is cleared, so that no view's old pixels stay where the layout moved it.
    if (drawn === 'all') {
      r.setScissorTest(false);
      r.clear();
    }
    r.setScissorTest(true);
    keepTouchAction();
    for (const view of views) {
      if (drawn !== 'all' && !drawn.has(view)) continue;
      const rect = view.element.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) continue;
      const left = rect.left - canvasRect.left;
      const bottom = canvasRect.bottom - rect.bottom;
      r.setViewport(left, bottom, rect.width, rect.height);
      r.setScissor(left, bottom, rect.width, rect.height);
      view.camera.aspect = rect.width / rect.height;
      view.camera.zoom = Math.min(1, view.camera.aspect / view.minAspect);
      view.camera.updateProjectionMatrix();
      r.render(view.scene, view.camera);
      view.labels.setSize(rect.width, rect.height);
      view.labels.render(view.scene, view.camera);
    }
  }

  /** A control added to a view later (TransformControls) writes `touch-action: none` on it when it connects. */
  function keepTouchAction() {
    for (const view of views)
      if (view.element.style.touchAction !== VIEW_TOUCH_ACTION) view.element.style.touchAction = VIEW_TOUCH_ACTION;
  }

  const drawnSize = new Vector2();
  function sizeRenderer() {
    const { width, height } = element.getBoundingClientRect();
    if (!renderer || width <= 0 || height <= 0) return;
    // Setting a canvas's size, even to the one it has, makes its drawing buffer again (costly in software WebGL):
    // a renderer lent from the viewport before (presenter mode) often has this size already.
    renderer.getSize(drawnSize);
    if (drawnSize.x !== width || drawnSize.y !== height) renderer.setSize(width, height, false);
  }

  /**
   * Each reset button sits over its view (the regions are laid out by CSS, chapter by chapter): it is given the
   * view's edges as --view-top, --view-right, --view-bottom and --view-left, and viewport.css puts it in the bottom
   * right corner, which a chapter's own CSS may change to another.
   */
  function placeResets() {
    const box = element.getBoundingClientRect();
    for (const view of orbitViews) {
      const rect = view.element.getBoundingClientRect();
      const button = view.orbit.reset;
      button.hidden = unavailable || rect.width < 1 || rect.height < 1;
      if (button.hidden) continue;
      button.style.setProperty('--view-top', `${rect.top - box.top}px`);
      button.style.setProperty('--view-right', `${box.right - rect.right}px`);
      button.style.setProperty('--view-bottom', `${box.bottom - rect.bottom}px`);
      button.style.setProperty('--view-left', `${rect.left - box.left}px`);
    }
  }

  const resize = () => {
    keepTouchAction();
    sizeRenderer();
    placeResets();
    redrawView('all');
  };
  const resizeObserver = new ResizeObserver(resize);
  resizeObserver.observe(element);
  for (const view of views) resizeObserver.observe(view.element);

  let onScreen = false;
  let disposed = false;
  // Nothing is drawn while the view is scrolled away or the page hidden; what changed meanwhile is drawn on return.
  const updateActive = () => scheduler.setActive(onScreen && !document.hidden);
  const setOnScreen = (now: boolean) => {
    const was = onScreen;
    onScreen = now;
    updateActive();
    lease.setOnScreen(onScreen);
    // Whatever changed while the view was away is drawn once it is back.
    if (onScreen && !was) redrawView('all');
  };
  const intersection = new IntersectionObserver((entries) => setOnScreen(entries[entries.length - 1]!.isIntersecting));
  intersection.observe(element);
  // The full page shows its chapter's view as it opens, and a viewport made in place of one on screen (presenter
  // mode) shows at once too: the context is taken and the first frame drawn with the page's layout, not a frame
  // later when the observer first reports (it corrects this if the view is away). Once mounted: the element is in
  // the host only then.
  queueMicrotask(() => {
    if (!onScreen && !disposed && rendererHostFor(element)?.takesAtOnce) setOnScreen(true);
  });
  const onVisibility = () => {
    updateActive();
    lease.setHidden(document.hidden);
  };
  document.addEventListener('visibilitychange', onVisibility);
  lease.setHidden(document.hidden);
  updateActive();

  return registerViewport({
    element,
    views,
    get available() {
      return !unavailable;
    },
    view(id) {
      const found = views.find((v) => v.id === id);
      if (!found) throw new RangeError(`No view "${id}"`);
      return found;
    },
    requestRender(viewId) {
      if (viewId === undefined) return redrawView('all');
      const view = views.find((v) => v.id === viewId);
      if (view) redrawView(view);
    },
    get frameCount() {
      return frameCount;
    },
    dispose() {
      disposed = true;
      lease.stop();
      scheduler.stop();
      resizeObserver.disconnect();
      intersection.disconnect();
      document.removeEventListener('visibilitychange', onVisibility);
      for (const cleanup of cleanups) cleanup();
      cameraListeners.clear();
      // A host's renderer frees the scenes itself, after its next frame (their programs may serve the next chapter).
      const lent = context.lent;
      giveContext(true);
      for (const view of views) {
        view.controls?.dispose();
        if (!lent) disposeTree(view.scene);
      }
      element.remove();
    },
  });
}
