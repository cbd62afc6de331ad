/**
 * The half angle made visible. q = cos(θ/2)·1 + sin(θ/2)·u lies on the unit
 * circle through the quaternions 1 and u (a great circle of the 4D unit
 * sphere), at the angle θ/2: across is q_w, up is the part along u. Around it
 * an outer track shows the teapot's own turn θ, a spiral once it is more than
 * a turn. At θ = 360° the teapot is back at the start while q has reached
 * −1; at 720° both are back. SVG through src/ui/svg.ts, text as textContent.
 */
import type { Translate } from '../../i18n';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { pointsAttr, svg } from '../../ui/svg';
import type { Dial } from './model';
import type { RotationKey } from './text.en';

/** Radius of the teapot's track, and how much it grows per full turn (a spiral past 360°). */
const TRACK = 1.3;
const TRACK_GROWTH = 0.12;
const HALF_ARC = 0.32;
const SAMPLES_PER_TURN = 120;

/** Points (x, y up) along a circle or spiral from angle 0 to `angle`. */
function arc(angle: number, radius: (a: number) => number): [number, number][] {
  const n = Math.max(2, Math.ceil((Math.abs(angle) / (2 * Math.PI)) * SAMPLES_PER_TURN));
  return Array.from({ length: n + 1 }, (_, i) => {
    const a = (angle * i) / n;
    return [radius(a) * Math.cos(a), -radius(a) * Math.sin(a)] as [number, number];
  });
}
const trackRadius = (a: number) => TRACK + (TRACK_GROWTH * Math.abs(a)) / (2 * Math.PI);

export interface DialView {
  readonly element: HTMLElement;
  update(dial: Dial, angleDeg: number, status: string): void;
}

export function createDial(t: Translate<RotationKey>): DialView {
  const figure = svg('svg', {
    viewBox: '-1.75 -1.75 3.5 3.5',
    class: 'rotation-dial',
    role: 'img',
    'aria-label': t('rotation.dial.label'),
  });
  const text = (x: number, y: number, content: string, cls: string, anchor = 'middle') =>
    svg('text', { x, y, class: cls, 'text-anchor': anchor, text: content });
  figure.append(
    svg('circle', { cx: 0, cy: 0, r: TRACK, class: 'dial-track' }),
    svg('circle', { cx: 0, cy: 0, r: 1, class: 'dial-circle' }),
    svg('line', { x1: -1.18, y1: 0, x2: 1.18, y2: 0, class: 'dial-axis' }),
    svg('line', { x1: 0, y1: -1.18, x2: 0, y2: 1.18, class: 'dial-axis' }),
    text(1.06, -0.07, '1', 'dial-tick', 'start'),
    text(-1.06, -0.07, '−1', 'dial-tick', 'end'),
    text(0.08, -1.06, 'u', 'dial-tick', 'start'),
    text(0.08, 1.16, '−u', 'dial-tick', 'start'),
  );
  const trackArc = svg('polyline', { class: 'dial-turn' });
  const trackDot = svg('circle', { r: 0.07, class: 'dial-turn-dot' });
  const trackLabel = text(0, 0, 'θ', 'dial-label dial-label-turn');
  const halfArc = svg('polyline', { class: 'dial-half' });
  const halfLabel = text(0, 0, 'θ/2', 'dial-label dial-label-half');
  const dropW = svg('line', { class: 'dial-drop' });
  const dropU = svg('line', { class: 'dial-drop' });
  const radius = svg('line', { class: 'dial-radius' });
  const negDot = svg('circle', { r: 0.06, class: 'dial-neg' });
  const negLabel = text(0, 0, '−q', 'dial-label dial-label-neg');
  const qDot = svg('circle', { r: 0.08, class: 'dial-q' });
  const qLabel = text(0, 0, 'q', 'dial-label dial-label-q');
  figure.append(
    trackArc,
    trackDot,
    trackLabel,
    halfArc,
    halfLabel,
    dropW,
    dropU,
    radius,
    negDot,
    negLabel,
    qDot,
    qLabel,
  );

  // The numbers on the dial, as notation (the same in every language): θ and θ/2, then q's two coordinates here.
  const angles = el('span', { 'data-readout': 'angles' });
  const w = el('span', { 'data-readout': 'w' });
  const s = el('span', { 'data-readout': 'sin' });
  const readout = el(
    'div',
    { className: 'dial-readout' },
    el('p', {}, angles),
    el('p', {}, 'q', el('sub', { text: 'w' }), ' = cos(θ/2) = ', w),
    el('p', {}, 'sin(θ/2) = ', s),
  );
  const status = el('p', { className: 'dial-status', 'data-readout': 'turn' });
  const element = el('figure', { className: 'rotation-dial-view' }, figure, el('figcaption', {}, readout, status));

  const place = (node: SVGElement, x: number, y: number) => {
    node.setAttribute('x', x.toFixed(3));
    node.setAttribute('y', y.toFixed(3));
  };
  const line = (node: SVGElement, x1: number, y1: number, x2: number, y2: number) => {
    for (const [name, v] of [
      ['x1', x1],
      ['y1', y1],
      ['x2', x2],
      ['y2', y2],
    ] as const)
      node.setAttribute(name, v.toFixed(4));
  };
  const centre = (node: SVGElement, x: number, y: number) => {
    node.setAttribute('cx', x.toFixed(4));
    node.setAttribute('cy', y.toFixed(4));
  };

  return {
    element,
    update(d, angleDeg, statusText) {
      const [qw, qs] = d.point;
      // SVG's y runs down: the part along u is drawn up.
      const qx = qw,
        qy = -qs;
      centre(qDot, qx, qy);
      centre(negDot, -qx, -qy);
      place(qLabel, qx * 1.2, qy * 1.2 + 0.06);
      place(negLabel, -qx * 1.2, -qy * 1.2 + 0.06);
      line(radius, 0, 0, qx, qy);
      line(dropW, qx, qy, qx, 0);
      line(dropU, qx, qy, 0, qy);
      halfArc.setAttribute('points', pointsAttr(arc(d.half, () => HALF_ARC)));
      const mid = d.half / 2;
      place(halfLabel, (HALF_ARC + 0.2) * Math.cos(mid), -(HALF_ARC + 0.2) * Math.sin(mid) + 0.05);
      halfLabel.style.display = Math.abs(d.half) < 0.2 ? 'none' : '';
      trackArc.setAttribute('points', pointsAttr(arc(d.theta, trackRadius)));
      const end = trackRadius(d.theta);
      centre(trackDot, end * Math.cos(d.theta), -end * Math.sin(d.theta));
      place(trackLabel, (end + 0.22) * Math.cos(d.theta), -(end + 0.22) * Math.sin(d.theta) + 0.05);
      angles.textContent = `θ = ${fmtDeg(angleDeg)}, θ/2 = ${fmtDeg(angleDeg / 2)}`;
      w.textContent = fmt(qw);
      s.textContent = fmt(qs);
      status.textContent = statusText;
    },
  };
}
