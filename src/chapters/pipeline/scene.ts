/**
 * The pipeline chapter's two 3D views, drawn by one renderer: the teapot
 * played by the lecture's recipe (turned by the rotation matrix of the
 * in-between quaternion at t, with its own axes), optionally beside a faint
 * teapot transformed by the blend of the key matrices (which squashes it);
 * and the chosen key's teapot with a rotation gizmo that sets the key.
 */
import { Group } from 'three';
import type { Translate } from '../../i18n';
import type { Mat3 } from '../../math/matrix';
import type { Quat } from '../../math/quaternion';
import { anchorLabelsOutward } from '../../scene/labels';
import { createAxes, createTeapot, setLinearMatrix, setQuaternion, setRotationMatrix } from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { createRotateGizmo } from '../../scene/rotateGizmo';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import type { PipelineKey } from './text.en';

export interface PipelineSceneState {
  /** The rotation matrix of q(t) (step 3). */
  readonly matrix: Mat3;
  /** The blended key matrices, when they are shown. */
  readonly lerped: Mat3 | null;
  readonly key: Quat;
  readonly caption: string;
  readonly keyCaption: string;
}

/** How far to the side the blended teapot stands. */
const BESIDE = 1.35;

export function createPipelineScene(t: Translate<PipelineKey>, onRotateKey: (q: Quat) => void) {
  const viewport = createViewport(
    [
      { id: 'teapot', label: t('pipeline.teapot.label'), cameraPosition: [2.6, 2.2, 4.4], minAspect: 1 },
      { id: 'key', label: t('pipeline.key.label'), cameraPosition: [2.6, 2.2, 4.4], minAspect: 0.9 },
    ],
    t,
  );
  const main = viewport.view('teapot');
  const keyView = viewport.view('key');

  const palette = scenePalette();
  const teapot = createTeapot({ size: 0.6 });
  teapot.add(createAxes({ length: 1.1, upper: true, radius: 0.012 }));
  // The blend of the key matrices, its own axes squashed with it (the matrix's columns are where they go).
  const blended = createTeapot({ size: 0.6, ...palette.ghost.neutral });
  blended.add(createAxes({ length: 1.1, upper: true, radius: 0.012 }));
  const beside = new Group();
  beside.position.x = BESIDE / 2;
  beside.visible = false;
  beside.add(blended);
  main.scene.add(anchorLabelsOutward(createAxes()), teapot, beside);

  const keyTeapot = createTeapot({ size: 0.6, color: palette.body.key });
  keyView.scene.add(anchorLabelsOutward(createAxes()), keyTeapot);
  const gizmo = createRotateGizmo(keyView, keyTeapot, {
    onRotate: onRotateKey,
    onChange: () => viewport.requestRender(),
  });

  const caption = el('p', { className: 'view-caption' });
  const keyCaption = el('p', { className: 'view-caption' });
  main.element.append(caption);
  keyView.element.append(keyCaption);

  return {
    element: viewport.element,
    regions: { teapot: viewport.element },
    update(s: PipelineSceneState) {
      setRotationMatrix(teapot, s.matrix);
      // Side by side when the blend is shown, so that the squashed teapot does not hide the right one.
      teapot.position.x = s.lerped ? -BESIDE / 2 : 0;
      beside.visible = s.lerped !== null;
      if (s.lerped) setLinearMatrix(blended, s.lerped);
      setQuaternion(keyTeapot, s.key);
      caption.textContent = s.caption;
      keyCaption.textContent = s.keyCaption;
      viewport.requestRender();
    },
    dispose() {
      gizmo.dispose();
      viewport.dispose();
    },
  };
}
