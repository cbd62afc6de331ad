/**
 * The rotation chapter's 3D view: the world axes, the axis u as an arrow
 * whose tip the student drags (and −u, fainter), curved arrows showing that
 * (u, θ) and (−u, −θ) turn the same way, p and where it goes, the circles it
 * sweeps about each axis with the swept arcs, a second axis u_r when there is
 * a second rotation (and the swapped product's path in grey), and the teapot
 * turned by the combined rotation. The model gives every point
 * (model.picture); this file only makes three.js objects of them.
 *
 * While θ plays, most of the picture stays as it is: each object is kept for
 * as long as what it is made of (a length, a colour, a circle) does not
 * change, and only turned or moved, so a frame builds just the arcs that grew.
 */
import { Group, type Object3D } from 'three';
import type { Translate } from '../../i18n';
import type { Vec3 } from '../../math/quaternion';
import type { SweepCircle } from '../../math/sweep';
import { anchorLabelsOutward } from '../../scene/labels';
import { createArc, type ArcSpec } from '../../scene/arcs';
import { frameView } from '../../scene/framing';
import { createDot } from '../../scene/markers';
import {
  createArrow,
  createAxes,
  createLabel,
  createPolyline,
  createTeapot,
  pointAlong,
  setPosition,
  setQuaternion,
} from '../../scene/objects';
import { scenePalette, type ScenePalette } from '../../scene/palette';
import { attachTipDrag } from '../../scene/tipDrag';
import { disposeTree } from '../../scene/renderer';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import type { ArrowRole, Picture, PictureLeg } from './model';
import type { RotationKey } from './text.en';
import { addVec3, lengthVec3, scaleVec3, subVec3 } from '../../math/vector';

/**
 * The arrows' colours: p and where it goes (s's colour), the swapped product in the grey of what is drawn for
 * comparison only. r's own colour (its axis and arcs) is the palette's `second`, apart from the axis colours and
 * the roles p, q, s; the final p″, when there is an intermediate p′, is its `final` (another shade of s).
 */
const arrowColors = (palette: ScenePalette): Record<ArrowRole, number> => ({
  p: palette.role.p,
  mid: palette.role.s,
  end: palette.role.s,
  otherMid: palette.other,
  otherEnd: palette.other,
});
const CAMERA = [3.6, 2.5, 4.6] as const;
/** Small beside the arrows it sits among, which start at its centre. */
const TEAPOT_SIZE = 0.2;
/** The axis arrow's tip: big enough to find with a finger. */
const HANDLE_RADIUS = 0.075;

export interface RotationSceneState {
  readonly picture: Picture;
  readonly caption: string;
}

const unit = (v: Vec3): Vec3 => scaleVec3(v, 1 / lengthVec3(v));
/** Numbers in a cache key: what differs below this is not seen. */
const k = (...values: number[]) => values.map((v) => v.toFixed(5)).join(',');
const kv = (v: Vec3) => k(v.x, v.y, v.z);

/**
 * The objects of one picture, each under a key that says what it is made of:
 * asking for a key the last picture had gives the same object back; what the
 * new picture no longer asks for is disposed by `sweep`.
 */
class KeptObjects {
  private kept = new Map<string, Object3D>();
  private asked = new Set<string>();
  constructor(private readonly group: Group) {}

  get<T extends Object3D>(key: string, make: () => T): T {
    this.asked.add(key);
    let object = this.kept.get(key) as T | undefined;
    if (!object) {
      object = make();
      this.kept.set(key, object);
      this.group.add(object);
    }
    return object;
  }

  sweep(): void {
    for (const [key, object] of this.kept) {
      if (this.asked.has(key)) continue;
      this.group.remove(object);
      disposeTree(object);
      this.kept.delete(key);
    }
    this.asked.clear();
  }
}

