import type { Texts } from '../../app/chapter';
import type { Keyframes3dKey } from './text.en';

const ko: Texts<Keyframes3dKey> = {
  'keyframes-3d.intro1':
    '3차원에서는 키프레임 하나가 위치와 자세를 함께 가집니다. 여기서는 x, y, z와 오일러 각 세 개입니다. 이 여섯 개의 수가 각각 시간에 대한 그래프가 되고, 중간 프레임은 모두 자기 시각에서 여섯 그래프의 값을 읽어서 만듭니다.',
  'keyframes-3d.intro2':
    '강의에서는 그래프에서 표본을 일곱 개 뽑아 표본마다 주전자를 하나씩 그립니다. 키프레임을 추가·수정·삭제하고 고차 곡선으로도 전환해 보면서, 그래프와 주전자가 함께 달라지는 모습을 살펴보십시오.',
  'keyframes-3d.view.scene': '주전자 {samples}개',
  'keyframes-3d.view.graphs': '그래프',
  'keyframes-3d.scene.label':
    '트랙 전체에서 주전자가 지나는 경로, 점으로 표시한 키프레임, 표본 주전자들, 그리고 t에서의 주전자. 드래그하면 시점을 돌릴 수 있습니다',
  'keyframes-3d.scene.caption': '표본 {samples}개 · {interp} · {order}',
  'keyframes-3d.interp.linear': '선형',
  'keyframes-3d.interp.cubic': 'Catmull–Rom',
  'keyframes-3d.interp.linear.long':
    '키프레임 사이를 직선으로 잇습니다. 강의의 식 p(t) = (1 − t)p₀ + t·p₁ 그대로입니다',
  'keyframes-3d.interp.cubic.long':
    '고차 곡선: 모든 키프레임을 지나는 3차 곡선으로, 키프레임에서의 기울기를 이웃 키프레임으로부터 구합니다',
  'keyframes-3d.timeline.label': 't = 0부터 1까지의 타임라인: 점은 키프레임, 위쪽 표시는 표본 시각, 세로선은 현재 t',
  'keyframes-3d.time': '시간',
  'keyframes-3d.t': '트랙 전체에서의 t',
  'keyframes-3d.play': '재생',
  'keyframes-3d.pause': '일시 정지',
  'keyframes-3d.step': 't를 0.1씩 늘리기',
  'keyframes-3d.prevKey': '이전 키프레임으로 가기',
  'keyframes-3d.nextKey': '다음 키프레임으로 가기',
  'keyframes-3d.prevSample': '이전 표본으로 가기',
  'keyframes-3d.nextSample': '다음 표본으로 가기',
  'keyframes-3d.addKey': 't에 키프레임 추가하기',
  'keyframes-3d.removeKey': '키프레임 {key} 삭제하기',
  'keyframes-3d.full': '트랙에는 키프레임을 최대 {max}개까지 둘 수 있습니다.',
  'keyframes-3d.atKey': '이 t에는 이미 키프레임이 있습니다. 키프레임을 추가하려면 t를 두 키프레임 사이로 옮기십시오.',
  'keyframes-3d.fewest': '트랙에는 키프레임이 적어도 {min}개 있어야 합니다.',
  'keyframes-3d.where': '현재 구간 {from} → {to}, 구간의 매개변수 u = {u}',
  'keyframes-3d.onSample': '표본 {n}/{count}',
  'keyframes-3d.betweenSamples': '표본 {n}번과 {next}번 사이',
  'keyframes-3d.angles': 'x, y, z축 회전각 =',
  'keyframes-3d.sampling': '보간과 표본',
  'keyframes-3d.interp': '보간 방법',
  'keyframes-3d.samples': '표본 수 N',
  'keyframes-3d.samples.less': '표본 하나 줄이기',
  'keyframes-3d.samples.more': '표본 하나 늘리기',
  'keyframes-3d.samples.whole': '정수를 입력하십시오.',
  'keyframes-3d.samples.lecture': '강의처럼 일곱 개로 하기',
  'keyframes-3d.samples.hint':
    '양 끝을 포함해 t = i/(N − 1) (i = 0, 1, …, N − 1) 위치에 주전자 N개를 그립니다. 그래프에도 표본을 뽑은 곳을 표시합니다.',
  'keyframes-3d.keys': '키프레임',
  'keyframes-3d.choose': '편집할 키프레임',
  'keyframes-3d.keyTime': '트랙에서 키프레임 {key}의 시간',
  'keyframes-3d.firstTime': '첫 번째 키프레임은 t = 0에 고정됩니다.',
  'keyframes-3d.lastTime': '마지막 키프레임은 t = 1에 고정됩니다.',
  'keyframes-3d.key.x': '위치 x',
  'keyframes-3d.key.y': '위치 y',
  'keyframes-3d.key.z': '위치 z',
  'keyframes-3d.key.ax': 'x축 회전각',
  'keyframes-3d.key.ay': 'y축 회전각',
  'keyframes-3d.key.az': 'z축 회전각',
  'keyframes-3d.dragHint':
    '그래프에서 키프레임의 점을 위아래로 드래그하면 그 키프레임의 해당 값이 바뀝니다. 타임라인에서는 안쪽 키프레임을 드래그해 시간을 옮길 수 있습니다.',
  'keyframes-3d.spacing.even': '키프레임이 시간상 고르게 놓여 있습니다: {times}.',
  'keyframes-3d.spacing.own': '키프레임마다 시간을 따로 정했습니다: {times}.',
  'keyframes-3d.even': '고르게 배치하기',
  'keyframes-3d.order': '오일러 각의 회전 순서',
  'keyframes-3d.orderHint':
    '보간한 세 각을 이 순서로 결합해 주전자를 돌립니다. 소문자는 고정축(월드 축) 기준(외재적 회전), 대문자는 주전자의 지역 축 기준(내재적 회전)입니다.',
  'keyframes-3d.graphs': '여섯 개의 그래프',
  'keyframes-3d.graph.x': 'x',
  'keyframes-3d.graph.y': 'y',
  'keyframes-3d.graph.z': 'z',
  'keyframes-3d.graph.ax': 'x축 회전각 (°)',
  'keyframes-3d.graph.ay': 'y축 회전각 (°)',
  'keyframes-3d.graph.az': 'z축 회전각 (°)',
  'keyframes-3d.graphs.hint':
    '점은 키프레임, 네모는 표본입니다. 네모가 세로로 한 줄 놓인 곳마다 주전자가 하나입니다. 점을 위아래로 드래그하면 그 키프레임이 바뀝니다.',
  'keyframes-3d.formula': 't에서의 자세',
  'keyframes-3d.formula.linear':
    '선형: 강의의 p(t) = (1 − t)p₀ + t·p₁에서 t를 구간의 매개변수 u로 읽습니다. 위치에 쓰고, 세 각에도 하나씩 따로 씁니다.',
  'keyframes-3d.formula.cubic':
    'Catmull–Rom: 모든 키프레임을 지나는 3차 곡선입니다. 키프레임 i에서의 기울기는 이웃 키프레임으로부터 m_i = (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}) 식으로 구하고(양 끝에서는 한쪽 차분), u의 3차식인 에르미트 가중치 h₀₀, h₁₀, h₀₁, h₁₁ 네 개로 키프레임 값과 기울기를 결합합니다. 기울기에는 구간의 길이 h = t_{i+1} − t_i를 곱합니다.',
  'keyframes-3d.formula.euler':
    '강의의 이 슬라이드처럼 세 각을 각각 독립된 수로 보간합니다. 다음 단원에서 이 방법이 어디서 잘못되는지 살펴봅니다.',
  'keyframes-3d.formula.rotation': 't에서의 세 각을 회전 순서대로 결합해 주전자를 돌립니다:',
  'keyframes-3d.prose1':
    '주전자들은 그래프를 일곱 시점에서 읽은 것일 뿐입니다. 키프레임마다 수 여섯 개를 정하고, 중간의 주전자는 모두 여섯 곡선에서 읽은 수 여섯 개입니다.',
  'keyframes-3d.prose2':
    '선형 보간에서는 그래프마다 직선 조각이 이어져 있어서, 경로가 키프레임에서 꺾이고 움직임의 속도도 키프레임에서 갑자기 바뀝니다. Catmull–Rom은 키프레임을 그대로 두고 곡선을 부드럽게 휘어 지나가게 하므로, 움직임이 키프레임을 지나서도 매끄럽게 이어집니다.',
  'keyframes-3d.prose3':
    '고차 곡선은 키프레임의 값을 지나쳐 넘어갈(오버슈트) 수 있습니다. 키프레임 사이에서 그래프가 양쪽 이웃 키프레임보다 더 높거나 낮게 휘어 나갈 수 있습니다. 한 키프레임이 다음 키프레임보다 훨씬 높거나 낮을 때 살펴보십시오.',
  'keyframes-3d.code.linear': '구간 {from} → {to}, u = {u}: 채널마다 따로 직선으로 보간합니다.',
  'keyframes-3d.code.cubic':
    '구간 {from} → {to}, u = {u}: 에르미트 형식의 Catmull–Rom 곡선입니다. 구간의 길이(t 기준)는 h = {h}입니다.',
  'keyframes-3d.code.channels':
    '키프레임 값과 t 단위당 기울기: x, y, z, 그리고 x축, y축, z축에 대한 각(도)의 순서입니다.',
};

export default ko;
