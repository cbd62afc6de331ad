/**
 * The algebra chapter as code: p and q as they are typed (general
 * quaternions, never normalized), the products pq and qp, p's conjugate and
 * the magnitude of pq. Pure algebra: Unity's Quaternion multiplies the same
 * four numbers the same way, so its snippet keeps them as they are.
 */
import { csQuat } from '../../code/cs';
import { comment } from '../../code/text';
import { THREE_IMPORT, jsQuat } from '../../code/three';
import type { CodeSample } from '../../ui/codeLens';
import type { AlgebraModel, AlgebraState } from './model';

export function algebraCode(_model: AlgebraModel, state: AlgebraState): CodeSample {
  return {
    three: [
      THREE_IMPORT,
      '',
      comment('algebra.code.general'),
      `const p = ${jsQuat(state.p)};`,
      `const q = ${jsQuat(state.q)};`,
      comment('algebra.code.product'),
      'const pq = new THREE.Quaternion().multiplyQuaternions(p, q);',
      'const qp = new THREE.Quaternion().multiplyQuaternions(q, p);',
      comment('algebra.code.conjugate'),
      'const pConjugate = p.clone().conjugate();',
      'const pqLength = pq.length();',
    ],
    unity: [
      comment('algebra.code.unity'),
      `Quaternion p = ${csQuat(state.p)};`,
      `Quaternion q = ${csQuat(state.q)};`,
      comment('algebra.code.product'),
      'Quaternion pq = p * q;',
      'Quaternion qp = q * p;',
      comment('algebra.code.conjugate'),
      'Quaternion pConjugate = new Quaternion(-p.x, -p.y, -p.z, p.w);',
      'float pqLength = Mathf.Sqrt(Quaternion.Dot(pq, pq));',
    ],
  };
}
