import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Keyframe animation in 3D', ko: '3차원 키프레임 애니메이션' },
  summary: {
    en: 'Six graphs over time — position and three Euler angles — sampled seven times make seven teapots; a higher-order curve makes them flow.',
    ko: '위치와 오일러 각 세 개, 여섯 그래프를 일곱 번 샘플링하면 주전자 일곱 개가 됩니다. 고차 보간을 쓰면 움직임이 매끄러워집니다.',
  },
  showcase: 't=0.4',
} satisfies ChapterMeta;
