/**
 * The chapters that exist, in lecture order. Each is loaded by a dynamic
 * import, so the first page carries only the shell and the chapter in view.
 * Thumbnails are static PNGs (made by `npm run screenshots`), so the table of
 * contents loads no three.js.
 */
import type { I18nKey } from '../i18n';
import type { Chapter } from './chapter';
import type { ParamSpec } from './params';

export interface ChapterEntry {
  readonly id: string;
  readonly title: I18nKey;
  readonly summary: I18nKey;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- each chapter has its own state type
  readonly load: () => Promise<Chapter<readonly ParamSpec[]> | Chapter<any>>;
}

export const CHAPTERS: readonly ChapterEntry[] = [
  { id: 'euler', title: 'chapter.euler.title', summary: 'chapter.euler.summary', load: () => import('../chapters/euler').then((m) => m.default) },
  { id: 'slerp', title: 'chapter.slerp.title', summary: 'chapter.slerp.summary', load: () => import('../chapters/slerp').then((m) => m.default) },
  { id: 'matrix', title: 'chapter.matrix.title', summary: 'chapter.matrix.summary', load: () => import('../chapters/matrix').then((m) => m.default) },
  { id: 'gimbal', title: 'chapter.gimbal.title', summary: 'chapter.gimbal.summary', load: () => import('../chapters/gimbal').then((m) => m.default) },
];

/** Relative path (the site may be served from a sub-path) of a chapter's thumbnail. */
export const thumbnailPath = (id: string): string => `thumbs/${id}.png`;

export function findChapter(id: string): ChapterEntry | undefined {
  return CHAPTERS.find((entry) => entry.id === id);
}
