/** Text of the 3D keyframe animation chapter. */
const en = {
  'keyframes-3d.intro1':
    'In 3D a key holds a position and an orientation: here x, y and z, and three Euler angles. Each of the six numbers becomes a graph over time, and every in-between frame is read off those six graphs at its time.',
  'keyframes-3d.intro2':
    'The lecture samples the graphs seven times and draws a teapot for each sample. Add, change and remove keys, switch to a higher-order curve, and watch the graphs and the teapots change together.',
  'keyframes-3d.view.scene': '{samples} teapots',
  'keyframes-3d.view.graphs': 'Graphs',
  'keyframes-3d.scene.label':
    'The teapot’s path over the whole track, the keys as dots, the sampled teapots, and the teapot at t; drag to orbit',
  'keyframes-3d.scene.caption': '{samples} samples · {interp} · {order}',
  'keyframes-3d.interp.linear': 'Linear',
  'keyframes-3d.interp.cubic': 'Catmull–Rom',
  'keyframes-3d.interp.linear.long': 'Straight lines between the keys, as in the lecture’s p(t) = (1 − t)p₀ + t·p₁',
  'keyframes-3d.interp.cubic.long':
    'A higher-order curve: a cubic through every key, its slope taken from the neighbouring keys',
  'keyframes-3d.timeline.label': 'Timeline from t = 0 to 1: the keys as dots, the sampled times as marks above, and t',
  'keyframes-3d.time': 'Time',
  'keyframes-3d.t': 't on the whole track',
  'keyframes-3d.play': 'Play',
  'keyframes-3d.pause': 'Pause',
  'keyframes-3d.step': 'Step t by 0.1',
  'keyframes-3d.prevKey': 'Previous key',
  'keyframes-3d.nextKey': 'Next key',
  'keyframes-3d.prevSample': 'Previous sample',
  'keyframes-3d.nextSample': 'Next sample',
  'keyframes-3d.addKey': 'Add a key at t',
  'keyframes-3d.removeKey': 'Remove {key}',
  'keyframes-3d.full': 'A track holds at most {max} keys.',
  'keyframes-3d.atKey': 'There is a key at this t already; move t between two keys to add one.',
  'keyframes-3d.fewest': 'A track needs at least {min} keys.',
  'keyframes-3d.where': 'Current segment {from} → {to}, its own u = {u}',
  'keyframes-3d.onSample': 'At sample {n} of {count}',
  'keyframes-3d.betweenSamples': 'Between samples {n} and {next}',
  'keyframes-3d.angles': 'Angles about x, y, z =',
  'keyframes-3d.sampling': 'Interpolation and samples',
  'keyframes-3d.interp': 'Interpolation',
  'keyframes-3d.samples': 'Samples N',
  'keyframes-3d.samples.less': 'One sample fewer',
  'keyframes-3d.samples.more': 'One sample more',
  'keyframes-3d.samples.whole': 'Use a whole number.',
  'keyframes-3d.samples.lecture': 'Seven, as in the lecture',
  'keyframes-3d.samples.hint':
    'N teapots at t = i/(N − 1), both ends included. They mark the graphs where they are sampled.',
  'keyframes-3d.keys': 'Keys',
  'keyframes-3d.choose': 'Key to edit',
  'keyframes-3d.keyTime': 'Time of {key} on the track',
  'keyframes-3d.firstTime': 'The first key stays at t = 0.',
  'keyframes-3d.lastTime': 'The last key stays at t = 1.',
  'keyframes-3d.key.x': 'Position x',
  'keyframes-3d.key.y': 'Position y',
  'keyframes-3d.key.z': 'Position z',
  'keyframes-3d.key.ax': 'Angle about x',
  'keyframes-3d.key.ay': 'Angle about y',
  'keyframes-3d.key.az': 'Angle about z',
  'keyframes-3d.dragHint':
    'On the graphs, drag a key’s dot up or down to change that number of that key; on the timeline, drag an inner key to move it in time.',
  'keyframes-3d.spacing.even': 'The keys are evenly spaced in time: {times}.',
  'keyframes-3d.spacing.own': 'The keys have their own times: {times}.',
  'keyframes-3d.even': 'Space them evenly',
  'keyframes-3d.order': 'Euler order',
  'keyframes-3d.orderHint':
    'The three interpolated angles are combined in this order to turn the teapot (lowercase: about the fixed axes, UPPERCASE: about the teapot’s own).',
  'keyframes-3d.graphs': 'The six graphs',
  'keyframes-3d.graph.x': 'x',
  'keyframes-3d.graph.y': 'y',
  'keyframes-3d.graph.z': 'z',
  'keyframes-3d.graph.ax': 'angle about x (°)',
  'keyframes-3d.graph.ay': 'angle about y (°)',
  'keyframes-3d.graph.az': 'angle about z (°)',
  'keyframes-3d.graphs.hint':
    'Dots are the keys, squares the samples; each vertical line of squares is one teapot. Drag a dot up or down to change that key.',
  'keyframes-3d.formula': 'The pose at t',
  'keyframes-3d.formula.linear':
    'Linear: the lecture’s p(t) = (1 − t)p₀ + t·p₁ with its t read as the segment’s own u, for the position and, one by one, for the three angles.',
  'keyframes-3d.formula.cubic':
    'Catmull–Rom: a cubic through every key, its slope at key i taken from the neighbours, m_i = (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}) (one-sided at the ends). Four Hermite weights h₀₀, h₁₀, h₀₁ and h₁₁, cubics in u, blend the keys and their slopes, and the slopes are multiplied by the segment’s length h = t_{i+1} − t_i.',
  'keyframes-3d.formula.euler':
    'Each angle is interpolated on its own, as a plain number, as this slide of the lecture does. The next chapter shows where that goes wrong.',
  'keyframes-3d.formula.rotation': 'The three angles at t, combined in the order, turn the teapot:',
  'keyframes-3d.prose1':
    'The teapots are the graphs read at seven times, nothing more: the keys set six numbers each, and every teapot in between is six numbers read off six curves.',
  'keyframes-3d.prose2':
    'With linear interpolation each graph is a chain of straight pieces, so the path has corners at the keys and the motion changes speed there at once. Catmull–Rom keeps the keys but bends the curves through them, and the motion flows on past each key.',
  'keyframes-3d.prose3':
    'A higher-order curve can overshoot: between keys a graph may swing past both of its neighbours. Look for it when one key sits far above or below the next.',
  'keyframes-3d.code.linear': 'Segment {from} → {to}, at u = {u}: each channel on its own, along a straight line.',
  'keyframes-3d.code.cubic':
    'Segment {from} → {to}, at u = {u}: Catmull–Rom in Hermite form. The segment is h = {h} long in t.',
  'keyframes-3d.code.channels':
    'Keys and their slopes per unit of t: x, y, z, then the angles about x, y and z (degrees).',
} as const;

export default en;
export type Keyframes3dKey = keyof typeof en;
