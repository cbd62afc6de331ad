/**
 * The 2D chapter's figure: the plane with the keys of an arrow-nosed shape
 * (each a centre p and an angle θ), the straight path between their centres,
 * a dot at every in-between frame, optional onion skins, and the shape at t.
 * A key's centre drags to move it and the knob on its stick drags to turn it
 * (the Keys section has the same as fields, for the keyboard).
 */
import type { Translate } from '../../i18n';
import { degToRad, radToDeg } from '../../math/vector';
import { listen } from '../../ui/dom';
import { createMarks } from '../../ui/marks';
import { FINGER_RADIUS_PX, n, pointsAttr, svg } from '../../ui/svg';
import { subscripted } from '../../app/track';
import { EXTENT, type Keyframes2dModel, type Pose2 } from './model';
import type { Keyframes2dKey } from './text.en';

export interface PlaneHandlers {
  /** Key `index` was pressed on (it becomes the chosen one). */
  readonly onChoose: (index: number) => void;
  readonly onMove: (index: number, x: number, y: number) => void;
  readonly onTurn: (index: number, angleDeg: number) => void;
}

/** The outline of the shape, nose along +x, in plane units. */
const SHAPE: readonly [number, number][] = [
  [1.5, 0],
  [0.35, 0.85],
  [-1.1, 0.85],
  [-1.1, -0.85],
  [0.35, -0.85],
];
/** From a key's centre to the knob that turns it. */
const STICK = 2.6;
/** From a key's centre back to its name, behind the tail. */
const NAME_BEHIND = 2;
/** Positions snap to this grid while dragged, angles to whole degrees. */
const MOVE_STEP = 0.1;
const MARGIN = 1.2;
/**
 * How far from a handle's centre a finger still takes it (plane units, about 19 px on a phone, where the handles
 * are 12 to 14 px across): under half the stick, so that the two handles of a key never overlap.
 */
const HANDLE_REACH = 1.2;
const ANGLE_LIMIT = 720;

/** Screen coordinates (y down) of a point of the plane. */
const screen = (x: number, y: number): [number, number] => [x, -y];

function outline(p: Pose2): string {
  const a = degToRad(p.angleDeg),
    c = Math.cos(a),
    s = Math.sin(a);
  return pointsAttr(SHAPE.map(([x, y]) => screen(p.x + c * x - s * y, p.y + s * x + c * y)));
}
const knobAt = (p: Pose2): [number, number] =>
  screen(p.x + STICK * Math.cos(degToRad(p.angleDeg)), p.y + STICK * Math.sin(degToRad(p.angleDeg)));

/** The angle closest to `previous` that points the same way as `direction` (degrees): turning past 180° keeps counting. */
function unwrap(previous: number, direction: number): number {
  const step = ((((direction - previous) % 360) + 540) % 360) - 180;
  return previous + step;
}

