/**
 * The Euler chapter's two 3D views, drawn by one renderer: the teapot in the
 * chosen order (with faint copies at the poses on the way, and its own axes
 * for an intrinsic order), and a second teapot with the same angles in the
 * comparison order.
 */
import type { Translate } from '../../i18n';
import type { EulerKey } from './text.en';
import type { EulerOrder } from '../../math/euler';
import type { Mat3 } from '../../math/matrix';
import { createAxes, createTeapot, setRotationMatrix } from '../../scene/objects';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';

export interface EulerSceneState {
  readonly pose: Mat3;
  readonly ghosts: readonly Mat3[];
  /** Draw the teapot's own axes, turning with it (intrinsic orders). */
  readonly bodyAxes: boolean;
  readonly compare: Mat3;
  readonly order: EulerOrder;
  readonly compareOrder: EulerOrder;
}

const GHOST_OPACITY = 0.22;
const MAX_GHOSTS = 2;

export function createEulerScene(t: Translate<EulerKey>) {
  const viewport = createViewport(
    [
      { id: 'main', label: t('euler.view.mainLabel', { order: '' }) },
      { id: 'compare', label: t('euler.view.compareLabel', { order: '' }) },
    ],
    t,
  );
  const main = viewport.view('main');
  const compare = viewport.view('compare');

  const teapot = createTeapot({ size: 0.75 });
  const bodyAxes = createAxes({ length: 1.15, upper: true, radius: 0.012 });
  teapot.add(bodyAxes);
  const ghosts = Array.from({ length: MAX_GHOSTS }, () => createTeapot({ size: 0.75, opacity: GHOST_OPACITY, color: 0x8c96a8 }));
  main.scene.add(createAxes(), teapot, ...ghosts);

  const compareTeapot = createTeapot({ size: 0.75, color: 0x5b8cc9 });
  compare.scene.add(createAxes(), compareTeapot);

  const mainCaption = el('p', { className: 'view-caption' });
  const compareCaption = el('p', { className: 'view-caption' });
  main.element.append(mainCaption);
  compare.element.append(compareCaption);

  return {
    element: viewport.element,
    regions: { main: main.element, compare: compare.element },
    update(s: EulerSceneState) {
      setRotationMatrix(teapot, s.pose);
      bodyAxes.visible = s.bodyAxes;
      ghosts.forEach((ghost, i) => {
        const pose = s.ghosts[i];
        ghost.visible = pose !== undefined;
        if (pose) setRotationMatrix(ghost, pose);
      });
      setRotationMatrix(compareTeapot, s.compare);
      mainCaption.textContent = s.order;
      compareCaption.textContent = s.compareOrder;
      main.element.setAttribute('aria-label', t('euler.view.mainLabel', { order: s.order }));
      compare.element.setAttribute('aria-label', t('euler.view.compareLabel', { order: s.compareOrder }));
      viewport.requestRender();
    },
    dispose: () => viewport.dispose(),
  };
}
