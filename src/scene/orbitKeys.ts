/**
 * The key table's keys on a 3D view that has the keyboard focus (docs/ARCHITECTURE.md, "Keys"): ← and → orbit
 * the camera about the view's up axis, ↑ and ↓ over the top, + and − zoom. The moves are pure over a camera and its
 * orbit target; `orbitWithKeys` makes a view a Tab stop that takes them, and lets OrbitControls announce the change.
 */
import { Quaternion, Spherical, Vector3, type Camera } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { el, nextId } from '../ui/dom';

/** One press turns the camera this far (radians): 24 presses go once round. */
export const ORBIT_KEY_STEP = Math.PI / 12;
/** One press of + brings the camera this much nearer (− takes it as much farther). */
export const ZOOM_KEY_FACTOR = 0.85;
/** The polar angle stays this far (radians) from straight above or below, where the up axis would flip. */
const POLE_MARGIN = 0.01;

/** What a key press does to the camera, or null for a key the view leaves alone. */
export type OrbitKeyMove =
  | { readonly kind: 'turn'; readonly azimuth: number; readonly polar: number }
  | { readonly kind: 'zoom'; readonly factor: number };

/** The move a key asks for: by `event.key`, so + and − work from the main row and the keypad alike. */
export function orbitKeyMove(key: string): OrbitKeyMove | null {
  switch (key) {
    case 'ArrowLeft':
      return { kind: 'turn', azimuth: -ORBIT_KEY_STEP, polar: 0 };
    case 'ArrowRight':
      return { kind: 'turn', azimuth: ORBIT_KEY_STEP, polar: 0 };
    case 'ArrowUp':
      return { kind: 'turn', azimuth: 0, polar: -ORBIT_KEY_STEP };
    case 'ArrowDown':
      return { kind: 'turn', azimuth: 0, polar: ORBIT_KEY_STEP };
    case '+':
    case '=':
      return { kind: 'zoom', factor: ZOOM_KEY_FACTOR };
    case '-':
    case '−':
      return { kind: 'zoom', factor: 1 / ZOOM_KEY_FACTOR };
    default:
      return null;
  }
}

/**
 * Moves `camera` about `target` as `move` asks: a turn keeps its distance, a zoom its direction. The distance stays
 * within [minDistance, maxDistance] and the polar angle off the poles. → turns the camera to the right of the view,
 * so the scene seems to turn left, as a drag to the left does.
 */
export function applyOrbitKey(
  camera: Camera,
  target: Vector3,
  move: OrbitKeyMove,
  { minDistance = 0, maxDistance = Infinity }: { minDistance?: number; maxDistance?: number } = {},
): void {
  const toY = upToY(camera);
  const offset = camera.position.clone().sub(target).applyQuaternion(toY);
  const spherical = new Spherical().setFromVector3(offset);
  if (move.kind === 'turn') {
    spherical.theta += move.azimuth;
    spherical.phi = Math.min(Math.PI - POLE_MARGIN, Math.max(POLE_MARGIN, spherical.phi + move.polar));
  } else {
    spherical.radius = Math.min(maxDistance, Math.max(minDistance, spherical.radius * move.factor));
  }
  offset.setFromSpherical(spherical).applyQuaternion(toY.invert());
  camera.position.copy(target).add(offset);
  camera.lookAt(target);
}

/** The turn that takes the camera's up axis to +y, where Spherical measures its polar angle from. */
function upToY(camera: Camera): Quaternion {
  return new Quaternion().setFromUnitVectors(camera.up.clone().normalize(), new Vector3(0, 1, 0));
}

type Listen = <K extends keyof HTMLElementEventMap>(
  target: HTMLElement,
  type: K,
  listener: (event: HTMLElementEventMap[K]) => void,
  options?: AddEventListenerOptions,
) => void;

/**
 * Makes an orbitable view a Tab stop whose keys turn and zoom its camera, told to `controls` as a gesture (start,
 * change, end), so that the camera's URL and reset button follow as after a drag. A drag with the mouse or a finger
 * orbits without keeping the keyboard focus (a press focuses the view, and it lets go), so ← / → keep stepping the
 * chapter after it.
 */
export function orbitWithKeys(region: HTMLElement, controls: OrbitControls, hint: string, listen: Listen): void {
  region.tabIndex = 0;
  region.dataset.orbitKeys = '';
  // Described, not labelled: the chapters write the view's label as their state changes.
  const description = el('span', { className: 'visually-hidden', id: nextId('orbit-keys'), text: hint });
  region.append(description);
  region.setAttribute('aria-describedby', description.id);
  // A press gives the view the focus, as a press on any focusable element does; it is let go at once, to the page
  // (or the frame, which then has the keys) as a press on plain content leaves it.
  let pressed = false;
  listen(region, 'pointerdown', () => (pressed = true), { capture: true });
  listen(region, 'pointerup', () => (pressed = false));
  listen(region, 'pointercancel', () => (pressed = false));
  listen(region, 'focus', () => {
    if (pressed) region.blur();
  });
  listen(region, 'keydown', (event) => {
    const move = event.ctrlKey || event.metaKey || event.altKey ? null : orbitKeyMove(event.key);
    if (!move || !controls.enabled) return;
    event.preventDefault();
    controls.dispatchEvent({ type: 'start' });
    applyOrbitKey(controls.object, controls.target, move, controls);
    controls.update();
    controls.dispatchEvent({ type: 'end' });
  });
}
