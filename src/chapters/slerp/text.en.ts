/** Text of the slerp chapter. */
const en = {
  'slerp.intro1':
    'Unit quaternions live on the unit sphere in 4D, and slerp walks along that sphere: from p to q on the great circle through both, at constant speed. The lecture proves its formula with one cross-section of the sphere; here that cross-section is live, next to a picture of the whole sphere and the teapot it turns.',
  'slerp.intro2':
    'Move t, change p or q, or drag along the arc of the circle: all three views follow the same s. New to pictures of S³? The warm-up under the controls flattens a circle, then a sphere, then S³ from a pole, one step at a time.',
  'slerp.view.all': 'All',
  'slerp.view.circle': 'Circle',
  'slerp.view.sphere': 'S³',
  'slerp.view.teapot': 'Teapot',
  'slerp.view.warmup': 'Warm-up',
  'slerp.circle.label':
    'The great circle through p and q: p, q, the interpolated s, the angle φ, and the parallelogram s = l₁p + l₂q with the heights h₁ and h₂',
  'slerp.circle.caption': 'Fig. 11.11 (b): the great circle through p and q',
  'slerp.circle.keySlerp': 'slerp at t = 0, 0.1, …, 1 (inside)',
  'slerp.circle.keyNlerp': 'nlerp at the same t (outside)',
  'slerp.circle.keyLerp': 'lerp at the same t, on the chord',
  'slerp.sphere.label':
    'The unit quaternions as a 3-sphere, stereographically projected into 3D: p, q, −p, −q, the slerp arc and s, and where ±1, ±i, ±j, ±k land',
  'slerp.sphere.caption': 'Fig. 11.11 (a): S³ projected from the pole {pole}',
  'slerp.legend.arc': 'slerp, a dot per 0.1 of t',
  'slerp.legend.rings': 'nlerp, same t',
  'slerp.legend.other': 'other way, to {name}',
  'slerp.legend.axes': 'turns about x, y, z',
  'slerp.legend.half': 'w = 0: half turns',
  'slerp.legend.pole': '{pole} → ∞, {centre} at the centre',
  'slerp.legend.poleValue': 'pole {value} → ∞',
  'slerp.frame.legend': 'S³ camera:',
  'slerp.frame.arc': 'Frame the p–q arc',
  'slerp.frame.all': 'Show the whole picture',
  'slerp.teapot.label': 'A teapot turned by s, between faint copies at p (left) and q (right)',
  'slerp.teapot.caption': 'Teapot at s, between p and q',
  'slerp.keys': 'Key orientations p and q',
  'slerp.presets': 'Or start from one of these:',
  'slerp.preset.default': '120° about (1, 1, 1)',
  'slerp.preset.half': '90° about y, t = ½',
  'slerp.preset.far': 'p·q < 0',
  'slerp.preset.near': 'p ≈ q',
  'slerp.preset.wide': 'Long way, φ = 150°',
  'slerp.t.label': 't (0 at p, 1 at q)',
  'slerp.play': 'Play',
  'slerp.pause': 'Pause',
  'slerp.step': 'Step t by 0.1',
  'slerp.play.hint': 'Play runs t from 0 to 1 in four seconds. You can also drag along the arc of the circle.',
  'slerp.play.reducedHint':
    'Your system asks for reduced motion, so Play steps t by 0.1 at a time. You can also drag along the arc of the circle.',
  'slerp.short.section': 'Shortest path',
  'slerp.short.flip':
    'p·q = {dot} < 0: q lies more than 90° from p on the 4D sphere. slerp goes to −q instead — the same orientation — so the path is the short arc (φ = {phi}). The red arc is the way it does not take.',
  'slerp.short.longOn':
    'p·q = {dot} < 0, and you asked for the long way: slerp goes to q as given, φ = {phi} > 90°. The red arc is the short way, to −q.',
  'slerp.short.toggle': 'Take the long way (do not negate q)',
  'slerp.short.turnsShort':
    'Short way (shown): the teapot turns θ = {theta}. The long way ends at the same orientation but turns 360° − θ = {other} the other way round.',
  'slerp.short.turnsLong':
    'Long way (shown): the teapot turns 360° − θ = {other} the other way round, and ends at the same orientation as the short way, which turns only θ = {theta}.',
  'slerp.short.longSame':
    'p·q ≥ 0, so q is already on p’s side: the long way is the same path here (θ = {theta}). It differs once p·q < 0.',
  'slerp.short.near': 'p·q ≥ 0: q is already on p’s side, and the path turns the teapot by θ = {theta}.',
  'slerp.proj.section': 'The 4D sphere in 3D',
  'slerp.proj.pole': 'Projection pole',
  'slerp.proj.auto': 'auto',
  'slerp.pole.auto': 'Chosen away from ±p and ±q, so that none of them goes to infinity',
  'slerp.pole.-1': 'w = −1: the identity lands at the centre, −1 goes to infinity',
  'slerp.pole.1': 'w = +1: the identity goes to infinity',
  'slerp.pole.i': 'i = (1, 0, 0, 0), the half turn about x, goes to infinity',
  'slerp.pole.-i': '−i = (−1, 0, 0, 0) goes to infinity',
  'slerp.pole.j': 'j = (0, 1, 0, 0), the half turn about y, goes to infinity',
  'slerp.pole.-j': '−j = (0, −1, 0, 0) goes to infinity',
  'slerp.pole.k': 'k = (0, 0, 1, 0), the half turn about z, goes to infinity',
  'slerp.pole.-k': '−k = (0, 0, −1, 0) goes to infinity',
  'slerp.proj.used': 'Pole {pole}: every point is seen from {value}.',
  'slerp.proj.usedAuto':
    'Chosen automatically: {pole}. It can jump as p and q move; pick a fixed pole to hold the picture still.',
  'slerp.proj.far': 'Close to the pole, so drawn as arrows off to infinity: {names}.',
  'slerp.proj.atPole': 'At the pole itself (its image is the point at infinity): {names}.',
  'slerp.proj.allNear': 'Every point shown is well away from the pole.',
  'slerp.proj.grid':
    'Faint guides: the circles of turns about x, y and z (red, green, blue; they meet at ±1), and in grey the sphere w = 0 of all half turns. ±1, ±i, ±j, ±k are named where they land. Every great circle of S³, the slerp path included, shows as a circle or a straight line. Drag to orbit.',
  'slerp.compare.legend': 'Compare with',
  'slerp.compare.nlerp': 'nlerp: the same arc at uneven speed (rings)',
  'slerp.compare.lerp': 'lerp: the straight chord, inside the sphere',
  'slerp.proof.section': 'Proof of spherical linear interpolation, with live numbers',
  'slerp.proof.hint':
    'The lecture calls the two keys q and r; here they are p and q. s is split by the parallelogram rule s = l₁p + l₂q (11.23). sin φ = h₁/l₁ and h₁ = sin(φ(1−t)) give l₁ (11.24), and likewise l₂ (11.25). Put into (11.23), they give slerp itself, (11.22).',
  'slerp.proof.fallback': 'p·q is so close to 1 that slerp uses its fallback: normalized lerp, l₁ = 1 − t, l₂ = t.',
  'slerp.proof.antipodal':
    'q = −p on the long way: every great circle through p also passes through −p, so the picture picks one, through p and a direction e₂ ⟂ p, and s = cos(πt)·p + sin(πt)·e₂.',
  'slerp.proof.arbitrary': 'q = ±p: many planes contain p and q, so the picture uses one of them.',
  'slerp.speed.section': 'Speed: slerp against nlerp and lerp',
  'slerp.speed.turnPlot': 'Rotation turned from p against t',
  'slerp.speed.normPlot': 'Length of lerp’s point against t',
  'slerp.speed.turnAxis': 'turned from p',
  'slerp.speed.normAxis': '‖lerp(t)‖',
  'slerp.speed.key.slerp': 'slerp: a straight line, constant angular speed',
  'slerp.speed.key.nlerp': 'nlerp: bends, slower at the ends, faster in the middle',
  'slerp.speed.key.lerp': '‖lerp‖: sags below 1',
  'slerp.speed.undefined': 'undefined',
  'slerp.speed.nowBoth':
    'At t = {t} the teapot has turned {slerp} by slerp and {nlerp} by nlerp. Angular speed now: slerp {rate} per unit of t (at every t), nlerp {nrate}.',
  'slerp.speed.now':
    'At t = {t} the teapot has turned {slerp} by slerp. Its angular speed is {rate} per unit of t, the same at every t.',
  'slerp.speed.norm':
    '‖lerp(t)‖ = {norm}; its lowest value, at t = ½, is cos(φ/2) = {min}. Divided by its length, lerp’s point becomes nlerp’s.',
  'slerp.speed.hint': 'Angles are rotation angles between orientations (angleBetween), counted along the path.',
  'slerp.speed.gapSmall':
    'The bend only shows for large angles. Here nlerp falls behind slerp by at most {gap} (at t = {t}), {share} of the whole turn: too little to see on the plot. It is plain on a path with φ near 150°:',
  'slerp.speed.gapPlain':
    'Here nlerp falls behind slerp by up to {gap} (at t = {t}), {share} of the whole turn: the bend is plain. That gap shrinks fast as φ gets smaller.',
  'slerp.near.section': 'When p ≈ q: sin φ → 0',
  'slerp.near.fallback':
    'slerp is using its fallback now: p·q > {threshold}, so it returns normalized lerp with l₁ = 1 − t = {l1} and l₂ = t = {l2}, and never divides by sin φ. This close, the two agree far below what a double can show.',
  'slerp.near.accurate':
    'sin φ is tiny, but φ comes from the stable 2·atan2(|p − q|, |p + q|) rather than acos(p·q), so using the formula as it stands loses no precision.',
  'slerp.near.normal':
    'sin φ = {sin} is far from zero, so the formula is used as it is. Try the “p ≈ q” example above.',
  'slerp.near.naive': 'A naive version that takes φ = acos(p·q) gets the same l₁ = {l1}, l₂ = {l2} here.',
  'slerp.near.naiveDigits':
    'A naive version that takes φ = acos(p·q) gets φ = {phi} rad instead of {stable} rad: near p·q = 1, acos keeps only about half the digits of φ (relative error {error}). Its l₁ = {l1}, l₂ = {l2}.',
  'slerp.near.naiveNaN':
    'A naive version that takes φ = acos(p·q) gets φ = {phi} here and divides 0 by 0: its l₁ and l₂ come out NaN.',
  'slerp.warm.section': 'Warm-up: flattening a sphere from its pole',
  'slerp.warm.step': 'Step',
  'slerp.warm.step.1': '1 · circle → line',
  'slerp.warm.step.2': '2 · sphere → plane',
  'slerp.warm.step.3': '3 · S³ → space',
  'slerp.warm.next': 'Next step',
  'slerp.warm.again': 'Start again',
  'slerp.warm.angle': 'α, the angle of u from the top',
  'slerp.warm.label':
    'Stereographic projection: the pole N at the bottom, a point u, and the straight line from N through u to u′, where u lands',
  'slerp.warm.text.1':
    'A circle, with its pole N at the bottom. Draw the straight line from N through a point u of the circle: u lands at u′, where that line crosses the line through the centre. The top lands on 0, the two side points stay where they are, and the closer u comes to N, the farther out u′ runs. N alone lands nowhere: it goes to infinity.',
  'slerp.warm.text.2':
    'One dimension up: a sphere, and the plane through its equator. The same straight line from N through u lands u on the plane. The top lands at the centre, the equator stays put, and every circle of latitude lands as a circle, the wider the nearer N. Again only N has no place: it goes to infinity.',
  'slerp.warm.text.3':
    'Once more up: S³, the unit quaternions (x, y, z, w), flattened into our 3D space from the pole −1. No one can draw that line in 4D, but the rule is the same: divide by 1 + the last coordinate. 1, no turn at all, lands at the centre; every half turn (w = 0) lands on the unit sphere; a turn by θ about an axis lands tan(θ/4) out along that axis. Here u turns by θ = 2α about x.',
  'slerp.warm.at': 'u′ lies {r} from the centre: tan(α/2) = {r}.',
  'slerp.warm.atPole': 'u is the pole N itself: it lands nowhere, at infinity.',
  'slerp.warm.turn': 'u turns by θ = 2α = {theta} about x, and lands tan(θ/4) = {r} out along x.',
  'slerp.warm.turnPole': 'u is −1, a full turn of 360°, the pole itself: it goes to infinity.',
  'slerp.warm.viewPole':
    'The S³ view above uses the pole {pole}, so {centre} sits at its centre. From the pole −1 it is this very picture.',
  'slerp.warm.viewPoleValue': 'The S³ view above uses the pole {value}. From the pole −1 it is this very picture.',
  'slerp.warm.usePole': 'Use the pole −1 in the S³ view',
  'slerp.prose1':
    'Fig. 11.11 (b) is the plane through 0, p and q, cut out of the 4D sphere: a great circle. p sits at angle 0, q at angle φ with cos φ = p·q, and s at angle φt. Split s along p and q and you get a parallelogram. Its side l₁ along p must lift s to the height h₁ = sin(φ(1−t)) above the line through 0 and q, so l₁ sin φ = h₁: that is the whole proof.',
  'slerp.prose2':
    'The stereographic view flattens all of S³ into 3D space the way a map flattens a globe: one point, the pole, goes to infinity, and every great circle becomes a circle or a straight line. q and −q are two points of the sphere but one orientation of the teapot. That double cover is why slerp checks the sign of p·q.',
  'slerp.prose3':
    'When p·q < 0, heading for q directly takes the long arc, more than 90° on the sphere. The teapot then spins 360° − θ the other way round instead of θ, and arrives at the same orientation. Negating q picks the short arc.',
  'slerp.prose4':
    'nlerp normalizes the straight chord, so its points land on the same arc, but equal steps of t bunch up at the ends. For small angles the difference is tiny, which is why games often use nlerp; only slerp turns at constant angular speed.',
  'slerp.code.flip': 'p·q = {dot} < 0: slerp turns to −q, the same orientation, the short way (as the page does).',
  'slerp.code.longThree':
    'p·q = {dot} < 0 and the long way is asked: slerpQuaternions always takes the short way, so the lecture’s formula is written out.',
  'slerp.code.longUnity':
    'p·q = {dot} < 0 and the long way is asked: Quaternion.Slerp always takes the short way, so the lecture’s formula is written out.',
  'slerp.code.antipodal':
    'q = −p: every great circle through p reaches q; the page goes through e₂, a quaternion perpendicular to p.',
} as const;

export default en;
export type SlerpKey = keyof typeof en;
