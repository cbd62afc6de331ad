/**
 * The matrix chapter's 3D view: the teapot turned by the lecture's matrix of
 * q, with the world axes, the teapot's own axes (the matrix's columns are
 * where x, y and z go) and the rotation axis u of q. The three sets of arrows
 * have three lengths, the teapot's own the longest and out past its body, so
 * that their letters stay apart when the arrows line up. The runtime hides
 * it in embed mode while a figure is the view.
 */
import type { Translate } from '../../i18n';
import type { Mat3 } from '../../math/matrix';
import type { Vec3 } from '../../math/vector';
import { createBodyAxes } from '../../scene/bodyAxes';
import { anchorLabelsOutward, anchorOutward } from '../../scene/labels';
import { createArrow, createAxes, createLabel, createTeapot, pointAlong, setRotationMatrix } from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import type { MatrixKey } from './text.en';

export interface MatrixSceneState {
  /** The rotation part of the lecture's 4×4 matrix, row-major. */
  readonly rotation: Mat3;
  /** The rotation axis (unit); null for the identity. */
  readonly axis: Vec3 | null;
  /** The angle about it, in degrees. */
  readonly angleDeg: number;
}

/** The teapot reaches 1.31 from its centre (its spout); the world axes, u and its own axes end further and further out. */
const TEAPOT_SIZE = 0.6;
const WORLD_AXES_LENGTH = 1.45;
const AXIS_LENGTH = 1.75;
const BODY_AXES_LENGTH = 2.05;

export function createMatrixScene(t: Translate<MatrixKey>) {
  const viewport = createViewport(
    [{ id: 'teapot', label: t('matrix.view.teapotLabel'), cameraPosition: [3.8, 2.8, 4.8] }],
    t,
  );
  const view = viewport.view('teapot');

  const teapot = createTeapot({ size: TEAPOT_SIZE });
  teapot.add(createBodyAxes({ length: BODY_AXES_LENGTH }).group);
  const axisArrow = createArrow({ x: 0, y: 1, z: 0 }, AXIS_LENGTH, scenePalette().role.q, 0.018);
  const axisLabel = createLabel('u', 'axis-label matrix-axis-label');
  axisLabel.position.set(0, AXIS_LENGTH + 0.06, 0);
  anchorOutward(axisLabel);
  axisArrow.add(axisLabel);
  const worldAxes = createAxes({ length: WORLD_AXES_LENGTH, radius: 0.012 });
  anchorLabelsOutward(worldAxes);
  view.scene.add(worldAxes, teapot, axisArrow);

  const caption = el('p', { className: 'view-caption matrix-caption' });
  view.element.append(caption);

  return {
    element: viewport.element,
    regions: { teapot: viewport.element },
    update(s: MatrixSceneState) {
      setRotationMatrix(teapot, s.rotation);
      axisArrow.visible = s.axis !== null;
      if (s.axis) pointAlong(axisArrow, s.axis);
      const text = s.axis
        ? t('matrix.caption', { angle: fmtDeg(s.angleDeg), x: fmt(s.axis.x), y: fmt(s.axis.y), z: fmt(s.axis.z) })
        : t('matrix.caption.identity');
      caption.textContent = text;
      view.element.setAttribute('aria-label', `${t('matrix.view.teapotLabel')}: ${text}`);
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}
