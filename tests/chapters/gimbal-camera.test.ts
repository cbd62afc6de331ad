/**
 * The gimbal's default cameras: no ring of the rig is seen edge-on (where it
 * would seem to vanish) in the lecture's poses, nor anywhere the lock buttons
 * take the rig from there; and the ring normals they are checked against are
 * those of the rig the scene builds.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EULER_ORDERS, factorAxes, type EulerAngles } from '../../src/math/euler';
import { applyMat3, multiplyMat3, rotationX, rotationY, rotationZ } from '../../src/math/matrix';
import { degToRad, type Vec3 } from '../../src/math/vector';
import { QUAT_CAMERA, RIG_CAMERA } from '../../src/chapters/gimbal/camera';
import { TURN_DEGREES, ringAxes, ringNormals } from '../../src/chapters/gimbal/model';
import { expectVecClose } from '../math/helpers';

const unit = (v: readonly [number, number, number]): Vec3 => {
  const length = Math.hypot(...v);
  return { x: v[0] / length, y: v[1] / length, z: v[2] / length };
};
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;
const cross = (a: Vec3, b: Vec3): Vec3 => ({
  x: a.y * b.z - a.z * b.y,
  y: a.z * b.x - a.x * b.z,
  z: a.x * b.y - a.y * b.x,
});
/** How far from edge-on a ring looks: |cos| of the angle between its normal and the line of sight (0: edge-on, 1: face-on). */
const openness = (normal: Vec3, camera: Vec3) => Math.abs(dot(normal, camera));

/** The lecture's poses (order XYZ): β driven from 45° to 90° at α = 30°, γ = 20°; then in lock every pose 30° turns reach. */
function lecturePoses(): EulerAngles[] {
  const poses: EulerAngles[] = [];
  for (let beta = 45; beta <= 90; beta += 1) poses.push({ x: 30, y: beta, z: 20 });
  for (let i = 0; i < 360 / TURN_DEGREES; i++)
    for (let j = 0; j < 360 / TURN_DEGREES; j++)
      poses.push({ x: 30 + TURN_DEGREES * i, y: 90, z: 20 + TURN_DEGREES * j });
  return poses;
}

describe('the gimbal’s cameras', () => {
  it('see every ring at least 9° off edge-on in the lecture’s poses, and after any number of turns in lock', () => {
    const camera = unit(RIG_CAMERA);
    let least = 1;
    for (const pose of lecturePoses())
      for (const normal of ringNormals(pose, 'XYZ')) least = Math.min(least, openness(normal, camera));
    expect(least).toBeGreaterThan(Math.sin(degToRad(9)));
    // The old camera saw the outer and middle rings within 2° of edge-on after "Turn α by +30°" in lock (issue 12).
    const old = unit([3.7, 2.75, 5.2]);
    expect(Math.min(...ringNormals({ x: 60, y: 90, z: 20 }, 'XYZ').map((n) => openness(n, old)))).toBeLessThan(
      Math.sin(degToRad(2)),
    );
  });

  it('look at the rig and its teapot from one side: the quaternion view’s camera has the rig’s direction', () => {
    expectVecClose(unit(QUAT_CAMERA), unit(RIG_CAMERA), 1e-3);
    // Both see the lost line (the outer axis, x) at length, not end-on.
    expect(Math.abs(unit(RIG_CAMERA).x)).toBeLessThan(0.5);
  });

  it('checks the ring normals the rig has: each ring lies in the plane of its axis and its child’s', () => {
    const turn = { x: rotationX, y: rotationY, z: rotationZ };
    const e = { x: { x: 1, y: 0, z: 0 }, y: { x: 0, y: 1, z: 0 }, z: { x: 0, y: 0, z: 1 } };
    fc.assert(
      fc.property(
        fc.constantFrom(...EULER_ORDERS),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.double({ min: -180, max: 180, noNaN: true }),
        (order, x, y, z) => {
          const angles = { x, y, z };
          const [l, m, r] = factorAxes(order);
          const normals = ringNormals(angles, order);
          const axes = ringAxes(angles, order);
          // Ring frames, outermost first, built as src/scene/gimbal.ts nests them.
          const outer = turn[l](degToRad(angles[l]));
          const middle = multiplyMat3(outer, turn[m](degToRad(angles[m])));
          const inner = multiplyMat3(middle, turn[r](degToRad(angles[r])));
          // A normal is a line: its sign does not matter (e_l × e_m is ±e_r, by the order's parity).
          const sameLine = (a: Vec3, b: Vec3) => expect(Math.abs(dot(a, b))).toBeCloseTo(1, 12);
          sameLine(normals[0], cross(axes.outer, axes.middle));
          sameLine(normals[1], cross(axes.middle, axes.inner));
          sameLine(normals[2], cross(applyMat3(inner, e[r]), applyMat3(inner, e[l])));
          expectVecClose(axes.middle, applyMat3(middle, e[m]), 1e-12);
        },
      ),
    );
  });
});
