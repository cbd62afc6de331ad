/**
 * How numbers are written for the student, in one place: 4 decimals for
 * components and matrix entries, 2 for angles in degrees, never "-0.0000",
 * and the same rounding for what a chapter publishes in `data-state`.
 */
import type { Quat, Vec3 } from '../math/quaternion';

/** Formats a number the student reads: 4 decimals, and never "-0.0000". */
export function fmt(value: number, decimals = 4): string {
  const text = value.toFixed(decimals);
  return /^-0\.?0*$/.test(text) ? text.slice(1) : text;
}

/** An angle in degrees, e.g. "45.00°". */
export function fmtDeg(value: number, decimals = 2): string {
  return `${fmt(value, decimals)}°`;
}

/** A change of angle with its sign spelled out: "+30.00°", "-30.00°", "0.00°". */
export function fmtSignedDeg(value: number, decimals = 2): string {
  const text = fmtDeg(value, decimals);
  return value > 0 && Number(fmt(value, decimals)) !== 0 ? `+${text}` : text;
}

/** "(0.0000, 0.7071, 0.0000, 0.7071)": a quaternion's components x, y, z, w. */
export function fmtQuat(q: Quat, decimals = 4): string {
  return `(${fmt(q.x, decimals)}, ${fmt(q.y, decimals)}, ${fmt(q.z, decimals)}, ${fmt(q.w, decimals)})`;
}

/** "(1.0000, 0.0000, 0.0000)": a vector's components. */
export function fmtVec(v: Vec3, decimals = 4): string {
  return `(${fmt(v.x, decimals)}, ${fmt(v.y, decimals)}, ${fmt(v.z, decimals)})`;
}

/** A number as the page shows it, back as a number (4 decimals, no -0): what `data-state` publishes. */
export function roundShown(value: number, decimals = 4): number {
  return Number(fmt(value, decimals));
}
