/**
 * The Euler-interpolation chapter's model: the three methods at and between
 * the keys, their angular speeds (slerp's constant, the others not), the
 * matrix blend's determinant and nearest rotation, the sign each quaternion
 * is shown with, and the numbers of the pairs that show the problem.
 */
import fc from 'fast-check';
import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  anglesToRadians,
  eulerToQuat,
  factorAxes,
  quatToEuler,
  type EulerAngles,
  type EulerOrder,
} from '../../src/math/euler';
import { sampleQuatTrack } from '../../src/math/interpolate';
import {
  applyMat3,
  determinantMat3,
  mapMatrix,
  mat3FromArray,
  mat3FromMat4,
  multiplyMat3,
  transposeMat3,
  type Mat3,
} from '../../src/math/matrix';
import { angleBetween, dot, fromAxisAngle, negate, toMatrix4, type Quat } from '../../src/math/quaternion';
import { radToDeg } from '../../src/math/vector';
import {
  METHODS,
  PRESETS,
  SAMPLES,
  SPOUT_TIP,
  SPOUT_TIP_UNIT,
  TEAPOT_SIZE,
  blendShape,
  eulerInterpolationModel,
  eulerPose,
  keysOf,
  matrixPose,
  presetOf,
  slerpPose,
  speedAt,
  speedsWithGaps,
  tracksOf,
  type EulerInterpolationState,
  type PresetId,
} from '../../src/chapters/euler-interpolation/model';
import { DEG, expectQuatClose, expectSameRotation, expectVecClose } from '../math/helpers';

const RUNS = { numRuns: 150 };
const t01 = fc.double({ min: 0, max: 1, noNaN: true });
const angle = (max = 180) => fc.double({ min: -max, max, noNaN: true });
const anglesArb: fc.Arbitrary<EulerAngles> = fc.record({ x: angle(), y: angle(), z: angle() });
const orderArb = fc.constantFrom<EulerOrder>(...EULER_ORDERS);
const ALL = ['euler', 'slerp', 'matrix'] as const;

const stateOf = (preset: PresetId, t = 0.5): EulerInterpolationState => {
  const p = PRESETS.find((candidate) => candidate.id === preset)!;
  return { order: p.order, from: p.from, to: p.to, t, show: ALL };
};
const spread = (values: readonly (number | null)[]) => {
  const finite = values.filter((v): v is number => v !== null);
  return Math.max(...finite) - Math.min(...finite);
};
const deg = (radians: number | null) => (radians === null ? null : radToDeg(radians));

describe('the spout tip', () => {
  it('is the teapot’s vertex farthest along +x, where the spout points', () => {
    const geometry = new TeapotGeometry(1, 8, true, true, true, true, true);
    const position = geometry.getAttribute('position') as THREE.BufferAttribute;
    let best = 0;
    for (let i = 1; i < position.count; i++) if (position.getX(i) > position.getX(best)) best = i;
    expectVecClose(SPOUT_TIP_UNIT, { x: position.getX(best), y: position.getY(best), z: position.getZ(best) }, 1e-4);
    expectVecClose(SPOUT_TIP, { x: SPOUT_TIP_UNIT.x * TEAPOT_SIZE, y: SPOUT_TIP_UNIT.y * TEAPOT_SIZE, z: 0 }, 1e-15);
    geometry.dispose();
  });
});

