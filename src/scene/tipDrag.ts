/**
 * Dragging the tip of an arrow from the origin (a rotation axis, a vector)
 * around a sphere in a 3D view, with the mouse or a finger. A press within a
 * few pixels of the tip grabs it — the view does not orbit then — and the
 * tip follows the pointer over the sphere through it; a press anywhere else
 * orbits as usual. Our Vec3 in and out; the three.js camera stays in here.
 */
import { Raycaster, Vector2, Vector3 } from 'three';
import { addVec3, dotVec3, lengthVec3, normalizeVec3, scaleVec3, subVec3, type Vec3 } from '../math/vector';
import { listen } from '../ui/dom';
import type { View } from './viewport';

/** How far from the tip (CSS pixels) a press still grabs it: a fingertip's width. */
const GRAB_PIXELS = 22;

export interface TipDragOptions {
  /** Where the tip is now (scene units), or null when there is nothing to grab. */
  readonly tip: () => Vec3 | null;
  /** Told the tip's new place on the sphere of radius |tip| about the origin, while dragging. */
  readonly onDrag: (tip: Vec3) => void;
}

const along = (o: Vec3, d: Vec3, t: number): Vec3 => addVec3(o, scaleVec3(d, t));
const distance2 = (a: Vec3, b: Vec3) => dotVec3(subVec3(a, b), subVec3(a, b));

/**
 * Where the ray `origin + t·direction` (t ≥ 0) meets the sphere of `radius`
 * about the origin: of its two crossings, the one nearer `near` (so that a tip
 * on the far side stays there while it is dragged). A ray that misses gives
 * the sphere's point nearest to it (on its outline as seen from the origin of
 * the ray), so the tip follows a pointer that leaves the sphere. Null only for
 * a ray with no direction (zero or not finite) or a sphere of no radius.
 */
export function pointOnSphere(origin: Vec3, direction: Vec3, radius: number, near: Vec3): Vec3 | null {
  const d = normalizeVec3(direction);
  if (!d || !(radius > 0)) return null;
  const b = dotVec3(origin, d);
  const disc = b * b - (dotVec3(origin, origin) - radius * radius);
  if (disc >= 0) {
    const root = Math.sqrt(disc);
    const hits = [-b - root, -b + root].filter((t) => t >= 0).map((t) => along(origin, d, t));
    if (hits.length > 0) return hits.reduce((best, hit) => (distance2(hit, near) < distance2(best, near) ? hit : best));
  }
  const closest = along(origin, d, Math.max(0, -b));
  const unit = normalizeVec3(closest);
  return unit && scaleVec3(unit, radius);
}

/** Lets the student drag the tip in `view`; returns the function that removes the listeners. */
export function attachTipDrag(view: View, { tip, onDrag }: TipDragOptions): () => void {
  const region = view.element;
  const raycaster = new Raycaster();
  let drag: { pointer: number; radius: number; last: Vec3 } | null = null;

  const ndc = (e: PointerEvent) => {
    const rect = region.getBoundingClientRect();
    return new Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  };
  /** The tip on screen, in CSS pixels from the region's corner (written to data-tip for tools and tests). */
  const tipOnScreen = (): { x: number; y: number } | null => {
    const at = tip();
    if (!at) return null;
    view.camera.updateMatrixWorld();
    const p = new Vector3(at.x, at.y, at.z).project(view.camera);
    const rect = region.getBoundingClientRect();
    const screen = { x: ((p.x + 1) / 2) * rect.width, y: ((1 - p.y) / 2) * rect.height };
    region.dataset.tip = `${screen.x.toFixed(1)},${screen.y.toFixed(1)}`;
    return screen;
  };
  const nearTip = (e: PointerEvent) => {
    const screen = tipOnScreen();
    if (!screen) return false;
    const rect = region.getBoundingClientRect();
    return Math.hypot(e.clientX - rect.left - screen.x, e.clientY - rect.top - screen.y) <= GRAB_PIXELS;
  };

  // Capture phase: this runs before OrbitControls' own listener on the same element, which is then switched off.
  const onDown = (e: PointerEvent) => {
    const at = tip();
    if (e.button !== 0 || !at || !nearTip(e)) return;
    drag = { pointer: e.pointerId, radius: lengthVec3(at), last: at };
    if (view.controls) view.controls.enabled = false;
    region.setPointerCapture?.(e.pointerId);
    region.classList.add('tip-dragging');
    e.preventDefault();
  };
  const onMove = (e: PointerEvent) => {
    if (!drag) {
      if (e.pointerType === 'mouse') region.classList.toggle('tip-hover', nearTip(e));
      return;
    }
    if (e.pointerId !== drag.pointer) return;
    view.camera.updateMatrixWorld();
    raycaster.setFromCamera(ndc(e), view.camera);
    const { origin, direction } = raycaster.ray;
    const point = pointOnSphere(origin, direction, drag.radius, drag.last);
    if (!point) return;
    drag.last = point;
    onDrag(point);
  };
  const onUp = (e: PointerEvent) => {
    if (!drag || e.pointerId !== drag.pointer) return;
    drag = null;
    if (view.controls) view.controls.enabled = true;
    region.classList.remove('tip-dragging');
    tipOnScreen();
  };

  const stopPress = listen(region, { pointerdown: onDown }, { capture: true });
  const stopDrag = listen(region, { pointermove: onMove, pointerup: onUp, pointercancel: onUp });
  return () => {
    stopPress();
    stopDrag();
  };
}
