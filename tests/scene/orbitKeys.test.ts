/** The keys of a focused 3D view (src/scene/orbitKeys.ts): 15° a press round the target, + and − zoom, poles kept. */
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { ORBIT_KEY_STEP, ZOOM_KEY_FACTOR, applyOrbitKey, orbitKeyMove } from '../../src/scene/orbitKeys';

function cameraAt(position: [number, number, number], up: [number, number, number] = [0, 1, 0]) {
  const camera = new PerspectiveCamera();
  camera.up.set(...up);
  camera.position.set(...position);
  return camera;
}
const press = (camera: PerspectiveCamera, key: string, target = new Vector3(), limits = {}) =>
  applyOrbitKey(camera, target, orbitKeyMove(key)!, limits);

describe('orbit keys', () => {
  it('→ and ← turn the camera 15° round the up axis at the same distance, and undo each other', () => {
    const camera = cameraAt([0, 0, 5]);
    press(camera, 'ArrowRight');
    expect(camera.position.length()).toBeCloseTo(5, 12);
    expect(camera.position.y).toBeCloseTo(0, 12);
    expect(Math.atan2(camera.position.x, camera.position.z)).toBeCloseTo(ORBIT_KEY_STEP, 12);
    press(camera, 'ArrowLeft');
    expect(camera.position.toArray().map((v) => Number(v.toFixed(12)))).toEqual([0, 0, 5]);
    // The camera looks at the target after every press.
    const forward = new Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
    expect(forward.dot(new Vector3(0, 0, -1))).toBeCloseTo(1, 12);
  });

  it('↑ and ↓ go over the top and under, and stop short of the poles', () => {
    const camera = cameraAt([0, 0, 5]);
    press(camera, 'ArrowUp');
    expect(Math.asin(camera.position.y / 5)).toBeCloseTo(ORBIT_KEY_STEP, 12);
    for (let i = 0; i < 20; i++) press(camera, 'ArrowUp');
    expect(camera.position.length()).toBeCloseTo(5, 12);
    expect(camera.position.y).toBeLessThan(5);
    expect(camera.position.y).toBeGreaterThan(4.99);
  });

  it('the turn is about the camera’s own up axis: z for a z-up view', () => {
    const camera = cameraAt([5, 0, 0], [0, 0, 1]);
    press(camera, 'ArrowRight');
    expect(camera.position.z).toBeCloseTo(0, 12);
    expect(Math.hypot(camera.position.x, camera.position.y)).toBeCloseTo(5, 12);
    expect(Math.abs(Math.atan2(camera.position.y, camera.position.x))).toBeCloseTo(ORBIT_KEY_STEP, 12);
  });

  it('+ and − (main row or keypad) zoom along the line of sight, within the controls’ distances', () => {
    const target = new Vector3(1, 1, 1);
    const camera = cameraAt([1, 1, 6]);
    press(camera, '+', target);
    expect(camera.position.distanceTo(target)).toBeCloseTo(5 * ZOOM_KEY_FACTOR, 12);
    press(camera, '−', target);
    expect(camera.position.distanceTo(target)).toBeCloseTo(5, 12);
    for (let i = 0; i < 30; i++) press(camera, '=', target, { minDistance: 2, maxDistance: 8 });
    expect(camera.position.distanceTo(target)).toBeCloseTo(2, 12);
    for (let i = 0; i < 30; i++) press(camera, '-', target, { minDistance: 2, maxDistance: 8 });
    expect(camera.position.distanceTo(target)).toBeCloseTo(8, 12);
    expect(camera.position.x).toBeCloseTo(1, 12);
  });

  it('leaves every other key alone', () => {
    for (const key of [' ', 'Enter', 'a', 'PageUp', 'Home', 'Tab']) expect(orbitKeyMove(key), key).toBeNull();
  });
});
