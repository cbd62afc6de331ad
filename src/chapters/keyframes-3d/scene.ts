/**
 * The 3D keyframe chapter's view: the path of the teapot's centre over the
 * whole track, a dot at every key (named k₀, k₁, …), the N sampled teapots
 * (one InstancedMesh: the lecture's seven teapots are one draw call) and the
 * teapot at t, with the world axes. The camera is framed on the path when it
 * outgrows the view or shrinks well inside it, keeping the orbit direction.
 */
import { Group } from 'three';
import type { Translate } from '../../i18n';
import type { Vec3 } from '../../math/vector';
import { anchorLabelsOutward } from '../../scene/labels';
import { frameView } from '../../scene/framing';
import { createTeapotInstances } from '../../scene/instances';
import { createDot, createTube } from '../../scene/markers';
import { createAxes, createLabel, createTeapot, setPosition, setRotationMatrix } from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { disposeTree } from '../../scene/renderer';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import { subscripted } from '../../app/track';
import type { Pose3, TrackCurves } from './model';
import type { Keyframes3dKey } from './text.en';

export interface Keyframes3dSceneState {
  readonly curves: TrackCurves;
  /** The keys' positions. */
  readonly keys: readonly Vec3[];
  readonly chosen: number;
  readonly now: Pose3;
  readonly caption: string;
}

const SAMPLE_SIZE = 0.42;
const NOW_SIZE = 0.47;
const MAX_SAMPLES = 30;
const PATH_RADIUS = 0.035;
const KEY_RADIUS = 0.09;

export function createKeyframes3dScene(t: Translate<Keyframes3dKey>) {
  const viewport = createViewport(
    [{ id: 'scene', label: t('keyframes-3d.scene.label'), cameraPosition: [2.5, 4, 9], fov: 40, minAspect: 1.2 }],
    t,
  );
  const view = viewport.view('scene');
  const palette = scenePalette();
  const samples = createTeapotInstances(MAX_SAMPLES, { size: SAMPLE_SIZE, color: palette.body.teapot });
  const teapot = createTeapot({ size: NOW_SIZE, color: palette.role.s });
  const path = new Group();
  const keyMarks = new Group();
  view.scene.add(anchorLabelsOutward(createAxes({ length: 1 })), path, keyMarks, samples.mesh, teapot);
  const caption = el('p', { className: 'view-caption' });
  view.element.append(caption);

  let drawnCurves: TrackCurves | null = null;
  let drawnKeys: readonly Vec3[] | null = null;
  let drawnChosen = -1;
  /** The ball the camera was last framed on. */
  let framed: { centre: Vec3; radius: number } | null = null;

  function frameIfNeeded(points: readonly Vec3[]) {
    const lo = { x: Infinity, y: Infinity, z: Infinity },
      hi = { x: -Infinity, y: -Infinity, z: -Infinity };
    for (const p of points) {
      lo.x = Math.min(lo.x, p.x);
      lo.y = Math.min(lo.y, p.y);
      lo.z = Math.min(lo.z, p.z);
      hi.x = Math.max(hi.x, p.x);
      hi.y = Math.max(hi.y, p.y);
      hi.z = Math.max(hi.z, p.z);
    }
    const centre = { x: (lo.x + hi.x) / 2, y: (lo.y + hi.y) / 2, z: (lo.z + hi.z) / 2 };
    const radius = Math.max(1, ...points.map((p) => Math.hypot(p.x - centre.x, p.y - centre.y, p.z - centre.z)));
    const outside =
      framed &&
      Math.hypot(centre.x - framed.centre.x, centre.y - framed.centre.y, centre.z - framed.centre.z) + radius >
        framed.radius * 1.05;
    if (framed && !outside && radius > framed.radius * 0.5) return;
    framed = { centre, radius };
    frameView(view, points, 0.45);
  }

  return {
    element: viewport.element,
    regions: { scene: viewport.element },
    update(s: Keyframes3dSceneState) {
      if (s.curves !== drawnCurves) {
        drawnCurves = s.curves;
        disposeTree(path);
        const points = s.curves.curve.map((p) => p.position);
        path.add(createTube(points, PATH_RADIUS, palette.guide));
        samples.setPoses(s.curves.samples);
        frameIfNeeded(points);
      }
      if (s.keys !== drawnKeys || s.chosen !== drawnChosen) {
        drawnKeys = s.keys;
        drawnChosen = s.chosen;
        disposeTree(keyMarks);
        s.keys.forEach((p, i) => {
          const dot = createDot(
            i === s.chosen ? KEY_RADIUS * 1.5 : KEY_RADIUS,
            i === s.chosen ? palette.role.q : palette.ink,
          );
          setPosition(dot, p);
          const label = createLabel(subscripted('k', i), `kf3d-key-label${i === s.chosen ? ' chosen' : ''}`);
          label.position.set(p.x, p.y + 0.42, p.z);
          keyMarks.add(dot, label);
        });
      }
      setPosition(teapot, s.now.position);
      setRotationMatrix(teapot, s.now.rotation);
      caption.textContent = s.caption;
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}
