/** Text of the chapter "3D rotation through quaternions". */
const en = {
  'rotation.intro1':
    'To turn a vector p about an axis u by an angle θ, write both as quaternions. p becomes the pure quaternion (p, 0); the rotation becomes the unit quaternion q = (sin(θ/2)·u, cos(θ/2)). Multiply out q p q*: its imaginary part is the turned vector p′.',
  'rotation.intro2':
    'Drag the tip of the arrow u, type the axis and p, or change θ. Add a second rotation r to see two rotations become one product, and take θ past 360° to watch q turn into −q while the teapot comes back to where it started.',
  'rotation.view.rotation': 'Rotation',
  'rotation.view.compose': 'Composition',
  'rotation.view.composeSwapped': 'rq and qr',
  'rotation.view.cover': 'Double cover',
  'rotation.scene.label':
    'The vector p turned about the axis u by θ: p, p′, the circle p sweeps and the teapot, with u drawn as an arrow whose tip can be dragged',
  'rotation.dial.label':
    'The half angle: q on the unit circle through the quaternions 1 and u at θ/2, and around it the teapot’s turn θ',
  'rotation.turn.heading': 'The angle θ',
  'rotation.turn.angle': 'Angle θ about u',
  'rotation.turn.sweep': 'Turn p from 0° to θ',
  'rotation.turn.twice': 'Two full turns, 0° to 720°',
  'rotation.turn.stop': 'Stop',
  'rotation.try.heading': 'Try',
  'rotation.try.example': '90° about z',
  'rotation.try.flip': 'Flip to (−u, −θ)',
  'rotation.try.away': 'Change θ by a full turn (θ = {angle})',
  'rotation.try.hint': 'Flipping keeps every number of q; a full turn more or less gives −q and leaves p′ where it is.',
  'rotation.axis.heading': 'The axis u',
  'rotation.axis.legend': 'Components of the axis',
  'rotation.axis.drag': 'Or drag the round tip of the arrow u in the view.',
  'rotation.axis.unit': 'u is already a unit vector.',
  'rotation.axis.note': 'This axis has length {length}, not 1. It is divided by its length: u = {unit}.',
  'rotation.p.heading': 'The vector p',
  'rotation.p.legend': 'Components of p',
  'rotation.p.hint': 'p is written as the pure quaternion (p, 0). Each component from −5 to 5.',
  'rotation.p.onAxis': 'p lies on the axis, so the rotation leaves it where it is.',
  'rotation.field.x': 'x',
  'rotation.field.y': 'y',
  'rotation.field.z': 'z',
  'rotation.error.number': 'Type a number in each of the three fields.',
  'rotation.error.zeroAxis': 'An axis of length 0 points nowhere, and it cannot be divided by its length.',
  'rotation.error.zeroP': 'p = 0 stays where it is under every rotation: there is nothing to turn.',
  'rotation.error.range': 'Use components from {min} to {max}.',
  'rotation.error.kept': 'Kept {value}.',
  'rotation.r.heading': 'A second rotation r',
  'rotation.r.toggle': 'Turn again by r after q',
  'rotation.r.legend': 'Second rotation',
  'rotation.r.axisLegend': 'Components of the axis uᵣ',
  'rotation.r.angle': 'Angle θᵣ about uᵣ',
  'rotation.r.unit': 'uᵣ is already a unit vector.',
  'rotation.r.note': 'This axis has length {length}, not 1. It is divided by its length: uᵣ = {unit}.',
  'rotation.order.legend': 'Combined rotation',
  'rotation.order.rq': 'rq: q first, then r',
  'rotation.order.qr': 'qr: r first, then q',
  'rotation.order.hint': 'The lecture’s composition is rq. Choose qr to compare the product taken the other way round.',
  'rotation.q.heading': 'From u and θ to q',
  'rotation.q.lead': 'The teapot turns by θ, but q is built from half of it:',
  'rotation.product.heading': 'The rotated vector: q p q* (Eq. 11.15)',
  'rotation.product.lead': 'p as the quaternion (p, 0), the product q p, and then (q p) q*:',
  'rotation.product.real':
    'Its real part is {w}: q p q* is a pure quaternion again, and its imaginary part (marked) is the rotated vector p′ = {v}.',
  'rotation.product.onAxis': 'Here p lies on the axis: q p q* gives p back unchanged.',
  'rotation.compose.heading': 'Composition: r after q',
  'rotation.compose.none': 'There is no second rotation yet.',
  'rotation.compose.add': 'Add a second rotation r',
  'rotation.compose.lead':
    'Turn p′ = q p q* by r. Each line below is multiplied out as it is written, and all three give the same (p″, 0):',
  'rotation.compose.conj':
    'The conjugate of a product is the product of the conjugates the other way round: q* r* = (rq)*.',
  'rotation.compose.result': 'One quaternion, rq, does both: it turns p to p″ = {v}, with q acting first.',
  'rotation.compare.heading': 'The other order: qr',
  'rotation.compare.caption': 'The two products and where each one takes p',
  'rotation.compare.product': 'Product',
  'rotation.compare.quat': 'Quaternion',
  'rotation.compare.result': 'p turned by it',
  'rotation.compare.differ':
    'rq and qr are different rotations: the teapot’s two poses are {apart} apart. Quaternion multiplication does not commute, and neither do rotations.',
  'rotation.compare.same':
    'Here rq and qr are the same rotation (for instance, both turn about one line): for these two the order happens not to matter.',
  'rotation.compare.hint': 'Choose qr under “Combined rotation” to compare it with the product the other way round.',
  'rotation.cover.heading': 'The double cover',
  'rotation.cover.flip': 'About −u by −θ: both signs change, and they cancel in q.',
  'rotation.cover.neg': '−q turns p the same way: the sign appears twice in (−q) p (−q)*.',
  'rotation.cover.away': 'A full turn away, at θ = {angle}, q becomes −q:',
  'rotation.cover.readBack':
    'Read back from q alone (toAxisAngle), the rotation is {angle} about {axis}. q does not remember whether it came from (u, θ) or from (−u, −θ).',
  'rotation.cover.zero': 'θ = 0: q = 1, no rotation at all.',
  'rotation.cover.less': 'Less than a full turn. θ = {away} would give −q and the same pose.',
  'rotation.cover.full':
    'One full turn: the teapot and p are back where they started, yet q = −1. Both 1 and −1 mean no rotation.',
  'rotation.cover.past':
    'More than a full turn: the teapot is where θ = {away} puts it, but q is the negative of that angle’s quaternion.',
  'rotation.cover.double': 'Two full turns: q is back to 1, and the teapot is where it started.',
  'rotation.caption': 'teapot: {name} = {q}',
  'rotation.prose1':
    'q is built from half the angle. When the teapot has turned once, θ = 360°, q has gone only half way round its circle, to −1; it takes θ = 720° to bring q back to 1. The dial beside the view draws both turns.',
  'rotation.prose2':
    'A turn by −θ about −u is the same motion as a turn by θ about u. In q the two sign changes cancel, because sin(−θ/2)·(−u) = sin(θ/2)·u and cos(−θ/2) = cos(θ/2). “Flip to (−u, −θ)” turns the arrows round while every number of q stays.',
  'rotation.prose3':
    'q and −q are the same rotation: in q p q* the sign appears twice and cancels. Every rotation has exactly two unit quaternions, on opposite sides of the 4D unit sphere S³ — the double cover.',
  'rotation.prose4':
    'Turning p′ = q p q* by r gives r(q p q*)r* = (rq) p (q* r*) = (rq) p (rq)*: the combined rotation is the single quaternion rq, read from right to left, q first. Quaternion multiplication does not commute, so qr, which turns by r first, usually lands somewhere else.',
  'rotation.code.unityMirror':
    'Unity is left-handed (z mirrored): a vector (x, y, z) is (x, y, −z) there, and a turn about an axis is a turn about the mirrored axis by the opposite angle.',
  'rotation.code.q': 'q = (sin(θ/2)·u, cos(θ/2)), u the axis made unit length:',
  'rotation.code.sandwich': 'p′ = q p q*, the imaginary part of the product:',
  'rotation.code.rq': 'rq: turned by q first, then by r.',
  'rotation.code.qr': 'qr: turned by r first, then by q.',
} as const;

export default en;
export type RotationKey = keyof typeof en;
