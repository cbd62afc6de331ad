import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Keyframe animation in 3D', ko: '3차원 키프레임 애니메이션' },
  summary: {
    en: 'Six graphs over time — position and three Euler angles — sampled seven times make seven teapots; a higher-order curve makes them flow.',
    ko: '위치와 오일러 각 세 개를 나타내는 여섯 그래프에서 표본을 일곱 번 뽑으면 주전자 일곱 개가 됩니다. 고차 곡선으로 보간하면 움직임이 매끄럽게 이어집니다.',
  },
  showcase: 't=0.4',
  kind: '3d',
  buttons: [
    'keyframes-3d.play',
    'keyframes-3d.pause',
    'keyframes-3d.step',
    'keyframes-3d.prevKey',
    'keyframes-3d.nextKey',
    'keyframes-3d.prevSample',
    'keyframes-3d.nextSample',
    'keyframes-3d.addKey',
    'keyframes-3d.removeKey',
    'keyframes-3d.even',
    'keyframes-3d.samples.less',
    'keyframes-3d.samples.more',
    'keyframes-3d.samples.lecture',
  ],
} satisfies ChapterMeta;
