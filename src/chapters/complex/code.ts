/**
 * The complex-number chapter as code: p = x + yi as the point (x, y, 0) of
 * the plane z = 0, and multiplying by q = |q|(cos θ + i sin θ) as a turn by θ
 * about z (scaled by |q| when the length is free). Mirroring z for Unity
 * leaves the plane and turns about z as they are.
 */
import { csFloat, DEGREE_DECIMALS, COMPONENT_DECIMALS, codeNumber } from '../../code/number';
import { comment, type CodeLine } from '../../code/text';
import { THREE_IMPORT } from '../../code/three';
import { fmtComplex } from '../../ui/format';
import type { CodeSample } from '../../ui/codeLens';
import type { ComplexModel, ComplexState } from './model';

/** The free length r: 6 decimals in the URL. */
const LENGTH_DECIMALS = 4;

export function complexCode(model: ComplexModel, state: ComplexState): CodeSample {
  const { p } = model;
  const angle = codeNumber(state.angle, DEGREE_DECIMALS);
  const point = comment('complex.code.point', { p: fmtComplex(p.re, p.im), angle: `${angle}°` });
  const free: CodeLine[] = model.free
    ? [comment('complex.code.length', { r: codeNumber(model.length, LENGTH_DECIMALS) })]
    : [];
  const x = codeNumber(p.re, COMPONENT_DECIMALS),
    y = codeNumber(p.im, COMPONENT_DECIMALS);
  return {
    three: [
      THREE_IMPORT,
      '',
      point,
      `const p = new THREE.Vector3(${x}, ${y}, 0);`,
      `const q = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 0, 1), THREE.MathUtils.degToRad(${angle}));`,
      ...free,
      model.free
        ? `const pq = p.clone().applyQuaternion(q).multiplyScalar(${codeNumber(model.length, LENGTH_DECIMALS)});`
        : 'const pq = p.clone().applyQuaternion(q);',
    ],
    unity: [
      comment('code.unity.mirrorPlane'),
      point,
      `Vector3 p = new Vector3(${csFloat(p.re, COMPONENT_DECIMALS)}, ${csFloat(p.im, COMPONENT_DECIMALS)}, 0f);`,
      `Quaternion q = Quaternion.AngleAxis(${csFloat(state.angle, DEGREE_DECIMALS)}, Vector3.forward);`,
      ...free,
      model.free ? `Vector3 pq = ${csFloat(model.length, LENGTH_DECIMALS)} * (q * p);` : 'Vector3 pq = q * p;',
    ],
  };
}
