/** Chapter titles and one-line summaries for the table of contents. */
export const chaptersEn = {
  'chapter.euler.title': 'Euler transforms',
  'chapter.euler.summary': 'Three rotations about the principal axes make any orientation, and their order changes the result.',
  'chapter.slerp.title': 'slerp on the 4D sphere',
  'chapter.slerp.summary': 'Spherical linear interpolation: the great-circle proof, the unit quaternions as a 3-sphere in stereographic view, and the shortest path.',
  'chapter.matrix.title': 'Quaternion and matrix',
  'chapter.matrix.summary': 'The rotation matrix of a quaternion entry by entry, and the way back — which breaks near 180° unless done robustly.',
  'chapter.gimbal.title': 'Gimbal lock',
  'chapter.gimbal.summary': 'Three nested rings: turn the middle one to 90° and two of them share an axis, so one direction of turning is lost.',
} as const;