describe('every method at and between the keys', () => {
  it('starts at p and ends at q: Euler and slerp exactly (up to sign), the blend with det 1', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, (order, from, to) => {
        const keys = keysOf(order, from, to);
        expectQuatClose(eulerPose(keys, order, 0).quat, keys.p, 1e-12);
        expectQuatClose(eulerPose(keys, order, 1).quat, keys.q, 1e-12);
        // slerp ends at the q it heads for: −q when it flipped.
        expectQuatClose(slerpPose(keys, 0).quat, keys.p, 1e-12);
        expectQuatClose(slerpPose(keys, 1).quat, keys.qAligned, 1e-12);
        for (const [t, key] of [
          [0, keys.p],
          [1, keys.q],
        ] as const) {
          const blend = matrixPose(keys, t);
          expect(blend.det).toBeCloseTo(1, 12);
          expect(blend.correction!).toBeLessThan(1e-9);
          expectSameRotation(blend.quat!, key, 1e-9);
          // Read from a matrix: w ≥ 0.
          expect(blend.quat!.w).toBeGreaterThanOrEqual(0);
        }
      }),
      RUNS,
    );
  });

  it('lerps the angles as given, per axis: θ(t) = (1 − t)θ₀ + tθ₁, halfway at t = ½', () => {
    const keys = keysOf('xyz', { x: 0, y: 0, z: 0 }, { x: 90, y: 90, z: 90 });
    expectVecClose(eulerPose(keys, 'xyz', 0.5).angles, { x: 45, y: 45, z: 45 }, 1e-12);
    expectVecClose(eulerPose(keys, 'xyz', 0.25).angles, { x: 22.5, y: 22.5, z: 22.5 }, 1e-12);
    // Typed angles stay: y = 180° is not first read back as (180°, 0°, 180°).
    const half = keysOf('xyz', { x: 0, y: 0, z: 0 }, { x: 0, y: 180, z: 0 });
    expectVecClose(eulerPose(half, 'xyz', 0.5).angles, { x: 0, y: 90, z: 0 }, 1e-12);
  });

  it('is sampleQuatTrack’s euler-lerp wherever the typed angles are the ones it reads back', () => {
    // quatToEuler reads the middle factor's angle in [−90°, 90°] and the outer two in [−180°, 180°]: keys typed so
    // (and clear of the lock and of ±180°) come back as typed, and then both lerp the same angles.
    const canonical = (order: EulerOrder) =>
      fc.tuple(angle(170), angle(80), angle(170)).map(([outer1, middle, outer2]): EulerAngles => {
        const [a, b, c] = factorAxes(order);
        return { [a]: outer1, [b]: middle, [c]: outer2 } as unknown as EulerAngles;
      });
    fc.assert(
      fc.property(
        orderArb.chain((order) => fc.tuple(fc.constant(order), canonical(order), canonical(order), t01)),
        ([order, from, to, t]) => {
          const keys = keysOf(order, from, to);
          const track = sampleQuatTrack(
            { times: [0, 1], values: [keys.p, keys.q], interpolation: 'euler-lerp', order },
            t,
          );
          expectSameRotation(eulerPose(keys, order, t).quat, track, 1e-9);
        },
      ),
      RUNS,
    );
  });

  it('slerps on the short side: q is flipped to −q when p·q < 0, and the pose is slerp’s', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, t01, (order, from, to, t) => {
        const keys = keysOf(order, from, to);
        expect(keys.flipped).toBe(dot(keys.p, keys.q) < 0);
        expect(dot(keys.p, keys.qAligned)).toBeGreaterThanOrEqual(0);
        const pose = slerpPose(keys, t);
        // On the arc: θt from p and θ(1 − t) from q.
        expect(angleBetween(keys.p, pose.quat)).toBeCloseTo(keys.theta * t, 8);
        expect(angleBetween(pose.quat, keys.q)).toBeCloseTo(keys.theta * (1 - t), 8);
        // The lecture's coefficients give the same s.
        const s = pose.quat,
          q = keys.qAligned,
          p = keys.p;
        expectQuatClose(
          s,
          {
            x: pose.l1 * p.x + pose.l2 * q.x,
            y: pose.l1 * p.y + pose.l2 * q.y,
            z: pose.l1 * p.z + pose.l2 * q.z,
            w: pose.l1 * p.w + pose.l2 * q.w,
          },
          1e-9,
        );
      }),
      RUNS,
    );
  });
});

