/**
 * The 2D keyframe chapter as code: the current segment's two keys and its
 * own u, the lecture's p(t) = (1 − t)p₀ + t·p₁ and θ(t) = (1 − t)θ₀ + t·θ₁
 * (its t is u), and the pose in 3D: the point (x, y, 0) and a turn by θ about z.
 */
import { csVector2 } from '../../code/cs';
import { DEGREE_DECIMALS, csFloat, codeNumber } from '../../code/number';
import { comment } from '../../code/text';
import { THREE_IMPORT, jsVector2 } from '../../code/three';
import { subscripted } from '../../app/track';
import type { CodeSample } from '../../ui/codeLens';
import type { Keyframes2dModel, Keyframes2dState } from './model';

/** The segment's own u: written with enough digits that the lerp reproduces the page's numbers. */
const U_DECIMALS = 4;

export function keyframes2dCode(model: Keyframes2dModel, state: Keyframes2dState): CodeSample {
  const { segment, from, to } = model;
  const where = comment('keyframes-2d.code.segment', {
    from: subscripted('k', segment.index),
    to: subscripted('k', segment.index + 1),
    u: codeNumber(segment.u, U_DECIMALS),
    t: codeNumber(state.t, U_DECIMALS),
  });
  const plane = comment('keyframes-2d.code.plane');
  const angle = (v: number) => codeNumber(v, DEGREE_DECIMALS);
  return {
    three: [
      THREE_IMPORT,
      '',
      where,
      `const p0 = ${jsVector2(from.x, from.y)};`,
      `const p1 = ${jsVector2(to.x, to.y)};`,
      `const u = ${codeNumber(segment.u, U_DECIMALS)};`,
      'const p = new THREE.Vector2().lerpVectors(p0, p1, u);',
      `const theta = THREE.MathUtils.lerp(${angle(from.angleDeg)}, ${angle(to.angleDeg)}, u);`,
      plane,
      'const position = new THREE.Vector3(p.x, p.y, 0);',
      'const rotation = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), THREE.MathUtils.degToRad(theta));',
    ],
    unity: [
      comment('code.unity.mirrorPlane'),
      where,
      `Vector2 p0 = ${csVector2(from.x, from.y)};`,
      `Vector2 p1 = ${csVector2(to.x, to.y)};`,
      `float u = ${csFloat(segment.u, U_DECIMALS)};`,
      'Vector2 p = Vector2.Lerp(p0, p1, u);',
      `float theta = Mathf.Lerp(${csFloat(from.angleDeg, DEGREE_DECIMALS)}, ${csFloat(to.angleDeg, DEGREE_DECIMALS)}, u);`,
      plane,
      'Vector3 position = new Vector3(p.x, p.y, 0f);',
      'Quaternion rotation = Quaternion.AngleAxis(theta, Vector3.forward);',
    ],
  };
}
