/** Text of the Euler transforms chapter. */
const en = {
  'euler.intro1':
    'Turn an object about the principal axes three times in a row and it can end up facing any way at all. The three angles are its Euler angles, and multiplying the three rotation matrices gives one matrix for the whole orientation.',
  'euler.intro2':
    'Keep the angles, change the order, and the teapot lands somewhere else: the second teapot uses the same angles in another order.',
  'euler.view.both': 'Both',
  'euler.view.mainLabel': 'Teapot rotated by the Euler angles in order {order}',
  'euler.view.compareLabel': 'Teapot rotated by the same angles in order {order}',
  'euler.view.columns': 'Show each column of the matrix at the tip of its axis',
  'euler.view.columnsHint':
    'The teapot’s own X, Y and Z axes point where the matrix’s first, second and third columns say.',
  'euler.view.link': 'Link the two cameras (orbit one, the other follows)',
  'euler.angles': 'Euler angles',
  'euler.angle.x': 'Angle about x',
  'euler.angle.y': 'Angle about y',
  'euler.angle.z': 'Angle about z',
  'euler.lecture': 'Lecture example',
  'euler.lectureHint': 'The slide multiplies Rz(−45°) Ry(60°) Rx(45°): order xyz with x = 45°, y = 60°, z = −45°.',
  'euler.order': 'Rotation order',
  'euler.orderHint': 'lowercase: about the fixed world axes · UPPERCASE: about the teapot’s own axes',
  'euler.reading.fixed': 'About the fixed axes: {a}, then {b}, then {c}',
  'euler.reading.body': 'About the teapot’s own axes: {a}, then {b}, then {c}',
  'euler.reading.same':
    'Both readings are the same matrix, {product}; the teapot passes through different poses on the way.',
  'euler.reading.switch': 'Read it the other way ({order})',
  'euler.matrix': 'Concatenated matrix',
  'euler.matrixHint': 'Factors are written in the order they multiply; the rightmost one acts on the teapot first.',
  'euler.steps': 'One rotation at a time',
  'euler.step.none': 'Step 0 of 3: no rotation yet.',
  'euler.step.world': 'Step {n} of 3: {angle} about the fixed {axis} axis.',
  'euler.step.body': 'Step {n} of 3: {angle} about the teapot’s own {axis} axis.',
  'euler.step.reset': 'Start over',
  'euler.step.prev': 'Previous step',
  'euler.step.next': 'Next step',
  'euler.step.play': 'Play all three',
  'euler.step.ghosts': 'A faint teapot stays behind at each pose on the way.',
  'euler.compare': 'Same angles, another order',
  'euler.compareOrder': 'Order of the second teapot',
  'euler.compare.differs': 'The two matrices differ: the order of the rotations matters.',
  'euler.compare.same': 'These two orders give the same matrix for these angles.',
  'euler.prose1':
    'A lowercase order such as xyz turns the teapot about the world’s fixed axes: first x, then y, then z. The matrix of the second rotation multiplies from the left, so the product reads Rz·Ry·Rx.',
  'euler.prose2':
    'The same product can be read from left to right as turns about the teapot’s own axes: first about Z, then about the turned Y′, then about the twice-turned X″. That is the UPPERCASE order ZYX. Step through both readings and watch the teapot take different paths to the same pose.',
  'euler.prose3':
    'Matrix multiplication does not commute, so a different order of the same three angles almost always gives a different orientation — the lecture’s second figure uses y, then x, then z.',
  'euler.code.compare': 'The same angles in order {order} ({product}), to compare:',
} as const;

export default en;
export type EulerKey = keyof typeof en;
