/**
 * The Euler-interpolation chapter as code: the two keys' Euler angles
 * interpolated one by one and made a rotation (what goes wrong), beside the
 * keys as quaternions interpolated by slerp (what the chapter compares it with).
 */
import { csEulerDeclaration, csVector3 } from '../../code/cs';
import { UNITY_MIRROR_ANGLES, threeOrderNote, unityOrderNote } from '../../code/notes';
import { DEGREE_DECIMALS, codeNumber, csFloat } from '../../code/number';
import { comment } from '../../code/text';
import { THREE_DEG, THREE_IMPORT, jsEuler, jsVector3 } from '../../code/three';
import type { EulerAngles } from '../../math/euler';
import type { CodeSample } from '../../ui/codeLens';
import type { EulerInterpolationModel, EulerInterpolationState } from './model';

const T_DECIMALS = 4;
/** Angles as numbers written with the 2 decimals of degrees. */
const degrees = (a: EulerAngles) => ({
  x: codeNumber(a.x, DEGREE_DECIMALS),
  y: codeNumber(a.y, DEGREE_DECIMALS),
  z: codeNumber(a.z, DEGREE_DECIMALS),
});
const csDegrees = (a: EulerAngles) => ({
  x: csFloat(a.x, DEGREE_DECIMALS),
  y: csFloat(a.y, DEGREE_DECIMALS),
  z: csFloat(a.z, DEGREE_DECIMALS),
});

export function eulerInterpolationCode(model: EulerInterpolationModel, state: EulerInterpolationState): CodeSample {
  const { from, to } = model.keys;
  const { order } = state;
  const byAngles = { x: 'angles.x', y: 'angles.y', z: 'angles.z' };
  return {
    three: [
      THREE_IMPORT,
      '',
      THREE_DEG,
      threeOrderNote(order),
      `const t = ${codeNumber(state.t, T_DECIMALS)};`,
      comment('euler-interpolation.code.euler'),
      `const angles = new THREE.Vector3().lerpVectors(${jsVector3(degrees(from))}, ${jsVector3(degrees(to))}, t);`,
      `const eulerLerp = new THREE.Quaternion().setFromEuler(${jsEuler(byAngles, order)});`,
      comment('euler-interpolation.code.slerp'),
      `const p = new THREE.Quaternion().setFromEuler(${jsEuler(from, order)});`,
      `const q = new THREE.Quaternion().setFromEuler(${jsEuler(to, order)});`,
      'const slerped = new THREE.Quaternion().slerpQuaternions(p, q, t);',
    ],
    unity: [
      UNITY_MIRROR_ANGLES,
      unityOrderNote(order),
      `float t = ${csFloat(state.t, T_DECIMALS)};`,
      comment('euler-interpolation.code.euler'),
      `Vector3 angles = Vector3.Lerp(${csVector3(csDegrees(from))}, ${csVector3(csDegrees(to))}, t);`,
      csEulerDeclaration('eulerLerp', byAngles, order),
      comment('euler-interpolation.code.slerp'),
      csEulerDeclaration('p', from, order),
      csEulerDeclaration('q', to, order),
      'Quaternion slerped = Quaternion.Slerp(p, q, t);',
    ],
  };
}
