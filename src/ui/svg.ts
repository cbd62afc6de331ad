/**
 * A tiny SVG element builder (createElementNS; text only through
 * textContent, never markup), for 2D figures and plots.
 */
const SVG_NS = 'http://www.w3.org/2000/svg';

type Attrs = Record<string, string | number | undefined>;

export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string)[]
): SVGElementTagNameMap[K] {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined) continue;
    if (key === 'text') element.textContent = String(value);
    else element.setAttribute(key, String(value));
  }
  element.append(...children);
  return element;
}

/** A number for an SVG attribute: a few decimals are plenty for drawing. */
export const n = (value: number): string => (Math.abs(value) < 5e-5 ? '0' : value.toFixed(4));

/** A polyline's `points` attribute. */
export const pointsAttr = (points: readonly (readonly [number, number])[]): string =>
  points.map(([x, y]) => `${n(x)},${n(y)}`).join(' ');
