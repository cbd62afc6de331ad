/**
 * The slerp chapter as the kit runs it: slerpModel derives every number the
 * page shows from the URL's state (the lecture's example included), keeps the
 * expensive parts while only t moves (Play is the kit's: tests/app/play.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';
import { IDENTITY } from '../../src/math/quaternion';
import {
  NAMED_POLES,
  params,
  publishSlerp,
  slerpLocal,
  slerpModel,
  type SlerpState,
} from '../../src/chapters/slerp/model';
import { sumTex, warmupTex } from '../../src/chapters/slerp/tex';
import { DEG, expectQuatClose } from '../math/helpers';

/** The state a URL's query gives the chapter. */
const stateOf = (query: string): SlerpState => ({
  ...parseParams(params, new URLSearchParams(query)).state,
  ...slerpLocal(),
});
/** |a − b|, named in the failure message. */
const expectNear = (actual: number, expected: number, eps: number, what: string) =>
  expect(Math.abs(actual - expected), `${what}: ${actual} vs ${expected}`).toBeLessThan(eps);

describe('slerpModel', () => {
  it('the issue’s URL: s = (0, sin 22.5°, 0, cos 22.5°), l1 = l2 = sin 22.5° / sin 45°, φ = 45°, θ = 90°', () => {
    const model = slerpModel(stateOf('p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5'));
    expectQuatClose(model.point.s, { x: 0, y: Math.sin(22.5 * DEG), z: 0, w: Math.cos(22.5 * DEG) }, 1e-7);
    expectQuatClose(model.teapot, model.point.s, 1e-15);
    expectNear(model.point.l1, Math.sin(22.5 * DEG) / Math.sin(45 * DEG), 1e-7, 'l1');
    expectNear(model.point.l2, model.point.l1, 1e-12, 'l2');
    expectNear(model.phiDeg, 45, 1e-5, 'φ (°)');
    expectNear(model.thetaDeg, 90, 1e-5, 'θ (°)');
    expectNear(model.speed.rate, 90, 1e-5, 'slerp’s angular speed (° per unit of t)');
    expectNear(model.speed.slerp, 45, 1e-5, 'turned at t = ½ (°)');
    expectNear(model.lerpMin, Math.cos(22.5 * DEG), 1e-7, 'lerp’s shortest length');
    expect([model.near, model.naive, model.proof]).toEqual(['normal', 'same', null]);
    // What data-state publishes beside the state (the runtime rounds it to the 4 decimals shown).
    const published = publishSlerp(model);
    expect(published.s).toEqual([model.point.s.x, model.point.s.y, model.point.s.z, model.point.s.w]);
    // The teapot shows s, normalized (equal to the last bit or so).
    const [x, y, z, w] = published.teapotQuat as number[];
    expectQuatClose({ x: x!, y: y!, z: z!, w: w! }, model.point.s, 1e-15);
    expect(published).toMatchObject({
      farSide: false,
      flipped: false,
      linearFallback: false,
      l1: model.point.l1,
      l2: model.point.l2,
    });
    expect(published.circleS).toBe(model.point.circle.s);
  });

  it('the defaults: p = 1, q = 120° about (1, 1, 1), t = 0.3, shown from the pole i that auto picks', () => {
    const model = slerpModel(stateOf(''));
    expectNear(model.thetaDeg, 120, 1e-9, 'θ (°)');
    expectNear(model.phiDeg, 60, 1e-9, 'φ (°)');
    expect(model.pole).toEqual(NAMED_POLES.i);
    expect(model.poleText).toBe('i');
    expect(publishSlerp(model).poleUsed).toEqual([1, 0, 0, 0]);
    expect([model.showNlerp, model.showLerp]).toEqual([true, false]);
    expect(model.farNames).toEqual([]);
    expect(model.poleNames).toEqual([]);
  });

  it('p·q < 0: the short way flips to −q (φ = 60°), the long way keeps q (φ = 120°)', () => {
    const short = slerpModel(stateOf('q=0,0,0.866025,-0.5&t=0.5'));
    const long = slerpModel(stateOf('q=0,0,0.866025,-0.5&t=0.5&long=1'));
    expect([short.path.farSide, short.path.flipped, long.path.flipped]).toEqual([true, true, false]);
    expectNear(short.phiDeg, 60, 1e-4, 'φ the short way (°)');
    expectNear(long.phiDeg, 120, 1e-4, 'φ the long way (°)');
    expectQuatClose(short.point.s, { x: 0, y: 0, z: -0.5, w: Math.sqrt(3) / 2 }, 1e-6);
    expectQuatClose(long.point.s, { x: 0, y: 0, z: Math.sqrt(3) / 2, w: 0.5 }, 1e-6);
  });

  it('names the points the pole −1 sends to infinity: −p on it, a q 10° from it as an arrow', () => {
    expect(slerpModel(stateOf('pole=-1')).poleNames).toEqual(['−p']);
    expect(slerpModel(stateOf('pole=-1')).poleText).toBe('−1');
    const near = slerpModel(stateOf('q=0,0,0.087156,-0.996195&pole=-1'));
    expect(near.farNames).toContain('q');
  });

  it('p ≈ q: the fallback and the naive 0/0 for q = p; a tiny but exact φ at 0.01°', () => {
    const same = slerpModel(stateOf('q=0,0,0,1'));
    expect([same.near, same.naive, same.proof]).toEqual(['fallback', 'nan', 'fallback']);
    const hair = slerpModel(stateOf('q=0,0,0.000001,1&t=0.5'));
    expect(hair.near).toBe('fallback');
    expect(hair.point.linearFallback).toBe(true);
    const small = slerpModel({ ...stateOf(''), q: { x: Math.sin(0.005 * DEG), y: 0, z: 0, w: Math.cos(0.005 * DEG) } });
    expect(small.near).toBe('accurate');
    expect(small.naive, `naive φ loses ${small.naiveError} of φ`).toBe('digits');
    expect(small.naiveError).toBeGreaterThan(1e-12);
  });

  it('keeps the path, the curves, the picture and the grid while only t moves; a new pole redraws the picture, not the path', () => {
    const base = stateOf('t=0.2');
    const a = slerpModel(base);
    const b = slerpModel({ ...base, t: 0.7 });
    expect(b.path).toBe(a.path);
    expect(b.curves).toBe(a.curves);
    expect(b.ticks).toBe(a.ticks);
    expect(b.picture).toBe(a.picture);
    expect(b.grid).toBe(a.grid);
    expect(b.point).not.toBe(a.point);
    const c = slerpModel({ ...base, pole: 'k' });
    expect(c.path).toBe(a.path);
    expect(c.picture).not.toBe(a.picture);
    expect(c.grid).not.toBe(a.grid);
    // Equal values in new objects (a URL read again) are the same inputs.
    const d = slerpModel({ ...base, pole: 'k', p: { ...IDENTITY } });
    expect(d.path).toBe(a.path);
    expect(d.picture).toBe(c.picture);
    expect(slerpModel({ ...base, long: true }).path).not.toBe(a.path);
  });
});

