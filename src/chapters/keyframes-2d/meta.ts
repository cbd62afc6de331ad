import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Keyframe animation in 2D', ko: '2차원 키프레임 애니메이션' },
  summary: {
    en: 'A few keys, many in-between frames: the centre p and the angle θ interpolated, p(t) = (1 − t)p₀ + t·p₁.',
    ko: '키프레임 몇 개로 중간 프레임을 많이 만듭니다. 중심 p와 각 θ를 p(t) = (1 − t)p₀ + t·p₁처럼 보간합니다.',
  },
  showcase: 't=0.35&fps=10&onion=1',
  kind: '2d',
  buttons: [
    'keyframes-2d.play',
    'keyframes-2d.pause',
    'keyframes-2d.step',
    'keyframes-2d.prevKey',
    'keyframes-2d.nextKey',
    'keyframes-2d.prevFrame',
    'keyframes-2d.nextFrame',
    'keyframes-2d.addKey',
    'keyframes-2d.removeKey',
    'keyframes-2d.even',
  ],
} satisfies ChapterMeta;
