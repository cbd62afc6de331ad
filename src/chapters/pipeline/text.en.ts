/** Text of the summary chapter: keyframe quaternions → slerp → matrix → animation. */
const en = {
  'pipeline.intro1':
    'The lecture sums it up in one recipe: give each keyframe its orientation as a quaternion, interpolate the quaternions by slerp for the in-between frames, and turn each interpolated quaternion into a rotation matrix. Here the recipe runs: set the keys, and the teapot plays.',
  'pipeline.intro2':
    'Set a key by Euler angles, by axis and angle, by its four components, or by dragging the rings around its teapot. The three steps show their numbers at every t.',
  'pipeline.view.teapot': 'Teapot',
  'pipeline.view.steps': 'Three steps',
  'pipeline.teapot.label':
    'The teapot turned by the rotation matrix of the interpolated quaternion at t, with its own axes; drag to orbit',
  'pipeline.key.label': 'The chosen key’s teapot with a rotation gizmo: drag a ring to turn the key',
  'pipeline.key.caption': 'Key {key}: drag a ring',
  'pipeline.timeline.label':
    'Timeline from t = 0 to 1: the key orientations as dots, the in-between frames as ticks, and t',
  'pipeline.time': 'Time',
  'pipeline.t': 't on the whole track',
  'pipeline.play': 'Play',
  'pipeline.pause': 'Pause',
  'pipeline.step': 'Step t by 0.1',
  'pipeline.prevKey': 'Previous key',
  'pipeline.nextKey': 'Next key',
  'pipeline.prevFrame': 'Previous frame',
  'pipeline.nextFrame': 'Next frame',
  'pipeline.addKey': 'Add a key at t',
  'pipeline.removeKey': 'Remove {key}',
  'pipeline.full': 'A track holds at most {max} keys.',
  'pipeline.atKey': 'There is a key at this t already; move t between two keys to add one.',
  'pipeline.fewest': 'A track needs at least {min} keys.',
  'pipeline.where': 'Current segment {from} → {to}, its own u = {u}',
  'pipeline.presets': 'Start from:',
  'pipeline.preset.lecture': 'Four keys',
  'pipeline.preset.flip': 'A key with the other sign',
  'pipeline.interp': 'Interpolation',
  'pipeline.interp.slerp':
    'slerp, the lecture’s: each segment is the short arc between its two keys on the 4D unit sphere, turned at a constant angular speed.',
  'pipeline.interp.squad':
    'squad (Shoemake): one smooth curve through all the keys. The turn no longer changes direction abruptly at a key, but its speed varies within a segment.',
  'pipeline.keys': 'Key orientations',
  'pipeline.choose': 'Key to edit',
  'pipeline.keyTime': 'Time of {key} on the track',
  'pipeline.firstTime': 'The first key stays at t = 0.',
  'pipeline.lastTime': 'The last key stays at t = 1.',
  'pipeline.gizmoHint':
    'Or drag the rings around the key’s teapot in the view: red, green and blue turn it about the world’s x, y and z axes, the outer ring about your line of sight. Every key is kept as a unit quaternion.',
  'pipeline.spacing.even': 'The keys are evenly spaced in time: {times}.',
  'pipeline.spacing.own': 'The keys have their own times: {times}.',
  'pipeline.even': 'Space them evenly',
  'pipeline.compare': 'Why not blend the matrices?',
  'pipeline.compare.toggle':
    'Show the key matrices blended entry by entry, (1 − u)Mᵢ + u·Mᵢ₊₁ for the current segment, and a grey teapot transformed by it',
  'pipeline.compare.shrinks':
    'Its determinant is {det}, less than 1: the blend is no rotation, and the grey teapot shrinks and squashes. The matrix of the slerped quaternion has determinant {right}.',
  'pipeline.compare.same':
    'Here its determinant is {det}: at a key the blend is that key’s rotation, and between keys that hardly differ it is so nearly a rotation that four decimals cannot tell them apart. Move t into a segment to see the determinant shrink.',
  'pipeline.playback': 'Play takes {seconds} s over the whole track, t from 0 to 1, at {rate} frames per second.',
  'pipeline.speed.constant':
    'Angular speed over this segment: {speed} per second at every sample, constant, as slerp promises.',
  'pipeline.speed.varies':
    'Angular speed over this segment: from {lo} to {hi} per second. squad gives up the constant speed for a smooth turn through the keys.',
  'pipeline.steps': 'The recipe, step by step',
  'pipeline.step1': '1. Quaternions for the keyframes',
  'pipeline.step2': '2. Interpolated at t',
  'pipeline.step3': '3. Converted to a rotation matrix (Eq. 11.26)',
  'pipeline.table.key': 'Key',
  'pipeline.table.time': 't',
  'pipeline.table.q': 'Quaternion (x, y, z, w)',
  'pipeline.table.dot': 'qᵢ₋₁·qᵢ',
  'pipeline.flip':
    '{before}·{key} = {dot} < 0: {key} is used as −{key}, the same orientation, so the path between them takes the short way, as slerp does with −q.',
  'pipeline.noFlip': 'Every key’s dot product with the key before is positive: no key needs to be negated.',
  'pipeline.determinant': 'Its determinant is {det}: every in-between matrix is a rotation.',
  'pipeline.prose1':
    'Every frame of the animation goes through the same three steps: find the segment that t is in and its own u, slerp between the segment’s two key quaternions, and turn the result into the matrix the renderer applies to the teapot.',
  'pipeline.prose2':
    'q and −q are the same orientation. Before interpolating, each key is put on the same side of the 4D unit sphere as the key before it; otherwise slerp would take the long way round, and the teapot would spin the far way round between those two keys.',
  'pipeline.prose3':
    'Blending the matrices themselves looks simpler, but the blend of two rotation matrices is not a rotation: halfway between two orientations 120° apart its determinant is only 0.25. Interpolating quaternions and converting afterwards keeps every frame a true rotation.',
  'pipeline.code.slerpFormula':
    'The lecture’s slerp, which follows the quaternions as given (the engine’s slerp would turn to the other sign):',
  'pipeline.code.segment': 'Step 2: segment {from} → {to} at u = {u}, each key on the hemisphere of the key before it.',
  'pipeline.code.negated': 'Key {key} is negated: the same rotation, on the short way from the key before it.',
  'pipeline.code.squad':
    'squad with Shoemake’s inner control points s₀, s₁: q₁ = slerp(a, b, u), q₂ = slerp(s₀, s₁, u), q = slerp(q₁, q₂, 2u(1 − u)).',
  'pipeline.code.matrix': 'Step 3: the rotation matrix of q(t).',
} as const;

export default en;
export type PipelineKey = keyof typeof en;
