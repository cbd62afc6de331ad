import type { Texts } from '../../app/chapter';
import type { AlgebraKey } from './text.en';

const ko: Texts<AlgebraKey> = {
  'algebra.intro1':
    '사원수(쿼터니언) q = q_x i + q_y j + q_z k + q_w는 복소수의 허수 단위를 세 개로 늘린 수입니다. 두 사원수의 곱은 모두 i, j, k끼리의 곱에서 나오고, 그 규칙은 그림 하나에 담깁니다. 바로 i → j → k → i의 순환입니다.',
  'algebra.intro2':
    '곱셈표에서 칸을 하나 고르면 단위끼리의 곱을 볼 수 있습니다. 그다음 두 사원수 p와 q를 마음대로 입력해 보십시오. 곱 pq는 곱셈표의 곱 열여섯 개에 성분을 곱해 더한 것이며, 일반적으로 qp와 다릅니다.',

  'algebra.view.figure': '순환',
  'algebra.view.product': 'pq와 qp',
  'algebra.view.matrices': '행렬',
  'algebra.view.checks': '켤레',

  'algebra.cycle.label':
    'i에서 j로, j에서 k로, k에서 다시 i로 가는 화살표가 원을 이루고, 가운데에 있는 수는 1입니다. 고른 곱을 강조해 표시합니다.',
  'algebra.cycle.forward': '{a} → {b} 방향은 화살표를 따르므로 나머지 단위에 + 부호가 붙습니다.',
  'algebra.cycle.backward': '{a} → {b} 방향은 화살표를 거스르므로 나머지 단위에 − 부호가 붙습니다.',
  'algebra.cycle.square': 'i, j, k는 각각 자기 자신과 곱하면 −1입니다.',
  'algebra.cycle.identity': '곱하는 수가 1이면 아무것도 바뀌지 않습니다.',

  'algebra.bars.caption': '같은 축척으로 본 크기',
  'algebra.bars.label':
    'p, q, pq, qp의 성분 x, y, z, w와 크기를 같은 축척의 막대로 나타냅니다. 점선은 ‖p‖‖q‖의 높이입니다.',
  'algebra.bars.dashed': '점선:',

  'algebra.table.heading': '곱셈표',
  'algebra.table.legend': '행은 왼쪽 인수 a, 열은 오른쪽 인수 b입니다.',
  'algebra.table.cell': '곱 {a} × {b}, 결과 {product}',
  'algebra.table.use': 'a와 b를 p와 q로 쓰기',
  'algebra.table.useHint': 'p를 단위 a로, q를 단위 b로 바꿉니다. 그러면 아래의 곱 pq가 이 칸을 숫자로 보여 줍니다.',

  'algebra.input.heading': '사원수 p와 q',
  'algebra.input.hint':
    '각각 −1000 이상 1000 이하의 숫자 네 개이며, 정규화하지 않습니다(영 사원수도 됩니다). 적용을 누르거나 칸에서 엔터 키를 누르십시오.',
  'algebra.swap': 'p와 q 바꾸기',
  'algebra.normalize': '{name} 정규화하기',
  'algebra.unit.yes': '‖{name}‖ = 1: 단위 사원수입니다.',
  'algebra.unit.no': '‖{name}‖ ≠ 1: 단위 사원수가 아닙니다. 정규화하면 크기로 나눕니다.',
  'algebra.unit.zero': '{name} = 0, 곧 영 사원수입니다. 방향이 없으므로 정규화할 수 없습니다.',

  'algebra.product.heading': '곱 pq의 항별 전개 (식 11.8)',
  'algebra.product.lead':
    '두 합을 전개하면 p_a q_b 꼴의 곱 열여섯 개가 나옵니다. 각 항에는 두 단위의 곱(곱셈표)이 붙고, 그 곱이 항의 부호와 항이 더해질 pq의 성분을 정합니다:',
  'algebra.product.numbers':
    'p와 q의 성분 값을 넣고 pq의 성분마다 한 줄씩 적었습니다(강조한 항이 곱셈표에서 고른 칸입니다):',
  'algebra.product.row': '{unit} 성분',
  'algebra.product.compare': '두 순서를 나란히 놓으면:',
  'algebra.product.differ':
    'pq ≠ qp: 인수의 순서를 바꾸면 서로 다른 허수 단위 두 개로 된 항은 모두 부호가 바뀝니다(ij = k이지만 ji = −k). 실수부는 언제나 같고, 나머지는 벡터부의 외적의 두 배만큼 다릅니다.',
  'algebra.product.same':
    '여기서는 pq = qp입니다. p와 q의 벡터부가 평행하거나 둘 중 하나가 0이므로, 두 곱의 차이(벡터부 외적의 두 배)가 0입니다.',

  'algebra.matrices.heading': '행렬과 열벡터의 곱으로 본 pq (식 11.27, 11.28)',
  'algebra.matrices.lead':
    'pq의 각 성분은 p_x, p_y, p_z, p_w의 일차결합이고, q_x, q_y, q_z, q_w의 일차결합이기도 합니다. 그래서 pq는 q로 만든 4×4 행렬과 열벡터 p의 곱이며, p로 만든 4×4 행렬과 열벡터 q의 곱이기도 합니다.',
  'algebra.matrices.right': 'M_q는 q의 성분으로 만든 행렬이며, 열벡터 p에 곱합니다:',
  'algebra.matrices.left': 'N_p는 p의 성분으로 만든 행렬이며, 열벡터 q에 곱합니다:',
  'algebra.matrices.same':
    '둘 다 식 (11.8)의 pq와 같습니다. 세 결과는 반올림 오차 안에서 일치하며, 그 사이의 최대 차이는 {diff}입니다.',

  'algebra.checks.heading': '곱의 켤레와 크기',
  'algebra.checks.conjugate': '곱의 켤레는 켤레들을 반대 순서로 곱한 것입니다. 양변을 따로 계산하면:',
  'algebra.checks.conjugateDiff':
    '양변은 반올림 오차 안에서 일치합니다. 부동소수점 연산의 마지막 자릿수에서 생긴 차이는 최대 {diff}입니다.',
  'algebra.checks.sameOrder': '순서를 그대로 두면 성립하지 않습니다. p*q*와 (pq)*의 차이는 최대 {diff}입니다.',
  'algebra.checks.sameOrderHolds': '여기서는 p*q*도 (pq)*와 같은데, pq = qp이기 때문일 뿐입니다.',
  'algebra.checks.norm': '곱의 크기는 크기의 곱입니다. 양변을 따로 계산하면:',
  'algebra.checks.normDiff':
    '양변은 반올림 오차 안에서 일치합니다. 부동소수점 연산의 마지막 자릿수에서 생긴 차이는 {diff}입니다. 따라서 단위 사원수끼리의 곱은 다시 단위 사원수이고, 덕분에 단위 사원수로 회전을 나타낼 수 있습니다.',

  'algebra.prose1':
    '원을 따라 돌아 보십시오. ij와 jk, ki는 모두 화살표 방향으로 한 걸음 가므로 나머지 단위에 + 부호가 붙습니다. 이제 ji를 고르면 같은 걸음을 거꾸로 가므로 −k가 됩니다. 이 부호 하나 때문에 pq와 qp가 달라집니다.',
  'algebra.prose2':
    '곱셈표에서 ij 칸을 고르고 “a와 b를 p와 q로 쓰기”를 누르십시오. 그러면 p = (1, 0, 0, 0)이고 q = (0, 1, 0, 0)이므로, 열여섯 항 가운데 k 줄의 p_x q_y = 1만 남아 pq = k입니다.',
  'algebra.prose3':
    '크기가 2인 p와 크기가 3인 q를, 방향은 마음대로 정해 입력해 보십시오. ‖pq‖는 언제나 6입니다. 둘 다 정규화하면 곱도 다시 단위 사원수가 됩니다.',
  'algebra.code.general': '일반 사원수입니다. 네 수를 그대로 두며 정규화하지 않습니다.',
  'algebra.code.unity':
    '순수한 대수 계산입니다. Unity의 *도 같은 네 수를 같은 방식으로 곱하므로 여기서는 좌표를 반전하지 않습니다.',
  'algebra.code.product': '식 (11.8)의 pq와 비교용 qp:',
  'algebra.code.conjugate': '켤레와 크기를 직접 계산합니다:',
};

export default ko;
