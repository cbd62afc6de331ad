/**
 * Camera framing: turn a view's camera towards a set of points and back it
 * off until they all fit, keeping the direction the student orbited to.
 */
import { Vector3 } from 'three';
import type { Vec3 } from '../math/quaternion';
import type { View } from './viewport';

/**
 * Points the view's camera (and its orbit target) at the centre of `points`
 * and sets its distance so that a ball around them fits the view, with
 * `margin` scene units to spare. Nothing happens for an empty list.
 */
export function frameView(view: View, points: readonly Vec3[], margin = 0.3, minRadius = 0.8): void {
  if (points.length === 0) return;
  const min = new Vector3(Infinity, Infinity, Infinity);
  const max = new Vector3(-Infinity, -Infinity, -Infinity);
  for (const p of points) {
    min.min(new Vector3(p.x, p.y, p.z));
    max.max(new Vector3(p.x, p.y, p.z));
  }
  const centre = min.clone().add(max).multiplyScalar(0.5);
  let radius = minRadius;
  for (const p of points) radius = Math.max(radius, centre.distanceTo(new Vector3(p.x, p.y, p.z)));
  radius += margin;

  const camera = view.camera;
  const rect = view.element.getBoundingClientRect();
  const aspect = rect.width > 0 && rect.height > 0 ? rect.width / rect.height : 1;
  const halfV = (camera.fov * Math.PI) / 360;
  const halfH = Math.atan(Math.tan(halfV) * aspect);
  const distance = radius / Math.sin(Math.min(halfV, halfH));

  const target = view.controls?.target ?? new Vector3();
  const direction = camera.position.clone().sub(target);
  if (direction.lengthSq() === 0) direction.set(0, 0, 1);
  direction.normalize();
  target.copy(centre);
  camera.position.copy(centre).addScaledVector(direction, distance);
  camera.lookAt(centre);
  view.controls?.update();
}

/**
 * Turns a view's camera to face a plane (unit `normal`) from the side it is on now, tilted `tilt`
 * radians towards the world's up so that the picture keeps some depth, then frames `points` as
 * frameView does. (A circle in that plane is then seen as a circle, not edge-on.)
 */
export function frameViewFacing(
  view: View,
  points: readonly Vec3[],
  normal: Vec3,
  tilt: number,
  margin = 0.3,
  minRadius = 0.8,
): void {
  const target = view.controls?.target ?? new Vector3();
  const n = new Vector3(normal.x, normal.y, normal.z).normalize();
  if (n.dot(view.camera.position.clone().sub(target)) < 0) n.negate();
  const up = new Vector3(0, 1, 0).addScaledVector(n, -n.y);
  if (up.lengthSq() < 1e-6) up.set(1, 0, 0).addScaledVector(n, -n.x);
  up.normalize();
  view.camera.position.copy(target).add(n.multiplyScalar(Math.cos(tilt)).addScaledVector(up, Math.sin(tilt)));
  frameView(view, points, margin, minRadius);
}
