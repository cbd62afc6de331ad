import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  EULER_ORDERS,
  anglesToRadians,
  eulerToMatrix,
  factorAxes,
  quatToEuler,
  twinOrder,
  type EulerAngles,
  type EulerOrder,
} from '../../src/math/euler';
import { multiplyMat3, rotationX, rotationY, rotationZ } from '../../src/math/matrix';
import { angleBetween, conjugate, dot, multiply, rotateVector } from '../../src/math/quaternion';
import { degToRad, radToDeg, type Vec3 } from '../../src/math/vector';
import { expectMatClose, expectQuatClose, expectVecClose } from '../math/helpers';
import {
  CHART_SAMPLES,
  NEAR_LOCK_DEGREES,
  PROBE_DEGREES,
  SLERP_SPAN_DEGREES,
  anglesFor,
  collapsedForm,
  collapsedMatrix,
  dragTurn,
  evaluateSymbolic,
  gimbalModel,
  innerAxisOf,
  jumpForTurn,
  largestStep,
  lockStatus,
  orientation,
  orientationQuat,
  pathAt,
  publish,
  readBack,
  rigOrder,
  ringAngles,
  ringAxes,
  samplePath,
  slerpPath,
  symbolicCollapsed,
  wrapDegrees,
  type GimbalState,
} from '../../src/chapters/gimbal/model';
import { productTex } from '../../src/chapters/gimbal/tex';

const RUNS = { numRuns: 150 };
const deg = fc.double({ min: -180, max: 180, noNaN: true });
const orderArb = fc.constantFrom(...EULER_ORDERS);
const signArb = fc.constantFrom(1 as const, -1 as const);

const dot3 = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;

describe('the rig follows the order', () => {
  it('XYZ: outermost x, middle y, innermost z — the factors Rx·Ry·Rz left to right', () => {
    expect(factorAxes('XYZ')).toEqual(['x', 'y', 'z']);
    expect(factorAxes('YXZ')).toEqual(['y', 'x', 'z']);
    expect(factorAxes('ZXY')).toEqual(['z', 'x', 'y']);
  });

  it('a lowercase order is built as its uppercase twin (xyz ≡ ZYX: rings z, y, x)', () => {
    expect(factorAxes('xyz')).toEqual(['z', 'y', 'x']);
    expect(rigOrder('xyz')).toBe('ZYX');
    expect(rigOrder('YXZ')).toBe('YXZ');
    for (const order of EULER_ORDERS) {
      expect(factorAxes(order)).toEqual(factorAxes(twinOrder(order)));
      expect(factorAxes(rigOrder(order))).toEqual(factorAxes(order));
    }
  });

  it('the rings multiply out to the order’s matrix: R(outer)·R(middle)·R(inner) = eulerToMatrix', () => {
    const R = { x: rotationX, y: rotationY, z: rotationZ } as const;
    fc.assert(
      fc.property(orderArb, deg, deg, deg, (order, x, y, z) => {
        const a = { x, y, z };
        const [o, m, i] = factorAxes(order);
        const [ao, am, ai] = ringAngles(a, order);
        expect([ao, am, ai]).toEqual([a[o], a[m], a[i]]);
        const product = multiplyMat3(multiplyMat3(R[o](degToRad(ao)), R[m](degToRad(am))), R[i](degToRad(ai)));
        expectMatClose(product, eulerToMatrix(anglesToRadians(a), order));
      }),
      RUNS,
    );
  });
});

