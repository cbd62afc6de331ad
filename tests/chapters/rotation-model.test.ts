import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseParams, serializeParams } from '../../src/app/params';
import { conjugate, fromAxisAngle, multiply, negate, rotateVector, type Quat } from '../../src/math/quaternion';
import type { Vec3 } from '../../src/math/vector';
import { fmtQuat, fmtVec } from '../../src/ui/format';
import {
  DEFAULT_R_ANGLE,
  EXAMPLE,
  SNAP_DEGREES,
  axisAngleRotation,
  axisInfo,
  composition,
  cover,
  draggedAxis,
  fullTurnAway,
  params,
  publishRotation,
  rotationModel,
  sandwich,
  turnMarker,
  turnState,
  type RotationState,
} from '../../src/chapters/rotation/model';
import { DEG, axis, expectQuatClose, expectSameRotation, expectVecClose, unitQuat, vec3 } from '../math/helpers';

const RUNS = { numRuns: 200 };
const degrees = (max = 720) => fc.double({ min: -max, max, noNaN: true });
const pVector = () => vec3(5).filter((v) => Math.hypot(v.x, v.y, v.z) > 1e-3);
const defaults = (): RotationState => parseParams(params, new URLSearchParams()).state;
const state = (patch: Partial<RotationState>): RotationState => ({ ...defaults(), ...patch });
const cross = (a: Vec3, b: Vec3): Vec3 => ({
  x: a.y * b.z - a.z * b.y,
  y: a.z * b.x - a.x * b.z,
  z: a.x * b.y - a.y * b.x,
});
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;
const pure = (v: Vec3): Quat => ({ ...v, w: 0 });

describe('the brief’s example: 90° about z', () => {
  const model = rotationModel(state({ ...EXAMPLE }));

  it('gives q = (0, 0, 0.7071, 0.7071) and turns (1, 0, 0) into (0, 1, 0)', () => {
    expect(fmtQuat(model.rotation.q)).toBe('(0.0000, 0.0000, 0.7071, 0.7071)');
    expect(model.rotation.halfDeg).toBe(45);
    expect(fmtVec(model.pPrime)).toBe('(0.0000, 1.0000, 0.0000)');
    expect(fmtVec(model.product.rotated)).toBe('(0.0000, 1.0000, 0.0000)');
  });

  it('multiplies out q p q* step by step: p = (1, 0, 0, 0), q p = (0.7071, 0.7071, 0, 0), (q p) q* = (0, 1, 0, 0)', () => {
    expect(fmtQuat(model.product.p)).toBe('(1.0000, 0.0000, 0.0000, 0.0000)');
    expect(fmtQuat(model.product.qp)).toBe('(0.7071, 0.7071, 0.0000, 0.0000)');
    expect(fmtQuat(model.product.qConj)).toBe('(0.0000, 0.0000, -0.7071, 0.7071)');
    expect(fmtQuat(model.product.result)).toBe('(0.0000, 1.0000, 0.0000, 0.0000)');
  });

  it('has a unit axis already, and sweeps the unit circle about z', () => {
    expect(model.rotation.axis.wasUnit).toBe(true);
    expect(model.sweep.radius).toBe(1);
    expect(model.sweep.centre).toEqual({ x: 0, y: 0, z: 0 });
  });
});

describe('the default: 90° about (1, 1, 0), which is not unit', () => {
  const model = rotationModel(defaults());

  it('divides the axis by its length √2, as the lecture does, and says so', () => {
    expect(model.rotation.axis.wasUnit).toBe(false);
    expect(model.rotation.axis.length).toBeCloseTo(Math.SQRT2, 15);
    expect(fmtVec(model.rotation.axis.unit)).toBe('(0.7071, 0.7071, 0.0000)');
  });

  it('gives q = (sin 45°·u, cos 45°) = (0.5, 0.5, 0, 0.7071) and p′ = (0.5, 0.5, −0.7071)', () => {
    expect(fmtQuat(model.rotation.q)).toBe('(0.5000, 0.5000, 0.0000, 0.7071)');
    expect(model.rotation.sinHalf).toBeCloseTo(Math.SQRT1_2, 15);
    expect(fmtVec(model.pPrime)).toBe('(0.5000, 0.5000, -0.7071)');
  });
});

