/**
 * Small markers for pictures of points and paths: dots, rings threaded on a
 * path (tick marks), and tubes along a polyline (a line that stays visible on
 * a projector, where WebGL lines are one pixel wide). Our Vec3 in, three.js
 * objects out, as in objects.ts. They glow as the palette says (markMaterial),
 * and rings and tubes are as thick as its strokes.
 */
import {
  CatmullRomCurve3,
  InstancedMesh,
  Mesh,
  Object3D,
  SphereGeometry,
  TorusGeometry,
  TubeGeometry,
  Vector3,
  type BufferGeometry,
} from 'three';
import type { Vec3 } from '../math/quaternion';
import { markMaterial as material, pointAlong, setPosition } from './objects';
import { scenePalette } from './palette';

const dotGeometry = (radius: number) => new SphereGeometry(radius, 18, 12);

/** A small sphere of `radius` (scene units), e.g. a point on a curve; see-through below `opacity` 1 (a palette Tint). */
export function createDot(radius: number, color: number, opacity = 1): Mesh {
  return new Mesh(dotGeometry(radius), material(color, opacity));
}

/**
 * Dots of one radius and colour at each of `positions`, drawn at once (one instanced mesh): a picture's tick marks
 * or named points cost one draw call, not one each — which software WebGL pays for in every frame.
 */
export function createDots(positions: readonly Vec3[], radius: number, color: number): InstancedMesh {
  return placedInstances(
    dotGeometry(radius),
    color,
    positions.map((position) => ({ position })),
  );
}

function ringGeometry(radius: number, thickness: number): BufferGeometry {
  const geometry = new TorusGeometry(radius, thickness * scenePalette().width.stroke, 8, 24);
  // TorusGeometry's hole faces +z; pointAlong turns +y, so turn the hole to +y first.
  return geometry.rotateX(Math.PI / 2);
}

/**
 * A ring of `radius` threaded on a path: its hole faces `direction` (the
 * path's tangent there), so it reads as a tick mark around the curve.
 */
export function createRing(radius: number, thickness: number, color: number, direction: Vec3): Mesh {
  const ring = new Mesh(ringGeometry(radius, thickness), material(color, 1));
  pointAlong(ring, direction);
  return ring;
}

/** Rings as createRing makes them, one at each place facing its direction, drawn at once (one instanced mesh). */
export function createRings(
  places: readonly { readonly position: Vec3; readonly direction: Vec3 }[],
  radius: number,
  thickness: number,
  color: number,
): InstancedMesh {
  return placedInstances(ringGeometry(radius, thickness), color, places);
}

/** One instance of `geometry` at each place (turned so that its +y points along `direction` where one is given). */
function placedInstances(
  geometry: BufferGeometry,
  color: number,
  places: readonly { readonly position: Vec3; readonly direction?: Vec3 }[],
): InstancedMesh {
  const mesh = new InstancedMesh(geometry, material(color, 1), places.length);
  const place = new Object3D();
  places.forEach(({ position, direction }, i) => {
    place.quaternion.identity();
    if (direction) pointAlong(place, direction);
    setPosition(place, position);
    place.updateMatrix();
    mesh.setMatrixAt(i, place.matrix);
  });
  // The instances spread over the picture: the bounds of the geometry at the origin would cull them wrongly.
  mesh.computeBoundingSphere();
  return mesh;
}

/** A tube of `radius` through `points` (at least 2), following them closely. */
export function createTube(points: readonly Vec3[], radius: number, color: number): Mesh {
  const curve = new CatmullRomCurve3(
    points.map((p) => new Vector3(p.x, p.y, p.z)),
    false,
    'centripetal',
  );
  const geometry = new TubeGeometry(
    curve,
    Math.max(8, points.length * 2),
    radius * scenePalette().width.stroke,
    8,
    false,
  );
  return new Mesh(geometry, material(color));
}
