/**
 * A tiny SVG element builder (createElementNS; text only through
 * textContent, never markup), for 2D figures and plots.
 */
import { nextId } from './dom';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Half of 44 px, the least target a finger can aim at: the radius of a 2D figure's handle or key reach, in CSS px. */
export const FINGER_RADIUS_PX = 22;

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

/**
 * Arrowhead markers for `marker-end`, one per role, each with its own id (a page may show a figure twice) and its
 * path classed `mk mk-<role>`; `size` is in stroke widths, `tip` where the line ends on the 10-unit head.
 */
export function arrowMarkers<R extends string>(
  prefix: string,
  roles: readonly R[],
  { size = 4, tip = 9 }: { size?: number; tip?: number } = {},
): { defs: SVGDefsElement; ids: Record<R, string> } {
  const ids = {} as Record<R, string>;
  const defs = svg('defs');
  for (const role of roles) {
    ids[role] = nextId(`${prefix}-${role}`);
    defs.append(
      svg(
        'marker',
        {
          id: ids[role],
          viewBox: '0 0 10 10',
          refX: tip,
          refY: 5,
          markerWidth: size,
          markerHeight: size,
          orient: 'auto-start-reverse',
          markerUnits: 'strokeWidth',
        },
        svg('path', { d: 'M0,0 L10,5 L0,10 z', class: `mk mk-${role}` }),
      ),
    );
  }
  return { defs, ids };
}