describe('the axis', () => {
  it('counts as unit within the 4 decimals shown, and is divided by its length otherwise', () => {
    expect(axisInfo({ x: 0, y: 0, z: 1.00004 }).wasUnit).toBe(true);
    expect(axisInfo({ x: 0, y: 0, z: 1.0001 }).wasUnit).toBe(false);
    const big = axisInfo({ x: 0, y: 3, z: 4 });
    expect(big.length).toBe(5);
    expect(big.unit).toEqual({ x: 0, y: 0.6, z: 0.8 });
  });

  it('from a drag: the unit direction, put exactly on ±x, ±y, ±z within the snap angle', () => {
    expect(draggedAxis({ x: 0.02, y: 0, z: 2 })).toEqual({ x: 0, y: 0, z: 1 });
    expect(draggedAxis({ x: 0, y: -3, z: 0.1 })).toEqual({ x: 0, y: -1, z: 0 });
    const off = Math.tan((SNAP_DEGREES + 0.5) * DEG);
    const free = draggedAxis({ x: off, y: 0, z: 1 })!;
    expect(free.z).toBeLessThan(1);
    expect(Math.hypot(free.x, free.y, free.z)).toBeCloseTo(1, 15);
    expect(draggedAxis({ x: 0, y: 0, z: 0 })).toBeNull();
    expect(draggedAxis({ x: NaN, y: 0, z: 1 })).toBeNull();
  });
});

describe('q p q*', () => {
  it('is a pure quaternion whose imaginary part is rotateVector(q, p), for any unit q', () => {
    fc.assert(
      fc.property(unitQuat(), pVector(), (q, p) => {
        const s = sandwich(q, p);
        expect(Math.abs(s.result.w)).toBeLessThan(1e-12);
        expectVecClose(s.rotated, rotateVector(q, p), 1e-12);
        expectQuatClose(s.qp, multiply(q, pure(p)), 0);
      }),
      RUNS,
    );
  });

  it('keeps the length of p, and the part of p along u', () => {
    fc.assert(
      fc.property(axis(), degrees(), pVector(), (u, theta, p) => {
        const model = rotationModel(state({ axis: u, angle: theta, p }));
        const n = Math.hypot(u.x, u.y, u.z);
        const unit = { x: u.x / n, y: u.y / n, z: u.z / n };
        expect(Math.hypot(model.pPrime.x, model.pPrime.y, model.pPrime.z)).toBeCloseTo(Math.hypot(p.x, p.y, p.z), 10);
        expect(dot(model.pPrime, unit)).toBeCloseTo(dot(p, unit), 10);
      }),
      RUNS,
    );
  });
});

