/**
 * The chapters that exist, in lecture order. Each is loaded by a dynamic
 * import, so the first page carries only the shell and the chapter in view.
 * Thumbnails are static PNGs (made by `npm run screenshots`), so the table of
 * contents loads no three.js.
 */
import { addTexts, type I18nKey } from '../i18n';
import type { Chapter } from './chapter';
import type { ParamSpec } from './params';

export interface ChapterEntry {
  readonly id: string;
  readonly title: I18nKey;
  readonly summary: I18nKey;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- each chapter has its own state type
  readonly load: () => Promise<Chapter<readonly ParamSpec[]> | Chapter<any>>;
}

type Texts = Readonly<Record<string, string>>;

/** Loads a chapter together with its text in both languages, and adds the text before the chapter mounts. */
function withTexts<C>(chapter: () => Promise<{ default: C }>, english: () => Promise<Texts>, korean: () => Promise<Texts>): () => Promise<C> {
  return async () => {
    const [module, en, ko] = await Promise.all([chapter(), english(), korean()]);
    addTexts(en, ko);
    return module.default;
  };
}

export const CHAPTERS: readonly ChapterEntry[] = [
  { id: 'euler', title: 'chapter.euler.title', summary: 'chapter.euler.summary', load: withTexts(() => import('../chapters/euler'), () => import('../i18n/euler.en').then((t) => t.eulerEn), () => import('../i18n/euler.ko').then((t) => t.eulerKo)) },
  { id: 'slerp', title: 'chapter.slerp.title', summary: 'chapter.slerp.summary', load: withTexts(() => import('../chapters/slerp'), () => import('../i18n/slerp.en').then((t) => t.slerpEn), () => import('../i18n/slerp.ko').then((t) => t.slerpKo)) },
  { id: 'matrix', title: 'chapter.matrix.title', summary: 'chapter.matrix.summary', load: withTexts(() => import('../chapters/matrix'), () => import('../i18n/matrix.en').then((t) => t.matrixEn), () => import('../i18n/matrix.ko').then((t) => t.matrixKo)) },
  { id: 'gimbal', title: 'chapter.gimbal.title', summary: 'chapter.gimbal.summary', load: withTexts(() => import('../chapters/gimbal'), () => import('../i18n/gimbal.en').then((t) => t.gimbalEn), () => import('../i18n/gimbal.ko').then((t) => t.gimbalKo)) },
];

/** Relative path (the site may be served from a sub-path) of a chapter's thumbnail. */
export const thumbnailPath = (id: string): string => `thumbs/${id}.png`;

export function findChapter(id: string): ChapterEntry | undefined {
  return CHAPTERS.find((entry) => entry.id === id);
}
