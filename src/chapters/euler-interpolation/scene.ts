/**
 * The three methods side by side in one viewport (one renderer, three
 * regions): in each, the teapot at t — turned by the lerped Euler angles, by
 * slerp, or transformed by the blended matrix, squashed — the path its spout
 * tip traces over all of t, the tip at p, at q and now, and in the Euler and
 * matrix regions slerp's path, a thin line, for comparison. The three teapots share
 * one geometry, and orbiting one region turns the other two cameras with it.
 */
import { Group } from 'three';
import type { Translate } from '../../i18n';
import type { Mat3 } from '../../math/matrix';
import { lengthVec3, scaleVec3, type Vec3 } from '../../math/vector';
import { anchorLabelsOutward } from '../../scene/labels';
import { createDot, createTube } from '../../scene/markers';
import {
  createAxes,
  createLabel,
  createPolyline,
  createTeapots,
  drawOver,
  setLinearMatrix,
  setPosition,
} from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { disposeTree } from '../../scene/renderer';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import { fmt } from '../../ui/format';
import { METHODS, TEAPOT_SIZE, type Method, type Tracks } from './model';
import type { EulerInterpolationKey } from './text.en';

const PATH_RADIUS = 0.016;
const DOT_RADIUS = 0.045;
/** How far past the spout's tip p's and q's names sit, outward from the teapot's middle. */
const LABEL_OUT = 0.2;
/** After the teapot (0): the path, its dots and slerp's line are drawn over it, without the depth test. */
export const PATH_RENDER_ORDER = 2;
const NOW_RADIUS = 0.06;
/** Tips closer than this (scene units) are one point: a tube needs distinct points to find its direction. */
const SAME_POINT = 1e-9;
/** The tube follows every so many samples of the tip (it is a smooth curve through them; a tube costs per point). */
const TUBE_STRIDE = 2;

/**
 * Every TUBE_STRIDE-th point and the last, with repeats in a row dropped (a tip that stands still while its
 * teapot turns about an axis through it).
 */
function tubePoints(points: readonly Vec3[]): Vec3[] {
  const out: Vec3[] = [];
  points.forEach((p, i) => {
    if (i % TUBE_STRIDE !== 0 && i !== points.length - 1) return;
    const last = out[out.length - 1];
    if (!last || Math.hypot(p.x - last.x, p.y - last.y, p.z - last.z) > SAME_POINT) out.push(p);
  });
  return out;
}

export interface MethodView {
  /** The linear map of the teapot: a rotation, or the blended matrix. */
  readonly matrix: Mat3;
  readonly tip: Vec3;
  /** The caption: the method's name (and its short name, for a small frame) and its number at t. */
  readonly name: string;
  readonly short: string;
  readonly detail: string;
}

export interface EulerInterpolationSceneState {
  readonly tracks: Tracks;
  readonly methods: Readonly<Record<Method, MethodView>>;
  readonly shown: Readonly<Record<Method, boolean>>;
  /** Said over the empty viewport when no method is shown. */
  readonly emptyText: string;
}

export function createEulerInterpolationScene(t: Translate<EulerInterpolationKey>) {
  const palette = scenePalette();
  /** Each method's colour in the 3D views: slerp keeps the interpolated s's role colour; the other two match their plot curves (style.css). */
  const methodColors: Readonly<Record<Method, number>> = { ...palette.method, slerp: palette.role.s };
  const viewport = createViewport(
    METHODS.map((method) => ({
      id: method,
      label: t(`euler-interpolation.view.${method}Label`),
      cameraPosition: [2.45, 2.05, 3.2] as const,
      target: [0.15, 0.3, 0] as const,
      fov: 40,
      minAspect: 0.85,
    })),
    t,
  );
  const teapots = createTeapots(METHODS.length, { size: TEAPOT_SIZE });
  const empty = el('p', { className: 'ei-empty', hidden: true });
  viewport.element.append(empty);

  const parts = METHODS.map((method, i) => {
    const view = viewport.view(method);
    const paths = new Group();
    const now = createDot(NOW_RADIUS, palette.role.s);
    const axes = createAxes({ length: 1.25 });
    // Clear of the arrows, inside the short view, and below its caption (the y letter reached into it).
    anchorLabelsOutward(axes);
    view.scene.add(axes, teapots[i]!, paths, now);
    const name = el('span', { className: 'ei-caption-name' });
    const short = el('span', { className: 'ei-caption-short' });
    const detail = el('span', { className: 'ei-caption-detail' });
    view.element.append(el('p', { className: 'view-caption ei-caption' }, name, short, detail));
    return { method, view, teapot: teapots[i]!, paths, now, name, short, detail };
  });

  // One camera for the three regions: orbiting any of them turns the others the same way.
  let syncing = false;
  for (const { view } of parts) {
    view.controls?.addEventListener('change', () => {
      if (syncing) return;
      syncing = true;
      for (const other of parts) {
        if (other.view === view) continue;
        other.view.camera.position.copy(view.camera.position);
        other.view.controls?.update();
      }
      syncing = false;
    });
  }

  let drawnTracks: Tracks | null = null;
  function rebuildPaths(tracks: Tracks) {
    for (const { method, paths } of parts) {
      disposeTree(paths);
      const tips = tracks[method].tips;
      const path = tubePoints(tips);
      // Keys of one orientation leave the tip where it is: then there is no path to draw.
      if (path.length > 1) paths.add(createTube(path, PATH_RADIUS, methodColors[method]));
      // Slerp's path for comparison: a thin line beside the method's tube.
      if (method !== 'slerp') paths.add(createPolyline(tracks.slerp.tips, palette.role.s));
      for (const [role, tip] of [
        ['p', tips[0]!],
        ['q', tips[tips.length - 1]!],
      ] as const) {
        const dot = createDot(DOT_RADIUS, palette.role[role]);
        setPosition(dot, tip);
        // Outward from the teapot's middle, past the spout's tip: straight up put p and q on its lid.
        const label = createLabel(role, `ei-label ei-label-${role}`);
        setPosition(label, scaleVec3(tip, 1 + LABEL_OUT / (lengthVec3(tip) || 1)));
        paths.add(dot, label);
      }
      // The spout's path is drawn over the teapot: a short path (170° → −170° turns it 20°) lies behind the body.
      drawOver(paths, PATH_RENDER_ORDER);
    }
  }

  return {
    element: viewport.element,
    regions: Object.fromEntries(parts.map((part) => [part.method, part.view.element])) as Record<Method, HTMLElement>,
    update(s: EulerInterpolationSceneState): void {
      if (s.tracks !== drawnTracks) rebuildPaths(s.tracks);
      drawnTracks = s.tracks;
      for (const { method, view, teapot, now, name, short, detail } of parts) {
        const m = s.methods[method];
        setLinearMatrix(teapot, m.matrix);
        setPosition(now, m.tip);
        name.textContent = m.name;
        short.textContent = m.short;
        detail.textContent = m.detail;
        // Which methods are shown is state, not a view: a method left out gives its room to the others.
        view.element.dataset.off = String(!s.shown[method]);
        view.element.dataset.tip = [m.tip.x, m.tip.y, m.tip.z].map((c) => fmt(c)).join(',');
      }
      empty.hidden = METHODS.some((method) => s.shown[method]);
      empty.textContent = s.emptyText;
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}
