/**
 * What the tests in every layer (unit, DOM, browser) compare against, in one place: the lecture's worked numbers
 * as the page prints them, and how a number is printed to 4 decimals.
 */

/** A number to the 4 decimals the page shows, with ASCII minus and no "-0.0000". */
export function f4(value: number): string {
  const text = value.toFixed(4);
  return text === '-0.0000' ? '0.0000' : text;
}

/** The slide's Rz(−45°) Ry(60°) Rx(45°) (x = 45°, y = 60°, z = −45°, order xyz), row by row, to 4 decimals. */
export const SLIDE_MATRIX: readonly string[] = [
  '0.3536',
  '0.9330',
  '-0.0670',
  '-0.3536',
  '0.0670',
  '-0.9330',
  '-0.8660',
  '0.3536',
  '0.3536',
];

/** The Euler chapter's URL for the slide's example. */
export const SLIDE_EULER_QUERY = 'order=xyz&x=45&y=60&z=-45';