describe('lock detection per order', () => {
  it('the middle factor’s angle is the one that locks: y in XYZ, x in YXZ, z in XZY', () => {
    expect(lockStatus({ x: 30, y: 90, z: 20 }, 'XYZ').state).toBe('locked');
    expect(lockStatus({ x: 90, y: 30, z: 20 }, 'XYZ').state).toBe('free');
    expect(lockStatus({ x: 90, y: 30, z: 20 }, 'YXZ')).toMatchObject({ state: 'locked', middle: 'x' });
    expect(lockStatus({ x: 30, y: 90, z: 20 }, 'YXZ').state).toBe('free');
    expect(lockStatus({ x: 10, y: 20, z: -90 }, 'XZY')).toMatchObject({ state: 'locked', middle: 'z', sign: -1 });
  });

  it('every order locks at its middle angle ±90° and nowhere else among the three angles', () => {
    for (const order of EULER_ORDERS) {
      for (const sign of [1, -1] as const) {
        const [o, m, i] = factorAxes(order);
        expect(lockStatus(anglesFor(order, 40, sign * 90, -25), order)).toMatchObject({
          state: 'locked',
          middle: m,
          sign,
        });
        // The outer angles at 90° do not lock.
        const outerAt90 = { x: 0, y: 0, z: 0, [o]: 90, [i]: -90, [m]: 10 } as EulerAngles;
        expect(lockStatus(outerAt90, order).state).toBe('free');
      }
    }
  });

  it('lock within GIMBAL_LOCK_THRESHOLD: 89.98° is locked, 89.97° is only near, and it agrees with quatToEuler', () => {
    for (const order of EULER_ORDERS) {
      for (const [middle, expected] of [
        [89.98, 'locked'],
        [-89.98, 'locked'],
        [90.02, 'locked'],
        [89.97, 'near'],
        [-90.03, 'near'],
      ] as const) {
        const a = anglesFor(order, 30, middle, 20);
        expect(lockStatus(a, order).state, `${order} ${middle}`).toBe(expected);
        // The badge means what quatToEuler reports.
        expect(quatToEuler(orientationQuat(a, order), order).gimbalLock, `${order} ${middle}`).toBe(
          expected === 'locked',
        );
      }
    }
  });

  it(`"near" is within ${NEAR_LOCK_DEGREES}° of ±90°, inclusive, on both sides and both signs`, () => {
    const status = (m: number) => lockStatus(anglesFor('XYZ', 0, m, 0), 'XYZ');
    expect(status(85)).toMatchObject({ state: 'near', distance: 5 });
    expect(status(95).state).toBe('near');
    expect(status(-85).state).toBe('near');
    expect(status(84.99).state).toBe('free');
    expect(status(-95.01).state).toBe('free');
    expect(status(45)).toMatchObject({ state: 'free', distance: 45 });
    expect(status(-180).distance).toBe(90);
  });
});

