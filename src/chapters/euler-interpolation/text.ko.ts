import type { Texts } from '../../app/chapter';
import type { EulerInterpolationKey } from './text.en';

const ko: Texts<EulerInterpolationKey> = {
  'euler-interpolation.intro1':
    '키프레임 애니메이션은 키프레임 자세 사이의 중간 프레임을 채웁니다. 오일러 각을 하나씩 따로 보간하는 것이 가장 당연한 방법처럼 보이지만, 잘못되는 경우가 많습니다. 두 키프레임이 가까이 있어도 주전자가 긴 경로로 돌아가거나, 엉뚱한 곳으로 빠졌다가 돌아오거나, 빨라졌다 느려졌다 합니다.',
  'euler-interpolation.intro2':
    '같은 두 키프레임 p와 q를 세 가지 방법으로 나란히 보간합니다. 오일러 각의 선형 보간(lerp), 사원수(쿼터니언)의 구면 선형 보간(slerp), 회전 행렬의 성분별 선형 보간입니다. 주전자 주둥이 끝이 지나는 경로를 따라가 보고 각속도 그래프를 읽어 보십시오. 각속도가 일정한 방법은 slerp뿐입니다.',
  'euler-interpolation.view.teapots': '주전자',
  'euler-interpolation.view.plots': '그래프',
  'euler-interpolation.view.eulerLabel': '선형 보간한 오일러 각으로 회전한 주전자와, t에 따라 주둥이 끝이 지나는 경로',
  'euler-interpolation.view.slerpLabel': '키프레임 사원수의 slerp로 회전한 주전자와, t에 따라 주둥이 끝이 지나는 경로',
  'euler-interpolation.view.matrixLabel':
    '키프레임 행렬을 성분별로 보간한 행렬로 변환되어 키프레임 사이에서 찌그러지는 주전자와, t에 따라 주둥이 끝이 지나는 경로',
  'euler-interpolation.method.euler': '오일러 각 선형 보간',
  'euler-interpolation.method.slerp': '사원수 구면 선형 보간',
  'euler-interpolation.method.matrix': '행렬 성분별 선형 보간',
  'euler-interpolation.method.euler.hint': '세 각 각각에 θ(t) = (1 − t)θ₀ + tθ₁',
  'euler-interpolation.method.slerp.hint': '4차원 단위 구(S³)의 대원을 따라 p에서 q까지',
  'euler-interpolation.method.matrix.hint': '(1 − t)R_p + tR_q, 성분별로',
  'euler-interpolation.short.euler': '오일러 lerp',
  'euler-interpolation.short.slerp': 'slerp',
  'euler-interpolation.short.matrix': '행렬 lerp',
  'euler-interpolation.caption.off': 'slerp와의 차이 {angle}',
  'euler-interpolation.caption.speed': '일정한 각속도 {speed}',
  'euler-interpolation.caption.collapsed': 'det M = {det}: 붕괴',
  'euler-interpolation.empty': '“표시할 방법”에서 선택한 방법이 없습니다.',
  'euler-interpolation.t.label': 't (0이면 p, 1이면 q)',
  'euler-interpolation.play': '재생',
  'euler-interpolation.pause': '일시 정지',
  'euler-interpolation.step': 't를 0.1씩 늘리기',
  'euler-interpolation.play.reducedHint': '시스템에서 움직임 줄이기를 켜 두었기 때문에 재생 버튼은 t를 0.1씩 올립니다.',
  'euler-interpolation.presets': '문제를 보여 주는 키프레임 쌍',
  'euler-interpolation.preset.detour': '돌아가는 경로 보기',
  'euler-interpolation.preset.wrap': '170° → −170° 넘어가기',
  'euler-interpolation.preset.gimbal': '짐벌 락 넘어가기',
  'euler-interpolation.preset.half': '반 바퀴 떨어진 키프레임 보기',
  'euler-interpolation.preset.detour.hint':
    'xyz 순서에서 각 (90°, 90°, 90°)의 회전은 y축에 대한 90° 회전 한 번과 같습니다. 선형 보간한 각은 세 축에 대해 한꺼번에 돌기 때문에, 주전자가 그 회전에서 벗어났다가 되돌아옵니다.',
  'euler-interpolation.preset.wrap.hint':
    'z축 회전각이 170°에서 −170°까지 바뀝니다. 짧은 경로로는 20° 차이지만, 선형 보간은 0° 지점을 거쳐 340°만큼 되돌아가는 긴 경로를 택합니다.',
  'euler-interpolation.preset.gimbal.hint':
    '주전자의 지역 y축에 대한 20° 회전이 각이 잠기는 y = 90° 지점을 지나갑니다. 짐벌 락을 지나면 같은 자세를 각 (180°, 80°, −150°)의 값으로 읽게 되어 두 각이 180°씩 뛰고, 선형 보간은 두 키프레임 사이에서 크게 휘어 돌아갑니다.',
  'euler-interpolation.preset.half.hint':
    'q는 p에서 반 바퀴 떨어져 있습니다. 여기서는 오일러 각 선형 보간과 slerp가 일치하지만, 성분별로 보간한 행렬은 t = ½에서 y축 위로 붕괴합니다. 이때 det M = 0입니다.',
  'euler-interpolation.preset.none':
    '직접 정한 키프레임입니다. 위의 버튼을 누르면 문제를 보여 주는 키프레임 쌍으로 돌아갑니다.',
  'euler-interpolation.readout.caption': '방법별 값 (t = {t}, 각속도는 t 한 단위당)',
  'euler-interpolation.readout.method': '방법',
  'euler-interpolation.readout.quat': '사원수 (x, y, z, w)',
  'euler-interpolation.readout.off': 'slerp와의 차이',
  'euler-interpolation.readout.speed': '각속도',
  'euler-interpolation.readout.nearest':
    '보간한 행렬은 회전 행렬이 아닙니다(det M = {det}). 표의 사원수는 가장 가까운 회전 행렬(극분해)의 사원수이며 w ≥ 0입니다.',
  'euler-interpolation.readout.collapsed':
    'det M = {det}: 보간한 행렬이 직선 하나로 붕괴했습니다. R_p 다음에 그 직선에 대해 어떤 각만큼 돌려도 이 행렬과의 거리가 똑같으므로, 가장 가까운 회전 행렬이 하나로 정해지지 않고 보여 줄 사원수도 하나로 정할 수 없습니다(—).',
  'euler-interpolation.shape.rotation':
    '이 t에서 보간한 행렬은 회전 행렬입니다. 주전자의 지역 축 세 개는 길이가 1이고 서로 수직인 채로 남습니다.',
  'euler-interpolation.shape.perpendicular':
    '보간한 행렬은 주전자의 지역 축 세 개(M의 열벡터)를 길이가 차례로 {lengths}인 벡터로 보내며, 세 벡터는 여전히 서로 수직입니다. p에서 q로 가는 회전의 회전축이 주전자의 지역 {axis}축이기 때문입니다. M은 이 축 방향의 길이는 그대로 두고, 축에 수직인 방향의 길이는 모두 √det M = {shrink}배로 바꿉니다.',
  'euler-interpolation.shape.oblique':
    '보간한 행렬은 주전자의 지역 축 세 개(M의 열벡터)를 길이가 차례로 {lengths}인 벡터로 보내며, 세 벡터는 더 이상 서로 수직이 아닙니다. 지역 {a}축과 {b}축이 가는 두 벡터 사이의 각은 {angle}입니다. p에서 q로 가는 회전의 회전축이 좌표축과 어긋나 있기 때문입니다(p 자세의 지역 축 기준으로 a = {axis}). M은 a 방향의 길이는 그대로 두고, a에 수직인 방향의 길이는 모두 √det M = {shrink}배로 바꿉니다.',
  'euler-interpolation.keys.section': '키프레임 자세 p와 q',
  'euler-interpolation.order': '회전 순서',
  'euler-interpolation.order.hint':
    '소문자: 고정축(월드 축) 기준(외재적 회전) · 대문자: 주전자의 지역 축 기준(내재적 회전)',
  'euler-interpolation.key.p': '키프레임 p (t = 0)',
  'euler-interpolation.key.q': '키프레임 q (t = 1)',
  'euler-interpolation.angle.x': 'x축 회전각',
  'euler-interpolation.angle.y': 'y축 회전각',
  'euler-interpolation.angle.z': 'z축 회전각',
  'euler-interpolation.keys.apart': '두 자세 사이의 각은 {theta}입니다. p를 q로 보내는 회전 하나의 회전각입니다.',
  'euler-interpolation.keys.flipped':
    'p·q = {dot} < 0이므로 slerp는 q 대신 −q = {q} 쪽으로 갑니다. −q는 q와 같은 자세를 나타내며, 4차원 단위 구에서 p와 같은 쪽에 있습니다. 사원수의 부호만 바뀌었을 뿐 주전자의 자세는 그대로입니다.',
  'euler-interpolation.keys.kept': 'p·q = {dot} ≥ 0이므로 slerp는 q를 그대로 씁니다.',
  'euler-interpolation.keys.signs':
    'q와 −q는 같은 자세입니다. 오일러 방법의 사원수는 세 축 사원수의 곱이고 부호는 곱이 주는 대로입니다. 행렬 방법의 사원수는 행렬→사원수 변환으로 읽으며, 두 부호 가운데 w ≥ 0인 쪽을 택합니다. 두 자세 사이의 각은 부호와 관계없습니다.',
  'euler-interpolation.methods.section': '표시할 방법',
  'euler-interpolation.methods.legend': '화면, 표, 그래프에 표시하기',
  'euler-interpolation.plots.section': '각속도, slerp와의 차이, 행렬식',
  'euler-interpolation.plot.speed.label': 't에 따른 각 방법의 각속도',
  'euler-interpolation.plot.speed.axis': '각속도 (t 한 단위당)',
  'euler-interpolation.plot.off.label': 't에 따라 각 방법의 자세가 slerp의 자세와 이루는 각',
  'euler-interpolation.plot.off.axis': 'slerp 자세와의 각',
  'euler-interpolation.plot.det.label': 't에 따른 보간한 행렬의 행렬식. 회전 행렬이면 1입니다',
  'euler-interpolation.plots.now': 't = {t}일 때 t 한 단위당 각속도: {list}.',
  'euler-interpolation.plots.nothing': '표시한 방법이 없습니다.',
  'euler-interpolation.plots.clipped':
    '붕괴에 가까운 곳에서 행렬 lerp의 각속도는 t 한 단위당 최대 {max}이며, 그래프 위로 벗어납니다.',
  'euler-interpolation.plots.hint':
    '각속도는 이웃한 표본 사이의 각(angleBetween, t의 표본 {samples}개)을 t의 간격으로 나눈 값으로, slerp 단원과 같은 방법으로 잽니다. slerp의 각속도는 θ = {theta}인 평평한 직선이고, 나머지는 그렇지 않습니다.',
  'euler-interpolation.formulas.section': 't에서의 세 공식',
  'euler-interpolation.formulas.euler':
    '오일러 각 하나하나를 키프레임 공식 θ(t) = (1 − t)θ₀ + tθ₁에 따라 선형 보간합니다:',
  'euler-interpolation.formulas.slerp': '강의의 공식으로 p와 q를 slerp합니다. p·q < 0이면 q 대신 −q를 씁니다:',
  'euler-interpolation.formulas.matrix': '두 키프레임 행렬을 성분별로 보간합니다. θ는 p와 q 사이의 각입니다:',
  'euler-interpolation.formulas.nearest': '가장 가까운 회전 행렬 R(극분해 M = RS, S는 대칭 행렬)과, R에서 읽은 사원수:',
  'euler-interpolation.formulas.collapsed':
    '이 t에서 보간한 행렬은 특이 행렬입니다(det M = 0). 직선 하나로 붕괴해서, R_p 다음에 그 직선에 대해 어떤 각만큼 돌려도 똑같이 가까우므로 극분해 M = RS의 R이 하나로 정해지지 않습니다.',
  'euler-interpolation.prose1':
    '오일러 각을 선형 보간하면 세 각을 서로 독립인 세 숫자로 다루게 됩니다. 하지만 자세는 각의 평평한 격자 위에 놓여 있지 않습니다. 170°, −170° 두 각은 자세로는 20° 차이인데, 선형 보간은 그 사이의 340° 구간을 모두 지나갑니다. 짐벌 락 근처에서는 몇 도밖에 차이 나지 않는 두 자세의 각이 180°만큼이나 다를 수 있고, 선형 보간은 한쪽에서 다른 쪽으로 가려고 크게 휘어 돌아갑니다.',
  'euler-interpolation.prose2':
    '±180° 경계를 넘어가는 각이 없어도 선형 보간한 각은 세 축에 대해 한꺼번에 돌기 때문에, 주전자가 최단 경로를 벗어나고 도중에 각속도가 바뀝니다. slerp는 S³에서 p와 q를 잇는 대원을 따라가므로, 주둥이 끝이 일정한 속도로 호를 그립니다.',
  'euler-interpolation.prose3':
    '회전 행렬을 성분별로 보간하면 회전 행렬이 아닌 행렬이 나옵니다. 이 행렬은 p에서 q로 가는 회전의 회전축 방향의 길이는 그대로 두고 그 축에 수직인 방향의 길이를 모두 줄이므로, 주전자가 찌그러지고 det M은 t = ½에서 cos²(θ/2)까지 떨어집니다. 그 회전축이 주전자의 지역 축 가운데 하나이면 열벡터는 서로 수직인 채로 남고(위의 네 쌍 가운데 세 쌍), 그렇지 않으면 열벡터끼리 수직도 아니게 됩니다. 주둥이 끝은 곧은 현을 따라 움직입니다. 두 키프레임이 반 바퀴 떨어져 있으면 가운데 행렬은 회전축 위로 붕괴합니다. 보간한 행렬에 가장 가까운 회전 행렬은 slerp의 경로 위에 있지만, 그 경로를 일정한 속도로 따라가지는 않습니다.',
  'euler-interpolation.prose4':
    '모든 자세에는 사원수가 두 개, q와 −q가 있습니다. slerp는 먼저 q를 p 쪽으로 옮겨(p·q < 0이면 −q) 짧은 경로를 택하고, 행렬에서 읽을 때는 w ≥ 0인 쪽을 택합니다. 두 자세 사이의 각은 어느 부호를 써도 같습니다.',
  'euler-interpolation.code.euler': '오일러 각을 하나씩 따로 보간한 뒤 회전으로 만든 결과:',
  'euler-interpolation.code.slerp': '키프레임을 사원수로 바꾸어 구면 선형 보간(slerp)한 결과(짧은 경로):',
};

export default ko;
