import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Euler transforms', ko: '오일러 변환' },
  summary: {
    en: 'Three rotations about the principal axes make any orientation, and their order changes the result.',
    ko: '주축에 대한 세 번의 회전으로 어떤 자세든 만들 수 있고, 회전 순서가 바뀌면 결과도 바뀝니다.',
  },
  showcase: 'order=xyz&x=45&y=60&z=-45',
  kind: '3d',
  buttons: ['euler.lecture', 'euler.step.reset', 'euler.step.prev', 'euler.step.next', 'euler.step.play'],
} satisfies ChapterMeta;
