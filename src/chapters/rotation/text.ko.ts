import type { Texts } from '../../app/chapter';
import type { RotationKey } from './text.en';

const ko: Texts<RotationKey> = {
  'rotation.intro1':
    '벡터 p를 회전축 u에 대해 각 θ만큼 돌리려면 둘 다 사원수(쿼터니언)로 씁니다. p는 (p, 0) 꼴의 순수 사원수가 되고, 회전은 q = (sin(θ/2)·u, cos(θ/2)) 꼴의 단위 사원수가 됩니다. q p q*를 곱해 보면 그 허수부가 회전된 벡터 p′입니다.',
  'rotation.intro2':
    '화살표 u의 끝을 드래그하거나, 회전축과 p를 입력하거나, θ를 바꿔 보십시오. 두 번째 회전 r을 추가하면 두 회전이 곱 하나로 합쳐지는 것을, θ를 360° 넘게 돌리면 주전자는 처음 자리로 돌아오는데 q는 −q가 되는 것을 볼 수 있습니다.',
  'rotation.view.rotation': '회전',
  'rotation.view.compose': '합성',
  'rotation.view.composeSwapped': 'rq와 qr',
  'rotation.view.cover': '이중 피복',
  'rotation.scene.label':
    '회전축 u에 대해 θ만큼 돌린 벡터 p: p, p′, p가 그리는 원, 주전자. u는 끝을 드래그할 수 있는 화살표입니다',
  'rotation.dial.label': '반각: 두 사원수 1, u를 지나는 단위원 위 θ/2 자리의 q와, 그 바깥에 주전자가 돈 각 θ',
  'rotation.turn.heading': '회전각 θ',
  'rotation.turn.angle': 'u에 대한 회전각 θ',
  'rotation.turn.sweep': '0°부터 θ까지 p 돌리기',
  'rotation.turn.twice': '두 바퀴 돌리기 (0° → 720°)',
  'rotation.turn.stop': '멈춤',
  'rotation.try.heading': '해 보기',
  'rotation.try.example': 'z축에 대해 90° 돌리기',
  'rotation.try.flip': '(−u, −θ)로 뒤집기',
  'rotation.try.away': 'θ를 한 바퀴만큼 바꾸기 (θ = {angle})',
  'rotation.try.hint':
    '뒤집어도 q의 성분은 하나도 바뀌지 않습니다. 한 바퀴만큼 바꾸면 q는 −q가 되고 p′는 그 자리에 그대로 있습니다.',
  'rotation.axis.heading': '회전축 u',
  'rotation.axis.legend': '회전축 성분',
  'rotation.axis.drag': '화면에서 화살표 u의 둥근 끝을 드래그해도 됩니다.',
  'rotation.axis.unit': 'u는 이미 단위 벡터입니다.',
  'rotation.axis.note': '이 축은 단위 벡터가 아니라 길이가 {length}입니다. 길이로 나누면 u = {unit}입니다.',
  'rotation.p.heading': '벡터 p',
  'rotation.p.legend': 'p의 성분',
  'rotation.p.hint': 'p는 (p, 0) 꼴의 순수 사원수로 씁니다. 각 성분은 −5부터 5까지입니다.',
  'rotation.p.onAxis': 'p가 회전축 위에 있어서 회전해도 제자리에 있습니다.',
  'rotation.field.x': 'x 성분',
  'rotation.field.y': 'y 성분',
  'rotation.field.z': 'z 성분',
  'rotation.error.number': '세 칸 모두에 숫자를 입력하십시오.',
  'rotation.error.zeroAxis': '길이가 0인 축은 방향이 없고, 길이로 나눌 수도 없습니다.',
  'rotation.error.zeroP': 'p = 0이면 어떤 회전에도 움직이지 않으므로 돌릴 것이 없습니다.',
  'rotation.error.range': '각 성분은 {min}부터 {max}까지의 값으로 입력하십시오.',
  'rotation.error.kept': '값을 그대로 둡니다: {value}.',
  'rotation.r.heading': '두 번째 회전 r',
  'rotation.r.toggle': 'q 다음에 r로 한 번 더 돌리기',
  'rotation.r.legend': '두 번째 회전',
  'rotation.r.axisLegend': '회전축 uᵣ의 성분',
  'rotation.r.angle': 'uᵣ에 대한 회전각 θᵣ',
  'rotation.r.unit': 'uᵣ은 이미 단위 벡터입니다.',
  'rotation.r.note': '이 축은 단위 벡터가 아니라 길이가 {length}입니다. 길이로 나누면 uᵣ = {unit}입니다.',
  'rotation.order.legend': '합성한 회전',
  'rotation.order.rq': 'rq: q 먼저, 그다음 r',
  'rotation.order.qr': 'qr: r 먼저, 그다음 q',
  'rotation.order.hint': '강의의 합성은 rq입니다. qr을 고르면 순서를 바꾼 곱과 비교할 수 있습니다.',
  'rotation.q.heading': 'u와 θ에서 q로',
  'rotation.q.lead': '주전자는 θ만큼 돌지만, q는 반각 θ/2 값으로 만듭니다:',
  'rotation.product.heading': '회전된 벡터: q p q* (식 11.15)',
  'rotation.product.lead': 'p를 (p, 0) 꼴의 사원수로 쓰고, q p를 곱한 다음 (q p) q*를 곱합니다:',
  'rotation.product.real':
    '실수부는 {w}입니다. q p q*는 다시 순수 사원수이고, 표시한 허수부가 회전된 벡터 p′ = {v}입니다.',
  'rotation.product.onAxis': '여기서는 p가 회전축 위에 있어서 q p q*가 p를 그대로 돌려줍니다.',
  'rotation.compose.heading': '합성: q 다음에 r',
  'rotation.compose.none': '아직 두 번째 회전이 없습니다.',
  'rotation.compose.add': '두 번째 회전 r 추가하기',
  'rotation.compose.lead':
    'p′ = q p q*를 r로 돌립니다. 아래 세 줄은 각각 쓰인 그대로 곱한 것이고, 세 줄 모두 결과는 같은 (p″, 0)입니다:',
  'rotation.compose.conj': '곱의 켤레는 켤레들을 반대 순서로 곱한 것입니다: q* r* = (rq)*.',
  'rotation.compose.result':
    '사원수 하나 rq가 두 회전을 함께 합니다. q가 먼저 작용하고, p가 도착하는 곳은 p″ = {v}입니다.',
  'rotation.compare.heading': '반대 순서: qr',
  'rotation.compare.caption': '두 곱과, 각 곱이 p를 보내는 곳',
  'rotation.compare.product': '곱',
  'rotation.compare.quat': '사원수',
  'rotation.compare.result': '회전된 p',
  'rotation.compare.differ':
    'rq와 qr은 서로 다른 회전입니다. 두 주전자 자세의 차이는 {apart}입니다. 사원수 곱셈에는 교환 법칙이 성립하지 않고, 회전도 마찬가지입니다.',
  'rotation.compare.same':
    '여기서는 rq와 qr이 같은 회전입니다(예: 두 회전의 축이 같은 직선). 이 두 회전은 순서를 바꿔도 우연히 결과가 같습니다.',
  'rotation.compare.hint': '“합성한 회전”에서 qr을 고르면 순서를 바꾼 곱과 비교할 수 있습니다.',
  'rotation.cover.heading': '이중 피복: q와 −q',
  'rotation.cover.flip': '회전축 −u에 대해 −θ만큼 돌리면 부호가 두 번 바뀌고, q에서 서로 상쇄됩니다.',
  'rotation.cover.neg': '−q도 p를 똑같이 돌립니다. (−q) p (−q)*에는 부호가 두 번 나오기 때문입니다.',
  'rotation.cover.away': '한 바퀴 떨어진 θ = {angle}에서는 q가 −q가 됩니다:',
  'rotation.cover.readBack':
    'q만 보고 다시 구한 회전(toAxisAngle): 회전축 {axis}, 회전각 {angle}. q는 자신이 (u, θ)에서 왔는지 (−u, −θ)에서 왔는지 기억하지 않습니다.',
  'rotation.cover.zero': 'θ = 0: q = 1이고, 회전이 전혀 없습니다.',
  'rotation.cover.less': '아직 한 바퀴가 안 됩니다. θ = {away}이면 −q가 되고 자세는 같습니다.',
  'rotation.cover.full':
    '한 바퀴: 주전자와 p는 처음 자리로 돌아왔지만 q = −1입니다. 사원수 1, −1 둘 다 회전이 전혀 없음을 뜻합니다.',
  'rotation.cover.past':
    '한 바퀴를 넘었습니다. 주전자는 θ = {away}일 때와 같은 자리에 있지만, q는 그 각의 사원수에 −를 붙인 값입니다.',
  'rotation.cover.double': '두 바퀴: q는 다시 1이고, 주전자도 처음 자리에 있습니다.',
  'rotation.caption': '주전자: {name} = {q}',
  'rotation.prose1':
    'q는 반각 θ/2 값으로 만듭니다. 주전자가 한 바퀴(θ = 360°) 돌았을 때 q는 자기 원을 반 바퀴만 돌아 −1에 있고, q가 다시 1에 오려면 θ가 720°에 이르러야 합니다. 화면 옆의 다이얼이 두 회전을 함께 보여 줍니다.',
  'rotation.prose2':
    '회전축 −u에 대해 −θ 돌리는 것은 회전축 u에 대해 θ 돌리는 것과 같은 움직임입니다. sin(−θ/2)·(−u) = sin(θ/2)·u이고 cos(−θ/2) = cos(θ/2)이므로 q에서는 두 부호 변화가 상쇄됩니다. “(−u, −θ)로 뒤집기”를 누르면 화살표는 반대쪽을 향하지만 q의 성분은 모두 그대로입니다.',
  'rotation.prose3':
    'q와 −q는 같은 회전입니다. q p q*에서 부호가 두 번 나와 상쇄되기 때문입니다. 모든 회전에는 단위 사원수가 정확히 두 개 있고, 둘은 4차원 단위 구(S³)의 정반대 쪽에 있습니다. 이것이 이중 피복입니다.',
  'rotation.prose4':
    'p′ = q p q*를 r로 돌리면 r(q p q*)r* = (rq) p (q* r*) = (rq) p (rq)*이므로, 합성한 회전은 사원수 하나 rq입니다. 오른쪽부터 읽으므로 q가 먼저입니다. 사원수 곱셈에는 교환 법칙이 성립하지 않으므로, r로 먼저 돌리는 qr은 대개 다른 곳에 도착합니다.',
  'rotation.code.unityMirror':
    'Unity는 왼손 좌표계(z 반전)입니다. 벡터 (x, y, z)는 (x, y, −z)가 되고, 회전축에 대한 회전은 반전된 회전축에 대한 반대 각의 회전이 됩니다.',
  'rotation.code.q': 'q = (sin(θ/2)·u, cos(θ/2))이고, u는 회전축을 정규화한 단위 벡터입니다:',
  'rotation.code.sandwich': 'p′ = q p q*, 곱의 허수부:',
  'rotation.code.rq': 'rq: q로 먼저 회전한 뒤 r로 회전합니다.',
  'rotation.code.qr': 'qr: r로 먼저 회전한 뒤 q로 회전합니다.',
};

export default ko;
