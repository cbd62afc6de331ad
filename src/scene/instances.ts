/**
 * Many teapots for the price of one: an InstancedMesh of one lighter
 * TeapotGeometry and one material, each instance placed by our position and
 * row-major rotation matrix (the keyframe samples: seven teapots are one draw
 * call). Our values in, three.js objects out, as in objects.ts.
 */
import { InstancedMesh, Matrix4 } from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import type { Mat3 } from '../math/matrix';
import type { Vec3 } from '../math/vector';
import { surfaceMaterial } from './objects';

/** Where one instance stands and how it is turned. */
export interface InstancePose {
  readonly position: Vec3;
  /** A rotation, row-major (src/math's Mat3). */
  readonly rotation: Mat3;
}

export interface TeapotInstances {
  readonly mesh: InstancedMesh;
  /** Shows one teapot per pose (at most the `max` made room for), hides the rest. */
  setPoses(poses: readonly InstancePose[]): void;
}

export interface TeapotInstancesOptions {
  /** Height scale in scene units (TeapotGeometry's own default is 50). */
  readonly size: number;
  readonly color: number;
  /** Bezier patch segments: fewer than the single teapot's, since each copy is small. */
  readonly segments?: number;
}

export function createTeapotInstances(
  max: number,
  { size, color, segments = 5 }: TeapotInstancesOptions,
): TeapotInstances {
  const mesh = new InstancedMesh(
    new TeapotGeometry(size, segments, true, true, true, true, true),
    surfaceMaterial(color),
    max,
  );
  // The instances move about the scene: one bounding sphere for all of them would go stale.
  mesh.frustumCulled = false;
  mesh.count = 0;
  const matrix = new Matrix4();
  return {
    mesh,
    setPoses(poses) {
      const shown = Math.min(max, poses.length);
      for (let i = 0; i < shown; i++) {
        const { position: p, rotation: m } = poses[i]!;
        // Matrix4.set takes rows, as our Mat3 stores them.
        matrix.set(m[0], m[1], m[2], p.x, m[3], m[4], m[5], p.y, m[6], m[7], m[8], p.z, 0, 0, 0, 1);
        mesh.setMatrixAt(i, matrix);
      }
      mesh.count = shown;
      mesh.instanceMatrix.needsUpdate = true;
    },
  };
}
