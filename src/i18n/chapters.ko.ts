import type { chaptersEn } from './chapters.en';

export const chaptersKo: Record<keyof typeof chaptersEn, string> = {
  'chapter.euler.title': '오일러 변환',
  'chapter.euler.summary': '주축에 대한 세 번의 회전으로 어떤 방향이든 만들 수 있고, 회전 순서가 바뀌면 결과도 바뀝니다.',
};
