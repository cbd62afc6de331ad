/**
 * The lecture's figure as six live graphs over t: x, y, z and the three Euler
 * angles, each with its keys as dots, the N sampling times as marks on the
 * curve ("sampling the graphs seven times") and t as a line. A key's dot drags
 * up and down to change that channel of that key (its field in the Keys
 * section does the same from the keyboard). Each graph scales to its curve;
 * while a dot is dragged the scale holds still.
 */
import type { Translate } from '../../i18n';
import { fmt, roundShown } from '../../ui/format';
import { createMarks } from '../../ui/marks';
import { n, pointsAttr, svg } from '../../ui/svg';
import { subscripted } from '../../app/track';
import { CHANNELS, keysSpec, type Channel, type Keyframes3dModel } from './model';
import type { Keyframes3dKey } from './text.en';

export interface GraphHandlers {
  readonly onChoose: (index: number) => void;
  readonly onValue: (index: number, channel: number, value: number) => void;
}

const W = 240,
  H = 108;
const PLOT = { left: 36, right: 234, top: 16, bottom: 90 };
/** The least span a graph shows: a flat channel still gets a readable scale. */
const MIN_SPAN: Record<'position' | 'angle', number> = { position: 1, angle: 20 };
/** A dragged key's value snaps to this. */
const DRAG_STEP: Record<'position' | 'angle', number> = { position: 0.1, angle: 1 };
const xOf = (t: number) => PLOT.left + t * (PLOT.right - PLOT.left);

interface Range {
  readonly lo: number;
  readonly hi: number;
}

function rangeOf(values: readonly number[], minSpan: number): Range {
  let lo = Math.min(...values),
    hi = Math.max(...values);
  if (hi - lo < minSpan) {
    const mid = (lo + hi) / 2;
    lo = mid - minSpan / 2;
    hi = mid + minSpan / 2;
  }
  const pad = (hi - lo) * 0.08;
  return { lo: lo - pad, hi: hi + pad };
}

