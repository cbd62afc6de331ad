/**
 * A small SVG chart of the slerp path: above, the Euler angles read back from
 * the quaternion at each t (degrees); below, the quaternion's four components.
 * Built with createElementNS and textContent only. A line is broken where an
 * angle jumps by more than JUMP_DEGREES between neighbouring samples, so a
 * jump shows as a gap, not as a steep line.
 */
import type { Translate } from '../../i18n';
import type { PathSample } from './model';
import type { GimbalKey } from './text.en';

const SVG = 'http://www.w3.org/2000/svg';
const W = 360;
const PLOT = { left: 40, right: 352, eulerTop: 16, eulerBottom: 112, quatTop: 140, quatBottom: 212 };
const H = 236;
/** A change between neighbouring samples bigger than this is drawn as a break. */
const JUMP_DEGREES = 45;

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (text !== undefined) node.textContent = text;
  return node;
}

const xOf = (t: number) => PLOT.left + t * (PLOT.right - PLOT.left);
const yEuler = (deg: number) => PLOT.eulerTop + ((180 - deg) / 360) * (PLOT.eulerBottom - PLOT.eulerTop);
const yQuat = (c: number) => PLOT.quatTop + ((1 - c) / 2) * (PLOT.quatBottom - PLOT.quatTop);

/** An SVG path through the points, with a new subpath after each jump. */
function pathData(points: readonly { t: number; v: number }[], y: (v: number) => number, jump: number): string {
  let d = '';
  points.forEach((p, i) => {
    const prev = points[i - 1];
    const move = !prev || Math.abs(p.v - prev.v) > jump;
    d += `${move ? 'M' : 'L'}${xOf(p.t).toFixed(1)},${y(p.v).toFixed(1)}`;
  });
  return d;
}

export interface PathChart {
  readonly element: SVGSVGElement;
  /** Redraws for these samples; `marker` is the current t (or null for none). */
  update(samples: readonly PathSample[], marker: number | null): void;
}

export function createPathChart(t: Translate<GimbalKey>): PathChart {
  const element = svg('svg', {
    viewBox: `0 0 ${W} ${H}`,
    class: 'gimbal-chart',
    role: 'img',
    'aria-label': t('gimbal.chart.label'),
  });
  const frame = svg('g', { class: 'chart-frame' });
  for (const [top, bottom] of [
    [PLOT.eulerTop, PLOT.eulerBottom],
    [PLOT.quatTop, PLOT.quatBottom],
  ] as const) {
    frame.append(
      svg('rect', { x: PLOT.left, y: top, width: PLOT.right - PLOT.left, height: bottom - top, class: 'chart-box' }),
    );
  }
  for (const deg of [180, 90, 0, -90, -180]) {
    frame.append(
      svg('line', {
        x1: PLOT.left,
        x2: PLOT.right,
        y1: yEuler(deg),
        y2: yEuler(deg),
        class: deg === 0 ? 'chart-zero' : 'chart-grid',
      }),
    );
    frame.append(
      svg('text', { x: PLOT.left - 4, y: yEuler(deg) + 3, class: 'chart-tick', 'text-anchor': 'end' }, `${deg}°`),
    );
  }
  for (const c of [1, 0, -1]) {
    frame.append(
      svg('line', {
        x1: PLOT.left,
        x2: PLOT.right,
        y1: yQuat(c),
        y2: yQuat(c),
        class: c === 0 ? 'chart-zero' : 'chart-grid',
      }),
    );
    frame.append(
      svg('text', { x: PLOT.left - 4, y: yQuat(c) + 3, class: 'chart-tick', 'text-anchor': 'end' }, String(c)),
    );
  }
  for (const tick of [0, 0.5, 1]) {
    frame.append(
      svg(
        'text',
        {
          x: xOf(tick),
          y: H - 10,
          class: 'chart-tick',
          'text-anchor': tick === 0 ? 'start' : tick === 1 ? 'end' : 'middle',
        },
        `t = ${tick}`,
      ),
    );
  }
  frame.append(svg('line', { x1: xOf(0.5), x2: xOf(0.5), y1: PLOT.eulerTop, y2: PLOT.quatBottom, class: 'chart-mid' }));
  frame.append(svg('text', { x: PLOT.left + 2, y: PLOT.eulerTop - 4, class: 'chart-title' }, t('gimbal.chart.euler')));
  frame.append(svg('text', { x: PLOT.left + 2, y: PLOT.quatTop - 4, class: 'chart-title' }, t('gimbal.chart.quat')));
  element.append(frame);

  const eulerLines = (['x', 'y', 'z'] as const).map((axis) =>
    svg('path', { class: `chart-line line-${axis}`, 'data-line': `euler-${axis}` }),
  );
  const quatLines = (['x', 'y', 'z', 'w'] as const).map((c) =>
    svg('path', { class: `chart-line line-${c}`, 'data-line': `quat-${c}` }),
  );
  const marker = svg('line', { x1: 0, x2: 0, y1: PLOT.eulerTop, y2: PLOT.quatBottom, class: 'chart-marker' });
  element.append(...eulerLines, ...quatLines, marker);

  // Legend: α β γ, and x y z w.
  const legend = svg('g', { class: 'chart-legend' });
  const greek = [
    ['x', 'α'],
    ['y', 'β'],
    ['z', 'γ'],
  ] as const;
  greek.forEach(([axis, letter], i) =>
    legend.append(
      svg('text', { x: PLOT.right - 60 + i * 22, y: PLOT.eulerTop - 4, class: `chart-key line-${axis}` }, letter),
    ),
  );
  (['x', 'y', 'z', 'w'] as const).forEach((c, i) =>
    legend.append(svg('text', { x: PLOT.right - 80 + i * 22, y: PLOT.quatTop - 4, class: `chart-key line-${c}` }, c)),
  );
  element.append(legend);

  // The lines change with the path, not with t: drawn again only for new samples.
  let drawn: readonly PathSample[] | null = null;
  return {
    element,
    update(samples, at) {
      if (samples !== drawn) {
        drawn = samples;
        (['x', 'y', 'z'] as const).forEach((axis, i) => {
          eulerLines[i]!.setAttribute(
            'd',
            pathData(
              samples.map((s) => ({ t: s.t, v: s.euler[axis] })),
              yEuler,
              JUMP_DEGREES,
            ),
          );
        });
        (['x', 'y', 'z', 'w'] as const).forEach((c, i) => {
          quatLines[i]!.setAttribute(
            'd',
            pathData(
              samples.map((s) => ({ t: s.t, v: s.q[c] })),
              yQuat,
              Infinity,
            ),
          );
        });
      }
      marker.style.display = at === null ? 'none' : '';
      if (at !== null) {
        marker.setAttribute('x1', xOf(at).toFixed(1));
        marker.setAttribute('x2', xOf(at).toFixed(1));
      }
    },
  };
}
