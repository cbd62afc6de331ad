import type { Texts } from '../../app/chapter';
import type { SlerpKey } from './text.en';

const ko: Texts<SlerpKey> = {
  'slerp.intro1':
    '단위 사원수(쿼터니언)는 4차원 단위 구(S³) 위에 있고, 구면 선형 보간(slerp)은 S³ 위를 따라 움직입니다. p에서 q까지, 두 점을 지나는 대원을 따라 일정한 속도로 갑니다. 강의에서는 S³의 단면 하나로 이 공식을 증명하는데, 여기서는 그 단면을 직접 움직여 보면서 S³ 전체의 그림과 그에 따라 회전하는 주전자를 함께 볼 수 있습니다.',
  'slerp.intro2':
    't를 움직이거나 p, q를 바꾸거나 원의 호를 따라 드래그해 보십시오. 세 화면이 모두 같은 s를 따라 움직입니다. S³ 그림이 처음이라면, 조작부 아래의 준비 단계에서 원, 구, S³ 순서로 하나씩 극에서 펼쳐 보십시오.',
  'slerp.view.all': '전체',
  'slerp.view.circle': '대원',
  'slerp.view.sphere': 'S³',
  'slerp.view.teapot': '주전자',
  'slerp.view.warmup': '준비 단계',
  'slerp.circle.label': 'p와 q를 지나는 대원: p, q, 보간된 s, 각 φ, 그리고 평행사변형 s = l₁p + l₂q와 그 높이 h₁, h₂',
  'slerp.circle.caption': '그림 11.11 (b): p와 q를 지나는 대원',
  'slerp.circle.keySlerp': 't = 0, 0.1, …, 1에서의 slerp (안쪽)',
  'slerp.circle.keyNlerp': '같은 t에서의 nlerp (바깥쪽)',
  'slerp.circle.keyLerp': '같은 t에서의 lerp (현 위)',
  'slerp.sphere.label':
    '단위 사원수 전체인 4차원 단위 구를 입체 사영으로 3차원에 옮긴 그림: p, q, −p, −q, slerp 호와 s, 그리고 ±1, ±i, ±j, ±k가 놓이는 곳',
  'slerp.sphere.caption': '그림 11.11 (a): 극 {pole}에서 입체 사영한 S³',
  'slerp.legend.arc': 'slerp: t가 0.1 늘 때마다 점 하나',
  'slerp.legend.rings': 'nlerp, 같은 t',
  'slerp.legend.other': '반대쪽 경로, 끝점 {name}',
  'slerp.legend.axes': 'x, y, z축 회전',
  'slerp.legend.half': 'w = 0: 반 바퀴 회전',
  'slerp.legend.pole': '{pole} → ∞, 중심에는 {centre}',
  'slerp.legend.poleValue': '극 {value} → ∞',
  'slerp.frame.legend': 'S³ 카메라:',
  'slerp.frame.arc': 'p–q 호에 맞추기',
  'slerp.frame.all': '전체 그림 보기',
  'slerp.teapot.label': 's 자세의 주전자와, 그 왼쪽과 오른쪽에 있는 p와 q 자세의 흐린 주전자',
  'slerp.teapot.caption': 's 자세의 주전자 (왼쪽 p, 오른쪽 q)',
  'slerp.keys': '키프레임 자세 p와 q',
  'slerp.presets': '아래 예제에서 시작해도 됩니다:',
  'slerp.preset.default': '(1, 1, 1) 축에 대한 120° 회전 보기',
  'slerp.preset.half': 'y축에 대한 90° 회전, t = ½ 보기',
  'slerp.preset.far': 'p·q < 0인 경우 보기',
  'slerp.preset.near': 'p ≈ q인 경우 보기',
  'slerp.preset.wide': '긴 경로로 φ = 150° 보기',
  'slerp.t.label': 't (0이면 p, 1이면 q)',
  'slerp.play': '재생',
  'slerp.pause': '일시 정지',
  'slerp.step': 't를 0.1씩 늘리기',
  'slerp.play.hint': '재생을 누르면 t가 4초 동안 0에서 1까지 움직입니다. 원의 호를 따라 드래그해도 됩니다.',
  'slerp.play.reducedHint':
    '시스템에서 움직임 줄이기를 켜 두었기 때문에 재생 버튼은 t를 0.1씩 올립니다. 원의 호를 따라 드래그해도 됩니다.',
  'slerp.short.section': '최단 경로',
  'slerp.short.flip':
    'p·q = {dot} < 0입니다. 4차원 단위 구 위에서 q가 p로부터 90°보다 멀리 있다는 뜻입니다. 그래서 slerp는 q 대신 같은 자세를 나타내는 −q로 가고, 경로는 짧은 호가 됩니다(φ = {phi}). 빨간 호는 택하지 않은 쪽 경로입니다.',
  'slerp.short.longOn':
    'p·q = {dot} < 0인데 긴 경로를 선택했습니다. slerp는 주어진 q 그대로 가므로 φ = {phi} > 90°입니다. 빨간 호가 −q로 가는 짧은 경로입니다.',
  'slerp.short.toggle': '긴 경로로 가기 (q의 부호를 바꾸지 않음)',
  'slerp.short.turnsShort':
    '짧은 경로(현재): 주전자가 θ = {theta} 회전합니다. 긴 경로로 가도 같은 자세에 도착하지만, 반대 방향으로 360° − θ = {other} 돌아갑니다.',
  'slerp.short.turnsLong':
    '긴 경로(현재): 주전자가 반대 방향으로 360° − θ = {other} 돌아서, θ = {theta} 도는 짧은 경로와 같은 자세에 도착합니다.',
  'slerp.short.longSame':
    'p·q ≥ 0이므로 q가 이미 p 쪽에 있습니다. 여기서는 긴 경로도 같은 경로입니다(θ = {theta}). p·q < 0일 때부터 차이가 생깁니다.',
  'slerp.short.near': 'p·q ≥ 0: q가 이미 p 쪽에 있고, 이 경로로 주전자는 θ = {theta} 회전합니다.',
  'slerp.proj.section': '4차원 단위 구를 3차원으로',
  'slerp.proj.pole': '사영의 극',
  'slerp.proj.auto': '자동',
  'slerp.pole.auto': '±p, ±q에서 멀리 떨어진 극을 골라 어느 점도 무한대로 가지 않게 합니다',
  'slerp.pole.-1': 'w = −1: 항등 사원수가 중심에 오고, 무한대로 가는 점은 −1입니다',
  'slerp.pole.1': 'w = +1: 항등 사원수가 무한대로 갑니다',
  'slerp.pole.i': 'i = (1, 0, 0, 0), 곧 x축에 대한 반 바퀴 회전이 무한대로 갑니다',
  'slerp.pole.-i': '−i = (−1, 0, 0, 0) 점이 무한대로 갑니다',
  'slerp.pole.j': 'j = (0, 1, 0, 0), 곧 y축에 대한 반 바퀴 회전이 무한대로 갑니다',
  'slerp.pole.-j': '−j = (0, −1, 0, 0) 점이 무한대로 갑니다',
  'slerp.pole.k': 'k = (0, 0, 1, 0), 곧 z축에 대한 반 바퀴 회전이 무한대로 갑니다',
  'slerp.pole.-k': '−k = (0, 0, −1, 0) 점이 무한대로 갑니다',
  'slerp.proj.used': '극 {pole}: 모든 점을 {value}에서 사영합니다.',
  'slerp.proj.usedAuto':
    '자동으로 고른 극: {pole}. p와 q가 움직이면 극이 바뀌어 그림이 튈 수 있습니다. 그림을 고정하려면 극을 직접 고르십시오.',
  'slerp.proj.far': '극에 가까워서 무한대로 향하는 화살표로 그린 점: {names}.',
  'slerp.proj.atPole': '극 위에 있는 점(사영하면 무한원점): {names}.',
  'slerp.proj.allNear': '표시된 점은 모두 극에서 충분히 떨어져 있습니다.',
  'slerp.proj.grid':
    '흐린 보조선: x, y, z축에 대한 회전들이 이루는 원(빨강, 초록, 파랑, ±1에서 만남)과, 모든 반 바퀴 회전이 모인 구 w = 0(회색)입니다. ±1, ±i, ±j, ±k는 놓이는 곳에 이름을 붙였습니다. slerp 경로를 포함해 S³의 대원은 모두 원이나 직선으로 보입니다. 드래그해서 시점을 돌려 보십시오.',
  'slerp.compare.legend': '비교 대상',
  'slerp.compare.nlerp': 'nlerp(정규화 선형 보간): 같은 호, 고르지 않은 속도 (고리 표시)',
  'slerp.compare.lerp': 'lerp(선형 보간): S³ 안쪽을 지나는 직선 현',
  'slerp.proof.section': '구면 선형 보간의 증명과 실시간 값',
  'slerp.proof.hint':
    '강의에서는 두 키프레임을 q와 r이라 부르는데, 여기서는 p와 q입니다. 식 (11.23)의 평행사변형 법칙 s = l₁p + l₂q에 따라 s를 p 방향과 q 방향으로 분해합니다. sin φ = h₁/l₁이고 h₁ = sin(φ(1−t))이므로 식 (11.24)의 l₁ 값을 얻고, 식 (11.25)의 l₂ 값도 같은 방법으로 구합니다. 두 값을 식 (11.23)에 넣으면 slerp 공식인 식 (11.22)에 이릅니다.',
  'slerp.proof.fallback': 'p·q가 1에 너무 가까워서 slerp가 대체 계산으로 nlerp를 씁니다(l₁ = 1 − t, l₂ = t).',
  'slerp.proof.antipodal':
    '긴 경로에서 q = −p인 경우: p를 지나는 대원은 모두 −p도 지나므로, 그림에서는 p와 e₂(p에 수직인 방향)가 펼치는 평면의 대원 하나를 골라 s = cos(πt)·p + sin(πt)·e₂ 식으로 계산합니다.',
  'slerp.proof.arbitrary': 'q = ±p: p와 q를 포함하는 평면이 여러 개이므로 그림에서는 그중 하나를 씁니다.',
  'slerp.speed.section': '속도: slerp, nlerp, lerp 비교',
  'slerp.speed.turnPlot': 't에 따라 p에서부터 회전한 각',
  'slerp.speed.normPlot': 't에 따른 lerp 점의 크기',
  'slerp.speed.turnAxis': 'p에서 회전한 각',
  'slerp.speed.normAxis': '‖lerp(t)‖',
  'slerp.speed.key.slerp': 'slerp: 직선, 각속도 일정',
  'slerp.speed.key.nlerp': 'nlerp: 휘어짐, 양 끝에서 느리고 가운데서 빠름',
  'slerp.speed.key.lerp': '‖lerp‖: 1보다 작아짐',
  'slerp.speed.undefined': '정의되지 않음',
  'slerp.speed.nowBoth':
    't = {t}에서 주전자는 slerp로 {slerp}, nlerp로 {nlerp} 회전했습니다. 현재 각속도: slerp는 t 한 단위당 {rate}(모든 t에서 같음), nlerp는 {nrate}입니다.',
  'slerp.speed.now':
    't = {t}에서 주전자는 slerp로 {slerp} 회전했습니다. 각속도는 t 한 단위당 {rate}이며, 모든 t에서 같습니다.',
  'slerp.speed.norm':
    '‖lerp(t)‖ = {norm}입니다. 가장 작은 값은 t = ½일 때의 cos(φ/2) = {min}입니다. lerp의 점을 그 크기로 나누면 nlerp의 점이 됩니다.',
  'slerp.speed.hint': '각은 두 자세 사이의 회전각(angleBetween)이며, 경로를 따라 잽니다.',
  'slerp.speed.gapSmall':
    '휘어짐은 각이 클 때만 눈에 띕니다. 이 경로에서 nlerp가 slerp보다 뒤처지는 각은 최대 {gap}입니다(t = {t}). 전체 회전 중 비율로는 {share}이므로 그래프에서 알아보기에는 너무 작습니다. φ가 150°에 가까운 경로에서는 뚜렷하게 보입니다:',
  'slerp.speed.gapPlain':
    '이 경로에서 nlerp가 slerp보다 뒤처지는 각은 최대 {gap}입니다(t = {t}). 전체 회전 중 비율로는 {share}이므로 휘어짐이 뚜렷합니다. 이 차이는 φ가 작아지면 빠르게 줄어듭니다.',
  'slerp.near.section': 'p ≈ q일 때: sin φ → 0',
  'slerp.near.fallback':
    '지금 slerp는 대체 계산을 쓰고 있습니다. p·q > {threshold}이므로 nlerp를 돌려주고(l₁ = 1 − t = {l1}, l₂ = t = {l2}), sin φ로 나누지 않습니다. 이렇게 가까우면 두 결과의 차이는 배정밀도 실수로 나타낼 수 있는 것보다도 훨씬 작습니다.',
  'slerp.near.accurate':
    'sin φ가 아주 작지만, φ를 acos(p·q)가 아니라 안정적인 2·atan2(|p − q|, |p + q|)로 구하므로 공식을 그대로 써도 정밀도를 잃지 않습니다.',
  'slerp.near.normal':
    'sin φ = {sin}이므로 0에서 충분히 멀어, 공식을 그대로 씁니다. 위의 “p ≈ q인 경우 보기” 버튼을 눌러 보십시오.',
  'slerp.near.naive': 'φ = acos(p·q)로 계산하는 단순한 구현도 여기서는 같은 값을 얻습니다(l₁ = {l1}, l₂ = {l2}).',
  'slerp.near.naiveDigits':
    'φ = acos(p·q)로 계산하는 단순한 구현은 φ = {stable}라디안 대신 {phi}라디안을 얻습니다. p·q가 1에 가까우면 acos는 φ의 유효 숫자를 절반쯤 잃습니다(상대 오차 {error}). 이때 l₁ = {l1}, l₂ = {l2}입니다.',
  'slerp.near.naiveNaN':
    'φ = acos(p·q)로 계산하는 단순한 구현은 여기서 φ = {phi}인 값을 얻고 분자와 분모가 모두 0인 나눗셈을 하게 되어, l₁, l₂ 모두 NaN이 됩니다.',
  'slerp.warm.section': '준비 단계: 극에서 구를 펼치기',
  'slerp.warm.step': '단계',
  'slerp.warm.step.1': '1 · 원 → 직선',
  'slerp.warm.step.2': '2 · 구 → 평면',
  'slerp.warm.step.3': '3 · S³ → 공간',
  'slerp.warm.next': '다음 단계로 가기',
  'slerp.warm.again': '처음부터 다시 하기',
  'slerp.warm.angle': 'α: 맨 위에서 잰 u의 각',
  'slerp.warm.label': '입체 사영: 아래쪽의 극 N, 점 u, 그리고 N에서 u를 지나 u가 놓이는 점 u′까지 그은 직선',
  'slerp.warm.text.1':
    '아래쪽에 극 N이 있는 원입니다. N에서 원 위의 점 u를 지나는 직선을 그으면, 그 직선이 중심을 지나는 가로선과 만나는 곳 u′에 u가 놓입니다. 맨 위의 점은 0에, 양옆의 두 점은 제자리에 놓이고, u가 N에 가까워질수록 u′는 멀리 달아납니다. N만은 놓일 곳이 없어 무한대로 갑니다.',
  'slerp.warm.text.2':
    '한 차원 올라가면 구와, 그 적도를 지나는 평면입니다. N에서 u를 지나는 같은 직선이 u를 평면 위에 놓습니다. 맨 위의 점은 중심에, 적도는 제자리에 놓이고, 위도선은 모두 원으로 놓이는데 N에 가까울수록 큰 원이 됩니다. 이번에도 N만 놓일 곳이 없어 무한대로 갑니다.',
  'slerp.warm.text.3':
    '한 번 더 올라가면, 단위 사원수 (x, y, z, w) 전체가 이루는 4차원 단위 구를 극 −1에서 우리의 3차원 공간으로 펼칩니다. 4차원에서 그 직선을 그릴 수는 없지만 규칙은 같습니다. 나머지 좌표를 1 + (마지막 좌표)로 나눕니다. 회전이 전혀 없는 항등 사원수는 중심에, 모든 반 바퀴 회전은(w = 0) 단위 구면 위에 놓이고, 어떤 축에 대해 θ만큼 도는 회전은 그 축 방향으로 tan(θ/4)만큼 떨어진 곳에 놓입니다. 여기서 u는 x축에 대해 θ = 2α만큼 도는 회전입니다.',
  'slerp.warm.at': 'u′는 중심에서 {r} 떨어져 있습니다. tan(α/2) = {r}입니다.',
  'slerp.warm.atPole': 'u가 바로 극 N입니다. 놓일 곳이 없어 무한대로 갑니다.',
  'slerp.warm.turn': 'u는 x축에 대해 θ = 2α = {theta} 회전하고, x축 방향으로 tan(θ/4) = {r}인 곳에 놓입니다.',
  'slerp.warm.turnPole': 'u는 360° 한 바퀴 회전인 −1, 곧 극 자신이므로 무한대로 갑니다.',
  'slerp.warm.viewPole':
    '위의 S³ 화면은 극 {pole}에서 사영한 그림이며, 중심에 놓인 점은 {centre}입니다. 극 −1에서 사영하면 바로 이 그림이 됩니다.',
  'slerp.warm.viewPoleValue':
    '위의 S³ 화면은 극 {value}에서 사영한 그림입니다. 극 −1에서 사영하면 바로 이 그림이 됩니다.',
  'slerp.warm.usePole': 'S³ 화면을 극 −1에서 보기',
  'slerp.prose1':
    '그림 11.11 (b)는 4차원 단위 구를 0, p, q를 지나는 평면으로 자른 단면, 즉 대원입니다. p는 각 0에, q는 cos φ = p·q인 각 φ에, s는 각 φt에 있습니다. s를 p 방향과 q 방향으로 분해하면 평행사변형이 생깁니다. 길이가 l₁인 p 방향의 변이 s를 원점과 q를 잇는 직선에서 높이 h₁ = sin(φ(1−t))만큼 들어 올려야 하므로 l₁ sin φ = h₁입니다. 증명은 이것이 전부입니다.',
  'slerp.prose2':
    '입체 사영은 지도가 지구본을 평면에 펼치듯 S³ 전체를 3차원 공간에 펼칩니다. 극이라는 한 점만 무한대로 가고, 대원은 모두 원이나 직선이 됩니다. q와 −q는 S³ 위의 서로 다른 두 점이지만 주전자의 자세로는 같습니다. 이 이중 피복 때문에 slerp는 p·q의 부호를 확인합니다.',
  'slerp.prose3':
    'p·q < 0일 때 q로 바로 가면 S³ 위에서 90°보다 긴 호를 지나게 됩니다. 그러면 주전자는 θ 대신 반대 방향으로 360° − θ를 돌아서 같은 자세에 도착합니다. q의 부호를 바꾸면 짧은 호를 택하게 됩니다.',
  'slerp.prose4':
    'nlerp는 직선 현을 정규화하므로 점들이 같은 호 위에 놓이지만, t를 같은 간격씩 늘려도 점들이 양 끝에 몰립니다. 각이 작으면 차이가 아주 작아서 게임에서는 nlerp를 많이 쓰지만, 각속도가 일정한 것은 slerp뿐입니다.',
  'slerp.code.flip': 'p·q = {dot} < 0이므로 slerp는 같은 자세인 −q를 향해 짧은 경로로 갑니다(화면과 같습니다).',
  'slerp.code.longThree':
    'p·q = {dot} < 0이고 긴 경로를 골랐습니다. slerpQuaternions는 항상 짧은 경로를 택하므로 강의의 식을 직접 씁니다.',
  'slerp.code.longUnity':
    'p·q = {dot} < 0이고 긴 경로를 골랐습니다. Quaternion.Slerp는 항상 짧은 경로를 택하므로 강의의 식을 직접 씁니다.',
  'slerp.code.antipodal':
    'q = −p이면 p를 지나는 모든 대원이 q에 닿습니다. 화면은 p와 p에 수직인 사원수 e₂의 평면에 놓인 대원을 따라갑니다.',
};

export default ko;
