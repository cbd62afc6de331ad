/** Text of the "2D rotation through complex numbers" chapter. */
const en = {
  'complex.intro1':
    'Write a point of the plane as one complex number, p = x + yi, and a turn by θ as the unit-length complex number q = cos θ + sin θ i. Their product pq is the point turned by θ: its real and imaginary parts are exactly what the 2×2 rotation matrix gives.',
  'complex.intro2':
    'Drag p or q in the plane, or type their values. Both computations are written out with the live numbers, and two similar triangles show why multiplying by q turns and scales.',
  'complex.view.plane': 'Plane',
  'complex.view.compute': 'pq and the matrix',
  'complex.plane.label': 'The complex plane: p = {p}, q = {q}, pq = {pq}.',
  'complex.plane.hint': 'Drag the dots p and q.',
  'complex.construct.section': 'Similar triangles',
  'complex.construct.t': 'From (0, 1, q) to (0, p, pq)',
  'complex.construct.play': 'Play the construction',
  'complex.construct.stop': 'Stop',
  'complex.construct.step': 'Move a quarter of the way',
  'complex.construct.hint':
    'Multiplying by p takes 1 to p and q to pq: the triangle turns by arg p and is scaled by |p| without changing its shape.',
  'complex.construct.reducedHint':
    'Reduced motion is on: each press moves the triangle a quarter of the way, and the slider moves it too.',
  'complex.examples': 'Examples',
  'complex.examples.hint': 'i turns by 90°, −1 by 180°, and 1 + i by 45° while it scales by √2.',
  'complex.p.section': 'The point p = x + yi',
  'complex.p.x': 'x (real part)',
  'complex.p.y': 'y (imaginary part)',
  'complex.p.hint': 'Drag p in the plane, or type x and y from −10 to 10.',
  'complex.q.section': 'The turn q',
  'complex.q.angle': 'Angle θ',
  'complex.q.hint': 'Drag q around the circle, or type θ from −720° to 720°.',
  'complex.q.free': 'Let q leave the unit circle',
  'complex.q.freeHint': 'Off, q has length 1 and only turns. On, q = r(cos θ + sin θ i) also scales by its length r.',
  'complex.q.length': 'Length r = |q|',
  'complex.compute.section': 'Two ways to turn p',
  'complex.compute.product': 'As complex numbers, multiply p by q:',
  'complex.compute.matrix': 'As a matrix, multiply (x, y) by the rotation matrix:',
  'complex.compute.matrixScaled': 'As a matrix, multiply (x, y) by r times the rotation matrix:',
  'complex.compute.same': 'Both give the same point: the real part of pq is x′, and its imaginary part is y′.',
  'complex.compute.rounding':
    'The two computations differ only by {gap}, in the last bits of the floating-point arithmetic.',
  'complex.triangles.section': 'Why multiplying by q turns by θ',
  'complex.triangles.map':
    'Multiplying by p takes 0, 1 and q to 0, p and pq. It turns the triangle (0, 1, q) by arg p = {arg} and scales it by |p| = {abs}, so (0, p, pq) has the same shape.',
  'complex.triangles.angle': 'Same shape, same angle at 0: from 1 to q it is {one}, from p to pq it is {two}.',
  'complex.triangles.ratio': 'Same shape, same ratio of sides: |pq| / |p| = {ratio}, and |q| / 1 = {length}.',
  'complex.triangles.conclusion':
    'So multiplying by q turns any point by θ about 0 and scales its distance from 0 by |q|.',
  'complex.triangles.zero':
    'With p = 0 the product pq is 0 for every q, and the triangle (0, p, pq) shrinks to a point: drag p away from 0.',
  'complex.triangles.wrapped': 'θ = {angle} ends where {turn} does: whole turns bring q back to the same place.',
  'complex.bridge.section': 'On to 3D: quaternions',
  'complex.bridge.lead':
    'In the plane one imaginary unit is enough, because a turn there is a single angle. A turn in space also needs an axis, and a complex number has no room for one.',
  'complex.bridge.units':
    'The quaternion has three imaginary units instead of one, each squaring to −1, and four components:',
  'complex.bridge.same':
    'The turn on this page is a rotation about the z axis in space. Its unit quaternion holds half the angle, and the imaginary part of q p q* (Eq. 11.15) is the turned point:',
  'complex.bridge.match':
    'Its first two components are x′ and y′ from above: the plane here is the slice z = 0 of space.',
  'complex.bridge.scaled':
    'A unit quaternion only turns. Here q also scales by r = {length}, so pq is r times the turned point.',
  'complex.bridge.link': 'Open this rotation in the 3D chapter',
  'complex.prose1':
    'The lecture starts from the rotation matrix: x′ = x cos θ − y sin θ and y′ = x sin θ + y cos θ. Write the point as x + yi and the turn as cos θ + sin θ i, multiply, and the same two lines come out, because i² = −1 turns the term yi · sin θ i into −y sin θ.',
  'complex.prose2':
    'Watch the two triangles. The one on 0, 1 and q has the same shape as the one on 0, p and pq, only turned and scaled. That is why the angle from p to pq is θ wherever you drag p.',
  'complex.prose3':
    'Let q leave the unit circle: every point it multiplies now also moves r times as far from 0. A rotation keeps lengths, so a rotation needs |q| = 1; the quaternions of the next chapter follow the same rule.',
  'complex.code.point': 'p = {p} as the point (x, y, 0) of the plane z = 0; q turns it about z by θ = {angle}.',
  'complex.code.length': 'q also has length |q| = {r}: the product is scaled by it.',
} as const;

export default en;
export type ComplexKey = keyof typeof en;
