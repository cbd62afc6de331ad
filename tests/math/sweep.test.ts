import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fromAxisAngle, rotateVector } from '../../src/math/quaternion';
import { pointOnSweep, sweepArc, sweepCircle } from '../../src/math/sweep';
import type { Vec3 } from '../../src/math/vector';
import { DEG, angle, axis, expectVecClose, vec3 } from './helpers';

const RUNS = { numRuns: 300 };
const dot = (a: Vec3, b: Vec3) => a.x * b.x + a.y * b.y + a.z * b.z;
const len = (v: Vec3) => Math.hypot(v.x, v.y, v.z);

describe('sweepCircle: the circle p sweeps about u', () => {
  it('splits p into the part along u (the centre) and the part across it', () => {
    const c = sweepCircle({ x: 0, y: 0, z: 2 }, { x: 1, y: 2, z: 3 });
    expect(c.axis).toEqual({ x: 0, y: 0, z: 1 });
    expect(c.centre).toEqual({ x: 0, y: 0, z: 3 });
    expect(c.start).toEqual({ x: 1, y: 2, z: 0 });
    // u × a = z × (1, 2, 0) = (−2, 1, 0): a turned by 90° about z.
    expect(c.side).toEqual({ x: -2, y: 1, z: 0 });
    expect(c.radius).toBeCloseTo(Math.sqrt(5), 15);
  });

  it('is a circle about the axis: centre on it, start and side across it, perpendicular and of one radius', () => {
    fc.assert(
      fc.property(axis(), vec3(5), (u, p) => {
        const c = sweepCircle(u, p);
        const n = len(u);
        const unit = { x: u.x / n, y: u.y / n, z: u.z / n };
        expectVecClose(c.axis, unit, 1e-15);
        // The centre is (p·u)u, and p = centre + start.
        expectVecClose(
          c.centre,
          { x: dot(p, unit) * unit.x, y: dot(p, unit) * unit.y, z: dot(p, unit) * unit.z },
          1e-13,
        );
        expectVecClose({ x: c.centre.x + c.start.x, y: c.centre.y + c.start.y, z: c.centre.z + c.start.z }, p, 1e-13);
        expect(Math.abs(dot(c.start, c.axis))).toBeLessThan(1e-12);
        expect(Math.abs(dot(c.side, c.axis))).toBeLessThan(1e-12);
        expect(Math.abs(dot(c.side, c.start))).toBeLessThan(1e-12);
        expect(len(c.side)).toBeCloseTo(c.radius, 12);
        // |p × u| for the unit u.
        const cross = {
          x: p.y * unit.z - p.z * unit.y,
          y: p.z * unit.x - p.x * unit.z,
          z: p.x * unit.y - p.y * unit.x,
        };
        expect(c.radius).toBeCloseTo(len(cross), 12);
      }),
      RUNS,
    );
  });

  it('does not depend on the length of the axis, only on its direction', () => {
    fc.assert(
      fc.property(axis(), vec3(5), fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (u, p, s) => {
        const a = sweepCircle(u, p);
        const b = sweepCircle({ x: u.x * s, y: u.y * s, z: u.z * s }, p);
        expectVecClose(a.centre, b.centre, 1e-12);
        expectVecClose(a.side, b.side, 1e-12);
      }),
      RUNS,
    );
  });

  it('has radius 0 for a p on the axis, which then does not move', () => {
    const c = sweepCircle({ x: 1, y: 1, z: 1 }, { x: -2, y: -2, z: -2 });
    expect(c.radius).toBeLessThan(1e-15);
    expectVecClose(pointOnSweep(c, 1.234), { x: -2, y: -2, z: -2 }, 1e-15);
  });

  it('refuses a zero axis and non-finite input with a RangeError', () => {
    expect(() => sweepCircle({ x: 0, y: 0, z: 0 }, { x: 1, y: 0, z: 0 })).toThrow(/zero length/);
    expect(() => sweepCircle({ x: NaN, y: 0, z: 1 }, { x: 1, y: 0, z: 0 })).toThrow(RangeError);
    expect(() => sweepCircle({ x: 0, y: 0, z: 1 }, { x: 1, y: Infinity, z: 0 })).toThrow(RangeError);
    expect(() => pointOnSweep(sweepCircle({ x: 0, y: 0, z: 1 }, { x: 1, y: 0, z: 0 }), NaN)).toThrow(RangeError);
  });
});

