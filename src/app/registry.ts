/**
 * The chapters that exist, in lecture order. A chapter is its folder
 * `src/chapters/<id>/` (index.ts, meta.ts, texts, model, views, CSS) plus its
 * id in this list; catalog.ts finds the rest. Kept free of Vite and the DOM so
 * that the tests (Vitest and Playwright) can read it too.
 */
export const CHAPTER_IDS = [
  'euler',
  'keyframes-2d',
  'keyframes-3d',
  'euler-interpolation',
  'algebra',
  'complex',
  'rotation',
  'slerp',
  'matrix',
  'gimbal',
  'pipeline',
] as const;

export type ChapterId = (typeof CHAPTER_IDS)[number];

/** Relative path (the site may be served from a sub-path) of a chapter's thumbnail, made by `npm run screenshots`. */
export const thumbnailPath = (id: string): string => `thumbs/${id}.png`;
