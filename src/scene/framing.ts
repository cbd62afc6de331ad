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
