import type { Texts } from '../../app/chapter';
import type { GimbalKey } from './text.en';

const ko: Texts<GimbalKey> = {
  'gimbal.intro1':
    '짐벌은 고리 세 개가 서로 안에 끼워진 장치로, 각 고리는 자기 축을 중심으로 돌고 주전자는 가장 안쪽 고리에 고정되어 있습니다. 오일러 각 세 개가 세 고리의 회전각을 정하고, 세 회전을 곱하면 하나의 회전 행렬이 됩니다. 가장 바깥 고리가 맨 왼쪽 행렬, 가장 안쪽 고리가 맨 오른쪽 행렬입니다.',
  'gimbal.intro2':
    '가운데 고리를 ±90°까지 돌리면 바깥 고리와 안쪽 고리가 같은 직선을 중심으로 돌게 됩니다. 두 각이 같은 일을 하게 되어 돌릴 수 있는 방향 하나, 곧 자유도 하나를 잃습니다. 이것이 짐벌 락입니다.',
  'gimbal.view.both': '둘 다',
  'gimbal.view.rig': '짐벌',
  'gimbal.view.quat': '사원수',
  'gimbal.view.rigLabel': '{order} 순서로 배치한 세 고리의 짐벌과 가장 안쪽 고리 안의 주전자',
  'gimbal.view.quatLabel': '같은 주전자를 사원수(쿼터니언)로 회전한 모습. 드래그하면 돌릴 수 있습니다',
  'gimbal.view.rigCaption': '{order} · 오일러 각',
  'gimbal.view.rigCaptionQuat': '{order} · q에서 다시 구한 각',
  'gimbal.view.quatCaption': '{q}',
  'gimbal.scene.lostNote': '축 하나',
  'gimbal.scene.blocked': '막힌 축: 어느 고리로도 돌릴 수 없음',
  'gimbal.scene.legendLock': '빨간 고리: {inner}축이 이 고리를 가리키면(±{outer}축 방향) 짐벌 락이 걸립니다',
  'gimbal.scene.legendTrace': '청록색 선: slerp를 따라 {inner}축이 지나가는 길',
  'gimbal.rig': '짐벌 구성',
  'gimbal.order': '회전 순서',
  'gimbal.ring.0': '가장 바깥 고리: 고정축(월드 축)인 {axis}축을 중심으로 {angle} = {value}',
  'gimbal.ring.1': '가운데 고리: 바깥 고리에 실려 {axis}축을 중심으로 {angle} = {value} — ±90°에서 락이 걸리는 각',
  'gimbal.ring.2': '가장 안쪽 고리(주전자 고정): {axis}축을 중심으로 {angle} = {value}',
  'gimbal.extrinsic':
    '{order} 순서는 고정축 기준의 회전(외재적 회전)입니다. 이 순서의 행렬은 {twin} 순서의 행렬과 같은 {product}이므로, 짐벌은 {twin} 순서로 구성합니다. 이때도 가장 바깥 고리가 맨 왼쪽 행렬입니다.',
  'gimbal.angles': '오일러 각',
  'gimbal.angle.x': 'α, x축 회전각',
  'gimbal.angle.y': 'β, y축 회전각',
  'gimbal.angle.z': 'γ, z축 회전각',
  'gimbal.drive': '락으로 보내기 ({angle} → 90°)',
  'gimbal.stop': '멈춤',
  'gimbal.badge.locked': '짐벌 락',
  'gimbal.badge.near': '락 근처: {angle} 각이 {target}까지 {off} 남음',
  'gimbal.status.locked': '짐벌 락: 가운데 각 {angle} = {value}.',
  'gimbal.status.near':
    '락 근처: {angle} 각이 {target}에서 {near}° 이내입니다({off} 차이). 조금만 돌려도 가장 바깥 고리와 가장 안쪽 고리가 크게 돌아야 합니다.',
  'gimbal.status.free':
    '정상: 가운데 각 {angle} 값이 ±90°에서 {off} 떨어져 있고, 세 고리가 서로 다른 세 축을 중심으로 회전합니다.',
  'gimbal.lock': '고리 둘, 축 하나',
  'gimbal.lock.text':
    '이제 바깥 고리({outer}축)와 안쪽 고리({inner}축)가 같은 직선을 중심으로 회전합니다. 각 {a}, {c} 하나하나는 더 이상 의미가 없고, {combo} = {value}만 남습니다.',
  'gimbal.lock.notYet':
    '락이 아닐 때는 바깥 고리({outer}축)와 안쪽 고리({inner}축)가 서로 다른 축을 중심으로 회전합니다. 가운데 각 {angle} 값을 90°까지 보내서 두 축이 겹치는 것을 보십시오.',
  'gimbal.turn': '{angle} 각을 {delta}만큼 바꾸기',
  'gimbal.turn.same': '락 상태에서는 두 버튼이 주전자를 완전히 똑같이 움직입니다. 고리 하나가 쓸모없어진 셈입니다.',
  'gimbal.turn.different': '락이 아닐 때는 두 버튼이 주전자를 서로 다른 축을 중심으로 돌립니다.',
  'gimbal.blocked':
    '짐벌 그림에 화살표로 표시한 {axis} 방향의 축은 막힌 축입니다. 어느 고리로도 이 축을 중심으로 주전자를 돌릴 수 없습니다. 이 축에 대해 {probe}만 돌리려 해도 오일러 각이 크게 튀어야 합니다. 짐벌이 어느 쪽을 택하든 가장 바깥 각과 가장 안쪽 각 가운데 하나는 최소 {least} 바뀌어야 합니다.',
  'gimbal.table.angle': '각',
  'gimbal.table.now': '현재',
  'gimbal.table.after': '회전 후',
  'gimbal.table.change': '변화량',
  'gimbal.quat': '비교: 사원수',
  'gimbal.quat.slerp': '이 자세를 지나는 slerp 재생',
  'gimbal.quat.back': '오일러 각으로 돌아가기',
  'gimbal.quat.t': 'slerp의 t',
  'gimbal.quat.driving':
    '지금은 사원수가 주전자를 움직입니다. 막힌 축(어느 고리로도 돌릴 수 없는 축)을 중심으로 이 자세 앞뒤 {span}°씩 주전자를 일정한 속도로 돌립니다. 락에 가장 가까이 갈 때의 거리는 {closest}입니다. 짐벌은 q에서 다시 구한 오일러 각을 따라갑니다.',
  'gimbal.quat.idle':
    'slerp는 막힌 축을 중심으로 이 자세 앞뒤 {span}°씩 주전자를 돌리며, 락에서 {closest} 떨어진 곳을 지납니다.',
  'gimbal.quat.q': 'q',
  'gimbal.quat.euler': '오일러 각',
  'gimbal.quat.readBack': 'q에서 다시 구한 오일러 각 (quatToEuler):',
  'gimbal.quat.readBackLocked':
    'q에서 다시 구한 오일러 각 (quatToEuler는 짐벌 락을 알리고 가장 안쪽 각을 0 값으로 둡니다):',
  'gimbal.quat.scipy':
    'SciPy는 락 상태에서 소문자 순서를 반대쪽부터 읽으므로, 가장 안쪽 각 대신 가장 바깥 각인 {angle} 쪽을 0 값으로 둡니다.',
  'gimbal.quat.dragHint':
    '사원수 화면의 주전자를 드래그하면 자유롭게 돌릴 수 있습니다. 주전자는 매끄럽게 돌고, 짐벌은 사원수에서 다시 구한 오일러 각을 따라갑니다.',
  'gimbal.matrix': '회전 행렬',
  'gimbal.matrixHint': '곱하는 순서대로 적었습니다. 맨 왼쪽이 가장 바깥 고리, 맨 오른쪽이 가장 안쪽 고리입니다.',
  'gimbal.collapsed': '락에서 단순해진 행렬',
  'gimbal.collapsed.hint':
    '락 상태에서는 모든 성분이 0, ±1, 또는 {combo}의 ±sin, ±cos입니다. 가장 바깥 각과 가장 안쪽 각은 이 조합으로 묶여서만 의미가 있습니다.',
  'gimbal.collapsed.waiting':
    '락이 아닙니다. 가운데 각 {angle} 값이 +90°에 이르면 이 행렬은 {comboPlus}에만, −90°에 이르면 {comboMinus}에만 의존합니다.',
  'gimbal.chart': 'slerp를 따라가며',
  'gimbal.chart.label': '그래프: t = 0에서 1까지 slerp를 따라가며 다시 구한 오일러 각과 사원수의 네 성분',
  'gimbal.chart.euler': '다시 구한 오일러 각 (°)',
  'gimbal.chart.quat': '사원수 성분',
  'gimbal.chart.note':
    '사원수는 표본 하나마다 똑같이 {quat}씩 회전합니다. 가장 바깥 각과 가장 안쪽 각은 이웃한 두 표본 사이에서 최대 {euler}까지 바뀝니다. 락에서는 값이 튀고, 락 근처에서는 짧은 사이에 크게 바뀝니다.',
  'gimbal.prose.heading': '자유도 하나가 사라지는 이유',
  'gimbal.prose1':
    '강의 예제는 R = Rx(α)·Ry(β)·Rz(γ)입니다. β = 90°일 때 cos β = 0, sin β = 1이므로 가운데 행렬이 고정된 행렬이 되고, 곱을 전개하면 sin(α + γ)와 cos(α + γ)만 남습니다. α를 10° 바꾸든 γ를 10° 바꾸든 같은 행렬이 나옵니다.',
  'gimbal.prose2':
    '짐벌을 보면 그 이유를 알 수 있습니다. β = 90°에서 가운데 고리가 안쪽 고리의 축을 바깥 고리의 축 위로 옮겨 놓습니다. 바깥 고리와 가운데 고리가 한 평면에 놓이고, 바깥 고리를 돌리든 안쪽 고리를 돌리든 주전자는 같은 직선을 중심으로 회전합니다.',
  'gimbal.prose3':
    '어떤 조합이 남는지는 회전 순서와 가운데 각의 부호에 달려 있습니다. XYZ, YZX, ZXY에서는 +90°에서 합, −90°에서 차가 남고, 나머지 세 순서는 반대입니다. 어느 순서든 락이 걸리는 것은 가운데 행렬의 각입니다. YXZ라면 x축 회전각 α입니다.',
  'gimbal.prose4':
    '자세 자체에는 아무 문제가 없고, 세 각으로 나타내는 방법만 무너집니다. 사원수에는 이런 특이한 자세가 없으므로, slerp는 주전자를 락 자세를 지나 매끄럽게 움직이고 그 사원수에서 다시 구한 오일러 각만 튑니다.',
  'gimbal.code.readBack':
    '사원수에서 다시 읽은 오일러 각(도)입니다. 짐벌 락에서는 화면과 같이 {axis}축 각을 0 값으로 둡니다(락에서는 두 각의 합이나 차만 정해지기 때문입니다).',
  'gimbal.code.slerp': '사원수가 자세를 정합니다. 막힌 축에 대한 구면 선형 보간(slerp), t = {t}:',
};

export default ko;
