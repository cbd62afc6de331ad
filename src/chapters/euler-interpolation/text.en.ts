/** Text of the chapter "A Problem of Euler Angles". */
const en = {
  'euler-interpolation.intro1':
    'Keyframe animation fills in the frames between key orientations. Interpolating each Euler angle on its own looks like the obvious way to do it, and it often goes wrong: the teapot turns the long way round, swings off on a detour, or speeds up and slows down, even when the two keys are close together.',
  'euler-interpolation.intro2':
    'The same two keys p and q are interpolated three ways side by side: the Euler angles lerped, the quaternions slerped, and the rotation matrices blended entry by entry. Follow the spout tip, and read the speed plot: only slerp turns at a constant angular speed.',
  'euler-interpolation.view.teapots': 'Teapots',
  'euler-interpolation.view.plots': 'Plots',
  'euler-interpolation.view.eulerLabel':
    'Teapot turned by the lerped Euler angles, with the path of its spout tip over t',
  'euler-interpolation.view.slerpLabel':
    'Teapot turned by slerp of the key quaternions, with the path of its spout tip over t',
  'euler-interpolation.view.matrixLabel':
    'Teapot transformed by the blend of the key matrices, squashed between the keys, with the path of its spout tip over t',
  'euler-interpolation.method.euler': 'Euler angles, lerped',
  'euler-interpolation.method.slerp': 'Quaternions, slerped',
  'euler-interpolation.method.matrix': 'Matrices, lerped',
  'euler-interpolation.method.euler.hint': 'θ(t) = (1 − t)θ₀ + tθ₁ for each of the three angles',
  'euler-interpolation.method.slerp.hint': 'along the great circle of S³ from p to q',
  'euler-interpolation.method.matrix.hint': '(1 − t)R_p + tR_q, entry by entry',
  'euler-interpolation.short.euler': 'Euler lerp',
  'euler-interpolation.short.slerp': 'slerp',
  'euler-interpolation.short.matrix': 'matrix lerp',
  'euler-interpolation.caption.off': '{angle} from slerp',
  'euler-interpolation.caption.speed': 'constant speed {speed}',
  'euler-interpolation.caption.collapsed': 'det M = {det}: collapsed',
  'euler-interpolation.empty': 'No method is ticked under “Methods shown”.',
  'euler-interpolation.t.label': 't (0 at p, 1 at q)',
  'euler-interpolation.play': 'Play',
  'euler-interpolation.pause': 'Pause',
  'euler-interpolation.step': 'Step t by 0.1',
  'euler-interpolation.play.reducedHint': 'Your system asks for reduced motion, so Play steps t by 0.1 at a time.',
  'euler-interpolation.presets': 'Key pairs that show the problem',
  'euler-interpolation.preset.detour': 'A detour',
  'euler-interpolation.preset.wrap': 'Wrapping: 170° → −170°',
  'euler-interpolation.preset.gimbal': 'Across gimbal lock',
  'euler-interpolation.preset.half': 'Half a turn apart',
  'euler-interpolation.preset.detour.hint':
    'In order xyz, (90°, 90°, 90°) is one 90° turn about y. The lerped angles turn about all three axes at once, so the teapot leaves that turn and comes back to it.',
  'euler-interpolation.preset.wrap.hint':
    'The angle about z goes from 170° to −170°: 20° apart the short way, but the lerp runs the 340° back through 0°, the long way round.',
  'euler-interpolation.preset.gimbal.hint':
    'A 20° turn about the teapot’s own y axis through y = 90°, where the angles lock. Past the lock the same orientation reads (180°, 80°, −150°): two angles jump by 180°, and the lerp swings wide between the keys.',
  'euler-interpolation.preset.half.hint':
    'q is half a turn from p. The Euler lerp and slerp agree here, but the blended matrix collapses onto the y axis at t = ½: det M = 0.',
  'euler-interpolation.preset.none': 'Your own keys. The buttons above bring back a pair that shows the problem.',
  'euler-interpolation.readout.caption': 'Each method at t = {t} (angular speed per unit of t)',
  'euler-interpolation.readout.method': 'Method',
  'euler-interpolation.readout.quat': 'Quaternion (x, y, z, w)',
  'euler-interpolation.readout.off': 'From slerp',
  'euler-interpolation.readout.speed': 'Angular speed',
  'euler-interpolation.readout.nearest':
    'The blended matrix is no rotation (det M = {det}): its quaternion is that of its nearest rotation (polar decomposition), with w ≥ 0.',
  'euler-interpolation.readout.collapsed':
    'det M = {det}: the blended matrix has collapsed onto a line. R_p followed by any turn about that line is equally near it, so there is no single nearest rotation, and no one quaternion to show (—).',
  'euler-interpolation.shape.rotation':
    'At this t the blend is a rotation: the teapot’s own x, y and z axes stay unit length and perpendicular.',
  'euler-interpolation.shape.perpendicular':
    'The blend takes the teapot’s own x, y and z axes (the columns of M) to lengths {lengths}, still perpendicular, because the turn from p to q is about the teapot’s own {axis} axis: M keeps lengths along that axis and scales every length across it by √det M = {shrink}.',
  'euler-interpolation.shape.oblique':
    'The blend takes the teapot’s own x, y and z axes (the columns of M) to lengths {lengths}, and they are no longer perpendicular: the images of {a} and {b} are {angle} apart. The turn from p to q is about a = {axis} (in the teapot’s own axes at p), which is no coordinate axis: M keeps lengths along a and scales every length across it by √det M = {shrink}.',
  'euler-interpolation.keys.section': 'Key orientations p and q',
  'euler-interpolation.order': 'Rotation order',
  'euler-interpolation.order.hint': 'lowercase: about the fixed world axes · UPPERCASE: about the teapot’s own axes',
  'euler-interpolation.key.p': 'Key p (t = 0)',
  'euler-interpolation.key.q': 'Key q (t = 1)',
  'euler-interpolation.angle.x': 'Angle about x',
  'euler-interpolation.angle.y': 'Angle about y',
  'euler-interpolation.angle.z': 'Angle about z',
  'euler-interpolation.keys.apart':
    'The two orientations are {theta} apart: the angle of the one rotation that takes p to q.',
  'euler-interpolation.keys.flipped':
    'p·q = {dot} < 0, so slerp heads for −q = {q} instead: the same orientation, on p’s side of the 4D sphere. q is flipped; the teapot is not.',
  'euler-interpolation.keys.kept': 'p·q = {dot} ≥ 0, so slerp takes q as it is.',
  'euler-interpolation.keys.signs':
    'q and −q are one orientation. The Euler method’s quaternion is the product of its three axis quaternions, whatever its sign; the matrix method’s is read from a matrix, with the sign chosen so that w ≥ 0. The angles between orientations do not depend on the sign.',
  'euler-interpolation.methods.section': 'Methods shown',
  'euler-interpolation.methods.legend': 'Show in the views, the table and the plots',
  'euler-interpolation.plots.section': 'Angular speed, distance from slerp, determinant',
  'euler-interpolation.plot.speed.label': 'Angular speed of each method against t',
  'euler-interpolation.plot.speed.axis': 'angular speed (per unit of t)',
  'euler-interpolation.plot.off.label': 'Angle between each method’s pose and slerp’s against t',
  'euler-interpolation.plot.off.axis': 'angle from slerp’s pose',
  'euler-interpolation.plot.det.label': 'Determinant of the blended matrix against t; a rotation has 1',
  'euler-interpolation.plots.now': 'Angular speed at t = {t}, per unit of t: {list}.',
  'euler-interpolation.plots.nothing': 'No method is shown.',
  'euler-interpolation.plots.clipped':
    'Near its collapse the matrix lerp turns up to {max} per unit of t, off the top of the plot.',
  'euler-interpolation.plots.hint':
    'Each speed is the angle between neighbouring samples (angleBetween, {samples} samples of t) over their step in t, as in the slerp chapter. slerp’s is a flat line at θ = {theta}; the others are not.',
  'euler-interpolation.formulas.section': 'The three formulas at t',
  'euler-interpolation.formulas.euler':
    'The Euler angles, each lerped with the keyframe formula θ(t) = (1 − t)θ₀ + tθ₁:',
  'euler-interpolation.formulas.slerp': 'slerp of p and q (the lecture’s formula), with q made −q when p·q < 0:',
  'euler-interpolation.formulas.matrix': 'The key matrices blended entry by entry; θ is the angle between p and q:',
  'euler-interpolation.formulas.nearest':
    'Its nearest rotation R (polar decomposition M = RS, S symmetric), and the quaternion read from R:',
  'euler-interpolation.formulas.collapsed':
    'At this t the blend is singular (det M = 0): it has collapsed onto a line, and R_p followed by any turn about that line is equally near, so the rotation R of M = RS is not unique.',
  'euler-interpolation.prose1':
    'Lerping Euler angles treats them as three independent numbers, but orientations do not lie on a flat grid of angles. 170° and −170° are 20° apart as orientations, yet the lerp runs through the 340° between them. Near gimbal lock, two orientations a few degrees apart can have angles 180° apart, and the lerp swings wide to get from one to the other.',
  'euler-interpolation.prose2':
    'Even where nothing wraps, the lerped angles turn about three axes at once, so the teapot leaves the shortest way and its angular speed changes along the way. slerp follows the great circle of S³ from p to q: the spout tip moves along an arc at constant speed.',
  'euler-interpolation.prose3':
    'Blending the rotation matrices entry by entry gives a matrix that is no rotation. It keeps lengths along the axis of the turn from p to q and shrinks every length across that axis, so the teapot is squashed and det M drops to cos²(θ/2) at t = ½. Its columns stay perpendicular when that axis is one of the teapot’s own axes, as in three of the four pairs above, and lean out of square when it is not. Its spout tip runs along the straight chord. Keys half a turn apart make the middle matrix collapse onto the rotation axis. The blend’s nearest rotation lies on slerp’s path, but does not move along it at constant speed.',
  'euler-interpolation.prose4':
    'Every orientation has two quaternions, q and −q. slerp first puts q on p’s side (−q when p·q < 0), so it takes the short way; the quaternion read from a matrix is taken with w ≥ 0. The angle between two orientations is the same for either sign.',
  'euler-interpolation.code.euler': 'The Euler angles interpolated one by one, then made a rotation:',
  'euler-interpolation.code.slerp': 'The keys as quaternions, interpolated by slerp (the short way):',
} as const;

export default en;
export type EulerInterpolationKey = keyof typeof en;
