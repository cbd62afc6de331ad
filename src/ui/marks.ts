/**
 * The marks of a 2D figure (lines, dots, labels, arrows, axes) drawn into one SVG group again on every redraw
 * without rebuilding it: each redraw places its marks in order, and the element drawn in the same place last time is
 * kept when its tag is the same, with only the attributes (and text) that changed written. `end()` removes what
 * this redraw no longer drew. During Play a figure so moves its elements instead of making new ones each frame.
 *
 * Coordinates are the figure's own (its viewBox); text goes in only as textContent, never as markup.
 */
import { n, pointsAttr } from './svg';

const SVG_NS = 'http://www.w3.org/2000/svg';

/** A mark's attributes; `text` is its text content; undefined leaves an attribute out. */
export type MarkAttrs = Readonly<Record<string, string | number | undefined>>;

type Point = readonly [number, number];

export interface Marks {
  /** Places the next mark: an element `tag` with exactly these attributes. */
  add<K extends keyof SVGElementTagNameMap>(tag: K, attrs: MarkAttrs): SVGElementTagNameMap[K];
  /** A segment from `a` to `b`, classed `cls` (more attributes, e.g. a marker, in `extra`). */
  line(a: Point, b: Point, cls: string, extra?: MarkAttrs): SVGLineElement;
  /** A segment with an arrowhead at `b` (`marker` is the id of an `arrowMarkers` marker). */
  arrow(a: Point, b: Point, cls: string, marker: string): SVGLineElement;
  /** A dot of radius `r` at `at`. */
  dot(at: Point, r: number, cls: string, extra?: MarkAttrs): SVGCircleElement;
  /** Text centred on `at`. */
  label(at: Point, text: string, cls: string, extra?: MarkAttrs): SVGTextElement;
  /** A polyline through `points`. */
  polyline(points: readonly Point[], cls: string, extra?: MarkAttrs): SVGPolylineElement;
  /** An axis from `from` to `to` with a tick at each of `ticks` (points on it) of half-length `tick` across it. */
  axis(from: Point, to: Point, ticks: readonly Point[], tick: number, cls: string): void;
  /** Ends a redraw: the marks it did not place again are removed, and the next redraw starts from the first. */
  end(): void;
}

/** What each kept element was last given, so that an attribute left out this time is removed. */
const given = new WeakMap<Element, MarkAttrs>();

export function createMarks(group: SVGGElement | SVGSVGElement): Marks {
  let index = 0;

  function add<K extends keyof SVGElementTagNameMap>(tag: K, attrs: MarkAttrs): SVGElementTagNameMap[K] {
    let element = group.children[index] as SVGElementTagNameMap[K] | undefined;
    if (!element || element.localName !== tag) {
      const made = document.createElementNS(SVG_NS, tag);
      if (element) group.insertBefore(made, element);
      else group.append(made);
      element = made;
    }
    index += 1;
    const before = given.get(element) ?? {};
    for (const [key, value] of Object.entries(attrs)) {
      if (value === undefined) continue;
      const text = String(value);
      if (key === 'text') {
        if (element.textContent !== text) element.textContent = text;
      } else if (element.getAttribute(key) !== text) element.setAttribute(key, text);
    }
    for (const key of Object.keys(before))
      if (attrs[key] === undefined) {
        if (key === 'text') element.textContent = '';
        else element.removeAttribute(key);
      }
    given.set(element, attrs);
    return element;
  }

  const line = (a: Point, b: Point, cls: string, extra: MarkAttrs = {}) =>
    add('line', { x1: n(a[0]), y1: n(a[1]), x2: n(b[0]), y2: n(b[1]), class: cls, ...extra });

  return {
    add,
    line,
    arrow: (a, b, cls, marker) => line(a, b, cls, { 'marker-end': `url(#${marker})` }),
    dot: (at, r, cls, extra = {}) => add('circle', { cx: n(at[0]), cy: n(at[1]), r, class: cls, ...extra }),
    label: (at, text, cls, extra = {}) =>
      add('text', {
        x: n(at[0]),
        y: n(at[1]),
        class: cls,
        'text-anchor': 'middle',
        'dominant-baseline': 'central',
        ...extra,
        text,
      }),
    polyline: (points, cls, extra = {}) => add('polyline', { points: pointsAttr(points), class: cls, ...extra }),
    axis(from, to, ticks, tick, cls) {
      line(from, to, cls);
      const length = Math.hypot(to[0] - from[0], to[1] - from[1]) || 1;
      const across: Point = [(-(to[1] - from[1]) / length) * tick, ((to[0] - from[0]) / length) * tick];
      for (const at of ticks)
        line([at[0] - across[0], at[1] - across[1]], [at[0] + across[0], at[1] + across[1]], `${cls} tick`);
    },
    end() {
      while (group.children.length > index) group.lastElementChild!.remove();
      index = 0;
    },
  };
}