describe('the collapsed matrix', () => {
  it('the lecture’s XYZ case at β = +90°: [[0, 0, 1], [sin(α+γ), cos(α+γ), 0], [−cos(α+γ), sin(α+γ), 0]]', () => {
    const form = collapsedForm({ x: 30, y: 90, z: 20 }, 'XYZ')!;
    expect(form).toMatchObject({ combination: 'sum', sign: 1, left: 'x', right: 'z', middle: 'y', degrees: 50 });
    const s = Math.sin(degToRad(50)),
      c = Math.cos(degToRad(50));
    expectMatClose(form.matrix, [0, 0, 1, s, c, 0, -c, s, 0]);
    expect(form.symbolic).toEqual([
      { coef: 0, term: 'one' },
      { coef: 0, term: 'one' },
      { coef: 1, term: 'one' },
      { coef: 1, term: 'sin' },
      { coef: 1, term: 'cos' },
      { coef: 0, term: 'one' },
      { coef: -1, term: 'cos' },
      { coef: 1, term: 'sin' },
      { coef: 0, term: 'one' },
    ]);
    expect(form.sin.toFixed(4)).toBe('0.7660');
    expect(form.cos.toFixed(4)).toBe('0.6428');
    // And it is the matrix of the angles themselves.
    expectMatClose(form.matrix, orientation({ x: 30, y: 90, z: 20 }, 'XYZ'));
  });

  it('XYZ at β = −90° keeps the difference α − γ', () => {
    const form = collapsedForm({ x: 30, y: -90, z: 20 }, 'XYZ')!;
    expect(form).toMatchObject({ combination: 'difference', sign: -1, degrees: 10 });
    expectMatClose(form.matrix, orientation({ x: 40, y: -90, z: 30 }, 'XYZ'));
  });

  it('YXZ locks in α (about x) and keeps β − γ at +90°', () => {
    const form = collapsedForm({ x: 90, y: 70, z: 20 }, 'YXZ')!;
    expect(form).toMatchObject({ combination: 'difference', middle: 'x', left: 'y', right: 'z', degrees: 50 });
  });

  it('for all 12 orders at ±90°, the collapsed matrix equals eulerToMatrix for any outer angles', () => {
    fc.assert(
      fc.property(orderArb, signArb, deg, deg, (order, sign, left, right) => {
        const a = anglesFor(order, left, sign * 90, right);
        const form = collapsedForm(a, order)!;
        expect(form).not.toBeNull();
        const truth = eulerToMatrix(anglesToRadians(a), order);
        expectMatClose(form.matrix, truth, 1e-12);
        expectMatClose(evaluateSymbolic(form.symbolic, degToRad(form.degrees)), truth, 1e-12);
        // Only the combination matters: shifting both outer angles so that it stays gives the same matrix.
        const shift = 37;
        const same =
          form.combination === 'sum'
            ? anglesFor(order, left + shift, sign * 90, right - shift)
            : anglesFor(order, left + shift, sign * 90, right + shift);
        expectMatClose(eulerToMatrix(anglesToRadians(same), order), truth, 1e-12);
      }),
      RUNS,
    );
  });

  it('DESIGN’s rule: sum at +90° for XYZ, YZX, ZXY (and their lowercase twins), difference for the others; −90° the other way', () => {
    const sumAtPlus = new Set<EulerOrder>(['XYZ', 'YZX', 'ZXY', 'zyx', 'xzy', 'yxz']);
    for (const order of EULER_ORDERS) {
      const plus = collapsedForm(anglesFor(order, 10, 90, 20), order)!;
      const minus = collapsedForm(anglesFor(order, 10, -90, 20), order)!;
      expect(plus.combination, order).toBe(sumAtPlus.has(order) ? 'sum' : 'difference');
      expect(minus.combination, order).toBe(sumAtPlus.has(order) ? 'difference' : 'sum');
      expect(plus.degrees).toBe(sumAtPlus.has(order) ? 30 : -10);
    }
  });

  it('every symbolic entry is 0, ±1, ±sin φ or ±cos φ, and each of sin and cos appears twice', () => {
    for (const order of EULER_ORDERS) {
      for (const sign of [1, -1] as const) {
        const entries = symbolicCollapsed(order, sign);
        expect(entries.filter((e) => e.term === 'sin' && e.coef !== 0)).toHaveLength(2);
        expect(entries.filter((e) => e.term === 'cos' && e.coef !== 0)).toHaveLength(2);
        expect(entries.filter((e) => e.term === 'one' && e.coef !== 0)).toHaveLength(1);
        fc.assert(
          fc.property(fc.double({ min: -7, max: 7, noNaN: true }), (phi) =>
            expectMatClose(evaluateSymbolic(entries, phi), collapsedMatrix(phi, order, sign), 1e-12),
          ),
          { numRuns: 20 },
        );
      }
    }
  });

  it('is null out of lock, including just outside the threshold', () => {
    expect(collapsedForm({ x: 30, y: 89.97, z: 20 }, 'XYZ')).toBeNull();
    expect(collapsedForm({ x: 30, y: 45, z: 20 }, 'XYZ')).toBeNull();
    expect(collapsedForm({ x: 30, y: 89.98, z: 20 }, 'XYZ')).not.toBeNull();
  });
});

