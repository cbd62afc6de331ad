import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { complexAbs, complexMultiply } from '../../src/math/complex';
import { degToRad } from '../../src/math/vector';
import {
  angleFromDrag,
  complexModel,
  constructionMultiplier,
  EXAMPLES,
  fitExtent,
  lengthFromDrag,
  niceStep,
  PLANE_EXTENTS,
  pointFromDrag,
  publishComplex,
  qFromDrag,
  turnPath,
  type ComplexState,
} from '../../src/chapters/complex/model';

const RUNS = { numRuns: 200 };
const state = (patch: Partial<ComplexState> = {}): ComplexState => ({
  p: [2, 1],
  angle: 45,
  r: null,
  t: 1,
  hold: null,
  ...patch,
});
const part = fc.double({ min: -10, max: 10, noNaN: true });
const degrees = fc.double({ min: -720, max: 720, noNaN: true });
const length = fc.double({ min: 0.01, max: 5, noNaN: true });
const DEG = Math.PI / 180;

describe('the chapter opens on p = 2 + i and θ = 45°', () => {
  it('pq = (2 cos 45° − sin 45°) + (2 sin 45° + cos 45°)i = √2/2 + (3√2/2)i, and the matrix gives the same', () => {
    const m = complexModel(state());
    expect(m.q.re).toBeCloseTo(Math.SQRT1_2, 15);
    expect(m.q.im).toBeCloseTo(Math.SQRT1_2, 15);
    expect(m.product.re).toBeCloseTo(Math.SQRT1_2, 15);
    expect(m.product.im).toBeCloseTo(3 * Math.SQRT1_2, 15);
    expect(m.matrixResult.x).toBeCloseTo(m.product.re, 15);
    expect(m.matrixResult.y).toBeCloseTo(m.product.im, 15);
    expect(m.rotation).toEqual(m.matrix);
    expect(m.free).toBe(false);
    expect(m.length).toBe(1);
    expect(m.extent).toBe(3);
    expect(m.between).toBeNull();
  });

  it('publishes the numbers the page shows', () => {
    const published = publishComplex(complexModel(state()));
    expect(published).toMatchObject({ length: 1, extent: 3, ratio: 1 });
    expect(published.pq).toEqual(published.matrixResult);
  });

  it('the 3D bridge: 45° about z is (0, 0, sin 22.5°, cos 22.5°), and it takes (2, 1, 0) to (x′, y′, 0)', () => {
    const { bridge, product } = complexModel(state());
    expect(bridge.quat.x).toBe(0);
    expect(bridge.quat.y).toBe(0);
    expect(bridge.quat.z).toBeCloseTo(Math.sin(22.5 * DEG), 15);
    expect(bridge.quat.w).toBeCloseTo(Math.cos(22.5 * DEG), 15);
    expect(bridge.turned.x).toBeCloseTo(product.re, 14);
    expect(bridge.turned.y).toBeCloseTo(product.im, 14);
    expect(bridge.turned.z).toBeCloseTo(0, 15);
  });
});

