/**
 * The rotation chapter as code: q from the axis (made unit length) and the
 * angle, p′ = q p q* (three.js's applyQuaternion, Unity's q * p), and, with a
 * second rotation r, the composition rq or qr applied to p. Unity gets the
 * mirrored vectors and, for each turn, the mirrored axis and the opposite angle.
 */
import { csFloat, DEGREE_DECIMALS, codeNumber } from '../../code/number';
import { csVector3 } from '../../code/cs';
import { comment, type CodeLine } from '../../code/text';
import { THREE_IMPORT, jsVector3 } from '../../code/three';
import { unityVector } from '../../code/unity';
import type { CodeSample } from '../../ui/codeLens';
import type { RotationModel, RotationState } from './model';

export function rotationCode(model: RotationModel, state: RotationState): CodeSample {
  const { rotation, second } = model;
  const three: CodeLine[] = [
    THREE_IMPORT,
    '',
    comment('rotation.code.q'),
    `const axis = ${jsVector3(rotation.axis.raw)}.normalize();`,
    `const q = new THREE.Quaternion().setFromAxisAngle(axis, THREE.MathUtils.degToRad(${codeNumber(rotation.angleDeg, DEGREE_DECIMALS)}));`,
    `const p = ${jsVector3(model.p)};`,
    comment('rotation.code.sandwich'),
    'const rotated = p.clone().applyQuaternion(q);',
  ];
  const unity: CodeLine[] = [
    comment('rotation.code.unityMirror'),
    comment('rotation.code.q'),
    `Vector3 axis = ${csVector3(unityVector(rotation.axis.raw))}.normalized;`,
    `Quaternion q = Quaternion.AngleAxis(${csFloat(-rotation.angleDeg, DEGREE_DECIMALS)}, axis);`,
    `Vector3 p = ${csVector3(unityVector(model.p))};`,
    comment('rotation.code.sandwich'),
    'Vector3 rotated = q * p;',
  ];
  if (second) {
    const rq = state.order === 'rq';
    const angleDeg = second.r.angleDeg;
    three.push(
      `const rAxis = ${jsVector3(second.r.axis.raw)}.normalize();`,
      `const r = new THREE.Quaternion().setFromAxisAngle(rAxis, THREE.MathUtils.degToRad(${codeNumber(angleDeg, DEGREE_DECIMALS)}));`,
      comment(rq ? 'rotation.code.rq' : 'rotation.code.qr'),
      `const combined = new THREE.Quaternion().multiplyQuaternions(${rq ? 'r, q' : 'q, r'});`,
      'const result = p.clone().applyQuaternion(combined);',
    );
    unity.push(
      `Vector3 rAxis = ${csVector3(unityVector(second.r.axis.raw))}.normalized;`,
      `Quaternion r = Quaternion.AngleAxis(${csFloat(-angleDeg, DEGREE_DECIMALS)}, rAxis);`,
      comment(rq ? 'rotation.code.rq' : 'rotation.code.qr'),
      `Quaternion combined = ${rq ? 'r * q' : 'q * r'};`,
      'Vector3 result = combined * p;',
    );
  }
  return { three, unity };
}
