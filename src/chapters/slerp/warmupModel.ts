/** The warm-up: the same pole idea one dimension at a time — a circle onto a line, a sphere onto a plane, S³ into space. Pure. */
import { degToRad } from '../../math/vector';

// --- The warm-up: the same pole idea, one dimension at a time.

/** Its steps: a circle onto a line, a sphere onto a plane, S³ into space. */
export const WARM_STEPS = ['1', '2', '3'] as const;
export type WarmStep = (typeof WARM_STEPS)[number];
/** The warm-up's marks stand every this many degrees from the top. */
export const WARM_MARK_DEG = 30;

/**
 * Stereographic projection of a point u of the unit n-sphere (n + 1 coordinates, u assumed unit)
 * from the pole at the bottom, N = (0, …, 0, −1), onto the flat space through the centre:
 * u ↦ (u₁, …, uₙ) / (1 + uₙ₊₁). The top goes to 0, the equator stays, N has no image (null).
 * For a quaternion (x, y, z, w) it is the S³ view's projection from the pole −1 (stereographicProject).
 */
export function projectFromBottom(u: readonly number[]): number[] | null {
  const head = u.slice(0, -1);
  const last = u[u.length - 1] ?? 0;
  // 1 + uₙ₊₁ = |u − N|²/2 for unit u: the sum keeps its digits next to the pole.
  const denom = (head.reduce((sum, c) => sum + c * c, 0) + (last + 1) ** 2) / 2;
  return denom === 0 ? null : head.map((c) => c / denom);
}

/** A point of the warm-up's sphere and where it lands. */
export interface WarmPoint {
  /** Its angle from the top (radians); ±π is the pole. */
  readonly alpha: number;
  /** (sin α, 0, …, 0, cos α): in step 3 the quaternion (sin α, 0, 0, cos α), a turn by 2α about x. */
  readonly point: readonly number[];
  /** Where it lands, tan(α/2) along the first axis; null at the pole. */
  readonly image: readonly number[] | null;
}

export interface Warmup {
  readonly step: WarmStep;
  /** The dimension of the sphere: 1 (circle), 2 (sphere), 3 (S³). */
  readonly dimension: 1 | 2 | 3;
  readonly current: WarmPoint;
  /** Marks every WARM_MARK_DEG from the top, on both sides (the pole left out). */
  readonly marks: readonly WarmPoint[];
}

/** sin and cos of an angle in degrees, exact at multiples of 90°: at 180° u is the pole itself, not 10⁻¹⁶ beside it. */
function sinCosDeg(deg: number): [number, number] {
  const quarter = ((deg % 360) + 360) % 360;
  const exact: Record<number, [number, number]> = { 0: [0, 1], 90: [1, 0], 180: [0, -1], 270: [-1, 0] };
  if (quarter in exact) return exact[quarter]!;
  const a = degToRad(deg);
  return [Math.sin(a), Math.cos(a)];
}

/** The warm-up's point at `alphaDeg` (degrees) from the top of the sphere of `dimension`, and where it lands. */
export function warmPoint(dimension: number, alphaDeg: number): WarmPoint {
  const [sin, cos] = sinCosDeg(alphaDeg);
  const point = [sin, ...Array.from({ length: dimension - 1 }, () => 0), cos];
  return { alpha: degToRad(alphaDeg), point, image: projectFromBottom(point) };
}

export function warmup(step: WarmStep, alphaDeg: number): Warmup {
  const dimension = Number(step) as 1 | 2 | 3;
  const count = 180 / WARM_MARK_DEG - 1;
  const marks = Array.from({ length: 2 * count + 1 }, (_, i) => warmPoint(dimension, (i - count) * WARM_MARK_DEG));
  return { step, dimension, current: warmPoint(dimension, alphaDeg), marks };
}
