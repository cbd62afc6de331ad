import type { Texts } from '../../app/chapter';
import type { Keyframes2dKey } from './text.en';

const ko: Texts<Keyframes2dKey> = {
  'keyframes-2d.intro1':
    '손으로 그리는 만화 영화에서는 선임 작화가인 원화가가 키프레임(원화)을 그리고, 후임 작화가인 동화가가 그 사이의 프레임(동화)을 채워 넣습니다. 컴퓨터 애니메이션에서는 실행 중에 컴퓨터가 이 일을 합니다. 키프레임에 준 데이터, 여기서는 도형의 중심 p와 회전각 θ를 보간해서 중간 프레임을 하나하나 만듭니다.',
  'keyframes-2d.intro2':
    '키프레임의 중심을 드래그하면 키프레임이 움직이고, 막대 끝의 손잡이를 드래그하면 키프레임이 회전합니다. 그다음 t를 움직이거나 재생해 보십시오. 키프레임은 몇 개뿐이지만 중간 프레임은 많습니다. 타임라인의 눈금 하나하나가 컴퓨터가 만든 프레임입니다.',
  'keyframes-2d.view.plane': '평면',
  'keyframes-2d.plane.label':
    '평면: 중심과 회전각으로 정한 도형의 키프레임, 중심 사이의 직선 경로, 중간 프레임마다 찍은 점, 그리고 t에서의 도형',
  'keyframes-2d.timeline.label': 't = 0부터 1까지의 타임라인: 점은 키프레임, 눈금은 중간 프레임, 세로선은 현재 t',
  'keyframes-2d.time': '시간',
  'keyframes-2d.t': '트랙 전체에서의 t',
  'keyframes-2d.play': '재생',
  'keyframes-2d.pause': '일시 정지',
  'keyframes-2d.step': 't를 0.1씩 늘리기',
  'keyframes-2d.prevKey': '이전 키프레임으로 가기',
  'keyframes-2d.nextKey': '다음 키프레임으로 가기',
  'keyframes-2d.prevFrame': '이전 프레임으로 가기',
  'keyframes-2d.nextFrame': '다음 프레임으로 가기',
  'keyframes-2d.addKey': 't에 키프레임 추가하기',
  'keyframes-2d.removeKey': '키프레임 {key} 삭제하기',
  'keyframes-2d.full': '트랙에는 키프레임을 최대 {max}개까지 둘 수 있습니다.',
  'keyframes-2d.atKey': '이 t에는 이미 키프레임이 있습니다. 키프레임을 추가하려면 t를 두 키프레임 사이로 옮기십시오.',
  'keyframes-2d.fewest': '트랙에는 키프레임이 적어도 {min}개 있어야 합니다.',
  'keyframes-2d.where': '현재 구간 {from} → {to}, 구간의 매개변수 u = {u}',
  'keyframes-2d.onFrame': '중간 프레임 {frame}/{last}, {seconds}초 지점',
  'keyframes-2d.betweenFrames': '중간 프레임 {frame}번과 {next}번 사이, {seconds}초 지점',
  'keyframes-2d.keys': '키프레임',
  'keyframes-2d.choose': '편집할 키프레임',
  'keyframes-2d.keyTime': '트랙에서 키프레임 {key}의 시간',
  'keyframes-2d.firstTime': '첫 번째 키프레임은 t = 0에 고정됩니다.',
  'keyframes-2d.lastTime': '마지막 키프레임은 t = 1에 고정됩니다.',
  'keyframes-2d.key.x': '중심 x',
  'keyframes-2d.key.y': '중심 y',
  'keyframes-2d.key.angle': '회전각 θ',
  'keyframes-2d.dragHint':
    '평면에서 드래그해도 됩니다. 키프레임의 중심을 드래그하면 ±{extent} 범위 안에서 키프레임이 움직이고, 막대 끝의 손잡이를 드래그하면 키프레임이 회전합니다. 180° 너머로 계속 돌려도 각이 계속 커지므로 한 구간에서 한 바퀴보다 많이 돌 수도 있습니다. 타임라인에서는 안쪽 키프레임을 드래그해 시간을 옮길 수 있습니다.',
  'keyframes-2d.spacing.even': '키프레임이 시간상 고르게 놓여 있습니다: {times}.',
  'keyframes-2d.spacing.own': '키프레임마다 시간을 따로 정했습니다: {times}.',
  'keyframes-2d.even': '고르게 배치하기',
  'keyframes-2d.frames': '중간 프레임',
  'keyframes-2d.fps': '프레임 레이트 (초당 프레임 수)',
  'keyframes-2d.duration': '애니메이션 길이',
  'keyframes-2d.count':
    '초당 {fps}프레임으로 {duration}초 동안이면 프레임이 {frames}개이고, 이 프레임은 모두 키프레임 {keys}개만으로 보간해서 만든 것입니다.',
  'keyframes-2d.onion': '어니언 스킨: 중간 프레임마다 도형의 흐린 복사본 표시하기',
  'keyframes-2d.onionThin': '프레임이 많아서 흐린 복사본은 {stride}프레임마다 하나씩 그립니다.',
  'keyframes-2d.formula': 't에서의 중간 프레임',
  'keyframes-2d.formula.lead':
    '강의에서는 두 키프레임 사이를 p(t) = (1 − t)p₀ + t·p₁, θ(t) = (1 − t)θ₀ + t·θ₁ 식으로 씁니다. 키프레임이 더 많으면 구간마다 자기 매개변수가 있는데, 여기서는 이를 u라고 부릅니다. u는 구간의 첫 키프레임에서 0, 다음 키프레임에서 1이고, t는 트랙 전체에 걸쳐 움직입니다.',
  'keyframes-2d.formula.hint':
    '키프레임 위에서는 그 키프레임에서 시작하는 구간이 현재 구간입니다. 그래서 u = 0이고, 공식은 그 키프레임을 그대로 돌려줍니다.',
  'keyframes-2d.prose1':
    '사람이 정하는 것은 키프레임뿐입니다. 초당 2프레임으로 재생하면 도형이 프레임마다 툭툭 건너뛰고, 초당 30프레임으로 재생하면 같은 키프레임으로도 매끄럽게 움직입니다. 키프레임은 하나도 늘지 않고 중간 프레임만 열다섯 배가 됩니다.',
  'keyframes-2d.prose2':
    '중심은 구간마다 직선을 따라 일정한 속도로 움직이고, 도형은 일정한 각속도로 회전합니다. 키프레임에서는 중심의 이동 방향과 속도, 도형의 각속도가 한꺼번에 바뀔 수 있습니다. 경로는 키프레임에서 꺾이고, 다음 구간의 시간이 더 길거나 짧으면 속도도 갑자기 바뀝니다.',
  'keyframes-2d.prose3':
    '여기서 θ는 하나의 실수일 뿐이므로, 0°에서 450°까지는 4분의 1 바퀴가 아니라 한 바퀴 하고도 4분의 1 바퀴입니다. 3차원에서는 자세가 더 이상 수 하나가 아닙니다. 다음 단원에서는 오일러 각 세 개를, 그다음에는 사원수(쿼터니언)를 보간합니다.',
  'keyframes-2d.code.segment': '구간 {from} → {to}, 구간의 매개변수 u = {u} (트랙 전체의 t = {t}):',
  'keyframes-2d.code.plane': '3차원에서는 평면이 z = 0이고, θ는 z축에 대한 회전입니다.',
};

export default ko;