describe('pq and the matrix', () => {
  it('the lecture: pq = (x cos θ − y sin θ) + (x sin θ + y cos θ)i, and the rotation matrix times (x, y) is the same point', () => {
    fc.assert(
      fc.property(part, part, degrees, (x, y, angle) => {
        const m = complexModel(state({ p: [x, y], angle }));
        const c = Math.cos(degToRad(angle)),
          s = Math.sin(degToRad(angle));
        expect(m.product.re).toBeCloseTo(x * c - y * s, 12);
        expect(m.product.im).toBeCloseTo(x * s + y * c, 12);
        expect(m.matrix).toEqual([c, -s, s, c]);
        expect(m.matrixResult.x).toBeCloseTo(m.product.re, 12);
        expect(m.matrixResult.y).toBeCloseTo(m.product.im, 12);
        expect(m.gap).toBeLessThan(1e-12);
        expect(m.productAbs).toBeCloseTo(Math.hypot(x, y), 11);
      }),
      RUNS,
    );
  });

  it('off the unit circle q = r(cos θ + i sin θ): |pq| = r|p|, the matrix is r times the rotation, the turn is still θ', () => {
    fc.assert(
      fc.property(part, part, degrees, length, (x, y, angle, r) => {
        fc.pre(Math.hypot(x, y) > 1e-3);
        const m = complexModel(state({ p: [x, y], angle, r }));
        expect(m.free).toBe(true);
        expect(m.length).toBe(r);
        expect(complexAbs(m.q)).toBeCloseTo(r, 12);
        expect(m.matrix.map((v) => v / r).every((v, i) => Math.abs(v - m.rotation[i]!) < 1e-12)).toBe(true);
        expect(m.ratio!).toBeCloseTo(r, 10);
        expect(Math.abs(m.productTurnDeg! - m.turnDeg) % 360).toBeLessThan(1e-8);
        expect(m.matrixResult.x).toBeCloseTo(m.product.re, 11);
        expect(m.matrixResult.y).toBeCloseTo(m.product.im, 11);
        // The quaternion only turns: its turned point is pq / r.
        expect(m.bridge.turned.x * r).toBeCloseTo(m.product.re, 10);
        expect(m.bridge.turned.y * r).toBeCloseTo(m.product.im, 10);
      }),
      RUNS,
    );
  });

  it('a turn past 180° or by whole turns is the same turn in [−180°, 180°]', () => {
    expect(complexModel(state({ angle: 400 })).turnDeg).toBeCloseTo(40, 12);
    expect(complexModel(state({ angle: -270 })).turnDeg).toBeCloseTo(90, 12);
    expect(complexModel(state({ angle: 720 })).turnDeg).toBeCloseTo(0, 12);
    const m = complexModel(state({ angle: 720 }));
    expect(m.product.re).toBeCloseTo(2, 13);
    expect(m.product.im).toBeCloseTo(1, 13);
  });

  it('the examples: i turns by 90° (pq = ip), −1 by 180° (pq = −p), 1 + i by 45° and √2', () => {
    const [i, minusOne, onePlusI] = EXAMPLES;
    const byI = complexModel(state({ angle: i.angle, r: i.r }));
    expect(byI.product.re).toBeCloseTo(-1, 15);
    expect(byI.product.im).toBeCloseTo(2, 15);
    const byMinusOne = complexModel(state({ angle: minusOne.angle, r: minusOne.r }));
    expect(byMinusOne.product.re).toBeCloseTo(-2, 15);
    expect(byMinusOne.product.im).toBeCloseTo(-1, 15);
    const byOnePlusI = complexModel(state({ angle: onePlusI.angle, r: onePlusI.r }));
    expect(byOnePlusI.q.re).toBeCloseTo(1, 6);
    expect(byOnePlusI.q.im).toBeCloseTo(1, 6);
    // (2 + i)(1 + i) = 1 + 3i
    expect(byOnePlusI.product.re).toBeCloseTo(1, 6);
    expect(byOnePlusI.product.im).toBeCloseTo(3, 5);
  });

  it('p = 0: pq = 0 for every q, and the turn from p to pq and the ratio are undefined', () => {
    const m = complexModel(state({ p: [0, 0], angle: 30, r: 2 }));
    expect(m.product).toEqual({ re: 0, im: 0 });
    expect(m.pArgDeg).toBeNull();
    expect(m.productTurnDeg).toBeNull();
    expect(m.ratio).toBeNull();
  });
});

describe('the construction: (0, 1, q) carried onto (0, p, pq)', () => {
  it('starts at 1 and ends at p; the triangle in between is similar (same angle at 0, same ratio of sides)', () => {
    fc.assert(
      fc.property(part, part, degrees, length, fc.double({ min: 0, max: 1, noNaN: true }), (x, y, angle, r, u) => {
        const p = { re: x, im: y };
        const start = constructionMultiplier(p, 0);
        expect(start.re).toBeCloseTo(1, 15);
        expect(start.im).toBeCloseTo(0, 15);
        const end = constructionMultiplier(p, 1);
        expect(end.re).toBeCloseTo(x, 12);
        expect(end.im).toBeCloseTo(y, 12);
        const m = complexModel(state({ p: [x, y], angle, r, t: u }));
        if (u === 1) {
          expect(m.between).toBeNull();
          return;
        }
        const { a, b } = m.between!;
        fc.pre(complexAbs(a) > 1e-6);
        // b / a = q: the corner q rides along with the corner 1.
        const ratio = complexMultiply(b, { re: a.re, im: -a.im });
        const a2 = a.re * a.re + a.im * a.im;
        expect(ratio.re / a2).toBeCloseTo(m.q.re, 9);
        expect(ratio.im / a2).toBeCloseTo(m.q.im, 9);
      }),
      RUNS,
    );
  });

  it('is at rest (no triangle in between) at t = 1, and at t = 0 sits on (0, 1, q)', () => {
    expect(complexModel(state({ t: 1 })).between).toBeNull();
    const m = complexModel(state({ t: 0 }));
    expect(m.between!.a.re).toBeCloseTo(1, 15);
    expect(m.between!.b.re).toBeCloseTo(m.q.re, 15);
    expect(m.between!.b.im).toBeCloseTo(m.q.im, 15);
  });

  it('turnPath runs from p to pq, by θ, the distance from 0 going from |p| to |q||p|', () => {
    const m = complexModel(state({ angle: 400, r: 2 }));
    const path = turnPath(m.p, m.length, m.theta);
    expect(path[0]).toEqual(m.p);
    expect(path.at(-1)!.re).toBeCloseTo(m.product.re, 12);
    expect(path.at(-1)!.im).toBeCloseTo(m.product.im, 12);
    // More than a turn: enough samples to draw it round.
    expect(path.length).toBeGreaterThan(100);
    const unit = turnPath(m.p, 1, Math.PI / 2);
    for (const point of unit) expect(complexAbs(point)).toBeCloseTo(Math.sqrt(5), 12);
  });
});

