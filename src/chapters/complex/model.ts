/**
 * Everything the complex-numbers chapter shows, derived in one place from its
 * state (p, θ, the length r of q when it may leave the unit circle, and how
 * far the construction has gone): the product pq the lecture's way, the same
 * point by the 2×2 matrix, the similar triangles (0, 1, q) and (0, p, pq) with
 * the one in between, the path p·qᵘ along which q carries p, the size of the
 * plane, and the same turn as a 3D rotation about z for the bridge to the next
 * chapter. Also the pure rules that turn a drag into state. No DOM here.
 */
import type { KitOf } from '../../app/chapter';
import { playParam } from '../../app/play';
import { numberParam, numbersParam, type StateOf } from '../../app/params';
import {
  applyMat2,
  complexAbs,
  complexArg,
  complexConjugate,
  complexMultiply,
  fromAngle,
  fromPolar,
  toMatrix2,
  type Complex,
  type Mat2,
  type Vec2,
} from '../../math/complex';
import { fromAxisAngle, rotateVector, type Quat, type Vec3 } from '../../math/quaternion';
import { degToRad, radToDeg } from '../../math/vector';
import { roundShown } from '../../ui/format';
import type { ComplexKey } from './text.en';

/** p = x + yi: each part in [−10, 10], written with 4 decimals. */
export const POINT_RANGE = { min: -10, max: 10 } as const;
export const POINT_DECIMALS = 4;
/** A rotation angle in degrees (DESIGN: [−720, 720], more than a turn either way). */
export const ANGLE_RANGE = { min: -720, max: 720, decimals: 2 } as const;
/** |q| when q may leave the unit circle: (0, 5], the smallest length one hundredth; written with 6 decimals, as components are. */
export const LENGTH_RANGE = { min: 0.01, max: 5, decimals: 6 } as const;
/** The point p the chapter opens with: 2 + i. */
export const DEFAULT_POINT: readonly number[] = [2, 1];

/** p's two parts (the URL's list always has them: its default is not null). */
export const pointOf = (state: Pick<ComplexState, 'p'>): readonly number[] => state.p ?? DEFAULT_POINT;

export const params = [
  numbersParam('p', 2, DEFAULT_POINT, POINT_DECIMALS, POINT_RANGE),
  numberParam('angle', { default: 45, ...ANGLE_RANGE }),
  /** Absent: q = cos θ + i sin θ on the unit circle (length 1). Given (even 1): q = r(cos θ + i sin θ), the free length on. */
  numberParam('r', { default: null, ...LENGTH_RANGE }),
  /** How far the construction has carried (0, 1, q) towards (0, p, pq): 1 is all the way (it rests there). */
  numberParam('t', { default: 1, min: 0, max: 1, decimals: 4 }),
] as const;

/**
 * Play: the construction carries (0, 1, q) onto (0, p, pq) in 3 seconds, easing in and out; with reduced motion a
 * press moves it a quarter of the way.
 */
export const play = playParam('t', {
  name: 'construct',
  seconds: 3,
  reducedStep: 0.25,
  ease: (p) => 0.5 - 0.5 * Math.cos(Math.PI * p),
});

/**
 * Not in the URL: the size of the plane held while a point is dragged. Refitted under the pointer, the plane
 * would map the same spot to a point farther out, grow again, and run away; it is fitted again on release.
 */
export interface ComplexLocal {
  readonly hold: number | null;
}
export type ComplexState = StateOf<typeof params> & ComplexLocal;
export const complexLocal = (): ComplexLocal => ({ hold: null });
export type ComplexKit = KitOf<typeof params, ComplexModel, ComplexKey, ComplexLocal>;

/**
 * Half-widths the plane may take, in plane units: the smallest that leaves a
 * margin around 1, p, q and pq is used, so the picture changes size in steps.
 * The last one holds |pq| up to 10√2 · 5.
 */
export const PLANE_EXTENTS = [1.5, 2, 2.5, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 30, 40, 50, 60, 80, 100] as const;
/** Room left around the farthest point, as a share of its distance from 0. */
const PLANE_MARGIN = 1.15;
/** Grid lines per half-width of the plane, about. */
const GRID_LINES = 4;
/** A dragged point snaps to steps of about this share of the half-width. */
const SNAP_SHARE = 1 / 50;
/** A dragged q's length snaps to this step (and is never less). */
const LENGTH_SNAP = 0.05;
/** Samples along the path p·qᵘ, per half turn. */
const PATH_SAMPLES_PER_HALF_TURN = 48;

/** The largest of 1, 2, 5 × 10ᵏ that is at most `value` (> 0): steps a grid or a drag can use. */
export function niceStep(value: number): number {
  const power = 10 ** Math.floor(Math.log10(value));
  const mantissa = value / power;
  return (mantissa >= 5 ? 5 : mantissa >= 2 ? 2 : 1) * power;
}

