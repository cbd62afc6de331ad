import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  IDENTITY,
  angleBetween,
  dot,
  fromAxisAngle,
  negate,
  norm,
  quat,
  slerp,
  type Quat,
  type Vec3,
} from '../../src/math/quaternion';
import { DEFAULT_POLE, choosePole, stereographicProject, stereographicUnproject } from '../../src/math/sphere';
import {
  FAR_RADIUS,
  NAMED_POLES,
  PLAIN_GAP,
  POLES,
  PRESETS,
  TICK_STEPS,
  WARM_MARK_DEG,
  WIDE_PRESET,
  arcNormal,
  arcPoints,
  ballRadius,
  basisPoints,
  circleTicks,
  clippedPolylines,
  nlerpGap,
  placePoint,
  poleName,
  presetPatch,
  projectFromBottom,
  referenceGrid,
  resolvePole,
  slerpPath,
  slerpPoint,
  speedCurves,
  spherePicture,
  turnAlongPath,
  warmup,
} from '../../src/chapters/slerp/model';
import { DEG, unitQuat } from '../math/helpers';

const RUNS = { numRuns: 200 };
const t01 = fc.double({ min: 0, max: 1, noNaN: true });
const combine = (a: number, p: Quat, b: number, q: Quat): Quat => ({
  x: a * p.x + b * q.x,
  y: a * p.y + b * q.y,
  z: a * p.z + b * q.z,
  w: a * p.w + b * q.w,
});
const dist4 = (a: Quat, b: Quat) => norm(combine(1, a, -1, b));
const len3 = (v: Vec3) => Math.hypot(v.x, v.y, v.z);

/** p and q that are well apart and not antipodal, so the proof's quantities are well conditioned. */
const pair = fc.tuple(unitQuat(), unitQuat()).filter(([p, q]) => Math.abs(dot(p, q)) < 0.999);

describe('the issue example: p = 1, q = 90° about y, t = ½', () => {
  const path = slerpPath(IDENTITY, quat(0, 0.7071068, 0, 0.7071068), false);
  const point = slerpPoint(path, 0.5);

  it('gives s = (0, 0.3827, 0, 0.9239) and l1 = l2', () => {
    expect(point.s.x).toBeCloseTo(0, 6);
    expect(point.s.y).toBeCloseTo(Math.sin(22.5 * DEG), 6);
    expect(point.s.z).toBeCloseTo(0, 6);
    expect(point.s.w).toBeCloseTo(Math.cos(22.5 * DEG), 6);
    expect([point.s.y.toFixed(4), point.s.w.toFixed(4)]).toEqual(['0.3827', '0.9239']);
    expect(point.l1).toBeCloseTo(point.l2, 12);
    expect(point.l1).toBeCloseTo(Math.sin(22.5 * DEG) / Math.sin(45 * DEG), 6);
    expect(path.phi / DEG).toBeCloseTo(45, 5);
    expect(path.theta / DEG).toBeCloseTo(90, 5);
  });
});