describe('the double cover', () => {
  it('(u, θ) and (−u, −θ) give the same q, component by component', () => {
    fc.assert(
      fc.property(axis(), degrees(), pVector(), (u, theta, p) => {
        const rotation = axisAngleRotation(u, theta);
        const c = cover(rotation, p);
        expectQuatClose(c.flipped.q, rotation.q, 1e-15);
        expect(c.flipped.angleDeg).toBe(-theta);
        expectVecClose(
          c.flipped.axis.unit,
          { x: -rotation.axis.unit.x, y: -rotation.axis.unit.y, z: -rotation.axis.unit.z },
          0,
        );
      }),
      RUNS,
    );
  });

  it('q and −q turn p to the same p′', () => {
    fc.assert(
      fc.property(axis(), degrees(), pVector(), (u, theta, p) => {
        const rotation = axisAngleRotation(u, theta);
        const c = cover(rotation, p);
        expectQuatClose(c.negQ, negate(rotation.q), 0);
        expectVecClose(c.negRotated, rotateVector(rotation.q, p), 1e-12);
      }),
      RUNS,
    );
  });

  it('a full turn away gives −q and stays within ±720°', () => {
    fc.assert(
      fc.property(axis(), degrees(), pVector(), (u, theta, p) => {
        const c = cover(axisAngleRotation(u, theta), p);
        expect(Math.abs(c.away.angleDeg - theta)).toBe(360);
        expect(Math.abs(c.away.angleDeg)).toBeLessThanOrEqual(720);
        expectQuatClose(c.away.q, negate(fromAxisAngle(u, theta * DEG)), 1e-12);
      }),
      RUNS,
    );
    expect([0, 90, -90, 359, 360, 400, -400, 720, -720].map(fullTurnAway)).toEqual([
      360, 450, -450, 719, 0, 40, -40, 360, -360,
    ]);
  });

  it('says where θ stands against full turns', () => {
    expect([0, 120, -359.99, 360, -360, 361, 719.99, 720, -720].map(turnState)).toEqual([
      'zero',
      'less',
      'less',
      'full',
      'full',
      'past',
      'past',
      'double',
      'double',
    ]);
  });

  it('at θ = 360° q = −1 and p is back where it started; at 720° q = 1 again', () => {
    const full = rotationModel(state({ angle: 360 }));
    expectQuatClose(full.rotation.q, { x: 0, y: 0, z: 0, w: -1 }, 1e-15);
    expectVecClose(full.pPrime, full.p, 1e-15);
    expect(full.dial.point[0]).toBe(-1);
    const twice = rotationModel(state({ angle: 720 }));
    expectQuatClose(twice.rotation.q, { x: 0, y: 0, z: 0, w: 1 }, 1e-15);
  });

  it('reads q back (toAxisAngle) as an angle in [0°, 360°]: −90° about z comes back as 90° about −z', () => {
    const c = cover(axisAngleRotation({ x: 0, y: 0, z: 1 }, -90), { x: 1, y: 0, z: 0 });
    expect(c.readBack.angleDeg).toBeCloseTo(90, 12);
    expectVecClose(c.readBack.axis, { x: 0, y: 0, z: -1 }, 1e-15);
  });
});

describe('composition: r after q', () => {
  const q = axisAngleRotation({ x: 0, y: 0, z: 1 }, 90);
  const r = axisAngleRotation({ x: 1, y: 0, z: 0 }, 90);
  const p = { x: 1, y: 0, z: 0 };
  const c = composition(q.q, p, rotateVector(q.q, p), r);

  it('90° about z, then 90° about x: rq = (0.5, −0.5, 0.5, 0.5) takes x to y to z; qr takes x to x to y', () => {
    expect(fmtQuat(c.rq)).toBe('(0.5000, -0.5000, 0.5000, 0.5000)');
    expect(fmtQuat(c.qr)).toBe('(0.5000, 0.5000, 0.5000, 0.5000)');
    expect(fmtVec(c.rqRotated)).toBe('(0.0000, 0.0000, 1.0000)');
    expect(fmtVec(c.rFirst)).toBe('(1.0000, 0.0000, 0.0000)');
    expect(fmtVec(c.qrRotated)).toBe('(0.0000, 1.0000, 0.0000)');
    expect(c.commute).toBe(false);
    expect(c.apart).toBeCloseTo(120, 10);
  });

  it('the lecture’s three lines multiply out to one (p″, 0), and q* r* = (rq)*', () => {
    fc.assert(
      fc.property(axis(), degrees(), axis(), degrees(), pVector(), (u, theta, v, phi, pv) => {
        const qq = axisAngleRotation(u, theta).q;
        const pPrime = rotateVector(qq, pv);
        const cc = composition(qq, pv, pPrime, axisAngleRotation(v, phi));
        for (const step of cc.steps) {
          expect(Math.abs(step.w)).toBeLessThan(1e-12);
          expectVecClose(step, cc.rqRotated, 1e-12);
        }
        expectQuatClose(cc.qConjRConj, conjugate(cc.rq), 1e-15);
        expectVecClose(cc.rqRotated, rotateVector(cc.r.q, pPrime), 1e-12);
        expectVecClose(cc.qrRotated, rotateVector(qq, rotateVector(cc.r.q, pv)), 1e-12);
      }),
      RUNS,
    );
  });

  it('rq and qr are the same rotation about one axis, or for half turns about perpendicular axes (qr = −rq)', () => {
    const same = composition(q.q, p, rotateVector(q.q, p), axisAngleRotation({ x: 0, y: 0, z: 2 }, 30));
    expect(same.commute).toBe(true);
    const hx = axisAngleRotation({ x: 1, y: 0, z: 0 }, 180);
    const hy = axisAngleRotation({ x: 0, y: 1, z: 0 }, 180);
    const halves = composition(hx.q, p, rotateVector(hx.q, p), hy);
    expect(halves.commute).toBe(true);
    expectQuatClose(halves.qr, negate(halves.rq), 1e-15);
    expectSameRotation(halves.qr, halves.rq, 1e-15);
  });
});