describe('the size of the plane', () => {
  it('niceStep: the largest 1, 2 or 5 × 10ᵏ not above the value', () => {
    expect([0.03, 0.06, 0.75, 1, 1.25, 2.5, 4.9, 16, 20].map(niceStep)).toEqual([0.02, 0.05, 0.5, 1, 1, 2, 2, 10, 20]);
  });

  it('fits 1, p, q and pq with a margin, in steps, up to the largest |pq| the URL allows', () => {
    expect(fitExtent([])).toBe(1.5);
    expect(fitExtent([Math.sqrt(5), 1, Math.sqrt(5)])).toBe(3);
    expect(fitExtent([4.4])).toBe(6);
    const largest = complexModel(state({ p: [10, -10], angle: 45, r: 5 }));
    expect(largest.productAbs).toBeCloseTo(50 * Math.SQRT2, 10);
    expect(largest.extent).toBe(PLANE_EXTENTS.at(-1));
    expect(largest.extent).toBeGreaterThan(largest.productAbs);
    fc.assert(
      fc.property(part, part, degrees, length, (x, y, angle, r) => {
        const m = complexModel(state({ p: [x, y], angle, r }));
        expect(m.extent).toBeGreaterThan(Math.max(1, m.pAbs, m.length, m.productAbs));
        expect(m.extent / m.gridStep).toBeGreaterThanOrEqual(3);
        expect(m.extent / m.gridStep).toBeLessThanOrEqual(10);
      }),
      RUNS,
    );
  });

  it('while a point is held, the plane keeps its size, even when the point leaves it; let go, it fits again', () => {
    expect(complexModel(state({ hold: 10 })).extent).toBe(10);
    expect(complexModel(state({ p: [10, 10], hold: 3 })).extent).toBe(3);
    expect(complexModel(state({ p: [10, 10] })).extent).toBe(20);
  });
});

describe('dragging', () => {
  it('p snaps to the plane’s step (0.05 on the opening plane) and stays in [−10, 10]', () => {
    expect(pointFromDrag({ x: 1.234, y: -0.51 }, 3)).toEqual([1.25, -0.5]);
    expect(pointFromDrag({ x: 0.3000001, y: 0.1 + 0.2 }, 3)).toEqual([0.3, 0.3]);
    expect(pointFromDrag({ x: 14.7, y: -33 }, 20)).toEqual([10, -10]);
    expect(pointFromDrag({ x: 7.33, y: 2.1 }, 10)).toEqual([7.4, 2.2]);
  });

  it('q’s angle: whole degrees, and dragging on past 180° keeps counting turns', () => {
    expect(angleFromDrag({ x: 0, y: 1 }, 45)).toBe(90);
    expect(angleFromDrag({ x: Math.cos(190 * DEG), y: Math.sin(190 * DEG) }, 170)).toBe(190);
    expect(angleFromDrag({ x: Math.cos(10 * DEG), y: Math.sin(10 * DEG) }, 350)).toBe(370);
    expect(angleFromDrag({ x: Math.cos(-10 * DEG), y: Math.sin(-10 * DEG) }, -350)).toBe(-370);
    expect(angleFromDrag({ x: 2, y: 0.0001 }, 0)).toBe(0);
    // At the origin the pointer names no direction; past ±720° the angle stops.
    expect(angleFromDrag({ x: 0, y: 0 }, 33)).toBe(33);
    expect(angleFromDrag({ x: Math.cos(30 * DEG), y: Math.sin(30 * DEG) }, 710)).toBe(720);
  });

  it('q’s length (only when it may leave the unit circle): in steps of 0.05, or a grid point’s own, in [0.05, 5]', () => {
    expect(lengthFromDrag({ x: 1.2, y: 1.6 }, 3)).toBe(2);
    expect(lengthFromDrag({ x: 0.001, y: 0 }, 3)).toBe(0.05);
    expect(lengthFromDrag({ x: 30, y: 0 }, 3)).toBe(5);
    // Onto 1 + i (or near it, on the plane's 0.05 grid): √2 as the URL writes it, not 1.4.
    expect(lengthFromDrag({ x: 1, y: 1 }, 3)).toBe(1.414214);
    expect(lengthFromDrag({ x: 1.01, y: 0.99 }, 3)).toBe(1.414214);
    // Between grid points the pointer is nearer a step of 0.05.
    expect(lengthFromDrag({ x: 1.37, y: 0.37 }, 3)).toBe(1.4);
    expect(qFromDrag({ x: 0, y: 2 }, { angle: 0, r: null }, 3)).toEqual({ angle: 90 });
    expect(qFromDrag({ x: 0, y: 2 }, { angle: 0, r: 1 }, 3)).toEqual({ angle: 90, r: 2 });
    expect(qFromDrag({ x: 1, y: 1 }, { angle: 0, r: 1 }, 3)).toEqual({ angle: 45, r: 1.414214 });
  });
});
