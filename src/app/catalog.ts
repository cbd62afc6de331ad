/**
 * Each registered chapter with its table-of-contents entry (meta.ts, loaded
 * with the shell: a few lines each) and its loader (index.ts and everything it
 * imports, one chunk per chapter, loaded when the chapter is opened).
 */
import type { Chapter, ChapterMeta } from './chapter';
import { CHAPTER_IDS } from './registry';

export interface ChapterEntry {
  readonly id: string;
  readonly meta: ChapterMeta;
  readonly load: () => Promise<Chapter>;
}

const metas = import.meta.glob<ChapterMeta>('../chapters/*/meta.ts', { eager: true, import: 'default' });
const modules = import.meta.glob<Chapter>('../chapters/*/index.ts', { import: 'default' });

export const CHAPTERS: readonly ChapterEntry[] = CHAPTER_IDS.flatMap((id) => {
  const meta = metas[`../chapters/${id}/meta.ts`];
  const load = modules[`../chapters/${id}/index.ts`];
  // A unit test proves every id has both; a missing one is left out rather than breaking the shell.
  return meta && load ? [{ id, meta, load }] : [];
});

export function findChapter(id: string): ChapterEntry | undefined {
  return CHAPTERS.find((entry) => entry.id === id);
}
