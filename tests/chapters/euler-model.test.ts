import { describe, expect, it } from 'vitest';
import { EULER_ORDERS, anglesToRadians, eulerToMatrix, factorAxes, rotationSequence } from '../../src/math/euler';
import { eulerLocal, eulerModel, orientation, poseAfter, readings } from '../../src/chapters/euler/model';
import { expectMatClose, matDiff } from '../math/helpers';

const lecture = { x: 45, y: 60, z: -45 };

describe('euler chapter model', () => {
  it('multiplies the factors as DESIGN says: xyz → Rz·Ry·Rx, XYZ → Rx·Ry·Rz', () => {
    expect(factorAxes('xyz')).toEqual(['z', 'y', 'x']);
    expect(factorAxes('XYZ')).toEqual(['x', 'y', 'z']);
    expect(factorAxes('yxz')).toEqual(['z', 'x', 'y']);
    expect(rotationSequence('ZYX')).toEqual(['z', 'y', 'x']);
  });

  it('states both readings of an order', () => {
    expect(readings('xyz')).toEqual({ fixed: ['x', 'y', 'z'], body: ['Z', 'Y′', 'X″'] });
    expect(readings('ZYX')).toEqual({ fixed: ['x', 'y', 'z'], body: ['Z', 'Y′', 'X″'] });
    expect(readings('yxz')).toEqual({ fixed: ['y', 'x', 'z'], body: ['Z', 'X′', 'Y″'] });
  });

  it('shows the lecture matrix for order xyz, x = 45, y = 60, z = −45', () => {
    const r2 = Math.SQRT2,
      r3 = Math.sqrt(3);
    const slide = [r2 / 4, (2 + r3) / 4, (-2 + r3) / 4, -r2 / 4, (2 - r3) / 4, (-2 - r3) / 4, -r3 / 2, r2 / 4, r2 / 4];
    expectMatClose(orientation(lecture, 'xyz'), slide);
  });

  it('ends every step-through at the concatenated matrix, in every order', () => {
    for (const order of EULER_ORDERS)
      expectMatClose(poseAfter(lecture, order, 3), eulerToMatrix(anglesToRadians(lecture), order));
  });

  it('passes through different poses in the two readings of one matrix', () => {
    // xyz first turns about the fixed x axis; its twin ZYX first about Z.
    expect(matDiff(poseAfter(lecture, 'xyz', 1), poseAfter(lecture, 'ZYX', 1))).toBeGreaterThan(0.1);
    expectMatClose(poseAfter(lecture, 'xyz', 3), poseAfter(lecture, 'ZYX', 3));
  });

  it('interpolates a step: half of the first rotation is the rotation by half the angle', () => {
    expectMatClose(poseAfter(lecture, 'xyz', 0, 0.5), poseAfter({ x: 22.5, y: 0, z: 0 }, 'xyz', 1));
    expectMatClose(poseAfter(lecture, 'xyz', 0), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('derives the pose, the faint copies on the way and the comparison from one state', () => {
    const base = {
      order: 'xyz',
      ...lecture,
      compare: 'ZYX',
      step: 3,
      trail: true,
      link: true,
      columns: false,
    } as const;
    const halfway = eulerModel({ ...base, progress: 2.5 });
    expect(halfway.ghosts).toHaveLength(2);
    expectMatClose(halfway.ghosts[1]!, poseAfter(lecture, 'xyz', 2));
    expectMatClose(halfway.pose, poseAfter(lecture, 'xyz', 2, 0.5));
    // ZYX is xyz read the other way: the same matrix.
    expect(halfway.differs).toBe(false);
    expect(eulerModel({ ...base, compare: 'yxz', progress: 3 }).differs).toBe(true);
    expect(eulerModel({ ...base, progress: 3, trail: false }).ghosts).toEqual([]);
    expect(halfway.factors.map((f) => f.axis)).toEqual(['z', 'y', 'x']);
  });

  it('shows the step’s pose whenever no step animation runs: the step is the one source of it', () => {
    const base = { order: 'xyz', ...lecture, compare: 'ZYX', trail: false, link: true, columns: false } as const;
    for (const step of [0, 1, 2, 3]) {
      const model = eulerModel({ ...base, step, progress: null });
      expectMatClose(model.pose, poseAfter(lecture, 'xyz', step));
    }
    // A link opens at its step with nothing running.
    expect(eulerLocal()).toEqual({ progress: null, trail: false });
    // While an animation runs, its progress is shown instead.
    expectMatClose(eulerModel({ ...base, step: 1, progress: 1.5 }).pose, poseAfter(lecture, 'xyz', 1, 0.5));
  });
});
