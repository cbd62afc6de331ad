import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'A problem of Euler angles', ko: '오일러 각의 문제' },
  summary: {
    en: 'Lerping Euler angles takes detours, turns the long way round and changes speed; slerp does not; blended matrices squash the teapot.',
    ko: '오일러 각을 선형 보간하면 엉뚱한 곳으로 돌아가고, 긴 경로로 돌고, 속도가 바뀝니다. slerp는 그렇지 않고, 행렬을 성분별로 보간하면 주전자가 찌그러집니다.',
  },
  showcase: 't=0.3',
  kind: '3d',
  buttons: [
    'euler-interpolation.play',
    'euler-interpolation.pause',
    'euler-interpolation.step',
    'euler-interpolation.preset.detour',
    'euler-interpolation.preset.wrap',
    'euler-interpolation.preset.gimbal',
    'euler-interpolation.preset.half',
  ],
} satisfies ChapterMeta;
