/**
 * The complex plane as a live SVG: the grid with the real axis x and the
 * imaginary axis y, the unit circle (and the circle of radius |q| when q may
 * leave it), the triangles (0, 1, q) and (0, p, pq) with the one the
 * construction has reached, the path along which multiplying by q carries p,
 * the angle θ at both places, and p, q, pq as arrows from 0. p and q are
 * dragged by their handles (only they take `touch-action: none`, so a phone
 * still scrolls the page over the rest of the figure); the readout above the
 * plane says the numbers in words of the DOM.
 */
import type { Complex, Vec2 } from '../../math/complex';
import type { Translate } from '../../i18n';
import { el, listen } from '../../ui/dom';
import { fmt, fmtComplex, fmtDeg } from '../../ui/format';
import { createMarks } from '../../ui/marks';
import { arrowMarkers, n, pointsAttr, svg } from '../../ui/svg';
import type { ComplexModel, Triangle } from './model';
import type { ComplexKey } from './text.en';

/** What dragging a handle does, in plane coordinates. */
export interface PlaneDrag {
  /** A handle was taken: the plane keeps its size until it is let go. */
  start(): void;
  moveP(at: Vec2): void;
  moveQ(at: Vec2): void;
  end(): void;
}

type Role = 'p' | 'q' | 'pq';
type Point = readonly [number, number];

/** Radius of the angle mark at 0, as a share of the half-width; it grows by SPIRAL_GROWTH a turn when θ winds past 360°. */
const ANGLE_MARK = 0.16;
const SPIRAL_GROWTH = 0.3;
/** How far a label sits out from its point (share of the half-width). */
const LABEL_GAP = 0.075;
/** A handle's reach around its dot: about 24 px on a phone. */
const HANDLE_RADIUS = 0.075;
/** A grid line nearer the edge than this keeps its number off (it would be cut). */
const TICK_ROOM = 0.06;
/** More grid lines than this per half-width: only every other one is numbered. */
const MAX_LABELLED_LINES = 5;

