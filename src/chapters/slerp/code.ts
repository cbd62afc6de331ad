/**
 * The slerp chapter as code: p and q (normalized as the chapter does), t,
 * and s = slerp(p, q, t) by the engine's own slerp — which takes the short
 * way, as the chapter does unless the long way is asked while p·q < 0. Then
 * the lecture's formula is written out (and for q = −p, where every great
 * circle reaches q, the one through the chapter's e₂).
 */
import { csQuat } from '../../code/cs';
import { UNITY_MIRROR } from '../../code/notes';
import { codeNumber, csFloat } from '../../code/number';
import { csSlerpAsGiven, jsSlerpAsGiven } from '../../code/slerp';
import { comment, type CodeLine } from '../../code/text';
import { THREE_IMPORT, jsQuat } from '../../code/three';
import { unityQuat } from '../../code/unity';
import { norm, type Quat } from '../../math/quaternion';
import { fmt } from '../../ui/format';
import type { CodeSample } from '../../ui/codeLens';
import type { SlerpModel, SlerpState } from './model';

/** A quaternion the chapter normalizes first is written as given and normalized in the code too. */
const UNIT_WITHIN = 1e-12;
const T_DECIMALS = 4;

export function slerpCode(model: SlerpModel, state: SlerpState): CodeSample {
  const { path, point } = model;
  const long = path.long && path.farSide;
  const t = codeNumber(state.t, T_DECIMALS);
  const tf = csFloat(state.t, T_DECIMALS);
  const dot = fmt(path.dot);
  const threeQuat = (name: string, q: Quat) =>
    `const ${name} = ${jsQuat(q)}${Math.abs(norm(q) - 1) > UNIT_WITHIN ? '.normalize()' : ''};`;
  const unityQuatLine = (name: string, q: Quat) =>
    `Quaternion ${name} = ${csQuat(unityQuat(q))}${Math.abs(norm(q) - 1) > UNIT_WITHIN ? '.normalized' : ''};`;

  const three: CodeLine[] = [THREE_IMPORT, '', threeQuat('p', state.p), threeQuat('q', state.q), `const t = ${t};`];
  const unity: CodeLine[] = [
    UNITY_MIRROR,
    unityQuatLine('p', state.p),
    unityQuatLine('q', state.q),
    `float t = ${tf};`,
  ];

  if (long && point.antipodal) {
    // q = −p: the chapter turns through e₂ = perpendicular(p), by t·180°.
    const e2 = path.e2;
    three.push(
      comment('slerp.code.antipodal'),
      `const e2 = ${jsQuat(e2)};`,
      'const c = Math.cos(t * Math.PI);',
      'const sn = Math.sin(t * Math.PI);',
      'const s = new THREE.Quaternion(c * p.x + sn * e2.x, c * p.y + sn * e2.y, c * p.z + sn * e2.z, c * p.w + sn * e2.w);',
    );
    unity.push(
      comment('slerp.code.antipodal'),
      `Quaternion e2 = ${csQuat(unityQuat(e2))};`,
      'float c = Mathf.Cos(t * Mathf.PI);',
      'float sn = Mathf.Sin(t * Mathf.PI);',
      'Quaternion s = new Quaternion(c * p.x + sn * e2.x, c * p.y + sn * e2.y, c * p.z + sn * e2.z, c * p.w + sn * e2.w);',
    );
  } else if (long) {
    three.push(comment('slerp.code.longThree', { dot }), ...jsSlerpAsGiven('p', 'q', 't', 's'));
    unity.push(comment('slerp.code.longUnity', { dot }), ...csSlerpAsGiven('p', 'q', 't', 's'));
  } else {
    const flip = path.farSide ? [comment('slerp.code.flip', { dot })] : [];
    three.push(...flip, 'const s = new THREE.Quaternion().slerpQuaternions(p, q, t);');
    unity.push(...flip, 'Quaternion s = Quaternion.Slerp(p, q, t);');
  }
  return { three, unity };
}
