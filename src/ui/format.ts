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

/** Scientific notation with `digits` digits after the point, for numbers far below the 4 decimals shown: fmtSci(1e-12, 0) is "1e-12". */
export function fmtSci(value: number, digits: number): string {
  return value.toExponential(digits);
}

/** A small quantity that may vanish (φ, sin φ when p ≈ q): "0", 6 decimals, or scientific with 3 digits below 10⁻³. */
export function fmtSmall(value: number): string {
  if (value === 0) return '0';
  return Math.abs(value) < 1e-3 ? fmtSci(value, 3) : value.toFixed(6);
}

/**
 * A number 4 decimals would hide or drown — below 1e-3 (it would read 0.0000)
 * or from 1e5 on — as a mantissa of 2 decimals and a power of ten; null for
 * the rest (and for 0, NaN and ±∞).
 */
export function powerOfTen(value: number): { readonly mantissa: string; readonly exponent: number } | null {
  const size = Math.abs(value);
  if (!Number.isFinite(value) || value === 0 || (size >= 1e-3 && size < 1e5)) return null;
  const [mantissa, exponent] = value.toExponential(2).split('e');
  return { mantissa: mantissa!, exponent: Number(exponent) };
}

/** A number that may be tiny, huge or not one, in a sentence: "0.1235", "1.11×10⁻¹⁶", "NaN", "∞". */
export function fmtPow10(value: number): string {
  if (Number.isNaN(value)) return 'NaN';
  if (!Number.isFinite(value)) return value > 0 ? '∞' : '−∞';
  const power = powerOfTen(value);
  if (!power) return fmt(value);
  const sup = String(power.exponent).replace(/[-0-9]/g, (c) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(c)]!);
  return `${power.mantissa}×10${sup}`;
}

/** "2.0000 + 1.0000i", "0.7071 - 0.7071i": a complex number re + im·i, its parts as `fmt` writes them. */
export function fmtComplex(re: number, im: number, decimals = 4): string {
  const imaginary = fmt(im, decimals);
  return imaginary.startsWith('-')
    ? `${fmt(re, decimals)} - ${imaginary.slice(1)}i`
    : `${fmt(re, decimals)} + ${imaginary}i`;
}