describe('the model of a state', () => {
  it('has no second rotation until rangle is given, and then composes in the chosen order', () => {
    expect(rotationModel(defaults()).second).toBeNull();
    const base = { ...EXAMPLE, raxis: { x: 1, y: 0, z: 0 }, rangle: DEFAULT_R_ANGLE };
    const rq = rotationModel(state(base));
    expect(fmtQuat(rq.pose)).toBe('(0.5000, -0.5000, 0.5000, 0.5000)');
    expect(fmtVec(rq.result)).toBe('(0.0000, 0.0000, 1.0000)');
    const qr = rotationModel(state({ ...base, order: 'qr' }));
    expect(fmtQuat(qr.pose)).toBe('(0.5000, 0.5000, 0.5000, 0.5000)');
    expect(fmtVec(qr.result)).toBe('(0.0000, 1.0000, 0.0000)');
  });

  it('draws the teapot with the combined rotation, and p’s path leg by leg', () => {
    const one = rotationModel(state({ ...EXAMPLE })).picture;
    expect(one.legs.map((l) => [l.style, l.by])).toEqual([['main', 'q']]);
    expect(one.arrows.map((a) => a.label)).toEqual(['p', 'p′']);
    expectVecClose(one.legs[0]!.to, { x: 0, y: 1, z: 0 }, 1e-15);
    expect(one.legs[0]!.angle).toBeCloseTo(Math.PI / 2, 15);
    const base = { ...EXAMPLE, raxis: { x: 1, y: 0, z: 0 }, rangle: 90 };
    const lecture = rotationModel(state(base)).picture;
    expect(lecture.legs.map((l) => [l.style, l.by])).toEqual([
      ['main', 'q'],
      ['main', 'r'],
    ]);
    expect(lecture.arrows.map((a) => a.label)).toEqual(['p', 'p′', 'p″']);
    expectVecClose(lecture.legs[1]!.from, { x: 0, y: 1, z: 0 }, 1e-15);
    expectVecClose(lecture.legs[1]!.to, { x: 0, y: 0, z: 1 }, 1e-15);
    const swapped = rotationModel(state({ ...base, order: 'qr' })).picture;
    expect(swapped.legs.map((l) => [l.style, l.by])).toEqual([
      ['main', 'r'],
      ['main', 'q'],
      ['other', 'q'],
      ['other', 'r'],
    ]);
    expect(swapped.arrows.map((a) => a.role)).toEqual(['p', 'mid', 'end', 'otherMid', 'otherEnd']);
    expectVecClose(swapped.arrows[2]!.vector, { x: 0, y: 1, z: 0 }, 1e-15);
  });

  it('leaves out the circle of a p on the axis, which does not move', () => {
    const model = rotationModel(state({ axis: { x: 0, y: 0, z: 1 }, p: { x: 0, y: 0, z: 2 } }));
    expect(model.picture.legs[0]!.ring).toEqual([]);
    expectVecClose(model.picture.legs[0]!.to, { x: 0, y: 0, z: 2 }, 1e-15);
    expect(model.sweep.radius).toBe(0);
  });

  it('scales the picture to p: the axis arrow reaches past p', () => {
    expect(rotationModel(defaults()).picture.axisLength).toBeCloseTo(1.3, 15);
    expect(rotationModel(state({ p: { x: 3, y: 0, z: 4 } })).picture.axisLength).toBeCloseTo(6.5, 12);
  });

  it('has no turn markers at θ = 0; otherwise (u, θ) and (−u, −θ) curve the same way round', () => {
    expect(rotationModel(state({ angle: 0 })).picture.markers).toEqual([]);
    fc.assert(
      fc.property(
        axis(),
        degrees().filter((a) => Math.abs(a) > 1e-6),
        (u, theta) => {
          const { markers, u: unit } = rotationModel(state({ axis: u, angle: theta })).picture;
          expect(markers.map((m) => m.role)).toEqual(['u', 'negU']);
          // (point − centre) × direction of travel, along u: positive for a counter-clockwise turn seen from u's tip.
          const sense = markers.map((m) =>
            dot(
              cross(
                { x: m.end.x - m.circle.centre.x, y: m.end.y - m.circle.centre.y, z: m.end.z - m.circle.centre.z },
                m.tangent,
              ),
              unit,
            ),
          );
          expect(Math.sign(sense[0]!)).toBe(Math.sign(theta));
          expect(Math.sign(sense[1]!)).toBe(Math.sign(theta));
        },
      ),
      RUNS,
    );
  });

  it('a turn marker is an arc around its axis at its place, most of a turn long, the way the angle turns', () => {
    const m = turnMarker('u', { x: 0, y: 0, z: 1 }, { x: 0, y: 0, z: 1 }, 0.2, 45);
    expectVecClose(m.circle.centre, { x: 0, y: 0, z: 1 }, 1e-15);
    expect(m.circle.radius).toBeCloseTo(0.2, 15);
    for (const point of [m.mid, m.end]) {
      expect(point.z).toBeCloseTo(1, 15);
      expect(Math.hypot(point.x, point.y)).toBeCloseTo(0.2, 15);
    }
    expect(m.sweep).toBeCloseTo((250 * Math.PI) / 180, 15);
    expect(turnMarker('u', { x: 0, y: 0, z: 1 }, { x: 0, y: 0, z: 1 }, 0.2, -45).sweep).toBeCloseTo(
      (-250 * Math.PI) / 180,
      15,
    );
  });

  it('publishes the numbers it shows, rounded as they are shown by the runtime', () => {
    const published = publishRotation(rotationModel(state({ ...EXAMPLE, raxis: { x: 1, y: 0, z: 0 }, rangle: 90 })));
    expect(published).toMatchObject({ turn: 'less', second: { commute: false } });
    expect((published.q as number[]).map((v) => Number(v.toFixed(4)))).toEqual([0, 0, 0.7071, 0.7071]);
    expect((published.pPrime as number[]).map((v) => Math.round(v * 1e4) / 1e4 + 0)).toEqual([0, 1, 0]);
  });
});

