import type { Texts } from '../../app/chapter';
import type { EulerKey } from './text.en';

const ko: Texts<EulerKey> = {
  'euler.intro1':
    '물체를 주축에 대해 세 번 연달아 회전하면 어떤 자세든 만들 수 있습니다. 이 세 각도를 오일러 각이라 하고, 세 회전 행렬을 곱하면 전체 자세를 나타내는 하나의 행렬이 됩니다.',
  'euler.intro2':
    '각도는 그대로 두고 순서만 바꿔도 주전자의 자세가 달라집니다. 두 번째 주전자는 같은 각도를 다른 순서로 적용한 것입니다.',
  'euler.view.both': '둘 다',
  'euler.view.mainLabel': '오일러 각을 {order} 순서로 적용해 회전한 주전자',
  'euler.view.compareLabel': '같은 각도를 {order} 순서로 적용해 회전한 주전자',
  'euler.view.columns': '행렬의 각 열을 해당 축 끝에 표시하기',
  'euler.view.columnsHint': '주전자의 지역 축(X, Y, Z축)은 행렬의 첫째, 둘째, 셋째 열이 가리키는 방향을 향합니다.',
  'euler.view.link': '두 카메라 연동하기 (한쪽을 돌리면 다른 쪽도 따라 회전합니다)',
  'euler.angles': '오일러 각',
  'euler.angle.x': 'x축 회전각',
  'euler.angle.y': 'y축 회전각',
  'euler.angle.z': 'z축 회전각',
  'euler.lecture': '강의 예제 보기',
  'euler.lectureHint':
    '슬라이드의 곱 Rz(−45°) Ry(60°) Rx(45°)에서는 xyz 순서로 x = 45°, y = 60°, z = −45° 회전을 적용합니다.',
  'euler.order': '회전 순서',
  'euler.orderHint': '소문자: 고정축(월드 축) 기준(외재적 회전) · 대문자: 주전자의 지역 축 기준(내재적 회전)',
  'euler.reading.fixed': '고정축 기준: {a}, 그다음 {b}, 그다음 {c}',
  'euler.reading.body': '주전자의 지역 축 기준: {a}, 그다음 {b}, 그다음 {c}',
  'euler.reading.same': '두 해석 모두 같은 행렬 {product}입니다. 다만 도중에 거치는 자세가 다릅니다.',
  'euler.reading.switch': '반대로 해석하기 ({order})',
  'euler.matrix': '결합된 회전 행렬',
  'euler.matrixHint': '행렬은 곱하는 순서대로 적었습니다. 맨 오른쪽 행렬이 주전자에 가장 먼저 적용됩니다.',
  'euler.steps': '한 번에 한 회전씩',
  'euler.step.none': '0/3단계: 아직 회전하지 않았습니다.',
  'euler.step.world': '{n}/3단계: 고정축인 {axis}축에 대해 {angle} 회전.',
  'euler.step.body': '{n}/3단계: 주전자의 지역 축인 {axis}축에 대해 {angle} 회전.',
  'euler.step.reset': '처음부터 다시 하기',
  'euler.step.prev': '이전 단계로 가기',
  'euler.step.next': '다음 단계로 가기',
  'euler.step.play': '세 회전 모두 재생',
  'euler.step.ghosts': '지나온 자세마다 흐릿한 주전자가 남습니다.',
  'euler.compare': '같은 각도, 다른 순서',
  'euler.compareOrder': '두 번째 주전자의 회전 순서',
  'euler.compare.differs': '두 행렬이 다릅니다. 회전 순서가 결과를 바꿉니다.',
  'euler.compare.same': '이 각도에서는 두 순서가 같은 행렬을 만듭니다.',
  'euler.prose1':
    'xyz처럼 소문자로 쓴 순서는 주전자를 고정축에 대해 돌린다는 뜻입니다. 먼저 x, 다음 y, 마지막 z입니다. 나중 회전의 행렬이 왼쪽에서 곱해지므로 곱은 Rz·Ry·Rx가 됩니다.',
  'euler.prose2':
    '같은 곱을 왼쪽부터 읽으면 주전자의 지역 축에 대한 회전이 됩니다. 먼저 Z축, 다음 한 번 돌아간 Y′축, 마지막으로 두 번 돌아간 X″축에 대해 돌리는 것으로, 대문자 순서 ZYX입니다. 두 해석을 단계별로 재생해 보면 주전자가 서로 다른 길로 같은 자세에 도착합니다.',
  'euler.prose3':
    '행렬 곱셈은 교환 법칙이 성립하지 않으므로, 같은 세 각도라도 순서가 다르면 거의 언제나 다른 자세가 됩니다. 강의의 두 번째 그림은 y, x, z 순서를 씁니다.',
  'euler.code.compare': '비교용: 같은 각, 회전 순서 {order}({product}).',
};

export default ko;