export function createChannelGraphs(t: Translate<Keyframes3dKey>, handlers: GraphHandlers) {
  const element = document.createElement('div');
  element.className = 'kf3d-graphs';
  let model: Keyframes3dModel | null = null;
  let currentKeys: readonly (readonly number[])[] = [];

  const graphs = CHANNELS.map((name: Channel, c) => {
    const angle = c >= 3;
    const axis = (['x', 'y', 'z'] as const)[c % 3]!;
    const root = svg('svg', {
      class: `kf3d-graph graph-${name}`,
      viewBox: `0 0 ${W} ${H}`,
      preserveAspectRatio: 'xMidYMid meet',
      role: 'img',
      'aria-label': t(`keyframes-3d.graph.${name}`),
      'data-channel': name,
    });
    const content = svg('g');
    const marks = createMarks(content);
    const marker = svg('line', { y1: PLOT.top, y2: PLOT.bottom, class: 'graph-t' });
    root.append(
      svg('rect', {
        x: PLOT.left,
        y: PLOT.top,
        width: PLOT.right - PLOT.left,
        height: PLOT.bottom - PLOT.top,
        class: 'graph-box',
      }),
      svg('text', {
        x: PLOT.left,
        y: PLOT.top - 5,
        class: `graph-title axis-${axis}`,
        text: t(`keyframes-3d.graph.${name}`),
      }),
      content,
      marker,
    );
    element.append(root);

    let range: Range = { lo: -1, hi: 1 };
    let dragging: number | null = null;
    const yOf = (v: number) => PLOT.bottom - ((v - range.lo) / (range.hi - range.lo)) * (PLOT.bottom - PLOT.top);
    const valueAt = (event: PointerEvent) => {
      const m = root.getScreenCTM();
      if (!m) return null;
      const y = new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse()).y;
      const { min, max } = keysSpec.components[c]!;
      const v = range.lo + ((PLOT.bottom - y) / (PLOT.bottom - PLOT.top)) * (range.hi - range.lo);
      const step = DRAG_STEP[angle ? 'angle' : 'position'];
      return roundShown(Math.min(max, Math.max(min, Math.round(v / step) * step)), 2);
    };
    const keyValue = (i: number) => currentKeys[i]![c]!;

    function draw() {
      if (!model) return;
      const curve = model.curves.curve.map((p) => p.values[c]!);
      if (dragging === null)
        range = rangeOf([...curve, ...currentKeys.map((key) => key[c]!)], MIN_SPAN[angle ? 'angle' : 'position']);
      if (range.lo < 0 && range.hi > 0)
        marks.add('line', { x1: PLOT.left, x2: PLOT.right, y1: n(yOf(0)), y2: n(yOf(0)), class: 'graph-zero' });
      const unit = angle ? '°' : '';
      marks.add('text', {
        x: PLOT.left - 4,
        y: n(PLOT.top + 4),
        class: 'graph-tick',
        'text-anchor': 'end',
        text: `${fmt(range.hi, angle ? 0 : 1)}${unit}`,
      });
      marks.add('text', {
        x: PLOT.left - 4,
        y: n(PLOT.bottom),
        class: 'graph-tick',
        'text-anchor': 'end',
        text: `${fmt(range.lo, angle ? 0 : 1)}${unit}`,
      });
      marks.add('polyline', {
        points: pointsAttr(model.curves.curve.map((p, k) => [xOf(p.t), yOf(curve[k]!)])),
        class: `graph-curve line-${axis}`,
      });
      for (const p of model.curves.samples) {
        marks.add('line', {
          x1: n(xOf(p.t)),
          x2: n(xOf(p.t)),
          y1: PLOT.top,
          y2: PLOT.bottom,
          class: 'graph-sample-line',
        });
        marks.add('rect', {
          x: n(xOf(p.t) - 2.5),
          y: n(yOf(p.values[c]!) - 2.5),
          width: 5,
          height: 5,
          class: 'graph-sample',
        });
      }
      model.curves.times.forEach((time, i) => {
        const cls = `graph-key${i === model!.chosen ? ' chosen' : ''}`;
        marks.add('circle', { cx: n(xOf(time)), cy: n(yOf(keyValue(i))), r: 4.5, class: cls });
        // A bigger, invisible target for fingers.
        marks.add('circle', {
          cx: n(xOf(time)),
          cy: n(yOf(keyValue(i))),
          r: 11,
          class: 'graph-key-target',
          'data-key': i,
          'data-value': fmt(keyValue(i)),
        });
        marks.add('text', {
          x: n(xOf(time)),
          y: H - 6,
          class: 'graph-key-name',
          'text-anchor': 'middle',
          text: subscripted('k', i),
        });
      });
      marks.end();
    }

    root.addEventListener('pointerdown', (event) => {
      const hit = (event.target as Element).closest('[data-key]');
      if (!hit) return;
      dragging = Number(hit.getAttribute('data-key'));
      root.setPointerCapture?.(event.pointerId);
      event.preventDefault();
      handlers.onChoose(dragging);
    });
    root.addEventListener('pointermove', (event) => {
      if (dragging === null) return;
      const v = valueAt(event);
      if (v !== null) handlers.onValue(dragging, c, v);
    });
    const stop = () => {
      if (dragging === null) return;
      dragging = null;
      draw();
    };
    root.addEventListener('pointerup', stop);
    root.addEventListener('pointercancel', stop);
    return { draw, marker };
  });

  let shownCurves: Keyframes3dModel['curves'] | null = null;
  let shownChosen = -1;

  return {
    element,
    update(next: Keyframes3dModel, stateKeys: readonly (readonly number[])[], t: number) {
      model = next;
      currentKeys = stateKeys;
      if (next.curves !== shownCurves || next.chosen !== shownChosen) {
        shownCurves = next.curves;
        shownChosen = next.chosen;
        for (const g of graphs) g.draw();
      }
      for (const g of graphs) {
        g.marker.setAttribute('x1', n(xOf(t)));
        g.marker.setAttribute('x2', n(xOf(t)));
      }
    },
  };
}
