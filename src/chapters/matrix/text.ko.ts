import type { Texts } from '../../app/chapter';
import type { MatrixKey } from './text.en';

const ko: Texts<MatrixKey> = {
  'matrix.intro1':
    '단위 사원수(쿼터니언)와 회전 행렬은 같은 회전을 적는 두 가지 방법입니다. 여기서는 실제 숫자로 양쪽 방향을 모두 따라가 봅니다. 강의의 4×4 행렬을 q로부터 만들고, 거꾸로 행렬에서 q를 한 단계씩 구합니다.',
  'matrix.intro2':
    '강의의 행렬→사원수 변환은 4q_w로 나누기 때문에 q_w가 0에 가까워지는 180° 근처에서 무너집니다. 강건한 방법은 가장 큰 성분부터 구하므로 2보다 작은 수로 나누는 일이 없습니다.',
  'matrix.view.teapot': '주전자',
  'matrix.view.matrix': 'q → 행렬',
  'matrix.view.steps': '행렬 → q',
  'matrix.view.robust': '강건한 방법',
  'matrix.view.sweep': '180°까지',
  'matrix.view.derivation': '식 11.29',
  'matrix.view.teapotLabel': 'q의 회전 행렬로 회전한 주전자',
  'matrix.caption': 'u = ({x}, {y}, {z}) 축에 대해 {angle} 회전',
  'matrix.caption.identity': '회전 없음: q = (0, 0, 0, 1)',

  'matrix.input.heading': '회전 정하기',
  'matrix.examples': '예제',
  'matrix.example.lecture': '강의 예제 보기',
  'matrix.example.lectureHint': '오일러 변환 슬라이드의 회전 Rz(−45°) Ry(60°) Rx(45°)에 해당하는 사원수입니다.',
  'matrix.example.near': '180° 근처 보기',
  'matrix.example.nearHint':
    '(1, 2, 2) 축에 대해 179.98° 회전합니다. “180°에 다가가며”에서 이 회전의 행렬을 소수점 6자리로 적으면 강의의 방법은 엉뚱한 값을 냅니다.',
  'matrix.example.half': '정확히 180° 보기',
  'matrix.example.halfHint':
    '(1, 2, 2) 축에 대한 180° 회전: q_w = 0이므로 강의의 방법은 분모가 0인 나눗셈을 하게 됩니다.',

  'matrix.typed.heading': '3×3 행렬 입력',
  'matrix.typed.hint':
    '행 순서대로 숫자 아홉 개를 입력하십시오. 회전 행렬은 행들이 정규직교이고 행렬식이 +1입니다. 화면에 표시된 소수점 4자리 숫자를 옮겨 적어도 충분히 가까우므로, 가장 가까운 회전 행렬로 보정해서 씁니다. √2/2, 1/3 같은 정확한 꼴로 입력해도 됩니다.',
  'matrix.typed.entry': '{row}행 {col}열',
  'matrix.typed.apply': '행렬 적용',
  'matrix.typed.reset': '현재 행렬 보기',
  'matrix.typed.notNumber': '{row}행 {col}열이 숫자가 아닙니다.',
  'matrix.typed.notOrthonormal':
    '회전 행렬이 아닙니다. 행들이 정규직교가 아닙니다. M Mᵀ − I의 가장 큰 성분이 {error}입니다(회전 행렬이면 0이고, {tolerance}까지 허용합니다). 또 det M = {det}입니다.',
  'matrix.typed.determinant':
    '회전 행렬이 아닙니다. det M = {det}이므로 +1에서 {tolerance}보다 더 벗어났습니다. 행들은 거의 정규직교이지만 모두 조금씩 너무 길거나 짧습니다.',
  'matrix.typed.reflection':
    '회전 행렬이 아닙니다. det M = {det}이므로 이 행렬은 반사(거울상)입니다. 회전 행렬은 det M = +1입니다.',
  'matrix.typed.kept': '마지막 회전을 그대로 둡니다.',
  'matrix.typed.fromLink': '링크의 행렬 m은 사용하지 않고 q를 대신 보여 줍니다.',
  'matrix.typed.applied':
    '적용했습니다. 반올림 오차 안에서 회전 행렬입니다(M Mᵀ − I의 가장 큰 성분: {error}, det M = {det}). 가장 가까운 회전 행렬로 바꾸었고, 각 성분이 바뀐 양은 최대 {change}입니다. 아래 단계들은 이 회전 행렬을 변환합니다.',
  'matrix.typed.active': '입력한 행렬을 사용하는 중입니다. q를 바꾸면 이 행렬은 대체됩니다.',

  'matrix.q2m.heading': '사원수 → 행렬',
  'matrix.q2m.lead':
    '단위 사원수 $\\mathbf q = (q_x, q_y, q_z, q_w)$에 대한 강의의 행렬입니다. 모든 성분이 q의 성분으로 적혀 있습니다.',
  'matrix.q2m.numbers': '이 q의 성분 값을 넣으면:',
  'matrix.q2m.sign':
    '이 q는 $q_w < 0$입니다. $-\\mathbf q$도 똑같은 행렬을 주므로, 행렬→사원수 변환은 $q_w \\ge 0$인 $-\\mathbf q$를 돌려줍니다.',
  'matrix.entry.legend': '계산해 볼 성분',
  'matrix.entry.hint':
    'M의 각 열은 x, y, z축이 회전 후 놓이는 방향입니다. 주전자의 지역 축(X, Y, Z축)과 비교해 보십시오.',

  'matrix.steps.heading': '행렬 → 사원수: 강의의 방법',
  'matrix.steps.fromQ': '위에서 구한 q의 행렬 M에서 시작합니다.',
  'matrix.steps.fromTyped': '입력한 행렬에서 시작합니다.',
  'matrix.steps.correct':
    '먼저 회전 행렬로 만듭니다. 입력한 숫자는 반올림된 값이라 행들이 정확히 정규직교가 아니고($\\mathbf M\\mathbf M^{\\mathsf T} - I$의 가장 큰 성분은 {error}입니다), 아래 단계들은 이 오차를 $4q_w$로 나누게 됩니다. 가장 가까운 회전 행렬 $\\mathbf R$은 극분해 $\\mathbf M = \\mathbf R\\mathbf S$($\\mathbf S$는 대칭 행렬)로 구합니다. 그람–슈미트 과정과 달리 모든 회전 행렬 가운데 가장 가깝고, 세 행을 똑같이 다룹니다.',
  'matrix.steps.correctExact':
    '이미 회전 행렬입니다. 행들이 마지막 자리까지 정규직교이므로 가장 가까운 회전 행렬 $\\mathbf R$은 이 행렬 자신입니다. 아래 단계들은 이 행렬에 $m_{44} = 1$ 성분을 붙여 변환합니다.',
  'matrix.steps.correctSize':
    '보정의 크기는 $\\lVert\\mathbf R - \\mathbf M\\rVert = {size}$입니다(각 성분 변화량의 제곱을 모두 더한 값의 제곱근). 어느 성분도 {change}보다 많이 바뀌지 않습니다. 아래 단계들은 $\\mathbf R$에 $m_{44} = 1$ 성분을 붙여 변환합니다.',
  'matrix.steps.indices': '첨자는 강의처럼 1부터 셉니다. 예를 들어 $m_{21}$ 성분은 2행 1열에 있습니다.',
  'matrix.steps.sum':
    '대각 성분 네 개를 모두 더합니다. $q_x^2 + q_y^2 + q_z^2 = 1 - q_w^2$이므로 $q_x, q_y, q_z$의 제곱은 사라집니다.',
  'matrix.steps.trace':
    '3×3 행렬에는 $m_{44}$ 성분이 없으므로 대각합(트레이스)은 $m_{11} + m_{22} + m_{33} = 4q_w^2 - 1$이고, 여기서는 {trace}입니다.',
  'matrix.steps.root': '따라서 $q_w$는 $4q_w^2$의 제곱근의 절반입니다(강의에서는 양의 제곱근을 택합니다):',
  'matrix.steps.z': '$m_{21}$에서 $m_{12}$ 성분을 빼면 $q_xq_y$ 항이 소거되고, 이를 $4q_w$로 나누면 $q_z$가 나옵니다.',
  'matrix.steps.xy': '같은 방법으로 $m_{32} - m_{23} = 4q_wq_x$, $m_{13} - m_{31} = 4q_wq_y$입니다.',
  'matrix.steps.result': '이렇게 얻은 사원수:',
  'matrix.steps.ok.same': '맞습니다. 여기서는 $q_w$가 가장 큰 성분이므로, 강건한 방법도 정확히 이 계산을 합니다.',
  'matrix.steps.ok.small':
    '표시된 자릿수까지는 맞습니다. 하지만 나누는 수가 강건한 방법에서는 {robust}인데 여기서는 $4q_w = {divisor}$이므로, 성분의 오차가 {amp}배로 커집니다.',
  'matrix.steps.wrong':
    '틀렸습니다. 이 q는 최대 {error}만큼 어긋나 있고, 크기는 {norm}이므로 단위 사원수도 아닙니다. 180° 근처에서는 $q_w$가 아주 작아서, 성분에 있던 작은 반올림 오차가 $4q_w = {divisor}$인 수로 나누어지며 {amp}배로 불어났습니다.',
  'matrix.steps.fails.zero':
    '실패합니다. 대각 성분의 합이 정확히 0이므로 $q_w = 0$이고, 나머지 성분을 구하는 나눗셈은 모두 분모가 0입니다(NaN 또는 ∞). 180° 회전은 $q_w = 0$이므로 이 방법으로는 구할 수 없습니다.',
  'matrix.steps.fails.negative':
    '실패합니다. 반올림 때문에 대각 성분의 합이 0보다 작아졌고(값은 {sum}입니다), 음수에는 실수 제곱근이 없습니다(NaN).',
  'matrix.steps.fails.other':
    '실패합니다. 나누는 수 $4q_w = {divisor}$의 값이 너무 작아서 나눗셈에서 오버플로가 일어납니다(NaN 또는 ∞).',
  'matrix.steps.truth': '강건한 방법으로 구한 올바른 값은 $4q_w^2 = {truth}$입니다.',

  'matrix.robust.heading': '행렬 → 사원수: 강건한 방법',
  'matrix.robust.squares':
    '대각 성분만으로 네 제곱을 모두 구할 수 있습니다. 각 제곱 $4q_c^2$의 값은 1에 대각 성분 세 개를 더하거나 뺀 것입니다.',
  'matrix.robust.choice':
    '가장 큰 값은 $4{c}^2 = {square}$이므로, 이 값의 제곱근으로 ${c}$부터 구합니다(이를 결정하는 대각 성분을 표시했습니다). 네 제곱의 합은 4이므로 가장 큰 값은 1 이상이고, 따라서 ${c} \\ge \\tfrac12$이며 2보다 작은 수로 나누는 일은 없습니다.',
  'matrix.robust.rest': '나머지 세 성분은 비대각 성분의 합과 차를 $4{c} = {divisor}$ 값으로 나누어 구합니다:',
  'matrix.robust.flip':
    '$q_w$가 음수로 나왔으므로 네 성분의 부호를 모두 바꿉니다. $-\\mathbf q$는 같은 회전이며, 이제 강의의 방법처럼 $q_w \\ge 0$입니다.',
  'matrix.robust.result': '$q_w \\ge 0$인 사원수:',
  'matrix.robust.branch': '제곱근으로 먼저 구하는 성분: ${c}$',

  'matrix.sweep.heading': '180°에 다가가며: 반올림한 행렬에 두 방법 적용하기',
  'matrix.sweep.lead':
    '어떤 축에 대해 θ만큼 회전한 행렬을 화면에 표시하듯 소수점 몇 자리로 적은 다음, 두 방법으로 q를 다시 구합니다. 각 결과를 그 회전의 정확한 q와 비교합니다.',
  'matrix.sweep.angle': 'θ, 회전각',
  'matrix.sweep.about': '회전축',
  'matrix.sweep.digits': '행렬을 적는 자릿수',
  'matrix.sweep.digits4': '소수점 4자리',
  'matrix.sweep.digits6': '소수점 6자리',
  'matrix.sweep.method': '방법',
  'matrix.sweep.error': '오차',
  'matrix.sweep.lecture': '강의의 방법',
  'matrix.sweep.robust': '강건한 방법',
  'matrix.sweep.exact': '정확한 값',
  'matrix.sweep.caption':
    '{axis} 축에 대해 {angle} 회전한 행렬을 소수점 {digits}자리로 적고 구한 q입니다. 오차는 한 성분에서 정확한 q와 가장 크게 차이 나는 값입니다.',
  'matrix.sweep.ok': '{method}: 표시된 소수점 4자리까지 맞습니다(오차 {error}).',
  'matrix.sweep.wrong': '{method}: 표시된 소수점 4자리에서 틀립니다(오차 {error}).',
  'matrix.sweep.fails': '{method}: 숫자를 전혀 얻지 못합니다(NaN).',
  'matrix.sweep.divisor':
    '여기서 강의의 방법이 나누는 수는 $4q_w = {divisor}$입니다. 강건한 방법은 결코 2보다 작은 수로 나누지 않습니다.',
  'matrix.sweep.plotLabel': '그래프: θ가 90°에서 180°까지 갈 때 두 방법의 오차(두 축 모두 로그 눈금)',
  'matrix.sweep.plotAngle': 'θ: 눈금 하나마다 180°에 10배씩 가까워짐',
  'matrix.sweep.plotError': '오차',
  'matrix.sweep.plotNaN': '숫자 없음',
  'matrix.sweep.plotVisible': '소수점 4자리에 드러남',
  'matrix.sweep.note':
    '강의의 방법은 성분의 반올림 오차를 4q_w로 나누는데, 4q_w는 180°에 이르면 0까지 줄어듭니다. 그래서 오차가 점점 더 빠르게 커지고, 반 바퀴 가까이에서는 반올림 잡음의 제곱근을 구하게 됩니다. 강건한 방법은 2 이상의 수로 나누므로 오차가 반올림 크기에 머뭅니다. 자릿수를 늘려 적어도 무너지는 곳이 180°에 더 가까워질 뿐입니다.',

  'matrix.deriv.heading': '왜 이 행렬인가: 식 (11.29)',
  'matrix.deriv.lead':
    '곱 $\\mathbf p\\mathbf q$의 각 성분은 $p_x, p_y, p_z, p_w$의 일차결합이고, 동시에 $q_x, q_y, q_z, q_w$의 일차결합이기도 합니다. 그래서 곱은 4×4 행렬과 열벡터의 곱으로 쓸 수 있습니다: $\\mathbf p\\mathbf q = M_{\\mathbf q}\\mathbf p$ (11.27) $= N_{\\mathbf p}\\mathbf q$ (11.28). 회전 $\\mathbf q\\mathbf p\\mathbf q^*$는 이런 곱 두 번입니다.',
  'matrix.deriv.which':
    '$M_{\\mathbf q^*}$는 식 (11.27)의 행렬을 켤레 사원수 $\\mathbf q^* = (-q_x, -q_y, -q_z, q_w)$로 만든 것이고, $N_{\\mathbf q}$는 식 (11.28)의 행렬을 $\\mathbf q$로 만든 것입니다. 이 q에 대해:',
  'matrix.deriv.product': '두 행렬의 곱:',
  'matrix.deriv.equal': '위에 있는 식 (11.26)의 행렬 M과 같습니다. 두 행렬의 성분 차이는 최대 {diff}입니다.',
  'matrix.deriv.first': '첫 번째 성분을 $q_x^2 + q_y^2 + q_z^2 + q_w^2 = 1$ 관계로 다시 쓰면:',

  'matrix.prose1':
    '오일러 각 슬라이더로 주전자를 돌리면서 M을 보십시오. 첫째 열은 x축이, 둘째 열은 y축이, 셋째 열은 z축이 가는 방향입니다. 성분 하나를 고르면 그 식에 q의 성분을 넣은 계산이 나옵니다.',
  'matrix.prose2':
    '“180° 근처 보기”를 누르고 “180°에 다가가며”를 보십시오. 그 회전의 행렬을 소수점 6자리로 적으면 올바른 회전 행렬이지만, 4q_w²의 값은 약 0.0000001이므로 성분의 반올림 오차보다 작습니다. 강의의 방법은 이 반올림 잡음의 제곱근을 구해서 그것으로 나눕니다. 강건한 방법은 네 제곱 중 가장 큰 값의 제곱근을 구하는데, 그 값은 결코 1보다 작지 않습니다. θ를 드래그해서 강의의 방법이 어디서부터, 얼마나 빠르게 틀려지는지 보십시오.',
  'matrix.prose3':
    'q와 −q는 같은 회전이고 같은 행렬을 주므로, 어떤 행렬→사원수 변환도 둘을 구별할 수 없습니다. 두 방법 모두 q_w ≥ 0인 쪽을 돌려줍니다.',
  'matrix.code.toMatrix': '강의의 q 회전 행렬:',
  'matrix.code.typed': '입력한 행렬에 가장 가까운 회전 행렬(행 순서):',
  'matrix.code.typedColumns': '입력한 행렬에 가장 가까운 회전 행렬입니다. Matrix4x4 생성자는 열을 받습니다:',
  'matrix.code.back':
    '다시 사원수로 변환합니다. 엔진은 같은 회전인 −q를 줄 수 있으며, 화면은 w ≥ 0인 쪽을 보여 줍니다:',
};

export default ko;