/** The smallest plane extent with room for points at these distances from 0 (and for 1). */
export function fitExtent(distances: readonly number[]): number {
  const needed = PLANE_MARGIN * Math.max(1, ...distances);
  return PLANE_EXTENTS.find((extent) => extent >= needed) ?? PLANE_EXTENTS[PLANE_EXTENTS.length - 1]!;
}

/** The step a dragged point snaps to on a plane of this half-width. */
const dragStep = (extent: number): number => niceStep(extent * SNAP_SHARE);

/** Rounds to a multiple of `step`, then to `decimals` (so 0.1 + 0.2 is written 0.3). */
const snap = (value: number, step: number, decimals: number) => roundShown(Math.round(value / step) * step, decimals);
const clamp = (value: number, { min, max }: { readonly min: number; readonly max: number }) =>
  Math.min(max, Math.max(min, value));

/** p from where it is dragged to: snapped to the plane's drag step, kept in [−10, 10]. */
export function pointFromDrag(at: Vec2, extent: number): [number, number] {
  const step = dragStep(extent);
  return [clamp(snap(at.x, step, POINT_DECIMALS), POINT_RANGE), clamp(snap(at.y, step, POINT_DECIMALS), POINT_RANGE)];
}

/**
 * θ in degrees from where q is dragged to: the current angle plus the turn
 * from q to the pointer (the argument of pointer · q̄, in (−180°, 180°]), so
 * that dragging on past 180° keeps counting turns; whole degrees, in range.
 * At the origin the pointer names no direction and θ stays.
 */
export function angleFromDrag(at: Vec2, currentDeg: number): number {
  if (Math.hypot(at.x, at.y) === 0) return currentDeg;
  const turn = complexArg(complexMultiply({ re: at.x, im: at.y }, complexConjugate(fromAngle(degToRad(currentDeg)))));
  return clamp(Math.round(currentDeg + radToDeg(turn)), ANGLE_RANGE);
}

/**
 * |q| from where a free q is dragged to, in [LENGTH_SNAP, 5]: its distance from 0 in steps of LENGTH_SNAP, or the
 * exact length of the grid point the pointer snaps to (as p does on this plane), whichever is nearer the pointer.
 * So q dragged onto 1 + i is √2 long, not 1.4.
 */
export function lengthFromDrag(at: Vec2, extent: number): number {
  const distance = Math.hypot(at.x, at.y);
  const [x, y] = pointFromDrag(at, extent);
  const stepped = snap(distance, LENGTH_SNAP, LENGTH_RANGE.decimals);
  const gridPoint = roundShown(Math.hypot(x, y), LENGTH_RANGE.decimals);
  const length = Math.abs(gridPoint - distance) < Math.abs(stepped - distance) ? gridPoint : stepped;
  return clamp(length, { min: LENGTH_SNAP, max: LENGTH_RANGE.max });
}

/** The change a drag of q makes: its angle, and its length too when q may leave the unit circle. */
export function qFromDrag(
  at: Vec2,
  state: Pick<ComplexState, 'angle' | 'r'>,
  extent: number,
): Pick<ComplexState, 'angle'> & Partial<Pick<ComplexState, 'r'>> {
  const angle = angleFromDrag(at, state.angle);
  return state.r === null ? { angle } : { angle, r: lengthFromDrag(at, extent) };
}

/**
 * Where the construction has carried 1 at progress u ∈ [0, 1]: turned by u·arg p
 * and grown from length 1 to |p| linearly, so w(0) = 1 and w(1) = p. The
 * triangle (0, w, wq) is then (0, 1, q) at u = 0 and (0, p, pq) at u = 1, and a
 * similar triangle in between (multiplying by w turns and scales, nothing else).
 */
export function constructionMultiplier(p: Complex, u: number): Complex {
  return fromPolar(1 + u * (complexAbs(p) - 1), u * complexArg(p));
}

/**
 * The path of `start` multiplied by qᵘ for u from 0 to 1, where qᵘ turns by uθ
 * and has length 1 + u(|q| − 1): the way multiplying by q carries a point, a
 * circular arc when |q| = 1 (several turns when |θ| > 360°).
 */
export function turnPath(start: Complex, length: number, theta: number): Complex[] {
  const samples = Math.max(2, Math.ceil((Math.abs(theta) / Math.PI) * PATH_SAMPLES_PER_HALF_TURN));
  return Array.from({ length: samples + 1 }, (_, i) => {
    const u = i / samples;
    return complexMultiply(start, fromPolar(1 + u * (length - 1), u * theta));
  });
}

/** A triangle with one corner at 0: its other two corners. */
export interface Triangle {
  readonly a: Complex;
  readonly b: Complex;
}