describe('the matrix blend', () => {
  it('has det M(t) = 1 − 2t(1 − t)(1 − cos θ): below 1 between keys, cos²(θ/2) halfway', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, t01, (order, from, to, t) => {
        const keys = keysOf(order, from, to);
        const blend = matrixPose(keys, t);
        expect(blend.det).toBeCloseTo(determinantMat3(blend.matrix), 14);
        expect(blend.det).toBeCloseTo(1 - 2 * t * (1 - t) * (1 - Math.cos(keys.theta)), 9);
        expect(blend.det).toBeLessThanOrEqual(1 + 1e-12);
        expect(matrixPose(keys, 0.5).det).toBeCloseTo(Math.cos(keys.theta / 2) ** 2, 9);
      }),
      RUNS,
    );
  });

  it('has its nearest rotation on slerp’s path, at the same place only at ½', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, t01, (order, from, to, t) => {
        const keys = keysOf(order, from, to);
        fc.pre(keys.theta < 170 * DEG);
        const { quat } = matrixPose(keys, t);
        // On the geodesic from p to q: the two angles add up to θ.
        expect(angleBetween(keys.p, quat!) + angleBetween(quat!, keys.q)).toBeCloseTo(keys.theta, 7);
        expect(angleBetween(matrixPose(keys, 0.5).quat!, slerpPose(keys, 0.5).quat)).toBeLessThan(1e-7);
      }),
      RUNS,
    );
  });

  it('moves the spout tip along the straight chord between its key positions', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, t01, (order, from, to, t) => {
        const keys = keysOf(order, from, to);
        const a = applyMat3(keys.rp, SPOUT_TIP),
          b = applyMat3(keys.rq, SPOUT_TIP);
        expectVecClose(
          matrixPose(keys, t).tip,
          { x: (1 - t) * a.x + t * b.x, y: (1 - t) * a.y + t * b.y, z: (1 - t) * a.z + t * b.z },
          1e-12,
        );
      }),
      RUNS,
    );
  });

  it('collapses halfway for keys half a turn apart: no nearest rotation, no quaternion, no speed beside it', () => {
    const model = eulerInterpolationModel(stateOf('half'));
    expect(radToDeg(model.keys.theta)).toBeCloseTo(180, 9);
    expect(model.matrix.pose.det).toBeCloseTo(0, 12);
    expect(model.matrix.pose.quat).toBeNull();
    expect(model.matrix.pose.nearest).toBeNull();
    expect(model.matrix.offSlerp).toBeNull();
    expect(model.matrix.speed).toBeNull();
    const middle = (SAMPLES - 1) / 2;
    expect(model.tracks.matrix.quats[middle]).toBeNull();
    expect(model.tracks.matrix.speeds[middle - 1]).toBeNull();
    expect(model.tracks.matrix.speeds[middle]).toBeNull();
    // Just beside the middle it is a rotation again, squashed to a sliver: det = (1 − 2t)².
    expect(matrixPose(model.keys, 0.4).det).toBeCloseTo(0.04, 12);
    // Here the Euler lerp is a plain turn about y: it is slerp.
    for (const off of model.tracks.euler.offSlerp) expect(off!).toBeLessThan(1e-7);
  });
});

describe('angular speed (angleBetween of neighbouring samples over their step in t)', () => {
  it('is constant for slerp, θ per unit of t, to 1e-9, on every pair of keys', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, (order, from, to) => {
        const keys = keysOf(order, from, to);
        const { slerp } = tracksOf(keys, order);
        expect(slerp.speeds).toHaveLength(SAMPLES - 1);
        for (const speed of slerp.speeds) expect(speed!).toBeCloseTo(keys.theta, 9);
        expect(speedAt((u) => slerpPose(keys, u).quat, 0.37)!).toBeCloseTo(keys.theta, 9);
      }),
      { numRuns: 40 },
    );
  });

  it('is not constant for the Euler lerp on the detour, nor for the blend', () => {
    const model = eulerInterpolationModel(stateOf('detour'));
    expect(radToDeg(spread(model.tracks.euler.speeds))).toBeGreaterThan(50);
    expect(radToDeg(spread(model.tracks.matrix.speeds))).toBeGreaterThan(20);
    expect(radToDeg(spread(model.tracks.slerp.speeds))).toBeLessThan(1e-9);
  });

  it('leaves a gap on an interval with a missing orientation', () => {
    const q: Quat = { x: 0, y: 0, z: 0, w: 1 };
    const quarter: Quat = { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 };
    const speeds = speedsWithGaps([q, quarter, null, q], [0, 0.5, 0.75, 1]);
    expect(speeds[0]).toBeCloseTo(Math.PI, 12);
    expect(speeds.slice(1)).toEqual([null, null]);
  });
});

