/**
 * A mounted chapter's 3D scenes, each made by its factory in the palette of the mode in use (scene/palette.ts reads
 * presenter mode when an object is made), so that presenter mode makes them again in place: the new scene takes the
 * old one's place in the page and its regions, draws with the same WebGL context through the page's renderer host
 * (whose programs it finds compiled), and each view's camera stays where the student left it.
 */
import { camerasIn, type CameraPosition } from '../scene/cameraHub';
import type { ViewParts } from './chapter';
import type { ChapterViews } from './chapterViews';

export interface ChapterScenes {
  /** Makes a scene, registers its regions and keeps its factory; `place` puts its element in the page (this once). */
  add<V extends ViewParts>(make: () => V, place: (element: HTMLElement) => void): { readonly current: V };
  /**
   * Makes every scene again in its place; `drawn` draws them (the chapter's redraw), and then each view's camera is
   * put back where it was (a chapter that frames its picture places its cameras as it draws).
   */
  remake(drawn: () => void): void;
  /** Frees the scenes in use. */
  dispose(): void;
}

interface Kept {
  make: () => ViewParts;
  current: ViewParts;
}

/** `regions`: the chapter's views, which a scene's regions join (and a scene made again swaps them in). */
export function createChapterScenes(regions: Pick<ChapterViews, 'region' | 'swap'>): ChapterScenes {
  const scenes: Kept[] = [];
  return {
    add<V extends ViewParts>(make: () => V, place: (element: HTMLElement) => void) {
      const kept: Kept = { make, current: make() };
      place(kept.current.element);
      for (const [id, region] of Object.entries(kept.current.regions)) regions.region(id, region);
      scenes.push(kept);
      return kept as unknown as { readonly current: V };
    },
    remake(drawn) {
      const cameras = scenes.map((kept) => {
        const old = kept.current;
        const moved = movedCameras(old.element);
        // The place in the page, kept while the old scene gives its context back and leaves.
        const place = document.createComment('scene');
        old.element.before(place);
        old.dispose?.();
        old.element.remove();
        const next = kept.make();
        place.replaceWith(next.element);
        for (const [id, region] of Object.entries(next.regions)) {
          const was = old.regions[id];
          if (was) regions.swap(was, region);
          else regions.region(id, region);
        }
        kept.current = next;
        return [next.element, moved] as const;
      });
      drawn();
      for (const [element, moved] of cameras) placeCameras(element, moved);
    },
    dispose() {
      for (const kept of scenes.splice(0)) kept.current.dispose?.();
    },
  };
}

/** The cameras under `root` that the student moved from their view's start, by view. */
function movedCameras(root: HTMLElement): ReadonlyMap<string, CameraPosition> {
  const moved = new Map<string, CameraPosition>();
  for (const handle of camerasIn(root))
    for (const view of handle.views) if (!handle.isDefault(view)) moved.set(view, handle.position(view));
  return moved;
}

function placeCameras(root: HTMLElement, positions: ReadonlyMap<string, CameraPosition>): void {
  for (const handle of camerasIn(root))
    for (const view of handle.views) {
      const position = positions.get(view);
      if (position) handle.setPosition(view, position);
    }
}