export function createPlaneFigure(t: Translate<Keyframes2dKey>, handlers: PlaneHandlers) {
  const extent = EXTENT + MARGIN;
  const root = svg('svg', {
    class: 'kf2d-plane',
    viewBox: `${-extent} ${-extent} ${2 * extent} ${2 * extent}`,
    role: 'img',
    'aria-label': t('keyframes-2d.plane.label'),
    preserveAspectRatio: 'xMidYMid meet',
  });
  // The reach in the plane's units: HANDLE_REACH, or more where the plane is drawn so small (a phone) that it would be
  // under FINGER_RADIUS_PX on screen; kept as the plane is resized, and the circles drawn already follow at once.
  let reach = HANDLE_REACH;
  const resizes =
    typeof ResizeObserver === 'undefined'
      ? null
      : new ResizeObserver(([entry]) => {
          const side = Math.min(entry!.contentRect.width, entry!.contentRect.height);
          if (!(side > 0)) return;
          reach = Math.max(HANDLE_REACH, (FINGER_RADIUS_PX * 2 * extent) / side);
          for (const circle of root.querySelectorAll('.kf2d-reach')) circle.setAttribute('r', String(reach));
        });
  resizes?.observe(root);
  const grid = svg('g', { class: 'kf2d-grid' });
  for (let v = -EXTENT; v <= EXTENT; v += 2) {
    grid.append(svg('line', { x1: v, x2: v, y1: -EXTENT, y2: EXTENT, class: v === 0 ? 'axis-line' : 'grid-line' }));
    grid.append(svg('line', { y1: v, y2: v, x1: -EXTENT, x2: EXTENT, class: v === 0 ? 'axis-line' : 'grid-line' }));
  }
  grid.append(
    svg('line', { x1: 0, y1: 0, x2: EXTENT + 0.6, y2: 0, class: 'axis axis-x-line' }),
    svg('line', { x1: 0, y1: 0, x2: 0, y2: -EXTENT - 0.6, class: 'axis axis-y-line' }),
    svg('text', { x: EXTENT + 0.5, y: 0.9, class: 'axis-name axis-x-name', text: 'x' }),
    svg('text', { x: 0.45, y: -EXTENT - 0.2, class: 'axis-name axis-y-name', text: 'y' }),
  );
  for (const v of [-EXTENT, EXTENT]) {
    grid.append(svg('text', { x: v, y: 1.2, class: 'tick-name', 'text-anchor': 'middle', text: String(v) }));
    grid.append(svg('text', { x: -0.4, y: -v + 0.3, class: 'tick-name', 'text-anchor': 'end', text: String(v) }));
  }
  const onion = svg('g', { class: 'kf2d-onion' });
  const path = svg('polyline', { class: 'kf2d-path' });
  const frameDots = svg('g', { class: 'kf2d-frames' });
  const keyShapes = svg('g', { class: 'kf2d-keys' });
  const now = svg('polygon', { class: 'kf2d-now', 'data-role': 'now' });
  const nowCentre = svg('circle', { r: 0.16, class: 'kf2d-now-centre' });
  const handles = svg('g', { class: 'kf2d-handles' });
  root.append(grid, onion, path, frameDots, keyShapes, now, nowCentre, handles);
  const marks = {
    onion: createMarks(onion),
    frames: createMarks(frameDots),
    keys: createMarks(keyShapes),
    handles: createMarks(handles),
  };
  const element = document.createElement('figure');
  element.className = 'kf2d-figure';
  element.append(root);

  let model: Keyframes2dModel | null = null;
  let drawnFrames: unknown = null;
  let drawnOnion: unknown = null;
  let drawnKeys = '';
  let drag: { kind: 'move' | 'turn'; index: number } | null = null;

  const planePoint = (event: PointerEvent): [number, number] | null => {
    const matrix = root.getScreenCTM();
    if (!matrix) return null;
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(matrix.inverse());
    return [p.x, -p.y];
  };
  const onDown = (event: PointerEvent) => {
    const hit = (event.target as Element).closest('[data-drag]');
    if (!hit || !model) return;
    const index = Number(hit.getAttribute('data-key'));
    drag = { kind: hit.getAttribute('data-drag') === 'turn' ? 'turn' : 'move', index };
    root.setPointerCapture?.(event.pointerId);
    event.preventDefault();
    handlers.onChoose(index);
  };
  const onMove = (event: PointerEvent) => {
    if (!drag || !model) return;
    const point = planePoint(event);
    const key = model.keys[drag.index];
    if (!point || !key) return;
    if (drag.kind === 'move') {
      const snap = (v: number) => Math.min(EXTENT, Math.max(-EXTENT, Math.round(v / MOVE_STEP) * MOVE_STEP));
      handlers.onMove(drag.index, snap(point[0]), snap(point[1]));
    } else {
      const direction = radToDeg(Math.atan2(point[1] - key.y, point[0] - key.x));
      handlers.onTurn(
        drag.index,
        Math.min(ANGLE_LIMIT, Math.max(-ANGLE_LIMIT, Math.round(unwrap(key.angleDeg, direction)))),
      );
    }
  };
  const onUp = () => {
    drag = null;
  };
  const unlisten = listen(root, { pointerdown: onDown, pointermove: onMove, pointerup: onUp, pointercancel: onUp });

  return {
    element,
    update(next: Keyframes2dModel, showOnion: boolean) {
      model = next;
      const { frames } = next;
      if (frames !== drawnFrames) {
        drawnFrames = frames;
        for (const p of frames.poses) marks.frames.dot([p.x, -p.y], 0.11, 'kf2d-frame');
        marks.frames.end();
      }
      const onionKey = showOnion ? frames : null;
      if (onionKey !== drawnOnion) {
        drawnOnion = onionKey;
        if (showOnion)
          frames.poses.forEach((p, i) => {
            if (i % frames.stride === 0) marks.onion.add('polygon', { points: outline(p), class: 'kf2d-skin' });
          });
        marks.onion.end();
      }
      now.setAttribute('points', outline(next.now));
      nowCentre.setAttribute('cx', n(next.now.x));
      nowCentre.setAttribute('cy', n(-next.now.y));
      // The keys are drawn again only when they, the segment or the chosen key change (not as t plays).
      const keysShown = JSON.stringify([next.keys, next.segment.index, next.chosen]);
      if (keysShown === drawnKeys) return;
      drawnKeys = keysShown;
      path.setAttribute('points', pointsAttr(next.keys.map((k) => screen(k.x, k.y))));
      next.keys.forEach((k, i) => {
        const inSegment = i === next.segment.index || i === next.segment.index + 1;
        marks.keys.add('polygon', {
          points: outline(k),
          class: `kf2d-key${inSegment ? ' in-segment' : ''}${i === next.chosen ? ' chosen' : ''}`,
        });
      });
      marks.keys.end();
      next.keys.forEach((k, i) => {
        const centre = screen(k.x, k.y);
        const knob = knobAt(k);
        const chosen = i === next.chosen ? ' chosen' : '';
        // A fingertip's reach around each handle (CSS shows them to coarse pointers only), under the handles.
        marks.handles.dot(centre, reach, 'kf2d-reach', { 'data-drag': 'move', 'data-key': i });
        marks.handles.dot(knob, reach, 'kf2d-reach', { 'data-drag': 'turn', 'data-key': i });
        marks.handles.line(centre, knob, `kf2d-stick${chosen}`);
        marks.handles.dot(centre, 0.38, `kf2d-centre${chosen}`, { 'data-drag': 'move', 'data-key': i });
        marks.handles.dot(knob, 0.42, `kf2d-knob${chosen}`, { 'data-drag': 'turn', 'data-key': i });
        // The name sits behind the tail, away from the stick.
        marks.handles.label(
          [
            centre[0] - NAME_BEHIND * Math.cos(degToRad(k.angleDeg)),
            centre[1] + NAME_BEHIND * Math.sin(degToRad(k.angleDeg)),
          ],
          subscripted('k', i),
          'kf2d-key-name',
        );
      });
      marks.handles.end();
    },
    dispose() {
      unlisten();
      resizes?.disconnect();
      element.remove();
    },
  };
}
