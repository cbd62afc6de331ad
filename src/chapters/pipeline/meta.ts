import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Quaternion summary: keys to frames', ko: '사원수 정리: 키프레임에서 중간 프레임까지' },
  summary: {
    en: 'The lecture’s recipe, working: key quaternions, slerp for every in-between frame, and a rotation matrix for each.',
    ko: '강의의 방법을 그대로 실행합니다. 키프레임 사원수를 slerp로 보간해 중간 프레임을 만들고, 프레임마다 회전 행렬로 바꿉니다.',
  },
  showcase: 't=0.4',
  kind: '3d',
  buttons: [
    'pipeline.play',
    'pipeline.pause',
    'pipeline.step',
    'pipeline.prevKey',
    'pipeline.nextKey',
    'pipeline.prevFrame',
    'pipeline.nextFrame',
    'pipeline.addKey',
    'pipeline.removeKey',
    'pipeline.even',
    'pipeline.preset.lecture',
    'pipeline.preset.flip',
  ],
} satisfies ChapterMeta;
