/**
 * Labels that keep clear of what they name. A CSS2D label is centred on its
 * point by default, so its text lies across the arrow, ring or teapot it
 * labels. Anchored outward, its text starts at its point and runs away from a
 * centre on screen, whichever way the camera looks; with a clear radius it is
 * also pushed out until it starts beyond a disc of that radius about the
 * centre (a rig, say, whose rings would otherwise cross it). A label whose
 * point is in the view is kept whole inside it.
 */
import { Vector2, Vector3, type Object3D } from 'three';
import { CSS2DObject, type CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Vec3 } from '../math/quaternion';

export interface OutwardOptions {
  /** The world point the text runs away from (default: the origin). */
  readonly centre?: Vec3;
  /** Scene units: the label starts no nearer the centre on screen than a sphere of this radius about it reaches. */
  readonly clear?: number;
}

const ORIGIN: Vec3 = { x: 0, y: 0, z: 0 };
/** CSS pixels kept between a label and the edge of its view. */
const EDGE = 2;

/**
 * Anchors `label` on its side towards the centre, so that its text runs
 * outward, pushes it out of the disc the centre's sphere covers on screen
 * (with `clear`), and keeps it inside the view while its point is. Worked out
 * as each frame is drawn, from that frame's camera.
 */
export function anchorOutward(label: CSS2DObject, { centre = ORIGIN, clear = 0 }: OutwardOptions = {}): void {
  const world = new Vector3(centre.x, centre.y, centre.z);
  const point = new Vector3();
  const middle = new Vector3();
  const edge = new Vector3();
  // The label's size, measured again only when its text changes (measuring forces a layout).
  let measured: { text: string; width: number; height: number } | null = null;
  const sizeOf = (element: HTMLElement) => {
    const text = element.textContent ?? '';
    if (measured?.text !== text && element.isConnected)
      measured = { text, width: element.offsetWidth, height: element.offsetHeight };
    return measured?.text === text ? measured : null;
  };
  // A label shown for the first time joins the page only after this runs (the renderer appends it then): it is
  // placed again once it is there and can be measured, or it would stay unclamped until the next frame, which an
  // idle view never draws.
  label.onAfterRender = (renderer, scene, camera) => {
    if (measured === null && label.element.isConnected) label.onBeforeRender(renderer, scene, camera);
  };
  label.onBeforeRender = (renderer, _scene, camera) => {
    // The CSS2D renderer calls this with itself (three.js types it as the WebGL one): its size is the view's, in pixels.
    const view = (renderer as CSS2DRenderer).getSize();
    const toPixels = (v: Vector3) => new Vector2((v.x * view.width) / 2, (v.y * view.height) / 2);
    const at = toPixels(point.setFromMatrixPosition(label.matrixWorld).project(camera));
    const from = toPixels(middle.copy(world).project(camera));
    const away = at.clone().sub(from);
    const distance = away.length();
    let shiftX = 0;
    let shiftY = 0;
    if (distance < 1e-3) label.center.set(0.5, 0.5);
    else {
      away.divideScalar(distance);
      // Screen y is up here and down in CSS: the label's corner nearest the centre goes on its point.
      label.center.set(0.5 - 0.5 * away.x, 0.5 + 0.5 * away.y);
      if (clear > 0) {
        edge.setFromMatrixColumn(camera.matrixWorld, 0).multiplyScalar(clear).add(world).project(camera);
        const push = Math.max(0, toPixels(edge).sub(from).length() - distance);
        shiftX = push * away.x;
        shiftY = -push * away.y;
      }
    }
    // In CSS pixels from the view's top left: where the label's point is, and where its box would be.
    const pointX = view.width / 2 + at.x;
    const pointY = view.height / 2 - at.y;
    const size = sizeOf(label.element);
    if (size && pointX >= 0 && pointX <= view.width && pointY >= 0 && pointY <= view.height) {
      const left = pointX - label.center.x * size.width + shiftX;
      const top = pointY - label.center.y * size.height + shiftY;
      shiftX += clamp(left, EDGE, view.width - size.width - EDGE) - left;
      shiftY += clamp(top, EDGE, view.height - size.height - EDGE) - top;
      // Nor under the view's caption, whose text it would cross: below it, where the view has room.
      const caption = captionBox((renderer as CSS2DRenderer).domElement);
      const x = left + shiftX;
      const y = top + shiftY;
      if (
        caption &&
        x < caption.right &&
        x + size.width > caption.left &&
        y < caption.bottom &&
        y + size.height > caption.top &&
        caption.bottom + EDGE + size.height <= view.height - EDGE
      )
        shiftY += caption.bottom + EDGE - y;
    }
    // The `translate` property composes with the transform the renderer writes, so the shift survives it.
    label.element.style.translate = shiftX !== 0 || shiftY !== 0 ? `${shiftX.toFixed(1)}px ${shiftY.toFixed(1)}px` : '';
  };
}

interface Box {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
}

/** Caption boxes measured in the frame being drawn, by labels' layer (see captionBox). */
const captions = new WeakMap<HTMLElement, Box | null>();

/**
 * The box of the caption written over a view (`.view-caption`, beside the labels' layer), in the layer's CSS
 * pixels; null where the view has none or it is hidden. Measured once per view and frame: every label of the
 * frame reads the same box (a measurement per label would force a style pass between each label's writes), and
 * the cache is dropped once the frame's synchronous drawing is done.
 */
function captionBox(layer: HTMLElement): Box | null {
  if (captions.has(layer)) return captions.get(layer)!;
  const caption = layer.parentElement?.querySelector<HTMLElement>(':scope > .view-caption');
  let found: Box | null = null;
  if (caption && caption.offsetParent !== null) {
    const box = caption.getBoundingClientRect();
    const origin = layer.getBoundingClientRect();
    if (box.width > 0 && box.height > 0)
      found = {
        left: box.left - origin.left,
        top: box.top - origin.top,
        right: box.right - origin.left,
        bottom: box.bottom - origin.top,
      };
  }
  captions.set(layer, found);
  queueMicrotask(() => captions.delete(layer));
  return found;
}

/** Keeps v in [min, max]; when the range is empty (a label wider than its view), min wins. */
const clamp = (v: number, min: number, max: number) => Math.max(min, Math.min(v, max));

/** Anchors every label under `root` outward (see anchorOutward), e.g. the letters of a set of axes; returns `root`. */
export function anchorLabelsOutward<T extends Object3D>(root: T, options: OutwardOptions = {}): T {
  root.traverse((object) => {
    if (object instanceof CSS2DObject) anchorOutward(object, options);
  });
  return root;
}