export function createPlane(t: Translate<ComplexKey>, drag: PlaneDrag) {
  const readout = {
    p: el('span', { className: 'complex-readout-item role-p', 'data-readout': 'p' }),
    q: el('span', { className: 'complex-readout-item role-q', 'data-readout': 'q' }),
    turn: el('span', { className: 'complex-readout-item role-q', 'data-readout': 'turn' }),
    pq: el('span', { className: 'complex-readout-item role-pq', 'data-readout': 'pq' }),
  };
  const caption = el(
    'figcaption',
    { className: 'complex-readout' },
    readout.p,
    readout.q,
    readout.turn,
    readout.pq,
    el('span', { className: 'hint complex-readout-hint', text: t('complex.plane.hint') }),
  );
  const root = svg('svg', {
    class: 'complex-plane',
    viewBox: '-1 -1 2 2',
    role: 'img',
    preserveAspectRatio: 'xMidYMid meet',
  });
  const { defs, ids: markerIds } = arrowMarkers('complex-arrow', ['p', 'q', 'pq'] satisfies Role[]);
  const drawing = svg('g');
  const marks = createMarks(drawing);
  const handles = {
    p: svg('circle', { r: HANDLE_RADIUS, class: 'handle handle-p', 'data-handle': 'p' }),
    q: svg('circle', { r: HANDLE_RADIUS, class: 'handle handle-q', 'data-handle': 'q' }),
  };
  root.append(defs, drawing, handles.p, handles.q);
  const element = el('figure', { className: 'complex-plane-view' }, caption, root);

  // Plane coordinates ↔ the figure's: the half-width `extent` maps to 1 along the shorter side, and y points up.
  // The longer side shows more of the plane (`frame`: the figure's half-sizes, the shorter one 1).
  let extent = 1;
  let frame = { x: 1, y: 1 };
  let shown: ComplexModel | null = null;
  const observer = new ResizeObserver(() => {
    const { width, height } = root.getBoundingClientRect();
    if (!(width > 0 && height > 0)) return;
    const next = { x: Math.max(1, width / height), y: Math.max(1, height / width) };
    if (Math.abs(next.x - frame.x) < 1e-3 && Math.abs(next.y - frame.y) < 1e-3) return;
    frame = next;
    root.setAttribute('viewBox', `${n(-frame.x)} ${n(-frame.y)} ${n(2 * frame.x)} ${n(2 * frame.y)}`);
    if (shown) draw(shown);
  });
  observer.observe(root);
  const toFigure = (c: Complex): Point => [c.re / extent, -c.im / extent];
  const toPlane = (event: PointerEvent): Vec2 | null => {
    const matrix = root.getScreenCTM();
    if (!matrix) return null;
    const at = new DOMPoint(event.clientX, event.clientY).matrixTransform(matrix.inverse());
    return { x: at.x * extent, y: -at.y * extent };
  };

  let dragging: 'p' | 'q' | null = null;
  // Where the handle was taken, from its point: the point keeps that offset from the pointer instead of jumping to it.
  let grab: Vec2 = { x: 0, y: 0 };
  const onDown = (event: PointerEvent) => {
    const handle = (event.target as Element).closest('[data-handle]')?.getAttribute('data-handle');
    const at = toPlane(event);
    if ((handle !== 'p' && handle !== 'q') || !at || !shown) return;
    const point = handle === 'p' ? shown.p : shown.q;
    grab = { x: point.re - at.x, y: point.im - at.y };
    dragging = handle;
    root.setPointerCapture?.(event.pointerId);
    root.classList.add('dragging');
    event.preventDefault();
    drag.start();
  };
  const onMove = (event: PointerEvent) => {
    if (!dragging) return;
    const pointer = toPlane(event);
    if (!pointer) return;
    const at = { x: pointer.x + grab.x, y: pointer.y + grab.y };
    if (dragging === 'p') drag.moveP(at);
    else drag.moveQ(at);
  };
  const onUp = () => {
    if (!dragging) return;
    dragging = null;
    root.classList.remove('dragging');
    drag.end();
  };
  const unlisten = listen(root, {
    pointerdown: onDown,
    pointermove: onMove,
    pointerup: onUp,
    pointercancel: onUp,
    lostpointercapture: onUp,
  });

  const line = (a: Point, b: Point, cls: string, marker?: Role) =>
    marks.line(a, b, cls, { 'marker-end': marker ? `url(#${markerIds[marker]})` : undefined });
  const label = (at: Point, text: string, cls: string, anchor = 'middle') =>
    marks.label(at, text, `lbl ${cls}`, { 'text-anchor': anchor });
  /** Out from 0 through the point (or down-right of it, at 0). */
  const outward = ([x, y]: Point, gap = LABEL_GAP): Point => {
    const length = Math.hypot(x, y);
    return length < 1e-3 ? [x + gap * 0.7, y + gap * 0.7] : [x + (gap * x) / length, y + (gap * y) / length];
  };
  const triangle = ({ a, b }: Triangle, cls: string) =>
    marks.add('polygon', { points: pointsAttr([[0, 0], toFigure(a), toFigure(b)]), class: `tri ${cls}` });

  function grid(step: number): void {
    const every = extent / step > MAX_LABELLED_LINES ? 2 : 1;
    const decimals = step * every >= 1 ? 0 : Math.ceil(-Math.log10(step * every) - 1e-9);
    const lines = (half: number) => Math.floor((half * extent) / step + 1e-9);
    // Every (other) line is numbered, but not at the edge, where the number would be cut.
    const numbered = (k: number, at: number, half: number) => k % every === 0 && half - Math.abs(at) > TICK_ROOM;
    for (let k = -lines(frame.x); k <= lines(frame.x); k++) {
      const at = (k * step) / extent;
      if (k === 0) continue;
      line([at, -frame.y], [at, frame.y], 'grid');
      // The point 1 is named on the plane itself; its number would sit on the name.
      if (numbered(k, at, frame.x) && Math.abs(k * step - 1) > 1e-9) label([at, 0.05], fmt(k * step, decimals), 'tick');
    }
    for (let k = -lines(frame.y); k <= lines(frame.y); k++) {
      const at = (k * step) / extent;
      if (k === 0) continue;
      line([-frame.x, -at], [frame.x, -at], 'grid');
      if (numbered(k, at, frame.y)) label([-0.025, -at], fmt(k * step, decimals), 'tick', 'end');
    }
    line([-frame.x, 0], [frame.x, 0], 'axis axis-x');
    line([0, frame.y], [0, -frame.y], 'axis axis-y');
    label([frame.x - 0.04, -0.05], 'x', 'axis-name axis-x', 'end');
    label([0.05, -frame.y + 0.06], 'y', 'axis-name axis-y', 'start');
  }

  /** The angle θ at 0 from 1 to q, a spiral when it winds more than a turn. */
  function angleMark(theta: number): void {
    if (Math.abs(theta) < 1e-9) return;
    const turns = Math.abs(theta) / (2 * Math.PI);
    const growth = turns > 1 ? SPIRAL_GROWTH : 0;
    const samples = Math.max(8, Math.ceil(turns * 96));
    const points = Array.from({ length: samples + 1 }, (_, i): Point => {
      const u = i / samples;
      const radius = ANGLE_MARK * (1 + growth * u * turns);
      return [radius * Math.cos(u * theta), -radius * Math.sin(u * theta)];
    });
    const middle = theta / 2;
    const at: Point = [(ANGLE_MARK + 0.065) * Math.cos(middle), -(ANGLE_MARK + 0.065) * Math.sin(middle)];
    marks.polyline(points, 'angle-mark');
    label(at, 'θ', 'angle-label');
  }

  function dot(c: Complex, role: Role | 'one', r: number): SVGCircleElement {
    return marks.dot(toFigure(c), r, `dot dot-${role}`, {
      'data-role': role,
      'data-x': fmt(c.re),
      'data-y': fmt(c.im),
    });
  }

  function draw(model: ComplexModel) {
    shown = model;
    extent = model.extent;
    const { p, q, product } = model;
    grid(model.gridStep);
    marks.add('circle', { cx: 0, cy: 0, r: n(1 / extent), class: 'unit-circle' });
    if (model.free && Math.abs(model.length - 1) > 1e-9)
      marks.add('circle', { cx: 0, cy: 0, r: n(model.length / extent), class: 'length-circle' });

    // The similar triangles, and the one the construction has reached.
    triangle(model.start, 'tri-start');
    triangle(model.end, 'tri-end');
    if (model.between) triangle(model.between, 'tri-between');

    // How multiplying by q carries p to pq (an arc when |q| = 1), and θ at 0.
    marks.polyline(model.path.map(toFigure), 'turn-path');
    if (model.path.length > 2 && Math.abs(model.theta) > 1e-9) {
      const middle = toFigure(model.path[Math.floor(model.path.length / 2)]!);
      label(outward(middle, LABEL_GAP * 0.8), 'θ', 'angle-label');
    }
    angleMark(model.theta);

    // p, q and pq as arrows from 0, then the points and their names.
    const origin: Point = [0, 0];
    for (const [c, role] of [
      [p, 'p'],
      [q, 'q'],
      [product, 'pq'],
    ] as const) {
      if (Math.hypot(c.re, c.im) / extent > 0.02) line(origin, toFigure(c), `vec vec-${role}`, role);
    }
    const one = toFigure({ re: 1, im: 0 });
    dot({ re: 1, im: 0 }, 'one', 0.014);
    label([one[0], one[1] + 0.05], '1', 'pt-label pt-label-one');
    dot(q, 'q', 0.022);
    dot(p, 'p', 0.022);
    dot(product, 'pq', 0.022);
    label(outward(toFigure(q)), 'q', 'pt-label pt-label-q');
    label(outward(toFigure(p)), 'p', 'pt-label pt-label-p');
    label(outward(toFigure(product)), 'pq', 'pt-label pt-label-pq');
    marks.end();

    for (const [handle, c] of [
      [handles.p, p],
      [handles.q, q],
    ] as const) {
      const [x, y] = toFigure(c);
      handle.setAttribute('cx', n(x));
      handle.setAttribute('cy', n(y));
    }

    const texts = {
      p: `p = ${fmtComplex(p.re, p.im)}`,
      q: `q = ${fmtComplex(q.re, q.im)}`,
      turn: `θ = ${fmtDeg(model.angleDeg)}, |q| = ${fmt(model.length)}`,
      pq: `pq = ${fmtComplex(product.re, product.im)}`,
    };
    for (const role of ['p', 'q', 'turn', 'pq'] as const) readout[role].textContent = texts[role];
    root.setAttribute(
      'aria-label',
      t('complex.plane.label', {
        p: fmtComplex(p.re, p.im),
        q: fmtComplex(q.re, q.im),
        pq: fmtComplex(product.re, product.im),
      }),
    );
  }

  return {
    element,
    update: draw,
    dispose() {
      observer.disconnect();
      unlisten();
    },
  };
}
