import type { ChapterMeta } from '../../app/chapter';

export default {
  title: { en: 'Gimbal lock', ko: '짐벌 락' },
  summary: {
    en: 'Three nested rings: turn the middle one to 90° and two of them share an axis, so one direction of turning is lost.',
    ko: '고리 세 개가 겹친 짐벌에서 가운데 고리를 90°까지 돌리면 두 고리가 같은 축을 공유해 돌릴 수 있는 방향 하나(자유도 하나)를 잃습니다.',
  },
  showcase: 'order=XYZ&x=30&y=90&z=20',
  kind: '3d',
  buttons: ['gimbal.drive', 'gimbal.stop', 'gimbal.turn', 'gimbal.quat.slerp', 'gimbal.quat.back'],
} satisfies ChapterMeta;
