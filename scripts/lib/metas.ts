/**
 * Every registered chapter's meta.ts, in lecture order, for the tools that run in Node (the browser tests, the
 * benchmark, the screenshots, the engine smoke): what a chapter is — 2D or 3D, its title, its showcase — is read
 * from its folder, never restated.
 */
import type { ChapterMeta } from '../../src/app/chapter';
import { CHAPTER_IDS } from '../../src/app/registry';

export interface ChapterInfo {
  readonly id: string;
  readonly meta: ChapterMeta;
}

export const CHAPTER_METAS: readonly ChapterInfo[] = await Promise.all(
  CHAPTER_IDS.map(async (id) => ({
    id,
    meta: ((await import(`../../src/chapters/${id}/meta.ts`)) as { default: ChapterMeta }).default,
  })),
);

/** The chapters that draw with WebGL. */
export const CHAPTERS_3D: readonly string[] = CHAPTER_METAS.filter((c) => c.meta.kind === '3d').map((c) => c.id);

/** Whether `id` draws with WebGL (false for an id that is not registered). */
export const is3d = (id: string): boolean => CHAPTERS_3D.includes(id);