describe('pointOnSweep is Rodrigues’ formula: the imaginary part of q p q*', () => {
  it('90° about z turns (1, 0, 0) into (0, 1, 0), counter-clockwise seen from the tip of z', () => {
    const c = sweepCircle({ x: 0, y: 0, z: 1 }, { x: 1, y: 0, z: 0 });
    expectVecClose(pointOnSweep(c, 90 * DEG), { x: 0, y: 1, z: 0 }, 1e-15);
    expectVecClose(pointOnSweep(c, -90 * DEG), { x: 0, y: -1, z: 0 }, 1e-15);
  });

  it('agrees with rotateVector(fromAxisAngle(u, θ), p) for every axis, angle and vector', () => {
    fc.assert(
      fc.property(axis(), angle(4 * Math.PI), vec3(5), (u, theta, p) => {
        expectVecClose(pointOnSweep(sweepCircle(u, p), theta), rotateVector(fromAxisAngle(u, theta), p), 1e-12);
      }),
      RUNS,
    );
  });

  it('gives p back at angle 0 and after a full turn', () => {
    fc.assert(
      fc.property(axis(), vec3(5), (u, p) => {
        const c = sweepCircle(u, p);
        expectVecClose(pointOnSweep(c, 0), p, 1e-13);
        expectVecClose(pointOnSweep(c, 2 * Math.PI), p, 1e-12);
      }),
      RUNS,
    );
  });
});

describe('sweepArc', () => {
  const c = sweepCircle({ x: 0, y: 0, z: 1 }, { x: 1, y: 0, z: 0 });

  it('runs from the start angle to the end angle, either way round, in steps of at most a turn / stepsPerTurn', () => {
    const arc = sweepArc(c, 0, Math.PI / 2, 96);
    expect(arc.length).toBe(24 + 1);
    expectVecClose(arc[0]!, { x: 1, y: 0, z: 0 }, 1e-15);
    expectVecClose(arc.at(-1)!, { x: 0, y: 1, z: 0 }, 1e-15);
    const back = sweepArc(c, 0, -Math.PI, 96);
    expect(back.length).toBe(48 + 1);
    expectVecClose(back[24]!, { x: 0, y: -1, z: 0 }, 1e-15);
  });

  it('cuts an arc of more than a turn to one turn, which already covers the circle', () => {
    const arc = sweepArc(c, 0, 3 * Math.PI, 96);
    expect(arc.length).toBe(96 + 1);
    expectVecClose(arc.at(-1)!, { x: 1, y: 0, z: 0 }, 1e-14);
    expect(sweepArc(c, 0, -5 * Math.PI, 96).length).toBe(97);
  });

  it('has at least two segments, even for no angle at all', () => {
    const arc = sweepArc(c, 0, 0);
    expect(arc.length).toBe(3);
    for (const point of arc) expectVecClose(point, { x: 1, y: 0, z: 0 }, 0);
  });

  it('keeps every point on the circle', () => {
    fc.assert(
      fc.property(axis(), vec3(5), angle(8 * Math.PI), (u, p, to) => {
        const circle = sweepCircle(u, p);
        for (const point of sweepArc(circle, 0, to, 24)) {
          const d = { x: point.x - circle.centre.x, y: point.y - circle.centre.y, z: point.z - circle.centre.z };
          expect(len(d)).toBeCloseTo(circle.radius, 10);
          expect(Math.abs(dot(d, circle.axis))).toBeLessThan(1e-10);
        }
      }),
      { numRuns: 100 },
    );
  });

  it('refuses non-finite angles', () => {
    expect(() => sweepArc(c, 0, Infinity)).toThrow(RangeError);
    expect(() => sweepArc(c, NaN, 1)).toThrow(RangeError);
  });
});
