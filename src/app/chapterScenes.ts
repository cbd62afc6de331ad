/**
 * A mounted chapter's 3D scenes, each made by its factory in the palette of the mode in use (scene/palette.ts reads
 * presenter mode when an object is made), so that presenter mode makes them again in place: the new scene takes the
 * old one's place in the page and its regions, and draws with the same WebGL context through the page's renderer
 * host (whose programs it finds compiled). The runtime redraws it and puts the cameras back (chapterCameras.ts).
 */
import type { ViewParts } from './chapter';
import type { ChapterViews } from './chapterViews';

export interface ChapterScenes {
  /** Makes a scene, registers its regions and keeps its factory; `place` puts its element in the page (this once). */
  add<V extends ViewParts>(make: () => V, place: (element: HTMLElement) => void): { readonly current: V };
  /** Makes every scene again in its place (not drawn yet). */
  remake(): void;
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
    remake() {
      for (const kept of scenes) {
        const old = kept.current;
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
      }
    },
    dispose() {
      for (const kept of scenes.splice(0)) kept.current.dispose?.();
    },
  };
}
