/**
 * One WebGL renderer for all of a chapter's 3D views (viewport + scissor),
 * with OrbitControls and CSS2D labels per view, render on demand, pausing
 * when hidden or scrolled away, a readable message when WebGL is missing or
 * lost, and a dispose that frees everything; linkOrbits makes some views'
 * orbits move together.
 */
import { PerspectiveCamera, Scene, Vector3, WebGLRenderer, type Object3D, type Material, type Texture } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Translate } from '../i18n';
import { el } from '../ui/dom';
import { RenderScheduler } from './scheduler';
import { addLights } from './objects';

/** Sharper than this costs software renderers (and projectors) more than it shows. */
const MAX_PIXEL_RATIO = 2;
/** A view's scene is framed for at least this width/height ratio (see ViewSpec.minAspect). */
const DEFAULT_MIN_ASPECT = 0.75;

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
  /** False when WebGL is not available: views exist but nothing is drawn. */
  readonly available: boolean;
  view(id: string): View;
  /** Draw a frame soon (once), e.g. after the state changed. */
  requestRender(): void;
  /** Frames drawn so far (for benchmarks and diagnostics). */
  readonly frameCount: number;
  dispose(): void;
}

export function createViewport(specs: readonly ViewSpec[], t: Translate): Viewport {
  const element = el('div', { className: 'viewport' });
  const canvas = el('canvas', { className: 'viewport-canvas', 'aria-hidden': 'true' });
  const regions = el('div', { className: 'viewport-views' });
  const message = el('p', { className: 'viewport-message', role: 'status', hidden: true });
  element.append(canvas, regions, message);

  const gl = canvas.getContext('webgl2', { antialias: true, alpha: true, powerPreference: 'default' });
  let renderer: WebGLRenderer | null = null;
  if (gl) {
    try {
      renderer = new WebGLRenderer({ canvas, context: gl, antialias: true, alpha: true });
      renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
      // Production: three.js's shader check reads each program's log synchronously, which stalls on software WebGL.
      renderer.debug.checkShaderErrors = import.meta.env.DEV;
    } catch {
      renderer = null;
    }
  }
  const showMessage = (text: string | null) => {
    message.hidden = text === null;
    message.textContent = text ?? '';
  };
  if (!renderer) showMessage(t('webgl.unavailable'));

  const scheduler = new RenderScheduler(() => drawFrame(), {
    request: (cb) => requestAnimationFrame(cb),
    cancel: (handle) => cancelAnimationFrame(handle),
  });

  const views: (View & { labels: CSS2DRenderer; minAspect: number })[] = specs.map((spec) => {
    const region = el('div', {
      className: 'viewport-view',
      role: 'img',
      'aria-label': spec.label,
      'data-view': spec.id,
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
      controls.update();
      controls.addEventListener('change', () => scheduler.request());
    }
    return {
      id: spec.id,
      scene,
      camera,
      element: region,
      controls,
      labels,
      minAspect: spec.minAspect ?? DEFAULT_MIN_ASPECT,
    };
  });

  let frameCount = 0;

  function drawFrame(): boolean {
    if (renderer && !contextLost) {
      render(renderer);
      frameCount += 1;
    }
    return false;
  }

  function render(r: WebGLRenderer) {
    const canvasRect = canvas.getBoundingClientRect();
    r.setScissorTest(true);
    r.setClearColor(0x000000, 0);
    r.clear();
    for (const view of views) {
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

  const resize = () => {
    const { width, height } = element.getBoundingClientRect();
    if (renderer && width > 0 && height > 0) renderer.setSize(width, height, false);
    scheduler.request();
  };
  const resizeObserver = new ResizeObserver(resize);
  resizeObserver.observe(element);
  for (const view of views) resizeObserver.observe(view.element);

  let onScreen = true;
  // Nothing is drawn while the view is scrolled away or the page hidden; what changed meanwhile is drawn on return.
  const updateActive = () => scheduler.setActive(onScreen && !document.hidden);
  const intersection = new IntersectionObserver((entries) => {
    onScreen = entries.some((entry) => entry.isIntersecting);
    updateActive();
    // Whatever changed while the view was away is drawn once it is back.
    if (onScreen) scheduler.request();
  });
  intersection.observe(element);
  document.addEventListener('visibilitychange', updateActive);

  let contextLost = false;
  const onLost = () => {
    contextLost = true;
    showMessage(t('webgl.lost'));
    updateActive();
  };
  const onRestored = () => {
    contextLost = false;
    showMessage(null);
    updateActive();
    scheduler.request();
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  return {
    element,
    views,
    available: renderer !== null,
    view(id) {
      const found = views.find((v) => v.id === id);
      if (!found) throw new RangeError(`No view "${id}"`);
      return found;
    },
    requestRender: () => scheduler.request(),
    get frameCount() {
      return frameCount;
    },
    dispose() {
      scheduler.stop();
      resizeObserver.disconnect();
      intersection.disconnect();
      document.removeEventListener('visibilitychange', updateActive);
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      for (const view of views) {
        view.controls?.dispose();
        disposeTree(view.scene);
      }
      if (renderer) {
        renderer.dispose();
        renderer.forceContextLoss();
      }
      element.remove();
    },
  };
}

/** Frees every geometry, material and texture under `root`, and removes CSS2D label elements. */
export function disposeTree(root: Object3D): void {
  root.traverse((object) => {
    const mesh = object as Object3D & { geometry?: { dispose(): void }; material?: Material | Material[] };
    mesh.geometry?.dispose();
    const materials = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const material of materials) {
      for (const value of Object.values(material))
        if ((value as Texture | null)?.isTexture) (value as Texture).dispose();
      material.dispose();
    }
    if (object instanceof CSS2DObject) object.element.remove();
  });
  root.clear();
}

/** Orbits moving together (linkOrbits): switch the link on and off, and undo it. */
export interface OrbitLink {
  /** On: orbiting any of the views turns the others alike; switching it on brings them to the first view's camera. */
  setLinked(linked: boolean): void;
  dispose(): void;
}

/**
 * Links the orbits of some of a viewport's views, e.g. two teapots compared
 * side by side: orbiting (or zooming) one gives the others the same camera
 * direction, distance and up about their own targets, so that the comparison
 * stays a comparison from any side. Views without orbit controls are left
 * out. The link starts as `linked` says.
 */
export function linkOrbits(viewport: Viewport, ids: readonly string[], linked = true): OrbitLink {
  const views = ids
    .map((id) => viewport.view(id))
    .filter((view): view is View & { controls: OrbitControls } => view.controls !== null);
  let on = linked;
  let following = false;
  const follow = (leader: View & { controls: OrbitControls }) => {
    // Each follower's own update reports a change too: only the view the student moved leads.
    if (!on || following) return;
    following = true;
    const offset = leader.camera.position.clone().sub(leader.controls.target);
    for (const view of views) {
      if (view === leader) continue;
      view.camera.up.copy(leader.camera.up);
      view.camera.position.copy(view.controls.target).add(offset);
      view.controls.update();
    }
    following = false;
    viewport.requestRender();
  };
  const listeners = views.map((view) => {
    const listener = () => follow(view);
    view.controls.addEventListener('change', listener);
    return () => view.controls.removeEventListener('change', listener);
  });
  if (on && views[0]) follow(views[0]);
  return {
    setLinked(value) {
      if (value === on) return;
      on = value;
      if (on && views[0]) follow(views[0]);
    },
    dispose() {
      for (const remove of listeners) remove();
    },
  };
}
