import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: '2D rotation by complex numbers', ko: '복소수를 이용한 2차원 회전' },
  summary: {
    en: 'A point x + yi times cos θ + sin θ i is the point turned by θ: the product beside the rotation matrix, and the similar triangles that show why.',
    ko: '점 x + yi에 cos θ + sin θ i를 곱하면 θ만큼 회전한 점이 됩니다. 복소수 곱과 회전 행렬을 나란히 계산하고, 닮은 삼각형으로 그 이유를 봅니다.',
  },
  showcase: '',
  kind: '2d',
  buttons: ['complex.construct.play', 'complex.construct.stop', 'complex.construct.step'],
} satisfies ChapterMeta;