describe('the S³ view, the warm-up and the formulas from the URL', () => {
  it('frames the p–q arc unless frame=all; the legend names the pole i and −i at the centre', () => {
    const model = slerpModel(stateOf(''));
    expect(stateOf('').frame).toBe('arc');
    expect(stateOf('frame=all').frame).toBe('all');
    expect([model.poleText, model.centreText]).toEqual(['i', '−i']);
    expect(slerpModel(stateOf('pole=-1')).centreText).toBe('1');
    // A pole of the 24-cell has no name: the legend writes its components.
    const unnamed = slerpModel(stateOf('q=0.55,0.55,0.55,0.3'));
    expect([unnamed.poleText, unnamed.centreText, Math.abs(unnamed.pole.w)]).toEqual(['', '', 0.5]);
  });

  it('the warm-up: step and angle from the URL, u′ = tan(α/2) with the live numbers in the formula', () => {
    const first = slerpModel(stateOf(''));
    expect([first.warmup.step, first.warmup.current.image![0]]).toEqual(['1', expect.closeTo(Math.tan(30 * DEG), 12)]);
    expect(warmupTex(first.warmup)).toContain("x' &= \\frac{x}{1 + y} \\\\ &= \\frac{0.8660}{1.5000} = 0.5774");
    const third = slerpModel(stateOf('warm=3&warmangle=120'));
    expect(warmupTex(third.warmup)).toContain('\\mathbf u &= (x, y, z, w) = (0.8660, 0.0000, 0.0000, -0.5000)');
    expect(warmupTex(third.warmup)).toContain('= (1.7321, 0.0000, 0.0000)');
    expect(publishSlerp(third).warmImage).toEqual([expect.closeTo(Math.sqrt(3), 12), 0, 0]);
    expect(warmupTex(slerpModel(stateOf('warm=2&warmangle=-180')).warmup)).toContain('= \\infty');
  });

  it('p ≈ q: the fallback’s formula divides by the length of the same sum, written out (no empty ‖·‖)', () => {
    const near = slerpModel(stateOf('q=0,0,0.000001,1&t=0.5'));
    const tex = sumTex(near.path, near.point);
    expect(tex).toContain(
      '\\frac{(1-t)\\,\\mathbf{p} + t\\,\\mathbf{q}}{\\lVert (1-t)\\,\\mathbf{p} + t\\,\\mathbf{q} \\rVert}',
    );
    expect(tex).not.toContain('\\cdot');
  });

  it('publishes how far nlerp falls behind: about 0.92° for the issue’s 45°', () => {
    expect(publishSlerp(slerpModel(stateOf('q=0,0.7071068,0,0.7071068'))).gap).toBeCloseTo(0.919, 2);
  });
});
