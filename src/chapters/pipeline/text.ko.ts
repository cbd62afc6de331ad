import type { Texts } from '../../app/chapter';
import type { PipelineKey } from './text.en';

const ko: Texts<PipelineKey> = {
  'pipeline.intro1':
    '강의는 이 내용을 한 가지 방법으로 정리합니다. 키프레임마다 자세를 사원수(쿼터니언)로 주고, 중간 프레임은 사원수를 구면 선형 보간(slerp)해서 구하고, 보간한 사원수를 하나하나 회전 행렬로 바꿉니다. 여기서는 그 방법을 그대로 실행합니다. 키프레임을 정하면 주전자가 움직입니다.',
  'pipeline.intro2':
    '키프레임은 오일러 각, 회전축과 회전각, 네 성분으로 정하거나, 주전자를 둘러싼 고리를 드래그해서 정할 수 있습니다. 세 단계가 모든 t에서 값을 보여 줍니다.',
  'pipeline.view.teapot': '주전자',
  'pipeline.view.steps': '세 단계',
  'pipeline.teapot.label':
    't에서 보간한 사원수의 회전 행렬로 돌린 주전자와 그 지역 축. 드래그하면 시점을 돌릴 수 있습니다',
  'pipeline.key.label': '선택한 키프레임의 주전자와 회전 기즈모. 고리를 드래그하면 키프레임이 회전합니다',
  'pipeline.key.caption': '키프레임 {key}: 고리를 드래그하십시오',
  'pipeline.timeline.label': 't = 0부터 1까지의 타임라인: 점은 키프레임 자세, 눈금은 중간 프레임, 세로선은 현재 t',
  'pipeline.time': '시간',
  'pipeline.t': '트랙 전체에서의 t',
  'pipeline.play': '재생',
  'pipeline.pause': '일시 정지',
  'pipeline.step': 't를 0.1씩 늘리기',
  'pipeline.prevKey': '이전 키프레임으로 가기',
  'pipeline.nextKey': '다음 키프레임으로 가기',
  'pipeline.prevFrame': '이전 프레임으로 가기',
  'pipeline.nextFrame': '다음 프레임으로 가기',
  'pipeline.addKey': 't에 키프레임 추가하기',
  'pipeline.removeKey': '키프레임 {key} 삭제하기',
  'pipeline.full': '트랙에는 키프레임을 최대 {max}개까지 둘 수 있습니다.',
  'pipeline.atKey': '이 t에는 이미 키프레임이 있습니다. 키프레임을 추가하려면 t를 두 키프레임 사이로 옮기십시오.',
  'pipeline.fewest': '트랙에는 키프레임이 적어도 {min}개 있어야 합니다.',
  'pipeline.where': '현재 구간 {from} → {to}, 구간의 매개변수 u = {u}',
  'pipeline.presets': '시작 예제:',
  'pipeline.preset.lecture': '키프레임 네 개로 시작하기',
  'pipeline.preset.flip': '부호가 반대인 키프레임으로 시작하기',
  'pipeline.interp': '보간 방법',
  'pipeline.interp.slerp':
    '강의의 slerp: 구간마다 두 키프레임 사이의 4차원 단위 구(S³) 위 짧은 호를 따라 일정한 각속도로 회전합니다.',
  'pipeline.interp.squad':
    'squad(Shoemake): 모든 키프레임을 지나는 하나의 매끄러운 곡선입니다. 키프레임에서 회전 방향이 갑자기 바뀌지 않는 대신, 구간 안에서 속도가 달라집니다.',
  'pipeline.keys': '키프레임 자세',
  'pipeline.choose': '편집할 키프레임',
  'pipeline.keyTime': '트랙에서 키프레임 {key}의 시간',
  'pipeline.firstTime': '첫 번째 키프레임은 t = 0에 고정됩니다.',
  'pipeline.lastTime': '마지막 키프레임은 t = 1에 고정됩니다.',
  'pipeline.gizmoHint':
    '화면에서 키프레임의 주전자를 둘러싼 고리를 드래그해도 됩니다. 빨강, 초록, 파랑 고리는 고정축(월드 축)인 x, y, z축을 중심으로 주전자를 돌리고, 바깥 고리는 보는 방향을 중심으로 돌립니다. 키프레임은 모두 단위 사원수로 저장합니다.',
  'pipeline.spacing.even': '키프레임이 시간상 고르게 놓여 있습니다: {times}.',
  'pipeline.spacing.own': '키프레임마다 시간을 따로 정했습니다: {times}.',
  'pipeline.even': '고르게 배치하기',
  'pipeline.compare': '행렬을 직접 보간하지 않는 이유',
  'pipeline.compare.toggle':
    '현재 구간의 키프레임 행렬을 성분별로 보간한 (1 − u)Mᵢ + u·Mᵢ₊₁ 행렬과, 그 행렬로 변환한 회색 주전자 표시하기',
  'pipeline.compare.shrinks':
    '이 행렬의 행렬식은 {det}이므로 1보다 작습니다. 보간한 행렬은 회전 행렬이 아니어서 회색 주전자가 줄어들고 찌그러집니다. slerp한 사원수의 행렬은 행렬식이 {right}입니다.',
  'pipeline.compare.same':
    '여기서는 행렬식이 {det}입니다. t가 키프레임 위에 있으면 보간한 행렬은 그 키프레임의 회전 행렬 그대로이고, 두 키프레임이 거의 같으면 소수점 4자리로는 회전 행렬과 구별되지 않을 만큼 가깝습니다. t를 구간 안쪽으로 옮기면 행렬식이 줄어드는 것을 볼 수 있습니다.',
  'pipeline.playback': '재생은 전체 트랙(t = 0에서 1까지)을 {seconds}초 동안, 초당 {rate}프레임으로 보여 줍니다.',
  'pipeline.speed.constant':
    '이 구간의 각속도는 모든 표본에서 초당 {speed}이며 일정합니다. slerp가 약속하는 대로입니다.',
  'pipeline.speed.varies':
    '이 구간의 각속도는 초당 {lo}부터 {hi}까지 달라집니다. squad는 일정한 속도 대신 키프레임을 매끄럽게 지나는 회전을 택합니다.',
  'pipeline.steps': '단계별로 본 방법',
  'pipeline.step1': '1. 키프레임의 사원수',
  'pipeline.step2': '2. t에서의 보간',
  'pipeline.step3': '3. 회전 행렬로 변환 (식 11.26)',
  'pipeline.table.key': '키프레임',
  'pipeline.table.time': 't',
  'pipeline.table.q': '사원수 (x, y, z, w)',
  'pipeline.table.dot': 'qᵢ₋₁·qᵢ',
  'pipeline.flip':
    '{before}·{key} = {dot} < 0이므로 키프레임 {key} 대신 같은 자세인 −{key} 쪽을 씁니다. 그래서 두 키프레임 사이는 짧은 경로를 따라갑니다. slerp에서 −q를 쓰는 것과 같습니다.',
  'pipeline.noFlip': '모든 키프레임에서 이전 키프레임과의 내적이 양수이므로, 부호를 바꿀 키프레임이 없습니다.',
  'pipeline.determinant': '행렬식은 {det}입니다. 중간 프레임의 행렬은 모두 회전 행렬입니다.',
  'pipeline.prose1':
    '애니메이션의 프레임마다 같은 세 단계를 거칩니다. t가 있는 구간과 그 구간의 u를 찾고, 구간의 두 키프레임 사원수를 slerp하고, 그 결과를 렌더러가 주전자에 적용할 행렬로 바꿉니다.',
  'pipeline.prose2':
    'q와 −q는 같은 자세입니다. 보간하기 전에 키프레임마다 4차원 단위 구에서 이전 키프레임과 같은 쪽에 오도록 맞춥니다. 그렇지 않으면 slerp가 긴 경로를 택해, 두 키프레임 사이에서 주전자가 반대 방향으로 멀리 돌아갑니다.',
  'pipeline.prose3':
    '행렬 자체를 보간하는 것이 더 간단해 보이지만, 두 회전 행렬을 성분별로 보간한 행렬은 회전 행렬이 아닙니다. 120° 떨어진 두 자세의 한가운데에서 행렬식은 0.25밖에 되지 않습니다. 사원수를 보간한 다음 변환하면 모든 프레임이 진짜 회전으로 남습니다.',
  'pipeline.code.slerpFormula':
    '강의의 구면 선형 보간(slerp) 식입니다. 사원수를 주어진 부호 그대로 따릅니다(엔진의 slerp는 부호를 뒤집습니다):',
  'pipeline.code.segment': '2단계: 구간 {from} → {to}, u = {u}. 각 키프레임은 앞 키프레임과 같은 반구에 놓습니다.',
  'pipeline.code.negated':
    '키프레임 {key}의 부호를 뒤집었습니다. 같은 회전이며, 앞 키프레임에서 짧은 경로로 이어집니다.',
  'pipeline.code.squad':
    'Shoemake의 안쪽 제어점 s₀, s₁ 값을 쓴 squad: q₁ = slerp(a, b, u), q₂ = slerp(s₀, s₁, u), q = slerp(q₁, q₂, 2u(1 − u)).',
  'pipeline.code.matrix': '3단계: q(t)의 회전 행렬.',
};

export default ko;