describe('the shape of the blend: MᵀM = c·I + (1 − c)·aaᵀ, c = det M, a the axis of R_pᵀR_q', () => {
  const frobenius = (a: Mat3, b: Mat3) => Math.sqrt(a.reduce((sum, v, k) => sum + (v - b[k]!) ** 2, 0));
  const rotationOf = (q: Quat) => mat3FromMat4(toMatrix4(q));
  const outer = (a: { x: number; y: number; z: number }) => {
    const v = [a.x, a.y, a.z];
    return mat3FromArray(v.flatMap((vi) => v.map((vj) => vi * vj)));
  };

  it('holds for any keys and t: lengths along a kept, across a scaled by √c', () => {
    fc.assert(
      fc.property(orderArb, anglesArb, anglesArb, t01, (order, from, to, t) => {
        const keys = keysOf(order, from, to);
        fc.pre(keys.axis !== null && keys.theta > 1e-6);
        const pose = matrixPose(keys, t);
        const c = 1 - 2 * t * (1 - t) * (1 - Math.cos(keys.theta));
        expect(pose.det).toBeCloseTo(c, 12);
        const gram = multiplyMat3(transposeMat3(pose.matrix), pose.matrix);
        const expected = mapMatrix(outer(keys.axis), (v, k) => (1 - c) * v + (k % 4 === 0 ? c : 0));
        expect(frobenius(gram, expected)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('keeps the columns perpendicular in three of the four pairs, and only in those (at t = ¼)', () => {
    const shapes = Object.fromEntries(
      PRESETS.map((p) => [p.id, eulerInterpolationModel(stateOf(p.id, 0.25)).shape] as const),
    );
    // detour, gimbal and half all turn about the teapot's own y axis; wrap turns about a tilted axis.
    for (const id of ['detour', 'gimbal', 'half'] as const) {
      expect(shapes[id]).toMatchObject({ kind: 'perpendicular', axis: 'y' });
    }
    expect(shapes.wrap!.kind).toBe('oblique');
    // At t = ½ the opening pair's columns are 0.707, 1 and 0.707 long and exactly perpendicular.
    const detour = eulerInterpolationModel(stateOf('detour')).shape;
    expect(detour.kind).toBe('perpendicular');
    if (detour.kind !== 'perpendicular') return;
    expect(detour.columnLengths.map((v) => v.toFixed(4))).toEqual(['0.7071', '1.0000', '0.7071']);
    expect(detour.shrink).toBeCloseTo(Math.SQRT1_2, 12);
    const m = eulerInterpolationModel(stateOf('detour')).matrix.pose.matrix;
    const gram = multiplyMat3(transposeMat3(m), m);
    for (const k of [1, 2, 3, 5, 6, 7]) expect(Math.abs(gram[k]!)).toBeLessThan(1e-15);
  });

  it('tilts the columns of the wrapping pair: the angle shown is the one between the two columns', () => {
    const model = eulerInterpolationModel(stateOf('wrap'));
    const shape = model.shape;
    expect(shape.kind).toBe('oblique');
    if (shape.kind !== 'oblique') return;
    const m = model.matrix.pose.matrix;
    const index = { x: 0, y: 1, z: 2 } as const;
    const column = (name: 'x' | 'y' | 'z') => [m[index[name]], m[3 + index[name]]!, m[6 + index[name]]!];
    const [a, b] = shape.pair.map(column) as [number[], number[]];
    const cos = a.reduce((sum, v, k) => sum + v * b[k]!, 0) / (Math.hypot(...a) * Math.hypot(...b));
    expect(shape.pairAngle).toBeCloseTo(Math.acos(cos), 12);
    expect(Math.abs(radToDeg(shape.pairAngle) - 90)).toBeGreaterThan(0.5);
    // The axis is that of R_pᵀR_q, in the teapot's own axes at p, and not a coordinate axis.
    const turn = multiplyMat3(transposeMat3(model.keys.rp), model.keys.rq);
    expectVecClose(applyMat3(turn, shape.axis), shape.axis, 1e-12);
    expect([shape.axis.x, shape.axis.y, shape.axis.z].filter((v) => Math.abs(v) > 1e-3).length).toBeGreaterThan(1);
  });

  it('is a rotation at the keys and for equal keys', () => {
    expect(eulerInterpolationModel(stateOf('detour', 0)).shape.kind).toBe('rotation');
    expect(eulerInterpolationModel(stateOf('wrap', 1)).shape.kind).toBe('rotation');
    const same = {
      order: 'xyz',
      from: { x: 10, y: 20, z: 30 },
      to: { x: 10, y: 20, z: 30 },
      t: 0.5,
      show: ALL,
    } as const;
    expect(eulerInterpolationModel(same).shape.kind).toBe('rotation');
  });

  it('at the collapse, R_p followed by any turn about the line is equally near: the nearest rotation is not unique', () => {
    for (const from of [
      { x: 0, y: 0, z: 0 },
      { x: 30, y: -20, z: 75 },
    ]) {
      // q half a turn from p about the teapot's own y: at t = ½ the blend is R_p·aaᵀ, a = y.
      const rp = eulerToQuat(anglesToRadians(from), 'xyz');
      const rq = rotationOf(fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI));
      const rpm = rotationOf(rp);
      const m = mapMatrix(rpm, (v, k) => (v + multiplyMat3(rpm, rq)[k]!) / 2);
      expect(determinantMat3(m)).toBeCloseTo(0, 12);
      const line = applyMat3(rpm, { x: 0, y: 1, z: 0 });
      // Every R_p·R(a, φ) = R(R_p·a, φ)·R_p is √2 from M …
      for (const phi of [0, 0.3, 1, 2, Math.PI, 5]) {
        const candidate = multiplyMat3(rotationOf(fromAxisAngle(line, phi)), rpm);
        expect(frobenius(candidate, m)).toBeCloseTo(Math.SQRT2, 12);
      }
      // … and every other rotation is farther.
      fc.assert(
        fc.property(fc.double({ min: 0.05, max: Math.PI, noNaN: true }), (angle) => {
          const other = multiplyMat3(rotationOf(fromAxisAngle({ x: 1, y: 0.3, z: -0.2 }, angle)), rpm);
          expect(frobenius(other, m)).toBeGreaterThan(Math.SQRT2);
        }),
        { numRuns: 50 },
      );
    }
    const model = eulerInterpolationModel(stateOf('half'));
    expect(blendShape(model.keys, model.matrix.pose).kind).toBe('collapsed');
  });
});

describe('the pairs that show the problem, at t = ½', () => {
  it('detour: the angles (45°, 45°, 45°) are 33.68° from slerp’s 45° turn about y; det M = ½', () => {
    const model = eulerInterpolationModel(stateOf('detour'));
    expect(radToDeg(model.keys.theta)).toBeCloseTo(90, 9);
    expectQuatClose(model.slerp.pose.quat, { x: 0, y: Math.sin(22.5 * DEG), z: 0, w: Math.cos(22.5 * DEG) }, 1e-12);
    expect(deg(model.euler.offSlerp)!.toFixed(2)).toBe('33.68');
    expect(model.matrix.pose.det).toBeCloseTo(0.5, 12);
    expect(model.keys.flipped).toBe(false);
    expect(model.preset).toBe('detour');
  });

  it('wrap: 20° apart, but the Euler lerp turns 340° and is half a turn from slerp halfway; q is flipped', () => {
    const model = eulerInterpolationModel(stateOf('wrap'));
    expect(radToDeg(model.keys.theta)).toBeCloseTo(20, 9);
    expect(deg(model.euler.offSlerp)).toBeCloseTo(180, 6);
    for (const speed of model.tracks.euler.speeds) expect(radToDeg(speed!)).toBeCloseTo(340, 6);
    expect(model.keys.flipped).toBe(true);
    expectQuatClose(model.keys.qAligned, negate(model.keys.q), 0);
    expect(model.speedClipped).toBe(false);
  });

  it('gimbal: slerp crosses y = 90° halfway, where the angles lock; the Euler lerp is half a turn away', () => {
    const model = eulerInterpolationModel(stateOf('gimbal'));
    expect(radToDeg(model.keys.theta)).toBeCloseTo(20, 9);
    // The far key is the near key turned 20° more about its own y: y = 100°, read back as (180°, 80°, −150°).
    expectSameRotation(model.keys.q, eulerToQuat(anglesToRadians({ x: 0, y: 100, z: 30 }), 'xyz'), 1e-12);
    expect(quatToEuler(model.slerp.pose.quat, 'xyz').gimbalLock).toBe(true);
    expect(deg(model.euler.offSlerp)).toBeCloseTo(180, 6);
  });

  it('a state is recognized as a preset only when order and both keys match it', () => {
    expect(presetOf(stateOf('gimbal'))).toBe('gimbal');
    expect(presetOf({ ...stateOf('gimbal'), order: 'XYZ' })).toBeNull();
    expect(presetOf({ ...stateOf('wrap'), to: { x: 0, y: 40, z: -171 } })).toBeNull();
  });
});

describe('the speed plot’s scale', () => {
  it('ends on a round number above the shown curves, and clips the blend’s spike near a collapse', () => {
    const detour = eulerInterpolationModel(stateOf('detour'));
    const fastest = Math.max(...METHODS.flatMap((m) => detour.tracks[m].speeds.map((s) => radToDeg(s!))));
    expect(detour.speedTopDeg).toBeGreaterThanOrEqual(fastest);
    expect([1, 2, 2.5, 5]).toContain(detour.speedTopDeg / 10 ** Math.floor(Math.log10(detour.speedTopDeg)));
    expect(detour.speedClipped).toBe(false);
    // 179° apart: the blend turns about 2·tan(89.5°) ≈ 229 rad per unit of t near the middle, far above the rest.
    const near: EulerInterpolationState = {
      order: 'xyz',
      from: { x: 0, y: 0, z: 0 },
      to: { x: 0, y: 179, z: 0 },
      t: 0.5,
      show: ALL,
    };
    const model = eulerInterpolationModel(near);
    expect(model.speedClipped).toBe(true);
    expect(radToDeg(model.matrixTopSpeed!)).toBeGreaterThan(3 * model.speedTopDeg);
    // Without the blend nothing is clipped.
    expect(eulerInterpolationModel({ ...near, show: ['euler', 'slerp'] }).speedClipped).toBe(false);
    expect(eulerInterpolationModel({ ...near, show: ['euler', 'slerp'] }).matrixTopSpeed).toBeNull();
  });
});