export interface ComplexModel {
  /** p = x + yi. */
  readonly p: Complex;
  /** θ in degrees as set, and in radians. */
  readonly angleDeg: number;
  readonly theta: number;
  /** The same turn as θ, in [−180°, 180°]: what the triangle's angle at 0 shows. */
  readonly turnDeg: number;
  /** q may leave the unit circle (r is given). */
  readonly free: boolean;
  /** |q|: r when free, else 1. */
  readonly length: number;
  /** q = |q|(cos θ + i sin θ). */
  readonly q: Complex;
  /** The lecture's product pq = (x cos θ − y sin θ) + (x sin θ + y cos θ)i (times |q|). */
  readonly product: Complex;
  /** The rotation matrix of θ, and the matrix of multiplying by q (|q| times it). */
  readonly rotation: Mat2;
  readonly matrix: Mat2;
  /** The matrix times (x, y): the same point as pq, computed the other way. */
  readonly matrixResult: Vec2;
  /** The larger gap between a part of pq and the matching matrix result (rounding only). */
  readonly gap: number;
  /** |p|, arg p in degrees (null when p = 0), |pq|. */
  readonly pAbs: number;
  readonly pArgDeg: number | null;
  readonly productAbs: number;
  /** The turn from p to pq in [−180°, 180°] and |pq| / |p|; null when p = 0. */
  readonly productTurnDeg: number | null;
  readonly ratio: number | null;
  /** The triangles (0, 1, q) and (0, p, pq), and the one the construction has reached (null at rest, t = 1). */
  readonly start: Triangle;
  readonly end: Triangle;
  readonly between: Triangle | null;
  /** p·qᵘ for u from 0 to 1. */
  readonly path: readonly Complex[];
  /** Half-width of the plane (along its shorter side), and its grid step. */
  readonly extent: number;
  readonly gridStep: number;
  /** The turn as a unit quaternion about z, and what it does to (x, y, 0): the bridge to 3D. */
  readonly bridge: { readonly quat: Quat; readonly turned: Vec3 };
}

export function complexModel(state: ComplexState): ComplexModel {
  const [x, y] = pointOf(state);
  const p: Complex = { re: x!, im: y! };
  const theta = degToRad(state.angle);
  const length = state.r ?? 1;
  const unit = fromAngle(theta);
  const q = fromPolar(length, theta);
  const product = complexMultiply(p, q);
  const matrix = toMatrix2(q);
  const matrixResult = applyMat2(matrix, { x: p.re, y: p.im });
  const pAbs = complexAbs(p);
  const productAbs = complexAbs(product);
  const zero = pAbs === 0;
  const w = constructionMultiplier(p, state.t);
  const extent = state.hold ?? fitExtent([pAbs, length, productAbs]);
  return {
    p,
    angleDeg: state.angle,
    theta,
    turnDeg: radToDeg(complexArg(unit)),
    free: state.r !== null,
    length,
    q,
    product,
    rotation: toMatrix2(unit),
    matrix,
    matrixResult,
    gap: Math.max(Math.abs(product.re - matrixResult.x), Math.abs(product.im - matrixResult.y)),
    pAbs,
    pArgDeg: zero ? null : radToDeg(complexArg(p)),
    productAbs,
    productTurnDeg: zero ? null : radToDeg(complexArg(complexMultiply(product, complexConjugate(p)))),
    ratio: zero ? null : productAbs / pAbs,
    start: { a: { re: 1, im: 0 }, b: q },
    end: { a: p, b: product },
    between: state.t >= 1 ? null : { a: w, b: complexMultiply(w, q) },
    path: turnPath(p, length, theta),
    extent,
    gridStep: niceStep(extent / GRID_LINES),
    bridge: bridgeOf(p, theta),
  };
}

/** θ about the z axis as a unit quaternion (sin(θ/2)·z, cos(θ/2)), and the point (x, y, 0) turned by it. */
function bridgeOf(p: Complex, theta: number): ComplexModel['bridge'] {
  const quat = fromAxisAngle({ x: 0, y: 0, z: 1 }, theta);
  return { quat, turned: rotateVector(quat, { x: p.re, y: p.im, z: 0 }) };
}

/** The examples beside the view: q = i, q = −1 on the unit circle, and q = 1 + i (45°, length √2). */
export const EXAMPLES = [
  { id: 'i', label: 'q = i', angle: 90, r: null },
  { id: 'minus-one', label: 'q = −1', angle: 180, r: null },
  { id: 'one-plus-i', label: 'q = 1 + i', angle: 45, r: roundShown(Math.SQRT2, LENGTH_RANGE.decimals) },
] as const;

/** What `data-state` carries beside the state: the numbers the page shows. */
export function publishComplex(model: ComplexModel): Readonly<Record<string, unknown>> {
  const pair = (c: Complex) => [c.re, c.im];
  return {
    q: pair(model.q),
    pq: pair(model.product),
    matrixResult: [model.matrixResult.x, model.matrixResult.y],
    length: model.length,
    extent: model.extent,
    productTurn: model.productTurnDeg,
    ratio: model.ratio,
    bridgeQuat: [model.bridge.quat.x, model.bridge.quat.y, model.bridge.quat.z, model.bridge.quat.w],
    bridgeTurned: [model.bridge.turned.x, model.bridge.turned.y, model.bridge.turned.z],
  };
}
