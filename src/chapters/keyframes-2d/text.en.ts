/** Text of the 2D keyframe animation chapter. */
const en = {
  'keyframes-2d.intro1':
    'In a hand-drawn cartoon the senior artist draws the keyframes and a junior artist fills in the frames between them. A computer does the filling at run time: it interpolates the data of the keys — here the shape’s centre p and its angle θ — to make every in-between frame.',
  'keyframes-2d.intro2':
    'Drag a key’s centre to move it and the knob on its stick to turn it, then scrub or play t. A few keys, many in-betweens: every tick on the timeline is a frame the computer made.',
  'keyframes-2d.view.plane': 'Plane',
  'keyframes-2d.plane.label':
    'The plane: the keys of the shape with their centres and angles, the straight path between the centres, a dot at every in-between frame, and the shape at t',
  'keyframes-2d.timeline.label': 'Timeline from t = 0 to 1: the keys as dots, the in-between frames as ticks, and t',
  'keyframes-2d.time': 'Time',
  'keyframes-2d.t': 't on the whole track',
  'keyframes-2d.play': 'Play',
  'keyframes-2d.pause': 'Pause',
  'keyframes-2d.step': 'Step t by 0.1',
  'keyframes-2d.prevKey': 'Previous key',
  'keyframes-2d.nextKey': 'Next key',
  'keyframes-2d.prevFrame': 'Previous frame',
  'keyframes-2d.nextFrame': 'Next frame',
  'keyframes-2d.addKey': 'Add a key at t',
  'keyframes-2d.removeKey': 'Remove {key}',
  'keyframes-2d.full': 'A track holds at most {max} keys.',
  'keyframes-2d.atKey': 'There is a key at this t already; move t between two keys to add one.',
  'keyframes-2d.fewest': 'A track needs at least {min} keys.',
  'keyframes-2d.where': 'Current segment {from} → {to}, its own u = {u}',
  'keyframes-2d.onFrame': 'In-between frame {frame} of {last}, at {seconds} s',
  'keyframes-2d.betweenFrames': 'Between in-between frames {frame} and {next}, at {seconds} s',
  'keyframes-2d.keys': 'Keys',
  'keyframes-2d.choose': 'Key to edit',
  'keyframes-2d.keyTime': 'Time of {key} on the track',
  'keyframes-2d.firstTime': 'The first key stays at t = 0.',
  'keyframes-2d.lastTime': 'The last key stays at t = 1.',
  'keyframes-2d.key.x': 'Centre x',
  'keyframes-2d.key.y': 'Centre y',
  'keyframes-2d.key.angle': 'Angle θ',
  'keyframes-2d.dragHint':
    'You can also drag in the plane: a key’s centre moves it (within ±{extent}), the knob on its stick turns it. Turning on past 180° keeps counting, so one segment can make more than a full turn. On the timeline, drag an inner key to move it in time.',
  'keyframes-2d.spacing.even': 'The keys are evenly spaced in time: {times}.',
  'keyframes-2d.spacing.own': 'The keys have their own times: {times}.',
  'keyframes-2d.even': 'Space them evenly',
  'keyframes-2d.frames': 'In-between frames',
  'keyframes-2d.fps': 'Frame rate (frames per second)',
  'keyframes-2d.duration': 'Length of the animation',
  'keyframes-2d.count':
    '{fps} fps for {duration} s makes {frames} frames, every one of them interpolated from just {keys} keys.',
  'keyframes-2d.onion': 'Onion skin: a faint copy of the shape at every in-between frame',
  'keyframes-2d.onionThin': 'With this many frames, one faint copy is drawn per {stride} frames.',
  'keyframes-2d.formula': 'The in-between at t',
  'keyframes-2d.formula.lead':
    'Between two keys the lecture writes p(t) = (1 − t)p₀ + t·p₁ and θ(t) = (1 − t)θ₀ + t·θ₁. With more keys, each segment has its own parameter, called u here, from 0 at its first key to 1 at the next; t runs over the whole track.',
  'keyframes-2d.formula.hint':
    'At a key, the segment that starts there is current: u = 0, and the formulas give that key.',
  'keyframes-2d.prose1':
    'Only the keys are authored. Play at 2 fps and the shape jumps from frame to frame; at 30 fps the same keys give a smooth motion, with fifteen times as many in-betweens and not one more key.',
  'keyframes-2d.prose2':
    'The centre moves along straight lines at a constant speed within each segment, and the shape turns at a constant angular speed. At a key the centre’s direction and speed and the shape’s angular speed can all change at once: the path has a corner there, and the speed jumps when the next segment is longer or shorter in time.',
  'keyframes-2d.prose3':
    'θ is a plain number here, so 0° to 450° is a turn and a quarter, not a quarter turn. In 3D an orientation is no longer one number: the next chapters interpolate three Euler angles, and then quaternions.',
  'keyframes-2d.code.segment': 'Segment {from} → {to}, at u = {u} of the way (t = {t} on the track):',
  'keyframes-2d.code.plane': 'In 3D: the plane is z = 0, and θ is a turn about z.',
} as const;

export default en;
export type Keyframes2dKey = keyof typeof en;
