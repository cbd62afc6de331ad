/**
 * The lecture's Fig. 11.11 (b) as a live SVG: the great circle through p and
 * q (the cross-section of S³ in their plane), p at (1, 0) and the target q
 * (or −q) at angle φ, the interpolated s at angle φt, and the parallelogram
 * s = l1·p + l2·q with the heights h1 and h2 of the proof. Dragging on the
 * figure scrubs t (the t slider is the keyboard control for the same thing).
 */
import type { Translate } from '../../i18n';
import { fmt } from '../../ui/format';
import { scrubbable } from '../../ui/scrub';
import { arrowMarkers, n, pointsAttr, svg } from '../../ui/svg';
import { createMarks } from '../../ui/marks';
import type { CircleTicks, Point2, SlerpPath, SlerpPoint } from './model';
import type { SlerpKey } from './text.en';

export interface CircleViewState {
  readonly path: SlerpPath;
  readonly point: SlerpPoint;
  readonly ticks: CircleTicks;
  readonly showNlerp: boolean;
  readonly showLerp: boolean;
  /** The legend lines, already formatted (φ, t, l1, l2). */
  readonly legend: readonly string[];
}

/** Half the width of the figure, in units of the circle's radius. */
const EXTENT = 1.3;
/** Room above the circle for the legend lines, and below it for the key to the tick marks. */
const LEGEND_ROOM = 0.3;
const KEY_ROOM = 0.2;
const KEY_LINE = 0.115;
const LABEL_GAP = 0.13;
/** How far a name's middle stays inside the figure's side edges. */
const LABEL_INSET = 0.12;
/** Names of points closer than this (in the figure's units) are pushed apart along the circle. */
const LABEL_ROOM = 0.24;
/** Angles (radians) below which an angle mark has no room for its label. */
const MIN_LABELLED_ANGLE = 0.2;

const screen = ([x, y]: Point2): [number, number] => [x, -y];
const add = (a: Point2, b: Point2, k = 1): Point2 => [a[0] + k * b[0], a[1] + k * b[1]];
const len = (a: Point2) => Math.hypot(a[0], a[1]);
const unit = (a: Point2): Point2 => {
  const l = len(a);
  return l > 0 ? [a[0] / l, a[1] / l] : [1, 0];
};

function arc(radius: number, from: number, to: number, samples = 64): [number, number][] {
  const count = Math.max(2, Math.ceil((samples * Math.abs(to - from)) / Math.PI) + 1);
  return Array.from({ length: count + 1 }, (_, i) => {
    const a = from + ((to - from) * i) / count;
    return screen([radius * Math.cos(a), radius * Math.sin(a)]);
  });
}

