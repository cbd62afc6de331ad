import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: '3D rotation through quaternions', ko: '사원수로 나타내는 3차원 회전' },
  summary: {
    en: 'Turn a vector by q p q*, compose two rotations into one product rq, and see why q and −q, or (u, θ) and (−u, −θ), are the same rotation.',
    ko: 'q p q*로 벡터를 돌리고, 두 회전을 곱 rq 하나로 합성하며, q와 −q, (u, θ)와 (−u, −θ)가 왜 같은 회전인지 봅니다.',
  },
  showcase: 'raxis=0,0,1&rangle=90',
  kind: '3d',
  buttons: [
    'rotation.turn.sweep',
    'rotation.turn.twice',
    'rotation.turn.stop',
    'rotation.try.example',
    'rotation.try.flip',
    'rotation.try.away',
    'rotation.compose.add',
  ],
} satisfies ChapterMeta;
