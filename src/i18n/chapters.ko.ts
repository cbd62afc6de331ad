import type { chaptersEn } from './chapters.en';

export const chaptersKo: Record<keyof typeof chaptersEn, string> = {
  'chapter.euler.title': '오일러 변환',
  'chapter.euler.summary': '주축에 대한 세 번의 회전으로 어떤 방향이든 만들 수 있고, 회전 순서가 바뀌면 결과도 바뀝니다.',
  'chapter.slerp.title': '4차원 구면 위의 slerp',
  'chapter.slerp.summary': '구면 선형 보간: 대원을 이용한 증명, 입체 사영으로 본 단위 사원수의 3차원 구면, 그리고 최단 경로.',
  'chapter.matrix.title': '사원수와 행렬',
  'chapter.matrix.summary': '사원수의 회전 행렬을 성분별로 만들고, 거꾸로 행렬에서 사원수를 구합니다. 180° 근처에서는 견고한 방법이 필요합니다.',
  'chapter.gimbal.title': '짐벌 락',
  'chapter.gimbal.summary': '고리 세 개가 겹친 짐벌에서 가운데 고리를 90°로 돌리면 두 고리가 축을 공유해 회전 방향 하나를 잃습니다.',
};