describe('the great-circle picture (Fig. 11.11 b)', () => {
  it('p is at (1, 0), the target at (cos φ, sin φ), s at (cos φt, sin φt), on the short and the long way', () => {
    fc.assert(
      fc.property(pair, t01, fc.boolean(), ([p, q], t, long) => {
        const path = slerpPath(p, q, long);
        const c = slerpPoint(path, t).circle;
        expect(c.p[0]).toBeCloseTo(1, 12);
        expect(c.p[1]).toBeCloseTo(0, 12);
        expect(c.target[0]).toBeCloseTo(Math.cos(path.phi), 10);
        expect(c.target[1]).toBeCloseTo(Math.sin(path.phi), 10);
        expect(c.s[0]).toBeCloseTo(Math.cos(path.phi * t), 10);
        expect(c.s[1]).toBeCloseTo(Math.sin(path.phi * t), 10);
        // −p and the other representative of q sit opposite.
        expect(c.negP[0]).toBeCloseTo(-1, 12);
        expect(c.other[0]).toBeCloseTo(-c.target[0], 12);
        expect(c.other[1]).toBeCloseTo(-c.target[1], 12);
      }),
      RUNS,
    );
  });

  it('the parallelogram closes: l1·p + l2·q = s in 4D and in the picture', () => {
    fc.assert(
      fc.property(pair, t01, fc.boolean(), ([p, q], t, long) => {
        const path = slerpPath(p, q, long);
        const point = slerpPoint(path, t);
        expect(dist4(combine(point.l1, path.p, point.l2, path.target), point.s)).toBeLessThan(1e-9);
        const c = point.circle;
        expect(c.l1p[0] + c.l2q[0]).toBeCloseTo(c.s[0], 9);
        expect(c.l1p[1] + c.l2q[1]).toBeCloseTo(c.s[1], 9);
        expect(norm(point.s)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });

  it('the heights of the proof: h1 = l1 sin φ is s’s distance from the line of q, h2 = l2 sin φ from the line of p', () => {
    fc.assert(
      fc.property(pair, t01, ([p, q], t) => {
        const point = slerpPoint(slerpPath(p, q, false), t);
        const c = point.circle;
        expect(point.h1).toBeCloseTo(point.l1 * point.sinPhi, 10);
        expect(point.h2).toBeCloseTo(point.l2 * point.sinPhi, 10);
        expect(Math.hypot(c.s[0] - c.foot1[0], c.s[1] - c.foot1[1])).toBeCloseTo(point.h1, 9);
        expect(Math.hypot(c.s[0] - c.foot2[0], c.s[1] - c.foot2[1])).toBeCloseTo(point.h2, 9);
        // The feet lie on their lines: foot2 on the line of p (the horizontal), foot1 on the line of the target.
        expect(c.foot2[1]).toBe(0);
        expect(c.foot1[0] * c.target[1] - c.foot1[1] * c.target[0]).toBeCloseTo(0, 10);
      }),
      RUNS,
    );
  });

  it('the marks at equal steps: slerp’s are equally spaced on the circle, nlerp’s are lerp’s points normalized', () => {
    const path = slerpPath(IDENTITY, quat(0.5, 0.5, 0.5, 0.5), false);
    const ticks = circleTicks(path);
    expect(ticks.slerp).toHaveLength(TICK_STEPS + 1);
    ticks.slerp.forEach(([x, y], k) => expect(Math.atan2(y, x)).toBeCloseTo((k / TICK_STEPS) * path.phi, 10));
    ticks.nlerp.forEach(([x, y], k) => {
      const [lx, ly] = ticks.lerp[k]!;
      expect(Math.atan2(y, x)).toBeCloseTo(Math.atan2(ly, lx), 12);
      expect(Math.hypot(x, y)).toBeCloseTo(1, 12);
    });
    // lerp runs on the chord from p to q, inside the circle.
    expect(Math.hypot(...ticks.lerp[5]!)).toBeCloseTo(Math.cos(path.phi / 2), 12);
    // nlerp lags slerp in the first half and leads it in the second.
    expect(Math.atan2(ticks.nlerp[2]![1], ticks.nlerp[2]![0])).toBeLessThan(0.2 * path.phi);
    expect(Math.atan2(ticks.nlerp[8]![1], ticks.nlerp[8]![0])).toBeGreaterThan(0.8 * path.phi);
  });
});

describe('shortest path and the long way', () => {
  const q240 = fromAxisAngle({ x: 0, y: 0, z: 1 }, 240 * DEG); // p·q = −½

  it('p·q < 0: the short way flips to −q and turns θ; the long way keeps q and turns 360° − θ', () => {
    const short = slerpPath(IDENTITY, q240, false);
    const long = slerpPath(IDENTITY, q240, true);
    expect(short.farSide && long.farSide).toBe(true);
    expect(short.flipped).toBe(true);
    expect(long.flipped).toBe(false);
    expect(short.theta / DEG).toBeCloseTo(120, 9);
    expect(short.turn / DEG).toBeCloseTo(120, 9);
    expect(long.turn / DEG).toBeCloseTo(360 - 120, 9);
    expect(short.phi / DEG).toBeCloseTo(60, 9);
    expect(long.phi / DEG).toBeCloseTo(120, 9);
    // Both end at the same orientation (q or −q).
    const endShort = slerpPoint(short, 1).s;
    const endLong = slerpPoint(long, 1).s;
    expect(angleBetween(endShort, endLong)).toBeLessThan(1e-7);
    expect(dist4(endShort, negate(endLong))).toBeLessThan(1e-9);
    // Counted along the path, the long way has turned 240° at the end.
    expect(slerpPoint(long, 1).turnSlerp / DEG).toBeCloseTo(240, 7);
    expect(slerpPoint(short, 1).turnSlerp / DEG).toBeCloseTo(120, 7);
  });

  it('for any far-side pair, the long way turns 2π − θ and the short way θ', () => {
    fc.assert(
      fc.property(
        pair.filter(([p, q]) => dot(p, q) < -0.01),
        ([p, q]) => {
          const short = slerpPath(p, q, false);
          const long = slerpPath(p, q, true);
          expect(short.turn).toBeCloseTo(short.theta, 9);
          expect(long.turn).toBeCloseTo(2 * Math.PI - long.theta, 9);
          expect(slerpPoint(long, 1).turnSlerp).toBeCloseTo(2 * Math.PI - long.theta, 6);
        },
      ),
      RUNS,
    );
  });

  it('p·q ≥ 0: the long way is the same path', () => {
    fc.assert(
      fc.property(
        pair.filter(([p, q]) => dot(p, q) >= 0),
        t01,
        ([p, q], t) => {
          expect(dist4(slerpPoint(slerpPath(p, q, true), t).s, slerpPoint(slerpPath(p, q, false), t).s)).toBeLessThan(
            1e-12,
          );
        },
      ),
      RUNS,
    );
  });

  it('turnAlongPath is angleBetween on p’s side and 2π − angleBetween past it', () => {
    const p = IDENTITY;
    const a = fromAxisAngle({ x: 1, y: 0, z: 0 }, 100 * DEG);
    const b = fromAxisAngle({ x: 1, y: 0, z: 0 }, 300 * DEG); // w < 0: past half a turn
    expect(turnAlongPath(p, a) / DEG).toBeCloseTo(100, 9);
    expect(angleBetween(p, b) / DEG).toBeCloseTo(60, 9);
    expect(turnAlongPath(p, b) / DEG).toBeCloseTo(300, 9);
  });
});

describe('speed', () => {
  it('slerp turns at constant angular speed (a straight line); nlerp bends; lerp sags to cos(φ/2)', () => {
    const path = slerpPath(IDENTITY, fromAxisAngle({ x: 0, y: 1, z: 0 }, 170 * DEG), false);
    const curves = speedCurves(path, 100);
    curves.slerp.forEach((v, i) => expect(v).toBeCloseTo(curves.t[i]! * path.turn, 9));
    expect(curves.nlerp[0]).toBe(0);
    expect(curves.nlerp[100]!).toBeCloseTo(path.turn, 9);
    expect(curves.nlerp[50]!).toBeCloseTo(path.turn / 2, 9);
    // Not a straight line: behind at t = ¼, ahead at t = ¾, by degrees at 170°.
    expect(curves.nlerp[25]! - curves.slerp[25]!).toBeLessThan(-3 * DEG);
    expect(curves.nlerp[75]! - curves.slerp[75]!).toBeGreaterThan(3 * DEG);
    expect(Math.min(...curves.lerpNorm)).toBeCloseTo(Math.cos(path.phi / 2), 12);
    expect(curves.lerpNorm[50]).toBeCloseTo(Math.cos(path.phi / 2), 12);
    expect(curves.lerpNorm[0]).toBeCloseTo(1, 12);
  });

  it('the speed now: slerp’s is 2φ at every t; nlerp’s is 2 sin φ / ‖lerp‖², its derivative', () => {
    fc.assert(
      fc.property(pair, fc.double({ min: 0.01, max: 0.99, noNaN: true }), ([p, q], t) => {
        const path = slerpPath(p, q, false);
        const point = slerpPoint(path, t);
        expect(point.speedSlerp).toBeCloseTo(2 * path.phi, 12);
        const h = 1e-6;
        const numeric = (slerpPoint(path, t + h).turnNlerp! - slerpPoint(path, t - h).turnNlerp!) / (2 * h);
        expect(point.speedNlerp!).toBeCloseTo(numeric, 4);
        const slerpNumeric = (slerpPoint(path, t + h).turnSlerp - slerpPoint(path, t - h).turnSlerp) / (2 * h);
        expect(point.speedSlerp).toBeCloseTo(slerpNumeric, 4);
      }),
      RUNS,
    );
  });

  it('nlerp is undefined only where the chord passes through 0 (q = −p the long way, t = ½)', () => {
    const path = slerpPath(IDENTITY, negate(IDENTITY), true);
    const point = slerpPoint(path, 0.5);
    expect(point.nlerp).toBeNull();
    expect(point.turnNlerp).toBeNull();
    expect(point.speedNlerp).toBeNull();
    expect(point.lerpNorm).toBe(0);
    expect(speedCurves(path, 10).nlerp[5]).toBeNull();
    // slerp still goes round: half a turn on S³, a full turn of the teapot.
    expect(point.antipodal).toBe(true);
    expect(norm(point.s)).toBeCloseTo(1, 12);
    expect(dot(point.s, IDENTITY)).toBeCloseTo(0, 12);
  });
});

describe('p ≈ q: sin φ → 0', () => {
  it('q = p: slerp falls back to normalized lerp and returns p; the naive formula gives 0/0', () => {
    const path = slerpPath(IDENTITY, IDENTITY, false);
    const point = slerpPoint(path, 0.3);
    expect(point.linearFallback).toBe(true);
    expect(point.l1).toBeCloseTo(0.7, 15);
    expect(point.l2).toBeCloseTo(0.3, 15);
    expect(point.s).toEqual({ x: 0, y: 0, z: 0, w: 1 });
    expect(Number.isNaN(point.naive.l1)).toBe(true);
    expect(path.planeArbitrary).toBe(true);
  });

  it('q one hair (2·10⁻⁶ rad) from p: still inside the fallback, and s is between them', () => {
    const q = quat(0, 0, 0.000001, 1);
    const point = slerpPoint(slerpPath(IDENTITY, q, false), 0.5);
    expect(point.linearFallback).toBe(true);
    expect(point.s.z).toBeCloseTo(0.0000005, 12);
    expect(norm(point.s)).toBeCloseTo(1, 15);
  });

  it('q 0.01° from p: no fallback, the formula holds to full precision', () => {
    const q = fromAxisAngle({ x: 1, y: 2, z: 2 }, 0.01 * DEG);
    const path = slerpPath(IDENTITY, q, false);
    const point = slerpPoint(path, 0.25);
    expect(point.linearFallback).toBe(false);
    expect(angleBetween(point.s, slerp(IDENTITY, q, 0.25))).toBe(0);
    expect(point.turnSlerp / DEG).toBeCloseTo(0.0025, 9);
  });
});

describe('the stereographic picture', () => {
  const pole = NAMED_POLES['-1'];

  it('placePoint: a dot within FAR_RADIUS, an arrow to infinity beyond, and "at the pole" on it', () => {
    const centre = placePoint(IDENTITY, pole);
    expect(centre.kind === 'finite' && centre.distance).toBe(0);
    const onEquator = placePoint(quat(0, 1, 0, 0), pole);
    expect(onEquator.kind).toBe('finite');
    // 5° from the pole −1 on S³ (350° about z): far out along +z, at tan(350°/4) = 1/tan(10°/4).
    const near = fromAxisAngle({ x: 0, y: 0, z: 1 }, (360 - 10) * DEG);
    const placed = placePoint(near, pole);
    expect(placed.kind).toBe('far');
    if (placed.kind !== 'far') return;
    expect(placed.distance).toBeGreaterThan(FAR_RADIUS);
    expect(placed.distance).toBeCloseTo(1 / Math.tan((10 * DEG) / 4), 9);
    expect(placed.direction.z).toBeCloseTo(1, 12);
    expect(len3(placed.direction)).toBeCloseTo(1, 12);
    expect(placePoint(negate(IDENTITY), pole)).toEqual({ kind: 'pole' });
    expect(placePoint(quat(0, 0, 0, -1), NAMED_POLES['1']).kind).toBe('finite');
  });

  it('the switch from dot to arrow happens exactly at FAR_RADIUS', () => {
    // From −1, the rotation by θ about x lands at tan(θ/4)·x: FAR_RADIUS at θ = 4·atan(FAR_RADIUS).
    const edge = 4 * Math.atan(FAR_RADIUS);
    expect(placePoint(fromAxisAngle({ x: 1, y: 0, z: 0 }, edge - 1e-6), pole).kind).toBe('finite');
    expect(placePoint(fromAxisAngle({ x: 1, y: 0, z: 0 }, edge + 1e-6), pole).kind).toBe('far');
  });

  it('auto picks a candidate pole away from ±p and ±q, and the named poles are the quaternions they name', () => {
    expect(POLES[0]).toBe('auto');
    for (const name of POLES.slice(1) as Exclude<(typeof POLES)[number], 'auto'>[]) {
      expect(norm(NAMED_POLES[name])).toBe(1);
      expect(resolvePole(name, IDENTITY, IDENTITY)).toBe(NAMED_POLES[name]);
      expect(poleName(NAMED_POLES[name])).toBe(name);
    }
    expect(resolvePole('auto', IDENTITY, quat(0.5, 0.5, 0.5, 0.5))).toEqual(
      choosePole([IDENTITY, quat(0.5, 0.5, 0.5, 0.5)]),
    );
    expect(poleName(resolvePole('auto', IDENTITY, quat(0.5, 0.5, 0.5, 0.5)))).toBe('i');
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (p, q) => {
        const picture = spherePicture(slerpPath(p, q, false), resolvePole('auto', p, q));
        for (const placed of Object.values(picture.points)) expect(placed.kind).toBe('finite');
      }),
      RUNS,
    );
  });

  it('the slerp arc projects into one plane (a great circle becomes a circle or a line), back to the same points', () => {
    fc.assert(
      fc.property(pair, unitQuat(), ([p, q], n) => {
        const path = slerpPath(p, q, false);
        const pieces = clippedPolylines(arcPoints(path.e1, path.e2, 0, 2 * Math.PI, 60), n, 50);
        const points = pieces.flat();
        fc.pre(points.length >= 4);
        // Every point's unprojection lies on the great circle: no component outside the plane of e1, e2.
        for (const v of points) {
          const u = stereographicUnproject(v, n);
          const inPlane = combine(dot(u, path.e1), path.e1, dot(u, path.e2), path.e2);
          expect(dist4(u, inPlane)).toBeLessThan(1e-9);
        }
        // Coplanar: the normal from three points is orthogonal to the rest.
        const [a, b, c] = [
          points[0]!,
          points[Math.floor(points.length / 3)]!,
          points[Math.floor((2 * points.length) / 3)]!,
        ];
        const u1 = { x: b.x - a.x, y: b.y - a.y, z: b.z - a.z };
        const u2 = { x: c.x - a.x, y: c.y - a.y, z: c.z - a.z };
        const nrm = { x: u1.y * u2.z - u1.z * u2.y, y: u1.z * u2.x - u1.x * u2.z, z: u1.x * u2.y - u1.y * u2.x };
        const l = len3(nrm);
        fc.pre(l > 1e-3);
        for (const v of points)
          expect(Math.abs(((v.x - a.x) * nrm.x + (v.y - a.y) * nrm.y + (v.z - a.z) * nrm.z) / l)).toBeLessThan(1e-6);
      }),
      RUNS,
    );
  });

  it('clipping: a circle through the pole comes out as pieces that stay within the radius', () => {
    const n = NAMED_POLES.i;
    const through = arcPoints(IDENTITY, n, 0, 2 * Math.PI, 400); // the circle of turns about x passes through i
    const pieces = clippedPolylines(through, n);
    expect(pieces.length).toBeGreaterThanOrEqual(1);
    for (const piece of pieces) for (const v of piece) expect(len3(v)).toBeLessThanOrEqual(FAR_RADIUS);
    // …and it is a straight line (through the images of ±1).
    for (const v of pieces.flat()) expect(Math.hypot(v.y, v.z)).toBeLessThan(1e-12);
    expect(stereographicProject(n, n)).toBeNull();
  });

  it('ticks: slerp’s at equal steps along the arc, each with a unit tangent', () => {
    const path = slerpPath(IDENTITY, quat(0.5, 0.5, 0.5, 0.5), false);
    const picture = spherePicture(path, resolvePole('auto', path.p, path.q));
    expect(picture.slerpTicks).toHaveLength(TICK_STEPS + 1);
    expect(picture.nlerpTicks).toHaveLength(TICK_STEPS + 1);
    for (const tick of [...picture.slerpTicks, ...picture.nlerpTicks]) expect(len3(tick.tangent)).toBeCloseTo(1, 9);
    const back = picture.slerpTicks.map((tick) => stereographicUnproject(tick.position, picture.pole));
    back.forEach((u, k) => expect(turnAlongPath(IDENTITY, u)).toBeCloseTo((k / TICK_STEPS) * path.turn, 9));
    expect(picture.otherArc).toEqual([]);
    expect(
      spherePicture(slerpPath(IDENTITY, fromAxisAngle({ x: 0, y: 0, z: 1 }, 240 * DEG), false), NAMED_POLES.i).otherArc
        .length,
    ).toBeGreaterThan(0);
  });

  it('the reference grid from −1: the circles of turns about x, y, z are the coordinate axes; w = 0 is the unit sphere', () => {
    const grid = referenceGrid(pole);
    for (const { axis, lines } of grid.axes) {
      for (const v of lines.flat()) {
        const off = { x: ['y', 'z'], y: ['x', 'z'], z: ['x', 'y'] }[axis] as ('x' | 'y' | 'z')[];
        for (const c of off) expect(Math.abs(v[c])).toBeLessThan(1e-12);
      }
    }
    const sphere = grid.halfTurns.slice(0, 3).flat();
    for (const v of sphere) expect(len3(v)).toBeCloseTo(1, 12);
  });
});

describe('framing the S³ view on the p–q arc', () => {
  const poleArb = fc.constantFrom(...Object.values<Quat>(NAMED_POLES));

  it('arcNormal: every point of the great circle’s image lies in the plane it is the normal of', () => {
    fc.assert(
      fc.property(pair, fc.boolean(), poleArb, ([p, q], long, pole) => {
        const path = slerpPath(p, q, long);
        const normal = arcNormal(path, pole);
        const images = clippedPolylines(arcPoints(path.e1, path.e2, 0, 2 * Math.PI, 90), pole, 20).flat();
        fc.pre(normal !== null && images.length > 3);
        expect(len3(normal)).toBeCloseTo(1, 12);
        const a = images[0]!;
        const scale = Math.max(1, ...images.map(len3));
        for (const v of images)
          expect(
            Math.abs((v.x - a.x) * normal.x + (v.y - a.y) * normal.y + (v.z - a.z) * normal.z) / scale,
          ).toBeLessThan(1e-9);
      }),
      RUNS,
    );
  });

  it('arcNormal: null when the great circle passes through the pole (its image is a straight line)', () => {
    // p = 1, q = 90° about x: the circle of turns about x runs through i.
    const path = slerpPath(IDENTITY, fromAxisAngle({ x: 1, y: 0, z: 0 }, 90 * DEG), false);
    expect(arcNormal(path, NAMED_POLES.i)).toBeNull();
    expect(arcNormal(path, NAMED_POLES.j)).not.toBeNull();
  });

  it('the issue’s 90° about y from the pole i: the arc lies on the unit circle y = 0 of the image, framed alone it is small beside the whole picture', () => {
    // From i a turn by θ about y, (0, sin θ/2, 0, cos θ/2), lands at (cos θ/2, 0, −sin θ/2).
    const path = slerpPath(IDENTITY, quat(0, 0.7071068, 0, 0.7071068), false);
    const picture = spherePicture(path, NAMED_POLES.i);
    const n = picture.framing.normal!;
    expect(Math.abs(n.x)).toBeCloseTo(0, 6);
    expect(Math.abs(n.y)).toBeCloseTo(1, 6);
    expect(Math.abs(n.z)).toBeCloseTo(0, 6);
    for (const v of picture.arc.flat())
      expect([Math.hypot(v.x, v.z), v.y]).toEqual([expect.closeTo(1, 12), expect.closeTo(0, 12)]);
    // p and q land on the unit circle 45° apart; the arc's ball is half its chord, 2 sin(22.5°) / 2.
    expect(picture.framing.arcRadius).toBeCloseTo(Math.sin(22.5 * DEG), 3);
    expect(picture.framing.allRadius).toBeCloseTo(1, 12);
    expect(picture.framing.allRadius).toBeGreaterThan(2.5 * picture.framing.arcRadius);
  });

  it('the arc’s framing holds the arc and both its ends; the whole picture holds that and every finite named point', () => {
    fc.assert(
      fc.property(pair, fc.boolean(), poleArb, ([p, q], long, pole) => {
        const path = slerpPath(p, q, long);
        const { framing, arc, points } = spherePicture(path, pole);
        expect(framing.arc.slice(0, arc.flat().length)).toEqual(arc.flat());
        const key = (v: Vec3) => `${v.x},${v.y},${v.z}`;
        const all = new Set(framing.all.map(key));
        for (const v of framing.arc) expect(all.has(key(v))).toBe(true);
        const arcKeys = new Set(framing.arc.map(key));
        for (const end of [points.p, path.flipped ? points.negQ : points.q])
          if (end.kind === 'finite') expect(arcKeys.has(key(end.position))).toBe(true);
        for (const placed of [...Object.values(points), ...basisPoints(pole).map((b) => b.placed)]) {
          if (placed.kind === 'finite') expect(all.has(key(placed.position)), key(placed.position)).toBe(true);
        }
        expect(framing.arcRadius).toBeLessThanOrEqual(framing.allRadius + 1e-12);
      }),
      RUNS,
    );
  });

  it('ballRadius is the farthest point from the middle of the bounding box', () => {
    expect(ballRadius([])).toBe(0);
    expect(ballRadius([{ x: 1, y: 2, z: 3 }])).toBe(0);
    expect(
      ballRadius([
        { x: -1, y: 0, z: 0 },
        { x: 3, y: 0, z: 0 },
        { x: 1, y: 1, z: 0 },
        { x: 1, y: -1, z: 0 },
      ]),
    ).toBeCloseTo(2, 12);
    // The middle of the box, not of the points: (1, ½, 0) here.
    expect(
      ballRadius([
        { x: -1, y: 0, z: 0 },
        { x: 3, y: 0, z: 0 },
        { x: 1, y: 1, z: 0 },
      ]),
    ).toBeCloseTo(Math.hypot(2, 0.5), 12);
    expect(
      ballRadius([
        { x: 0, y: 0, z: 0 },
        { x: 2, y: 2, z: 2 },
      ]),
    ).toBeCloseTo(Math.sqrt(3), 12);
  });
});

describe('±1, ±i, ±j, ±k in the picture', () => {
  it('from a named pole: the pole at infinity, its opposite at the centre, the other six on the unit sphere', () => {
    for (const [name, pole] of Object.entries(NAMED_POLES)) {
      const basis = basisPoints(pole);
      expect([...basis.map((b) => b.name)].sort()).toEqual(['1', 'i', 'j', 'k', '−1', '−i', '−j', '−k']);
      for (const { name: shown, placed } of basis) {
        const u = NAMED_POLES[shown.replace('−', '-') as keyof typeof NAMED_POLES];
        if (dot(u, pole) === 1) expect(placed, `${shown} from ${name}`).toEqual({ kind: 'pole' });
        else if (dot(u, pole) === -1)
          expect(placed.kind === 'finite' && placed.distance, `${shown} from ${name}`).toBe(0);
        else expect(placed.kind === 'finite' && placed.distance, `${shown} from ${name}`).toBeCloseTo(1, 12);
      }
    }
  });

  it('from a pole of the 24-cell such as (½, ½, ½, ½): all eight land, at √3 or 1/√3 from the centre', () => {
    const basis = basisPoints(quat(0.5, 0.5, 0.5, 0.5));
    for (const { placed } of basis) {
      expect(placed.kind).toBe('finite');
      if (placed.kind === 'finite')
        expect([Math.sqrt(3), 1 / Math.sqrt(3)].some((d) => Math.abs(d - placed.distance) < 1e-12)).toBe(true);
    }
    expect(referenceGrid(NAMED_POLES.k).basis).toEqual(basisPoints(NAMED_POLES.k));
  });
});

describe('how far nlerp falls behind slerp', () => {
  /** 2(φt − α(t)): slerp's turn minus nlerp's, with nlerp's angle α in the plane of the great circle. */
  const lead = (phi: number, t: number) => 2 * (phi * t - Math.atan2(t * Math.sin(phi), 1 - t + t * Math.cos(phi)));

  it('the largest lead on the first half, where it is, and its share of the turn, for the sampled t', () => {
    for (const [q, long] of [
      [quat(0, 0.7071068, 0, 0.7071068), false],
      [WIDE_PRESET.q, true],
      [quat(0.5, 0.5, 0.5, 0.5), false],
    ] as const) {
      const path = slerpPath(IDENTITY, q, long);
      const curves = speedCurves(path);
      const gap = nlerpGap(curves, path.turn);
      const expected = Math.max(...curves.t.filter((t) => t <= 0.5).map((t) => lead(path.phi, t)));
      expect(gap.turn).toBeCloseTo(expected, 9);
      expect(lead(path.phi, gap.t)).toBeCloseTo(expected, 9);
      expect(gap.share).toBeCloseTo(gap.turn / path.turn, 12);
    }
  });

  it('too small to see for the issue’s 45° (about 0.92° at t ≈ 0.22), plain for the wide preset’s φ = 150°', () => {
    const issue = slerpPath(IDENTITY, quat(0, 0.7071068, 0, 0.7071068), false);
    const small = nlerpGap(speedCurves(issue), issue.turn);
    expect(small.turn / DEG).toBeCloseTo(0.919, 2);
    expect(small.t).toBeCloseTo(0.22, 2);
    expect(small.share).toBeLessThan(PLAIN_GAP);
    const wide = slerpPath(WIDE_PRESET.p, WIDE_PRESET.q, WIDE_PRESET.long!);
    expect(wide.phi / DEG).toBeCloseTo(150, 4);
    expect(nlerpGap(speedCurves(wide), wide.turn).share).toBeGreaterThan(5 * PLAIN_GAP);
  });

  it('grows with φ, and is 0 when p = q', () => {
    const shares = [20, 60, 100, 140, 170].map((deg) => {
      const path = slerpPath(IDENTITY, fromAxisAngle({ x: 0, y: 1, z: 0 }, 2 * deg * DEG), true);
      return nlerpGap(speedCurves(path), path.turn).share;
    });
    for (let i = 1; i < shares.length; i++) expect(shares[i]!).toBeGreaterThan(shares[i - 1]!);
    const same = slerpPath(IDENTITY, IDENTITY, false);
    expect(nlerpGap(speedCurves(same), same.turn)).toEqual({ turn: 0, t: 0, share: 0 });
  });

  it('presets take the short way unless they say otherwise; the wide one takes the long way', () => {
    for (const preset of PRESETS)
      expect(presetPatch(preset)).toEqual({ p: preset.p, q: preset.q, t: preset.t, long: preset.id === 'wide' });
  });
});

describe('the warm-up: one pole, three dimensions', () => {
  it('projectFromBottom of a quaternion is the S³ view’s projection from the pole −1', () => {
    fc.assert(
      fc.property(unitQuat(), (u) => {
        fc.pre(u.w > -0.999);
        const mine = projectFromBottom([u.x, u.y, u.z, u.w])!;
        const view = stereographicProject(u, DEFAULT_POLE)!;
        expect(mine[0]).toBeCloseTo(view.x, 9);
        expect(mine[1]).toBeCloseTo(view.y, 9);
        expect(mine[2]).toBeCloseTo(view.z, 9);
      }),
      RUNS,
    );
  });

  it('the top lands on 0, the equator stays where it is, the pole lands nowhere', () => {
    expect(projectFromBottom([0, 1])).toEqual([0]);
    expect(projectFromBottom([0, 0, 1])).toEqual([0, 0]);
    expect(projectFromBottom([1, 0])).toEqual([1]);
    expect(projectFromBottom([-1, 0])).toEqual([-1]);
    const equator = projectFromBottom([Math.cos(1), Math.sin(1), 0])!;
    expect(Math.hypot(equator[0]!, equator[1]!)).toBeCloseTo(1, 15);
    expect(projectFromBottom([0, -1])).toBeNull();
    expect(projectFromBottom([0, 0, 0, -1])).toBeNull();
  });

  it('u at angle α from the top lands tan(α/2) out in every step; in step 3 that is tan(θ/4) for the turn θ = 2α about x', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('1', '2', '3' as const),
        fc.double({ min: -179, max: 179, noNaN: true }),
        (step, alpha) => {
          const w = warmup(step, alpha);
          expect(w.dimension).toBe(Number(step));
          expect(w.current.point).toHaveLength(w.dimension + 1);
          expect(w.current.image![0]).toBeCloseTo(Math.tan((alpha * DEG) / 2), 9);
          for (const c of w.current.image!.slice(1)) expect(c).toBe(0);
        },
      ),
      RUNS,
    );
    const turn = warmup('3', 60).current.point;
    expect(turnAlongPath(IDENTITY, quat(turn[0]!, turn[1]!, turn[2]!, turn[3]!)) / DEG).toBeCloseTo(120, 9);
    expect(warmup('3', 120).current.image![0]).toBeCloseTo(Math.sqrt(3), 12);
    expect(warmup('1', 180).current.image).toBeNull();
    expect(warmup('2', -180).current.image).toBeNull();
  });

  it('marks every 30° from −150° to 150°, the pole left out', () => {
    const { marks } = warmup('2', 0);
    expect(marks.map((m) => Math.round(m.alpha / DEG))).toEqual([-150, -120, -90, -60, -30, 0, 30, 60, 90, 120, 150]);
    expect(WARM_MARK_DEG).toBe(30);
    for (const m of marks) expect(m.image).not.toBeNull();
  });
});
