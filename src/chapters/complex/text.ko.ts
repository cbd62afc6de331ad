import type { Texts } from '../../app/chapter';
import type { ComplexKey } from './text.en';

const ko: Texts<ComplexKey> = {
  'complex.intro1':
    '평면 위의 점을 복소수 하나로 p = x + yi처럼 쓰고, θ만큼의 회전을 크기가 1인 복소수 q = cos θ + sin θ i로 나타냅니다. 두 수의 곱 pq는 점을 θ만큼 회전한 결과이며, 그 실수부와 허수부는 2×2 회전 행렬로 계산한 값과 정확히 같습니다.',
  'complex.intro2':
    '평면에서 p나 q를 드래그하거나 값을 직접 입력해 보십시오. 두 가지 계산이 현재 숫자로 전개되고, 닮은 두 삼각형이 q를 곱하면 왜 회전과 확대·축소가 함께 일어나는지 보여 줍니다.',
  'complex.view.plane': '평면',
  'complex.view.compute': 'pq와 행렬',
  'complex.plane.label': '복소평면: p = {p}, q = {q}, pq = {pq}.',
  'complex.plane.hint': '점 p와 q를 드래그하십시오.',
  'complex.construct.section': '닮은 삼각형',
  'complex.construct.t': '삼각형 (0, 1, q)에서 삼각형 (0, p, pq)까지',
  'complex.construct.play': '작도 재생',
  'complex.construct.stop': '멈춤',
  'complex.construct.step': '4분의 1씩 옮기기',
  'complex.construct.hint':
    'p를 곱하면 1 → p, q → pq로 옮겨 갑니다. 삼각형은 모양이 바뀌지 않은 채 arg p만큼 회전하고, 크기가 |p|배가 됩니다(|p| < 1이면 줄어듭니다).',
  'complex.construct.reducedHint':
    '시스템에서 움직임 줄이기를 켜 두었기 때문에, 버튼을 누를 때마다 삼각형이 4분의 1씩 옮겨 갑니다. 슬라이더로도 옮길 수 있습니다.',
  'complex.examples': '예제',
  'complex.examples.hint': '곱하는 수가 i이면 90°, −1이면 180° 회전합니다. 1 + i이면 45° 회전하면서 √2배로 커집니다.',
  'complex.p.section': '점 p = x + yi',
  'complex.p.x': 'x (실수부)',
  'complex.p.y': 'y (허수부)',
  'complex.p.hint': '평면에서 p를 드래그하거나, −10에서 10 사이의 x와 y를 입력하십시오.',
  'complex.q.section': '회전 q',
  'complex.q.angle': '회전각 θ',
  'complex.q.hint': '원을 따라 q를 드래그하거나, −720°에서 720° 사이의 θ를 입력하십시오.',
  'complex.q.free': 'q가 단위원을 벗어나도록 허용하기',
  'complex.q.freeHint':
    '끄면 q의 크기는 1이고 회전만 합니다. 켜면 q = r(cos θ + sin θ i)가 되어 크기 r배로 확대나 축소도 합니다.',
  'complex.q.length': '크기 r = |q|',
  'complex.compute.section': 'p를 회전하는 두 가지 방법',
  'complex.compute.product': '복소수로 계산: p에 q를 곱합니다:',
  'complex.compute.matrix': '행렬로 계산: 회전 행렬에 (x, y)를 곱합니다:',
  'complex.compute.matrixScaled': '행렬로 계산: 회전 행렬의 r배에 (x, y)를 곱합니다:',
  'complex.compute.same': '두 계산은 같은 점을 줍니다. pq의 실수부가 x′이고, 허수부가 y′입니다.',
  'complex.compute.rounding':
    '두 계산의 차이는 부동소수점 연산의 마지막 몇 비트에서 생긴 것뿐이며, 그 크기는 {gap}입니다.',
  'complex.triangles.section': 'q를 곱하면 θ만큼 회전하는 이유',
  'complex.triangles.map':
    'p를 곱하면 0, 1, q가 각각 0, p, pq로 갑니다. 삼각형 (0, 1, q)는 arg p = {arg}만큼 회전하고 크기가 |p| = {abs}배가 되므로, 삼각형 (0, p, pq)와 모양이 같습니다.',
  'complex.triangles.angle':
    '모양이 같으니 0에서의 각 또한 같습니다. 1에서 q까지의 각은 {one}, p에서 pq까지의 각은 {two}입니다.',
  'complex.triangles.ratio':
    '모양이 같으니 변의 비도 같습니다. |pq| / |p|의 값은 {ratio}, |q| / 1의 값은 {length}입니다.',
  'complex.triangles.conclusion':
    '따라서 q를 곱하면 어떤 점이든 원점을 중심으로 θ만큼 회전하고, 원점까지의 거리는 |q|배가 됩니다.',
  'complex.triangles.zero':
    'p = 0이면 어떤 q를 곱해도 pq = 0이고, 삼각형 (0, p, pq)는 한 점으로 줄어듭니다. p가 0에서 떨어지도록 드래그해 보십시오.',
  'complex.triangles.wrapped':
    'θ = {angle}만큼 돌면 {turn}만큼 돌았을 때와 같은 곳에서 끝납니다. q는 한 바퀴씩 더 돌 때마다 같은 자리로 돌아오기 때문입니다.',
  'complex.bridge.section': '3차원으로: 사원수(쿼터니언)',
  'complex.bridge.lead':
    '평면에서는 허수 단위 하나로 충분합니다. 평면의 회전은 각 하나로 정해지기 때문입니다. 공간의 회전에는 회전축도 필요한데, 복소수에는 그것을 담을 자리가 없습니다.',
  'complex.bridge.units': '사원수는 허수 단위가 하나가 아니라 셋이고, 셋 모두 제곱이 −1이며, 성분은 넷입니다:',
  'complex.bridge.same':
    '이 단원의 회전은 공간에서 z축에 대한 회전입니다. 그 단위 사원수에는 반각이 들어가고, q p q*(식 11.15)의 허수부가 회전한 점입니다:',
  'complex.bridge.match': '앞의 두 성분은 위에서 구한 x′, y′와 같습니다. 이 단원의 평면은 공간의 z = 0 단면입니다.',
  'complex.bridge.scaled':
    '단위 사원수는 회전만 합니다. 여기서는 q가 크기도 r = {length}배로 바꾸므로, pq는 회전한 점의 r배입니다.',
  'complex.bridge.link': '이 회전을 3차원 단원에서 열기',
  'complex.prose1':
    '강의는 회전 행렬 x′ = x cos θ − y sin θ, y′ = x sin θ + y cos θ에서 출발합니다. 점을 x + yi로, 회전을 cos θ + sin θ i로 쓰고 곱하면 같은 두 식이 나옵니다. i² = −1이기 때문에 yi · sin θ i 항이 −y sin θ가 됩니다.',
  'complex.prose2':
    '두 삼각형을 살펴보십시오. 0, 1, q를 잇는 삼각형과 0, p, pq를 잇는 삼각형은 모양이 같고, 회전과 확대·축소만 다릅니다. 그래서 p를 어디로 드래그하든 p에서 pq까지의 각은 θ입니다.',
  'complex.prose3':
    'q가 단위원을 벗어나게 하면, q를 곱한 점은 원점까지의 거리도 r배가 됩니다. 회전은 길이를 바꾸지 않으므로, 회전에는 크기가 1인 q만 쓸 수 있습니다(|q| = 1). 다음 단원의 사원수도 같은 규칙을 따릅니다.',
  'complex.code.point': '평면 z = 0의 점 (x, y, 0) 꼴로 둔 p = {p}. q는 이 점을 z축에 대해 θ = {angle}만큼 회전합니다.',
  'complex.code.length': 'q의 크기가 |q| = {r}이므로 곱의 크기도 |q|배가 됩니다.',
};

export default ko;
