import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Quaternion algebra', ko: '사원수의 대수' },
  summary: {
    en: 'How i, j and k multiply, read off one cycle of arrows; the product pq term by term, beside qp; conjugate and magnitude.',
    ko: 'i, j, k의 곱셈을 화살표 순환 하나로 읽고, 곱 pq를 항별로 qp와 나란히 봅니다. 켤레와 크기도 다룹니다.',
  },
  showcase: 'a=j&b=i',
  kind: '2d',
  buttons: ['algebra.table.use', 'algebra.swap', 'algebra.normalize'],
} satisfies ChapterMeta;