export function createCircleView(t: Translate<SlerpKey>, onScrub: (t: number) => void) {
  const element = document.createElement('figure');
  element.className = 'slerp-circle-view';
  element.dataset.view = 'circle';
  const root = svg('svg', {
    class: 'slerp-circle',
    viewBox: `${-EXTENT} ${-EXTENT - LEGEND_ROOM} ${2 * EXTENT} ${2 * EXTENT + LEGEND_ROOM + KEY_ROOM}`,
    role: 'img',
    'aria-label': t('slerp.circle.label'),
    preserveAspectRatio: 'xMidYMid meet',
  });
  const { defs, ids: markerIds } = arrowMarkers('slerp-arrow', ['p', 'q', 's'] as const, { size: 5 });
  const drawing = svg('g');
  root.append(defs, drawing);
  const marks = createMarks(drawing);
  const caption = document.createElement('figcaption');
  caption.className = 'view-caption';
  caption.textContent = t('slerp.circle.caption');
  element.append(caption, root);

  let current: CircleViewState | null = null;

  // Scrubbing: the angle of the pointer around the centre picks t on the arc.
  const tFromPointer = (event: PointerEvent): number | null => {
    const matrix = root.getScreenCTM();
    if (!matrix || !current || current.path.phi <= 0) return null;
    const pt = new DOMPoint(event.clientX, event.clientY).matrixTransform(matrix.inverse());
    const a = ((Math.atan2(-pt.y, pt.x) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    const phi = current.path.phi;
    if (a <= phi) return a / phi;
    return a - phi < 2 * Math.PI - a ? 1 : 0;
  };
  const stopScrubbing = scrubbable(root, (event) => {
    const value = tFromPointer(event);
    if (value !== null) onScrub(value);
  });

  function line(a: Point2, b: Point2, cls: string, marker?: keyof typeof markerIds) {
    const [x1, y1] = screen(a);
    const [x2, y2] = screen(b);
    return marks.line([x1, y1], [x2, y2], cls, { 'marker-end': marker ? `url(#${markerIds[marker]})` : undefined });
  }
  function label(at: Point2, text: string, cls: string) {
    // Kept inside the figure: a side l₁p longer than the radius (φ > 90°) reaches past its edge.
    const [x, y] = screen([Math.max(-EXTENT + LABEL_INSET, Math.min(EXTENT - LABEL_INSET, at[0])), at[1]]);
    return marks.label([x, y], text, `lbl ${cls}`);
  }
  function dot(at: Point2, r: number, cls: string, data: Record<string, string> = {}) {
    const [x, y] = screen(at);
    return marks.dot([x, y], r, cls, Object.fromEntries(Object.entries(data).map(([k, v]) => [`data-${k}`, v])));
  }
  /** A right-angle mark at `foot`, between the line direction `along` and the height towards `to`. */
  function rightAngle(foot: Point2, along: Point2, to: Point2) {
    const up = unit([to[0] - foot[0], to[1] - foot[1]]);
    if (len([to[0] - foot[0], to[1] - foot[1]]) < 0.09) return null;
    // Along the line, towards the centre.
    const d = foot[0] * along[0] + foot[1] * along[1] > 0 ? ([-along[0], -along[1]] as Point2) : along;
    const k = 0.055;
    const a = add(foot, d, k);
    const b = add(a, up, k);
    const c = add(foot, up, k);
    return marks.polyline([screen(a), screen(b), screen(c)], 'right-angle');
  }

  return {
    element,
    update(s: CircleViewState) {
      current = s;
      const { path, point, ticks } = s;
      const c = point.circle;
      const phi = path.phi;
      const tphi = phi * point.t;

      // The circle, and the two lines through the centre that the heights drop onto.
      marks.add('circle', { cx: 0, cy: 0, r: 1, class: 'great-circle' });
      line(c.negP, c.p, 'axis-line');
      line(c.other, c.target, 'axis-line');
      // When q = −p both lines coincide; the second side of the parallelogram is then e2.
      if (point.antipodal) line([-c.side2[0], -c.side2[1]], c.side2, 'axis-line');

      // The way not taken, then the path.
      if (path.farSide) marks.add('polyline', { points: pointsAttr(arc(1, 0, phi - Math.PI)), class: 'other-arc' });
      marks.add('polyline', { points: pointsAttr(arc(1, 0, phi)), class: 'path-arc' });

      // Ticks at equal steps of t: slerp inside the circle, nlerp outside.
      for (const m of ticks.slerp) line(add([0, 0], m, 0.93), add([0, 0], m, 1), 'tick tick-s');
      if (s.showNlerp) for (const m of ticks.nlerp) line(add([0, 0], m, 1), add([0, 0], m, 1.08), 'tick tick-n');

      // lerp: the chord, its points at equal steps, and the rays that normalize them onto the circle (nlerp).
      if (s.showLerp) {
        line(c.p, c.target, 'chord');
        for (const m of ticks.lerp) {
          if (len(m) > 1e-9) line(m, unit(m), 'ray');
          dot(m, 0.016, 'lerp-dot');
        }
        const lp: Point2 = [
          (1 - point.t) * c.p[0] + point.t * c.target[0],
          (1 - point.t) * c.p[1] + point.t * c.target[1],
        ];
        dot(lp, 0.03, 'lerp-dot now', { role: 'lerp' });
      }

      // Angle marks at the centre: φt (p to s) and φ(1 − t) (s to the target), and φ itself.
      if (phi > 1e-6) {
        marks.add('polyline', { points: pointsAttr(arc(0.4, 0, phi)), class: 'angle angle-phi' });
        if (phi > MIN_LABELLED_ANGLE) label([0.5 * Math.cos(phi / 2), 0.5 * Math.sin(phi / 2)], 'φ', 'angle-label');
        if (tphi > 1e-6) marks.add('polyline', { points: pointsAttr(arc(0.24, 0, tphi)), class: 'angle angle-t' });
        if (phi - tphi > 1e-6)
          marks.add('polyline', { points: pointsAttr(arc(0.24, tphi, phi)), class: 'angle angle-rest' });
        if (tphi > MIN_LABELLED_ANGLE)
          label([0.31 * Math.cos(tphi / 2), 0.31 * Math.sin(tphi / 2)], 'φt', 'angle-label small');
        if (phi - tphi > MIN_LABELLED_ANGLE) {
          const mid = (tphi + phi) / 2;
          label([0.31 * Math.cos(mid), 0.31 * Math.sin(mid)], 'φ(1−t)', 'angle-label small');
        }
      }

      // The parallelogram: sides l1·p and l2·q from the centre, dashed copies meeting at s.
      if (!point.linearFallback) {
        line(c.l1p, c.s, 'para');
        line(c.l2q, c.s, 'para');
        line([0, 0], c.l1p, 'side side-p');
        line([0, 0], c.l2q, 'side side-q');
        const away1: Point2 = [0, -1];
        const away2: Point2 = [-c.side2[1], c.side2[0]];
        label(add([0.72 * c.l1p[0], 0], away1, 0.085), 'l₁p', 'side-label side-label-p');
        label(
          add(add([0, 0], c.l2q, 0.72), away2, 0.09),
          point.antipodal ? 'l₂e₂' : path.flipped ? 'l₂(−q)' : 'l₂q',
          'side-label side-label-q',
        );

        // Heights of the proof: h2 onto the line of p, h1 onto the line of the target.
        line(c.s, c.foot2, 'height');
        line(c.s, c.foot1, 'height');
        rightAngle(c.foot2, [1, 0], c.s);
        rightAngle(c.foot1, unit(c.side2), c.s);
        if (point.h2 > 0.06)
          label(add([(c.s[0] + c.foot2[0]) / 2, (c.s[1] + c.foot2[1]) / 2], [1, 0], 0.07), 'h₂', 'height-label');
        if (point.h1 > 0.06) {
          const mid: Point2 = [(c.s[0] + c.foot1[0]) / 2, (c.s[1] + c.foot1[1]) / 2];
          label(add(mid, unit(c.side2), 0.075), 'h₁', 'height-label');
        }
      }

      // Vectors from the centre, then the points with their names.
      line([0, 0], c.p, 'vec vec-p', 'p');
      line([0, 0], c.target, 'vec vec-q', 'q');
      line([0, 0], c.s, 'vec vec-s', 's');
      const main: Point2[] = [c.p, c.target, c.s];
      const near = (a: Point2) => main.some((b) => Math.hypot(a[0] - b[0], a[1] - b[1]) < 0.12);
      const [negPAt, otherAt] = apart(
        add(c.negP, unit(c.negP), LABEL_GAP),
        add(c.other, unit(c.other), LABEL_GAP),
        LABEL_ROOM,
      );
      if (!near(c.negP)) {
        dot(c.negP, 0.025, 'pt faint pt-p');
        label(negPAt, '−p', 'pt-label faint pt-label-p');
      }
      if (!near(c.other)) {
        dot(c.other, 0.025, 'pt faint pt-q');
        label(otherAt, path.flipped ? 'q' : '−q', 'pt-label faint pt-label-q');
      }
      dot(c.p, 0.035, 'pt pt-p', { role: 'p' });
      dot(c.target, 0.035, 'pt pt-q', { role: 'q' });
      dot(c.s, 0.045, 'pt pt-s', { role: 's', x: fmt(c.s[0]), y: fmt(c.s[1]) });
      const sOut = unit(c.s);
      label(add(c.p, [0.02, -1], LABEL_GAP), 'p', 'pt-label pt-label-p');
      const targetLabelAt =
        Math.hypot(c.target[0] - c.s[0], c.target[1] - c.s[1]) < 0.2
          ? add(c.target, [-sOut[1], sOut[0]], LABEL_GAP)
          : add(c.target, unit(c.target), LABEL_GAP);
      label(targetLabelAt, labelOf(path), 'pt-label pt-label-q');
      const sLabelAt =
        Math.hypot(c.s[0] - c.p[0], c.s[1] - c.p[1]) < 0.2 && point.t < 0.5
          ? add(c.s, [0.6, 0.8], LABEL_GAP)
          : add(c.s, sOut, LABEL_GAP);
      label(sLabelAt, 's', 'pt-label pt-label-s');

      // Legend with the live numbers (the figure alone, embedded, still says them).
      s.legend.forEach((text, i) => {
        marks.add('text', {
          x: n(-EXTENT + 0.05),
          y: n(-EXTENT - LEGEND_ROOM + 0.13 + i * 0.13),
          class: 'legend',
          text,
        });
      });
      // The key to the tick marks, under the circle on the right (an embed's drawer button takes the left
      // corner): what each kind is, then a sample of it.
      const keys: [string, string][] = [
        ['tick tick-s', t('slerp.circle.keySlerp')],
        ...(s.showNlerp ? [['tick tick-n', t('slerp.circle.keyNlerp')] as [string, string]] : []),
        ...(s.showLerp ? [['lerp-dot', t('slerp.circle.keyLerp')] as [string, string]] : []),
      ];
      const keyTop = EXTENT + KEY_ROOM - keys.length * KEY_LINE + 0.05;
      keys.forEach(([cls, text], i) => {
        const y = keyTop + i * KEY_LINE;
        const x = EXTENT - 0.06;
        marks.add('text', {
          x: n(x - 0.06),
          y: n(y),
          class: 'key',
          'text-anchor': 'end',
          'dominant-baseline': 'central',
          text,
        });
        if (cls === 'lerp-dot') marks.add('circle', { cx: n(x), cy: n(y), r: 0.016, class: cls });
        else marks.add('line', { x1: n(x), y1: n(y - 0.04), x2: n(x), y2: n(y + 0.04), class: cls });
      });
      marks.end();
    },
    dispose() {
      stopScrubbing();
      element.remove();
    },
  };
}

/**
 * Two label positions pushed apart to at least `room`, each moving half the way along the line
 * between them (along the circle's tangent at the first when they coincide), so that −p and −q
 * stay readable when their points are close.
 */
function apart(a: Point2, b: Point2, room: number): [Point2, Point2] {
  const d: Point2 = [b[0] - a[0], b[1] - a[1]];
  const gap = len(d);
  if (gap >= room) return [a, b];
  const dir = gap > 1e-9 ? unit(d) : unit([-a[1], a[0]]);
  const push = (room - gap) / 2;
  return [add(a, dir, -push), add(b, dir, push)];
}

/** The name of the point the path ends at: q, or −q when slerp flipped it. */
export const labelOf = (path: SlerpPath): string => (path.flipped ? '−q' : 'q');
