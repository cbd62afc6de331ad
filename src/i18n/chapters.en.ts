/** Chapter titles and one-line summaries for the table of contents. */
export const chaptersEn = {
  'chapter.euler.title': 'Euler transforms',
  'chapter.euler.summary': 'Three rotations about the principal axes make any orientation, and their order changes the result.',
} as const;
