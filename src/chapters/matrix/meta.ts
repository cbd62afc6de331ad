import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Quaternion and matrix', ko: '사원수와 행렬' },
  summary: {
    en: 'The rotation matrix of a quaternion entry by entry, and the way back — which breaks near 180° unless done robustly.',
    ko: '사원수의 회전 행렬을 성분별로 만들고, 행렬→사원수 변환도 단계별로 따라갑니다. 180° 근처에서는 강건한 방법이 필요합니다.',
  },
  showcase: '',
  kind: '3d',
  buttons: [
    'matrix.example.lecture',
    'matrix.example.near',
    'matrix.example.half',
    'matrix.typed.apply',
    'matrix.typed.reset',
  ],
} satisfies ChapterMeta;
