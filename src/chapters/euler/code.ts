/**
 * The Euler chapter as code: its angles in its order, and in the order it is
 * compared with, as three.js Euler objects (the order three.js names by the
 * matrix product) and as Unity rotations (Quaternion.Euler has one order
 * only; the others are three AngleAxis turns), with their matrices.
 */
import { csEulerDeclaration } from '../../code/cs';
import { UNITY_MIRROR_ANGLES, threeOrderNote, unityOrderNote } from '../../code/notes';
import { comment } from '../../code/text';
import { THREE_DEG, THREE_IMPORT, jsEuler, matrixProduct } from '../../code/three';
import type { CodeSample } from '../../ui/codeLens';
import type { EulerModel, EulerState } from './model';

export function eulerCode(model: EulerModel, state: EulerState): CodeSample {
  const { anglesDeg } = model;
  const compareNote = comment('euler.code.compare', { order: state.compare, product: matrixProduct(state.compare) });
  return {
    three: [
      THREE_IMPORT,
      '',
      THREE_DEG,
      threeOrderNote(state.order),
      `const euler = ${jsEuler(anglesDeg, state.order)};`,
      'const matrix = new THREE.Matrix4().makeRotationFromEuler(euler);',
      compareNote,
      `const compare = ${jsEuler(anglesDeg, state.compare)};`,
      'const compareMatrix = new THREE.Matrix4().makeRotationFromEuler(compare);',
    ],
    unity: [
      UNITY_MIRROR_ANGLES,
      unityOrderNote(state.order),
      csEulerDeclaration('rotation', anglesDeg, state.order),
      'Matrix4x4 matrix = Matrix4x4.Rotate(rotation);',
      compareNote,
      csEulerDeclaration('compare', anglesDeg, state.compare),
      'Matrix4x4 compareMatrix = Matrix4x4.Rotate(compare);',
    ],
  };
}
