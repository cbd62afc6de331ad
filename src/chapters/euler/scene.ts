/**
 * The Euler chapter's two 3D views, drawn by one renderer: the teapot in the
 * chosen order (with faint copies at the poses on the way), and a second
 * teapot with the same angles in the comparison order. Each carries its own
 * axes out past its body, optionally with its matrix column at each tip
 * ("the columns are where the axes go"), and the two views orbit together
 * unless the student unlinks them.
 */
import type { Translate } from '../../i18n';
import type { EulerKey } from './text.en';
import type { EulerOrder } from '../../math/euler';
import type { Mat3 } from '../../math/matrix';
import { createBodyAxes } from '../../scene/bodyAxes';
import { anchorLabelsOutward } from '../../scene/labels';
import { createAxes, createTeapot, setRotationMatrix } from '../../scene/objects';
import { scenePalette } from '../../scene/palette';
import { linkOrbits } from '../../scene/orbitLink';
import { createViewport } from '../../scene/viewport';
import { el } from '../../ui/dom';

export interface EulerSceneState {
  readonly pose: Mat3;
  readonly ghosts: readonly Mat3[];
  readonly compare: Mat3;
  readonly order: EulerOrder;
  readonly compareOrder: EulerOrder;
  /** Each teapot's matrix column at the tip of its axis. */
  readonly columns: boolean;
  /** The two views orbit together. */
  readonly linked: boolean;
}

const MAX_GHOSTS = 2;
/** The teapot reaches 1.31 from its centre (its spout); its own axes end well past it, and past the world's (1.4). */
const TEAPOT_SIZE = 0.6;
const BODY_AXES_LENGTH = 1.8;
/** Narrower than this, a view widens its field: the axes and their letters stay in it. */
const MIN_ASPECT = 0.85;

export function createEulerScene(t: Translate<EulerKey>, linked: boolean) {
  const palette = scenePalette();
  const viewport = createViewport(
    [
      { id: 'main', label: t('euler.view.mainLabel', { order: '' }), minAspect: MIN_ASPECT },
      { id: 'compare', label: t('euler.view.compareLabel', { order: '' }), minAspect: MIN_ASPECT },
    ],
    t,
  );
  const main = viewport.view('main');
  const compare = viewport.view('compare');
  const link = linkOrbits(viewport, ['main', 'compare'], linked);

  const worldAxes = () => {
    const axes = createAxes();
    anchorLabelsOutward(axes);
    return axes;
  };
  const teapot = createTeapot({ size: TEAPOT_SIZE });
  const bodyAxes = createBodyAxes({ length: BODY_AXES_LENGTH });
  teapot.add(bodyAxes.group);
  const ghosts = Array.from({ length: MAX_GHOSTS }, () =>
    createTeapot({ size: TEAPOT_SIZE, ...palette.ghost.neutral }),
  );
  main.scene.add(worldAxes(), teapot, ...ghosts);

  const compareTeapot = createTeapot({ size: TEAPOT_SIZE, color: palette.body.compare });
  const compareAxes = createBodyAxes({ length: BODY_AXES_LENGTH });
  compareTeapot.add(compareAxes.group);
  compare.scene.add(worldAxes(), compareTeapot);

  const mainCaption = el('p', { className: 'view-caption' });
  const compareCaption = el('p', { className: 'view-caption' });
  main.element.append(mainCaption);
  compare.element.append(compareCaption);

  return {
    element: viewport.element,
    regions: { main: main.element, compare: compare.element },
    update(s: EulerSceneState) {
      setRotationMatrix(teapot, s.pose);
      bodyAxes.showColumns(s.columns ? s.pose : null);
      compareAxes.showColumns(s.columns ? s.compare : null);
      link.setLinked(s.linked);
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
    dispose() {
      link.dispose();
      viewport.dispose();
    },
  };
}
