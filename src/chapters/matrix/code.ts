/**
 * The matrix chapter as code: the lecture's rotation matrix of q
 * (makeRotationFromQuaternion, Matrix4x4.Rotate) and the way back to a
 * quaternion (setFromRotationMatrix, Matrix4x4.rotation) — from a typed
 * matrix, as the rotation nearest to it, when one is in use.
 */
import { csQuat, csVector4 } from '../../code/cs';
import { UNITY_MIRROR } from '../../code/notes';
import { comment, type CodeLine } from '../../code/text';
import { THREE_IMPORT, jsMatrixRows, jsQuat } from '../../code/three';
import { unityMatrix3, unityQuat } from '../../code/unity';
import type { CodeSample } from '../../ui/codeLens';
import type { MatrixModel } from './model';

export function matrixCode(model: MatrixModel): CodeSample {
  const back = comment('matrix.code.back');
  if (model.typed) {
    const m = unityMatrix3(model.source3);
    const column = (j: number) => csVector4([m[j]!, m[3 + j]!, m[6 + j]!, 0]);
    return {
      three: [
        THREE_IMPORT,
        '',
        comment('matrix.code.typed'),
        `const m = new THREE.Matrix4().set(\n${jsMatrixRows(model.source3)},\n);`,
        back,
        'const q = new THREE.Quaternion().setFromRotationMatrix(m);',
        'if (q.w < 0) q.set(-q.x, -q.y, -q.z, -q.w);',
      ],
      unity: [
        UNITY_MIRROR,
        comment('matrix.code.typedColumns'),
        `Matrix4x4 m = new Matrix4x4(\n    ${[0, 1, 2].map(column).join(',\n    ')},\n    new Vector4(0f, 0f, 0f, 1f));`,
        back,
        'Quaternion q = m.rotation;',
      ],
    };
  }
  const three: CodeLine[] = [
    THREE_IMPORT,
    '',
    `const q = ${jsQuat(model.q)};`,
    comment('matrix.code.toMatrix'),
    'const m = new THREE.Matrix4().makeRotationFromQuaternion(q);',
    back,
    'const back = new THREE.Quaternion().setFromRotationMatrix(m);',
    'if (back.w < 0) back.set(-back.x, -back.y, -back.z, -back.w);',
  ];
  return {
    three,
    unity: [
      UNITY_MIRROR,
      `Quaternion q = ${csQuat(unityQuat(model.q))};`,
      comment('matrix.code.toMatrix'),
      'Matrix4x4 m = Matrix4x4.Rotate(q);',
      back,
      'Quaternion back = m.rotation;',
    ],
  };
}
