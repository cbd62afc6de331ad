/**
 * The matrix chapter's 3D view: the teapot turned by the lecture's matrix of
 * q, with the world axes, the teapot's own axes (the matrix's columns are
 * where x, y and z go) and the rotation axis u of q.
 */
import type { Translate } from '../../i18n';
import type { Mat3 } from '../../math/matrix';
import type { Vec3 } from '../../math/quaternion';
import { createArrow, createAxes, createLabel, createTeapot, pointAlong, ROLE_COLORS, setRotationMatrix } from '../../scene/objects';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';

export interface MatrixSceneState {
  /** The rotation part of the lecture's 4×4 matrix, row-major. */
  readonly rotation: Mat3;
  /** The rotation axis (unit) and angle text for the caption; null for the identity. */
  readonly axis: Vec3 | null;
  readonly caption: string;
  /** False while another view (a formula) fills the embedded frame. */
  readonly visible: boolean;
}

const AXIS_LENGTH = 1.7;

export function createMatrixScene(t: Translate) {
  const viewport = createViewport([{ id: 'teapot', label: t('matrix.view.teapotLabel'), cameraPosition: [3.7, 2.7, 4.7] }], t);
  const view = viewport.view('teapot');

  const teapot = createTeapot({ size: 0.75 });
  teapot.add(createAxes({ length: 1.15, upper: true, radius: 0.012 }));
  const axisArrow = createArrow({ x: 0, y: 1, z: 0 }, AXIS_LENGTH, ROLE_COLORS.q, 0.018);
  const axisLabel = createLabel('u', 'axis-label matrix-axis-label');
  axisLabel.position.set(0, AXIS_LENGTH + 0.15, 0);
  axisArrow.add(axisLabel);
  view.scene.add(createAxes(), teapot, axisArrow);

  const caption = el('p', { className: 'view-caption matrix-caption' });
  view.element.append(caption);

  return {
    element: viewport.element,
    update(s: MatrixSceneState) {
      setRotationMatrix(teapot, s.rotation);
      axisArrow.visible = s.axis !== null;
      if (s.axis) pointAlong(axisArrow, s.axis);
      caption.textContent = s.caption;
      view.element.setAttribute('aria-label', `${t('matrix.view.teapotLabel')}: ${s.caption}`);
      viewport.element.hidden = !s.visible;
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}
