/**
 * The gimbal chapter as code: the pose from the Euler angles in the rig's
 * order (or, when the quaternion drives, the slerp about the blocked axis),
 * and the angles read back from the quaternion, where three.js, like the
 * chapter, sets the rightmost factor's angle to 0 in gimbal lock.
 */
import { csEulerDeclaration, csQuat } from '../../code/cs';
import { UNITY_MIRROR, UNITY_MIRROR_ANGLES, threeOrderNote, unityOrderNote } from '../../code/notes';
import { codeNumber, csFloat } from '../../code/number';
import { comment, type CodeLine } from '../../code/text';
import { THREE_DEG, THREE_IMPORT, jsEuler, jsQuat, threeOrder } from '../../code/three';
import { unityQuat } from '../../code/unity';
import { factorAxes } from '../../math/euler';
import type { CodeSample } from '../../ui/codeLens';
import type { GimbalModel, GimbalState } from './model';

const T_DECIMALS = 4;

export function gimbalCode(model: GimbalModel, state: GimbalState): CodeSample {
  const { order } = state;
  const readBack: CodeLine[] = [
    comment('gimbal.code.readBack', { axis: factorAxes(order)[2] }),
    `const back = new THREE.Euler().setFromQuaternion(q, '${threeOrder(order)}');`,
    'const degrees = [back.x, back.y, back.z].map(THREE.MathUtils.radToDeg);',
  ];
  if (state.drive === 'quat') {
    const slerpNote = comment('gimbal.code.slerp', { t: codeNumber(state.t, T_DECIMALS) });
    return {
      three: [
        THREE_IMPORT,
        '',
        slerpNote,
        `const from = ${jsQuat(model.path.from)};`,
        `const to = ${jsQuat(model.path.to)};`,
        `const q = new THREE.Quaternion().slerpQuaternions(from, to, ${codeNumber(state.t, T_DECIMALS)});`,
        threeOrderNote(order),
        ...readBack,
      ],
      unity: [
        UNITY_MIRROR,
        slerpNote,
        `Quaternion from = ${csQuat(unityQuat(model.path.from))};`,
        `Quaternion to = ${csQuat(unityQuat(model.path.to))};`,
        `Quaternion q = Quaternion.Slerp(from, to, ${csFloat(state.t, T_DECIMALS)});`,
      ],
    };
  }
  return {
    three: [
      THREE_IMPORT,
      '',
      THREE_DEG,
      threeOrderNote(order),
      `const euler = ${jsEuler(model.shown, order)};`,
      'const q = new THREE.Quaternion().setFromEuler(euler);',
      ...readBack,
    ],
    unity: [UNITY_MIRROR_ANGLES, unityOrderNote(order), csEulerDeclaration('q', model.shown, order)],
  };
}
