/** Text of the gimbal lock chapter. */
const en = {
  'gimbal.intro1':
    'A gimbal is three rings inside one another, each turning about its own axis, with the teapot fixed in the innermost. Three Euler angles set the three rings, and the rings multiply out to one matrix: the outermost ring is the leftmost factor, the innermost the rightmost.',
  'gimbal.intro2':
    'Turn the middle ring to ±90° and the outer and inner rings end up turning about the same line. Two angles now do one job, and one direction of turning is gone: that is gimbal lock.',
  'gimbal.view.both': 'Both',
  'gimbal.view.rig': 'Gimbal',
  'gimbal.view.quat': 'Quaternion',
  'gimbal.view.rigLabel': 'Gimbal of three rings in order {order}, with the teapot in the innermost ring',
  'gimbal.view.quatLabel': 'The same teapot turned by a quaternion; drag to turn it',
  'gimbal.view.rigCaption': '{order} · Euler angles',
  'gimbal.view.rigCaptionQuat': '{order} · read back from q',
  'gimbal.view.quatCaption': '{q}',
  'gimbal.scene.lostNote': 'one axis',
  'gimbal.scene.blocked': 'no ring turns about this',
  'gimbal.scene.legendLock': 'Red rings: the rig locks when {inner} points at one, along ±{outer}',
  'gimbal.scene.legendTrace': 'Teal line: where {inner} goes along the slerp',
  'gimbal.rig': 'The rig',
  'gimbal.order': 'Rotation order',
  'gimbal.ring.0': 'Outermost ring: about the fixed world {axis} axis, {angle} = {value}',
  'gimbal.ring.1':
    'Middle ring: about {axis}, carried by the outer ring, {angle} = {value} — the angle that locks at ±90°',
  'gimbal.ring.2': 'Innermost ring, holding the teapot: about {axis}, {angle} = {value}',
  'gimbal.extrinsic':
    '{order} turns about the fixed world axes. It is the same matrix {product} as {twin}, so the rig is built as {twin}: the outermost ring is still the leftmost factor.',
  'gimbal.angles': 'Euler angles',
  'gimbal.angle.x': 'α, about x',
  'gimbal.angle.y': 'β, about y',
  'gimbal.angle.z': 'γ, about z',
  'gimbal.drive': 'Drive into lock ({angle} → 90°)',
  'gimbal.stop': 'Stop',
  'gimbal.badge.locked': 'Gimbal lock',
  'gimbal.badge.near': 'Near lock: {angle} is {off} from {target}',
  'gimbal.status.locked': 'Gimbal lock: the middle angle {angle} = {value}.',
  'gimbal.status.near':
    'Near lock: {angle} is within {near}° of {target} ({off} away). Small turns already need large swings of the outermost and innermost rings.',
  'gimbal.status.free':
    'Free: the middle angle {angle} is {off} from ±90°, and the three rings turn about three different axes.',
  'gimbal.lock': 'Two rings, one axis',
  'gimbal.lock.text':
    'The outer ring ({outer}) and the inner ring ({inner}) now turn about the same line. {a} and {c} no longer count one by one: only {combo} = {value} does.',
  'gimbal.lock.notYet':
    'Out of lock the outer ring ({outer}) and the inner ring ({inner}) turn about different axes. Drive {angle} to 90° and watch them line up.',
  'gimbal.turn': 'Turn {angle} by {delta}',
  'gimbal.turn.same': 'In lock, both buttons move the teapot in exactly the same way: one ring is spare.',
  'gimbal.turn.different': 'Out of lock, the two buttons turn the teapot about different axes.',
  'gimbal.blocked':
    'No ring can turn the teapot about the axis marked by an arrow in the rig, {axis}. To turn it just {probe} about that axis, the Euler angles must jump: at least {least} in the outermost or innermost angle, whichever way the rig chooses.',
  'gimbal.table.angle': 'Angle',
  'gimbal.table.now': 'Now',
  'gimbal.table.after': 'After the turn',
  'gimbal.table.change': 'Change',
  'gimbal.quat': 'A quaternion, for contrast',
  'gimbal.quat.slerp': 'Slerp through this pose',
  'gimbal.quat.back': 'Back to the Euler angles',
  'gimbal.quat.t': 't along the slerp',
  'gimbal.quat.driving':
    'The quaternion drives: it turns the teapot at a steady rate about the axis no ring can turn about, {span}° each side of this pose. Its closest approach to the lock is {closest}. The rig follows with the Euler angles read back from q.',
  'gimbal.quat.idle':
    'The slerp turns the teapot by {span}° each side of this pose about the axis no ring can turn about, passing {closest} from the lock.',
  'gimbal.quat.q': 'q',
  'gimbal.quat.euler': 'Euler angles',
  'gimbal.quat.readBack': 'The Euler angles read back from q (quatToEuler):',
  'gimbal.quat.readBackLocked':
    'The Euler angles read back from q (quatToEuler reports gimbal lock and sets the innermost angle to 0):',
  'gimbal.quat.scipy':
    'SciPy reads a lowercase order the other way round in lock: it would set the outermost angle, {angle}, to 0 instead.',
  'gimbal.quat.dragHint':
    'Drag the teapot in the quaternion view to turn it freely: it turns smoothly, and the rig follows with the Euler angles read back from the quaternion.',
  'gimbal.matrix': 'The matrix',
  'gimbal.matrixHint':
    'Factors in multiplication order: the leftmost is the outermost ring, the rightmost the innermost.',
  'gimbal.collapsed': 'The collapsed matrix',
  'gimbal.collapsed.hint':
    'In lock every entry is 0, ±1, or ±sin, ±cos of {combo}: the outermost and innermost angles only count together, in that combination.',
  'gimbal.collapsed.waiting':
    'Not in lock. When {angle} reaches +90°, this matrix depends only on {comboPlus}; at −90°, only on {comboMinus}.',
  'gimbal.chart': 'Along the slerp',
  'gimbal.chart.label':
    'Chart: the Euler angles read back along the slerp, and the four quaternion components, from t = 0 to 1',
  'gimbal.chart.euler': 'Euler angles read back (°)',
  'gimbal.chart.quat': 'Quaternion components',
  'gimbal.chart.note':
    'The quaternion turns the same {quat} from one sample to the next. The outermost and innermost Euler angles change by as much as {euler} between two samples: a jump at the lock, a fast swing near it.',
  'gimbal.prose.heading': 'Why a degree of freedom goes missing',
  'gimbal.prose1':
    'In the lecture’s example R = Rx(α)·Ry(β)·Rz(γ). Put β = 90°: cos β = 0 and sin β = 1, the middle factor becomes a fixed matrix, and multiplying out leaves only sin(α + γ) and cos(α + γ). Changing α by 10° or γ by 10° gives the same matrix.',
  'gimbal.prose2':
    'On the rig you can see why: at β = 90° the middle ring has swung the inner ring’s axis onto the outer ring’s axis. The outer and middle rings lie in one plane, and turning the outer ring or the inner ring spins the teapot about the same line.',
  'gimbal.prose3':
    'Which combination survives depends on the order and on the sign of the middle angle: for XYZ, YZX and ZXY the sum at +90° and the difference at −90°, for the other three the other way round. In every order it is the middle factor’s angle that locks — in YXZ that is α, the angle about x.',
  'gimbal.prose4':
    'The orientation itself is fine; only the three-angle description breaks down. A quaternion describes the same orientations without a special pose, so slerp moves the teapot smoothly through the lock while the Euler angles read back from it jump.',
  'gimbal.code.readBack':
    'Read back from the quaternion (degrees); in gimbal lock the {axis} angle is set to 0, as on the page.',
  'gimbal.code.slerp': 'The quaternion drives: a slerp about the blocked axis, at t = {t}:',
} as const;

export default en;
export type GimbalKey = keyof typeof en;
