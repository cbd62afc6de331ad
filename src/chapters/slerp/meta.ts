import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'slerp on the 4D sphere', ko: '4차원 단위 구 위의 slerp' },
  summary: {
    en: 'Spherical linear interpolation: the great-circle proof, the unit quaternions as a 3-sphere in stereographic view, and the shortest path.',
    ko: '구면 선형 보간: 대원을 이용한 증명, 입체 사영으로 본 4차원 단위 구(S³) 위의 단위 사원수, 그리고 최단 경로.',
  },
  showcase: '',
  kind: '3d',
  buttons: [
    'slerp.play',
    'slerp.pause',
    'slerp.step',
    'slerp.frame.arc',
    'slerp.frame.all',
    'slerp.warm.next',
    'slerp.warm.again',
    'slerp.warm.usePole',
    'slerp.preset.default',
    'slerp.preset.half',
    'slerp.preset.far',
    'slerp.preset.near',
    'slerp.preset.wide',
  ],
} satisfies ChapterMeta;