describe('the URL', () => {
  const read = (query: string) => parseParams(params, new URLSearchParams(query));

  it('takes axis, angle, p, raxis, rangle and order, and writes back only what is not default', () => {
    const { state: s, notices } = read('axis=0,0,1&angle=90&p=1,2,3&raxis=0,1,0&rangle=0&order=qr');
    expect(notices).toEqual([]);
    expect(s).toMatchObject({
      axis: { x: 0, y: 0, z: 1 },
      angle: 90,
      p: { x: 1, y: 2, z: 3 },
      raxis: { x: 0, y: 1, z: 0 },
      rangle: 0,
      order: 'qr',
    });
    expect(serializeParams(params, s)).toEqual([
      ['axis', '0,0,1'],
      ['p', '1,2,3'],
      ['raxis', '0,1,0'],
      ['rangle', '0'],
      ['order', 'qr'],
    ]);
  });

  it('has no second rotation without rangle, and writes rangle whenever there is one, even at 0', () => {
    expect(read('').state.rangle).toBeNull();
    expect(serializeParams(params, read('rangle=0').state)).toEqual([['rangle', '0']]);
  });

  it('refuses a zero axis or a zero p, and clamps angles to ±720° and p to ±5', () => {
    const { state: s, notices } = read('axis=0,0,0&raxis=0,0,0&p=0,0,0&angle=800&rangle=-1000');
    expect(notices.map((n) => [n.name, n.kind])).toEqual([
      ['axis', 'invalid'],
      ['angle', 'clamped'],
      ['p', 'invalid'],
      ['raxis', 'invalid'],
      ['rangle', 'clamped'],
    ]);
    expect(s).toMatchObject({ axis: { x: 1, y: 1, z: 0 }, angle: 720, p: { x: 1, y: 0, z: 0 }, rangle: -720 });
    expect(read('p=9,0,0').state.p).toEqual({ x: 5, y: 0, z: 0 });
  });
});