export function createRotationScene(t: Translate<RotationKey>, onAxisDrag: (direction: Vec3) => void) {
  const viewport = createViewport(
    [{ id: 'scene', label: t('rotation.scene.label'), cameraPosition: CAMERA, fov: 40, minAspect: 0.9 }],
    t,
  );
  const view = viewport.view('scene');
  const palette = scenePalette();
  const arrowColor = arrowColors(palette);
  const teapot = createTeapot({ size: TEAPOT_SIZE });
  const drawn = new Group();
  const objects = new KeptObjects(drawn);
  view.scene.add(anchorLabelsOutward(createAxes({ length: 1.4, radius: 0.01 })), teapot, drawn);

  const caption = el('p', { className: 'view-caption rotation-caption' });
  view.element.append(caption);

  let shown: Picture | null = null;
  let framedFor = 0;
  const detachDrag = attachTipDrag(view, {
    tip: () => (shown ? scaleVec3(shown.u, shown.axisLength) : null),
    onDrag: onAxisDrag,
  });

  /** A label of `text` at `at`; several labels of one text are told apart by `slot`. */
  function label(text: string, className: string, at: Vec3, slot = '') {
    setPosition(
      objects.get(`label:${text}:${className}:${slot}`, () => createLabel(text, `rotation-label ${className}`)),
      at,
    );
  }

  /** An arrow from the origin along `direction`, `length` long: built once for its length, then only turned. */
  function arrow(direction: Vec3, length: number, color: number, radius: number, slot: string) {
    if (!(length > 1e-9)) return;
    pointAlong(
      objects.get(`arrow:${slot}:${k(length, radius)}:${color}`, () =>
        createArrow({ x: 0, y: 1, z: 0 }, length, color, radius),
      ),
      direction,
    );
  }

  function polyline(points: readonly Vec3[], color: number, slot: string) {
    objects.get(`line:${slot}:${points.map(kv).join(';')}:${color}`, () => createPolyline(points, color));
  }

  /** The arc swept about a circle's centre (createArc), kept while it stays the same arc. */
  function arc(spec: ArcSpec, color: number) {
    // An arc of no angle (θ = 0) or on no circle has nothing to draw.
    if (!(Math.abs(spec.angle) > 0) || !(spec.radius > 0)) return;
    const key = `arc:${kv(spec.centre)}:${kv(spec.start)}:${kv(spec.quarter)}:${k(spec.radius, spec.angle, spec.tube)}:${color}`;
    objects.get(key, () => createArc(spec, color)!);
  }
  /** The arc of a swept circle from its angle 0 to `angle`. */
  const circleArc = (circle: SweepCircle, angle: number, tube: number): ArcSpec => ({
    centre: circle.centre,
    start: unit(circle.start),
    quarter: unit(circle.side),
    radius: circle.radius,
    angle,
    tube,
  });

  function drawLeg(leg: PictureLeg, extent: number, index: number) {
    const main = leg.style === 'main';
    // The swapped product's leg is told apart by its quieter grey and its thinner arc.
    const lineColor = main ? palette.guide : palette.other;
    if (leg.ring.length === 0) return;
    polyline(leg.ring, lineColor, `ring${index}`);
    const { circle } = leg;
    arc(
      circleArc(circle, leg.angle, (main ? 0.014 : 0.008) * extent),
      main ? (leg.by === 'r' ? palette.second : palette.role.q) : palette.other,
    );
    // The radii to the start and the end of the arc: the angle swept, at the centre of the circle.
    polyline([leg.from, circle.centre, leg.to], lineColor, `spokes${index}`);
    // r's arc is named θᵣ beside it, so that the θ of q's marker nearby is not read as its angle.
    if (main && leg.by === 'r' && leg.angle !== 0)
      label(
        'θᵣ',
        'rotation-label-r-angle',
        addVec3(leg.mid, scaleVec3(unit(subVec3(leg.mid, circle.centre)), 0.16 * extent)),
      );
  }

  function draw(picture: Picture) {
    const { extent, axisLength: L, u } = picture;
    // The axis as a line right through the origin, u as an arrow with its handle, −u quieter.
    polyline([scaleVec3(u, -L), scaleVec3(u, L)], palette.guide, 'axis');
    arrow(u, L, palette.role.q, 0.016 * extent, 'u');
    setPosition(
      objects.get(`handle:${k(extent)}`, () => createDot(HANDLE_RADIUS * extent, palette.role.q)),
      scaleVec3(u, L),
    );
    label('u', 'rotation-label-u', scaleVec3(u, L + 0.2 * extent));
    arrow(scaleVec3(u, -1), 0.85 * L, palette.other, 0.012 * extent, 'negU');
    label('−u', 'rotation-label-neg-u', scaleVec3(u, -(0.85 * L + 0.18 * extent)));
    for (const marker of picture.markers) {
      const color = marker.role === 'u' ? palette.role.q : palette.other;
      const { circle } = marker;
      arc(circleArc(circle, marker.sweep, 0.008 * extent), color);
      const head = objects.get(`head:${marker.role}:${k(extent)}:${color}`, () =>
        createArrow({ x: 0, y: 1, z: 0 }, 0.13 * extent, color, 0.012 * extent),
      );
      pointAlong(head, marker.tangent);
      setPosition(head, subVec3(marker.end, scaleVec3(unit(marker.tangent), 0.05 * extent)));
      const outward = subVec3(marker.mid, circle.centre);
      label(
        marker.role === 'u' ? 'θ' : '−θ',
        `rotation-label-marker rotation-label-${marker.role === 'u' ? 'u' : 'neg-u'}`,
        addVec3(marker.mid, scaleVec3(outward, 0.9)),
      );
    }
    if (picture.rAxis) {
      polyline([scaleVec3(picture.rAxis, -L), scaleVec3(picture.rAxis, L)], palette.second, 'rAxis');
      arrow(picture.rAxis, L, palette.second, 0.018 * extent, 'r');
      label('uᵣ', 'rotation-label-r', scaleVec3(picture.rAxis, L + 0.2 * extent));
    }
    picture.legs.forEach((leg, i) => drawLeg(leg, extent, i));
    const hasMid = picture.arrows.some((a) => a.role === 'mid');
    for (const a of picture.arrows) {
      const color = a.role === 'end' && hasMid ? palette.final : arrowColor[a.role];
      const length = lengthVec3(a.vector);
      arrow(a.vector, length, color, (a.role.startsWith('other') ? 0.012 : 0.02) * extent, a.role);
      label(a.label, `rotation-label-${a.role}`, scaleVec3(a.vector, 1 + (0.16 * extent) / Math.max(length, 1e-9)));
    }
    objects.sweep();
  }

  return {
    element: viewport.element,
    regions: { scene: viewport.element },
    update(s: RotationSceneState) {
      if (s.picture !== shown) draw(s.picture);
      shown = s.picture;
      setQuaternion(teapot, s.picture.pose);
      // Refit only when the picture's size changes, so that the view the student orbited to stays.
      if (s.picture.extent !== framedFor) {
        const r = 1.08 * Math.max(1.45, s.picture.axisLength);
        frameView(
          view,
          [
            { x: r, y: 0, z: 0 },
            { x: -r, y: 0, z: 0 },
            { x: 0, y: r, z: 0 },
            { x: 0, y: -r, z: 0 },
            { x: 0, y: 0, z: r },
            { x: 0, y: 0, z: -r },
          ],
          0,
        );
        framedFor = s.picture.extent;
      }
      caption.textContent = s.caption;
      viewport.requestRender();
    },
    dispose() {
      detachDrag();
      viewport.dispose();
    },
  };
}

export type RotationScene = ReturnType<typeof createRotationScene>;
