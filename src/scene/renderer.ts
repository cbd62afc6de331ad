/**
 * The viewport's WebGL renderer and what freeing a scene takes: a WebGL 2 renderer or null where WebGL is missing,
 * the listeners a released renderer leaves on what it drew, and a dispose of every geometry, material, texture
 * and CSS2D label under a root.
 */
import { InstancedMesh, Scene, WebGLRenderer, type Camera, type Material, type Object3D, type Texture } from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { linesOfBothPalettes } from './objects';

/** Sharper than this costs software renderers (and projectors) more than it shows. */
const MAX_PIXEL_RATIO = 2;

/**
 * A WebGL 2 renderer on `canvas`, or null where WebGL is missing (the view says so). Its drawing buffer is kept
 * between frames, so that a frame may redraw only the views that changed (an orbit moves one camera).
 */
export function createRenderer(canvas: HTMLCanvasElement): WebGLRenderer | null {
  const attributes = { antialias: true, alpha: true, preserveDrawingBuffer: true, powerPreference: 'default' } as const;
  const gl = canvas.getContext('webgl2', attributes) as WebGL2RenderingContext | null;
  if (!gl) return null;
  try {
    const renderer = new WebGLRenderer({ canvas, context: gl, ...attributes });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    // Production: three.js's shader check reads each program's log synchronously, which stalls on software WebGL.
    renderer.debug.checkShaderErrors = import.meta.env.DEV;
    return renderer;
  } catch {
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return null;
  }
}

/**
 * A renderer leaves a 'dispose' listener on every geometry, material and texture it drew, and its dispose() keeps
 * them: each released context would stay reachable from the scene it drew. The viewport's scenes are its own (no
 * other renderer draws them), so every such listener is the released renderer's.
 */
export function forgetRenderer(scene: Scene): void {
  const forget = (resource: unknown) => {
    const target = resource as {
      _listeners?: Record<string, ((event: unknown) => void)[] | undefined>;
      removeEventListener?(type: string, listener: (event: unknown) => void): void;
    } | null;
    const listeners = target?._listeners?.dispose;
    if (listeners) for (const listener of [...listeners]) target.removeEventListener?.('dispose', listener);
  };
  scene.traverse((object) => {
    const mesh = object as Object3D & { geometry?: unknown; material?: Material | Material[] };
    forget(object);
    forget(mesh.geometry);
    const materials = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const material of materials) {
      forget(material);
      for (const value of Object.values(material)) if ((value as Texture | null)?.isTexture) forget(value);
    }
  });
}

/** Frees every geometry, material, texture and instance buffer under `root`, and removes CSS2D label elements. */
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
    // An instanced mesh's matrices are a buffer of their own, freed by its dispose.
    if (object instanceof InstancedMesh) object.dispose();
    if (object instanceof CSS2DObject) object.element.remove();
  });
  root.clear();
}

/** The renderers that keep a line of each palette's kind compiled, with the scene that holds them. */
const keptLines = new WeakMap<WebGLRenderer, Scene>();

/**
 * Compiles, once per renderer and off the first frame's path, the programs of both palettes' lines (a plain line
 * and a wide one) for scenes lit as `like`, and keeps them: presenter mode switched in place makes scenes whose
 * lines are of the other kind, and finds their program compiled. Resolves when they are.
 */
export function keepLinePrograms(renderer: WebGLRenderer, like: Scene, camera: Camera): Promise<void> {
  if (keptLines.has(renderer)) return Promise.resolve();
  const lines = new Scene().add(...linesOfBothPalettes());
  keptLines.set(renderer, lines);
  return renderer.compileAsync(lines, camera, like).then(
    () => undefined,
    () => undefined,
  );
}
