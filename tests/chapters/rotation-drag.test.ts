import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { pointOnSphere } from '../../src/scene/tipDrag';
import { expectVecClose, vec3 } from '../math/helpers';

describe('pointOnSphere: where a pointer ray puts a dragged tip', () => {
  const down = { x: 0, y: 0, z: -1 };

  it('takes the crossing nearer the tip: the front of the sphere, or its back when the tip is there', () => {
    expectVecClose(pointOnSphere({ x: 0, y: 0, z: 5 }, down, 1, { x: 0, y: 0, z: 1 })!, { x: 0, y: 0, z: 1 }, 1e-15);
    expectVecClose(pointOnSphere({ x: 0, y: 0, z: 5 }, down, 1, { x: 0, y: 0, z: -1 })!, { x: 0, y: 0, z: -1 }, 1e-15);
    // The direction's length does not matter.
    expectVecClose(
      pointOnSphere({ x: 0.6, y: 0, z: 5 }, { x: 0, y: 0, z: -7 }, 1, { x: 0, y: 0, z: 1 })!,
      { x: 0.6, y: 0, z: 0.8 },
      1e-15,
    );
  });

  it('follows a pointer off the sphere along its outline', () => {
    expectVecClose(pointOnSphere({ x: 0, y: 3, z: 5 }, down, 1, { x: 0, y: 0, z: 1 })!, { x: 0, y: 1, z: 0 }, 1e-15);
    expectVecClose(pointOnSphere({ x: -4, y: 0, z: 5 }, down, 2, { x: 0, y: 0, z: 1 })!, { x: -2, y: 0, z: 0 }, 1e-15);
  });

  it('ignores the crossing behind the ray’s origin (a camera inside the sphere)', () => {
    expectVecClose(pointOnSphere({ x: 0, y: 0, z: 0.5 }, down, 1, { x: 0, y: 0, z: 1 })!, { x: 0, y: 0, z: -1 }, 1e-15);
  });

  it('takes a ray pointing away from the sphere to the sphere’s point nearest its origin', () => {
    expectVecClose(
      pointOnSphere({ x: 0, y: 0, z: 5 }, { x: 0, y: 0, z: 1 }, 1, { x: 0, y: 0, z: -1 })!,
      { x: 0, y: 0, z: 1 },
      1e-15,
    );
  });

  it('gives null for a ray of no direction or a sphere of no radius', () => {
    expect(pointOnSphere({ x: 0, y: 0, z: 5 }, { x: 0, y: 0, z: 0 }, 1, { x: 0, y: 0, z: 1 })).toBeNull();
    expect(pointOnSphere({ x: 0, y: 0, z: 5 }, down, 0, { x: 0, y: 0, z: 1 })).toBeNull();
    expect(pointOnSphere({ x: 0, y: 0, z: 5 }, { x: NaN, y: 0, z: 1 }, 1, { x: 0, y: 0, z: 1 })).toBeNull();
  });

  it('always lands on the sphere', () => {
    fc.assert(
      fc.property(
        vec3(10),
        vec3(1).filter((d) => Math.hypot(d.x, d.y, d.z) > 1e-3),
        fc.double({ min: 0.1, max: 5, noNaN: true }),
        vec3(1),
        (origin, direction, radius, near) => {
          const point = pointOnSphere(origin, direction, radius, near);
          if (point === null) return;
          expect(Math.hypot(point.x, point.y, point.z)).toBeCloseTo(radius, 9);
        },
      ),
      { numRuns: 300 },
    );
  });
});