describe('the lost axis and the blocked one', () => {
  it('in lock the inner ring’s axis lies on the outer ring’s axis: same direction for the sum, opposite for the difference', () => {
    fc.assert(
      fc.property(orderArb, signArb, deg, deg, (order, sign, left, right) => {
        const a = anglesFor(order, left, sign * 90, right);
        const axes = ringAxes(a, order);
        const along = dot3(axes.inner, axes.outer);
        expect(Math.abs(Math.abs(along) - 1), `inner·outer = ${along}`).toBeLessThan(1e-12);
        expect(Math.sign(along)).toBe(collapsedForm(a, order)!.combination === 'sum' ? 1 : -1);
      }),
      RUNS,
    );
  });

  it('the blocked axis is perpendicular to every ring axis in lock, and to the outer and middle ones always', () => {
    fc.assert(
      fc.property(orderArb, deg, deg, deg, (order, l, m, r) => {
        const axes = ringAxes(anglesFor(order, l, m, r), order);
        expect(Math.abs(dot3(axes.blocked, axes.outer)), 'blocked·outer').toBeLessThan(1e-12);
        expect(Math.abs(dot3(axes.blocked, axes.middle)), 'blocked·middle').toBeLessThan(1e-12);
        const locked = ringAxes(anglesFor(order, l, 90, r), order);
        expect(Math.abs(dot3(locked.blocked, locked.inner)), 'blocked·inner in lock').toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('the ring axes are where the rig puts them: the inner axis is the teapot’s own axis of the innermost factor', () => {
    fc.assert(
      fc.property(orderArb, deg, deg, deg, (order, x, y, z) => {
        const a = { x, y, z };
        const inner = ringAxes(a, order).inner;
        const viaQuat = innerAxisOf(orientationQuat(a, order), order);
        expectVecClose(inner, viaQuat, 1e-12);
      }),
      RUNS,
    );
  });

  it(`in lock, a ${PROBE_DEGREES}° turn about the blocked axis needs a 90° jump of the outer angles (XYZ, α = 30°, γ = 20°)`, () => {
    const jump = jumpForTurn({ x: 30, y: 90, z: 20 }, 'XYZ');
    expect(jump.after.x).toBeCloseTo(-60, 9);
    expect(jump.after.y).toBeCloseTo(89, 9);
    expect(jump.after.z).toBeCloseTo(110, 9);
    expect(jump.change.x).toBeCloseTo(-90, 9);
    expect(jump.change.z).toBeCloseTo(90, 9);
    expect(jump.leastOuterChange).toBeCloseTo(90, 9);
  });

  it('in every order and sign, the read-back after the probe reproduces the turned pose, and both Euler solutions jump ≈ 90°', () => {
    fc.assert(
      fc.property(orderArb, signArb, deg, deg, (order, sign, left, right) => {
        const a = anglesFor(order, left, sign * 90, right);
        const jump = jumpForTurn(a, order);
        const turned = orientationQuat(jump.after, order);
        // The turned pose is 1° from the locked one, about the blocked axis.
        expect(radToDeg(angleBetween(turned, orientationQuat(a, order)))).toBeCloseTo(PROBE_DEGREES, 6);
        expect(jump.leastOuterChange).toBeGreaterThan(89);
        expect(jump.leastOuterChange).toBeLessThan(91);
      }),
      RUNS,
    );
  });

  it('out of lock, the same probe costs little (the inner ring has a share of that axis)', () => {
    const jump = jumpForTurn({ x: 30, y: 20, z: 20 }, 'XYZ');
    expect(jump.leastOuterChange).toBeLessThan(2);
  });
});

describe('the quaternion path', () => {
  it('passes the current pose at t = 0.5, turning at a constant rate about the blocked axis', () => {
    fc.assert(
      fc.property(orderArb, deg, deg, deg, (order, x, y, z) => {
        const a = { x, y, z };
        const path = slerpPath(a, order);
        const mid = pathAt(path, 0.5);
        expect(angleBetween(mid, orientationQuat(a, order))).toBeLessThan(1e-9);
        expect(radToDeg(angleBetween(path.from, path.to))).toBeCloseTo(2 * SLERP_SPAN_DEGREES, 9);
        // From any t to any other the turn is about the blocked axis: the relative rotation leaves that axis where it is.
        const relative = multiply(pathAt(path, 0.8), conjugate(pathAt(path, 0.2)));
        const moved = rotateVector(relative, path.axis);
        expectVecClose(moved, path.axis, 1e-12);
        expect(radToDeg(angleBetween(pathAt(path, 0.8), pathAt(path, 0.2)))).toBeCloseTo(
          0.6 * 2 * SLERP_SPAN_DEGREES,
          9,
        );
        const steps = largestStep(samplePath(path, order, 41), order);
        expect(steps.quaternion).toBeCloseTo((2 * SLERP_SPAN_DEGREES) / 40, 9);
      }),
      { numRuns: 60 },
    );
  });

  it('the Euler angles read back reproduce each pose, but jump by 180° at the lock', () => {
    const order: EulerOrder = 'XYZ';
    const path = slerpPath({ x: 30, y: 90, z: 20 }, order);
    const samples = samplePath(path, order, 181);
    for (const s of samples) expect(angleBetween(orientationQuat(s.euler, order), s.q)).toBeLessThan(1e-6);
    const before = samples[89]!.euler;
    const after = samples[91]!.euler;
    expect(Math.abs(wrapDegrees(after.x - before.x))).toBeGreaterThan(179);
    expect(largestStep(samples, order).euler).toBeGreaterThan(100);
    // The quaternion itself changes by the same 0.5° at every step.
    for (let i = 1; i < samples.length; i++)
      expect(radToDeg(angleBetween(samples[i - 1]!.q, samples[i]!.q))).toBeCloseTo(0.5, 9);
    // Its components are continuous: no sample jumps in 4D.
    for (let i = 1; i < samples.length; i++) expect(dot(samples[i - 1]!.q, samples[i]!.q)).toBeGreaterThan(0.9999);
  });

  it('near the lock the outer angles swing fast (about 1/sin(distance) times the turn); far from it they do not', () => {
    const swing = (beta: number) => {
      const path = slerpPath({ x: 30, y: beta, z: 20 }, 'XYZ');
      const samples = samplePath(path, 'XYZ', 2001);
      const { euler, quaternion } = largestStep(samples, 'XYZ');
      return euler / quaternion;
    };
    expect(swing(89)).toBeGreaterThan(50);
    expect(swing(89)).toBeLessThan(60);
    expect(swing(85)).toBeGreaterThan(10);
    expect(swing(85)).toBeLessThan(13);
    expect(swing(45)).toBeLessThan(1.5);
  });

  it('readBack follows quatToEuler in degrees', () => {
    const q = orientationQuat({ x: 10, y: 20, z: 30 }, 'ZXY');
    const r = readBack(q, 'ZXY');
    expect(r.gimbalLock).toBe(false);
    expect(r.anglesDeg.x).toBeCloseTo(10, 9);
    expect(r.anglesDeg.y).toBeCloseTo(20, 9);
    expect(r.anglesDeg.z).toBeCloseTo(30, 9);
  });
});

describe('drag to turn', () => {
  it('turns the pose about a world axis and reads the angles back to 0.01°', () => {
    const start = orientationQuat({ x: 0, y: 0, z: 0 }, 'XYZ');
    const turned = dragTurn(start, { x: 0, y: 2, z: 0 }, degToRad(40), 'XYZ')!;
    expect(turned.anglesDeg).toEqual({ x: 0, y: 40, z: 0 });
    expect(dragTurn(start, { x: 0, y: 0, z: 0 }, 1, 'XYZ')).toBeNull();
    expect(dragTurn(start, { x: 1, y: 0, z: 0 }, 0, 'XYZ')).toBeNull();
  });

  it('the rounded angles give the turned pose to within the rounding', () => {
    fc.assert(
      fc.property(orderArb, deg, deg, deg, fc.double({ min: -1, max: 1, noNaN: true }), (order, x, y, z, angle) => {
        const start = orientationQuat({ x, y, z }, order);
        const turned = dragTurn(start, { x: 0.3, y: -0.5, z: 0.8 }, angle, order);
        if (!turned) return;
        expect(angleBetween(orientationQuat(turned.anglesDeg, order), turned.q)).toBeLessThan(1e-3);
      }),
      RUNS,
    );
  });
});

describe('helpers', () => {
  it('wrapDegrees keeps the slider range and never gives −0', () => {
    expect(wrapDegrees(190)).toBe(-170);
    expect(wrapDegrees(-190)).toBe(170);
    expect(wrapDegrees(180)).toBe(-180);
    expect(Object.is(wrapDegrees(-360), 0)).toBe(true);
    expect(wrapDegrees(45)).toBe(45);
  });
});

describe('the chapter model', () => {
  const state = (patch: Partial<GimbalState> = {}): GimbalState => ({
    order: 'XYZ',
    x: 30,
    y: 90,
    z: 20,
    drive: 'euler',
    t: 0,
    ...patch,
  });

  it('the lecture’s case: locked, the collapsed form, the jump, and the inner ring’s turn that matches the outer one', () => {
    const model = gimbalModel(state());
    expect(model.axes).toEqual(['x', 'y', 'z']);
    expect(model.status.state).toBe('locked');
    expect(model.shown).toEqual({ x: 30, y: 90, z: 20 });
    expect(model.form).toMatchObject({ combination: 'sum', degrees: 50 });
    expect(model.combination).toBe('sum');
    expect(model.innerTurn).toBe(30);
    expect(model.jump!.leastOuterChange).toBeCloseTo(90, 9);
    expectMatClose(model.matrix, orientation(model.shown, 'XYZ'));
    expectQuatClose(model.quat, orientationQuat(model.shown, 'XYZ'));
    expect(model.rings).toEqual([degToRad(30), degToRad(90), degToRad(20)]);
    // At −90° the difference survives, so the inner ring turns the other way for the same motion.
    expect(gimbalModel(state({ y: -90 })).innerTurn).toBe(-30);
  });

  it('out of lock there is no collapsed form and no jump', () => {
    const model = gimbalModel(state({ y: 45 }));
    expect(model.status.state).toBe('free');
    expect(model.form).toBeNull();
    expect(model.jump).toBeNull();
  });

  it('with the quaternion driving, the rig shows the angles read back from the slerp at t', () => {
    const model = gimbalModel(state({ drive: 'quat', t: 0.49 }));
    expectQuatClose(model.quat, pathAt(slerpPath({ x: 30, y: 90, z: 20 }, 'XYZ'), 0.49));
    expect(model.shown).toEqual(model.readBack.anglesDeg);
    expect(model.shown.x).toBeCloseTo(120, 9);
    expect(model.shown.y).toBeCloseTo(89.1, 9);
    expect(model.shown.z).toBeCloseTo(-70, 9);
    expect(model.status.state).toBe('near');
    // The sliders' angles stay the slerp's pose at t = 0.5.
    expect(model.anglesDeg).toEqual({ x: 30, y: 90, z: 20 });
  });

  it('keeps the path and its samples while only t changes (the slerp plays without resampling)', () => {
    const a = gimbalModel(state({ drive: 'quat', t: 0.2 }));
    const b = gimbalModel(state({ drive: 'quat', t: 0.7 }));
    expect(b.samples).toBe(a.samples);
    expect(b.trace).toBe(a.trace);
    expect(a.samples).toHaveLength(CHART_SAMPLES);
    expect(gimbalModel(state({ x: 31 })).samples).not.toBe(a.samples);
  });

  it('prints the product as the lecture writes it: R = R_x(α) R_y(β) R_z(γ) = R_x(30.00°)… = (M)', () => {
    const model = gimbalModel(state());
    const tex = productTex(model.factors, model.matrix);
    expect(
      tex.startsWith(
        '\\begin{aligned} R &= R_x(\\alpha)\\,R_y(\\beta)\\,R_z(\\gamma) \\\\ &= R_x(30.00^\\circ)\\,R_y(90.00^\\circ)\\,R_z(20.00^\\circ) \\\\ &= \\begin{pmatrix}',
      ),
    ).toBe(true);
    expect(tex.endsWith('\\end{pmatrix} \\end{aligned}')).toBe(true);
    // A lowercase order multiplies its factors the other way: xyz is Rz·Ry·Rx.
    const xyz = gimbalModel(state({ order: 'xyz' }));
    expect(productTex(xyz.factors, xyz.matrix)).toContain(
      'R &= R_z(\\gamma)\\,R_y(\\beta)\\,R_x(\\alpha) \\\\ &= R_z(20.00^\\circ)\\,R_y(90.00^\\circ)\\,R_x(30.00^\\circ)',
    );
  });

  it('publishes what the tests read: lock, the middle axis, the matrix, the read-back', () => {
    const published = publish(gimbalModel(state()));
    expect(published).toMatchObject({
      lock: 'locked',
      middle: 'y',
      collapsed: { combination: 'sum', sign: 1, degrees: 50 },
    });
    expect(publish(gimbalModel(state({ y: 10 })))).toMatchObject({ lock: 'free', collapsed: null, jump: null });
  });
});
