/**
 * The 3D keyframe chapter as code: the current segment's keys and its own u,
 * each of the six channels interpolated on its own — in a straight line, or
 * as the Catmull–Rom cubic in Hermite form with the chapter's tangents — and
 * the angles then made an Euler rotation in the chapter's order.
 */
import { csEulerDeclaration, csVector3 } from '../../code/cs';
import { UNITY_MIRROR, UNITY_MIRROR_ANGLES, threeOrderNote, unityOrderNote } from '../../code/notes';
import { COMPONENT_DECIMALS, DEGREE_DECIMALS, codeNumber, csFloat } from '../../code/number';
import { comment, type CodeLine } from '../../code/text';
import { THREE_DEG, THREE_IMPORT, jsEuler, jsVector3 } from '../../code/three';
import { unityVector } from '../../code/unity';
import { subscripted } from '../../app/track';
import type { CodeSample } from '../../ui/codeLens';
import type { Keyframes3dModel, Keyframes3dState } from './model';

const U_DECIMALS = 4;

/** Channels 0–2 (position) and 3–5 (angles about x, y, z, degrees) of a key or a tangent. */
const position = (values: readonly number[]) => ({ x: values[0]!, y: values[1]!, z: values[2]! });
/** Six channels as a JavaScript array: positions with 4 decimals, angles with 2. */
const jsChannels = (values: readonly number[]) =>
  `[${values.map((v, c) => codeNumber(v, c < 3 ? COMPONENT_DECIMALS : DEGREE_DECIMALS)).join(', ')}]`;

export function keyframes3dCode(model: Keyframes3dModel, state: Keyframes3dState): CodeSample {
  const { segment, form } = model;
  const names = { from: subscripted('k', segment.index), to: subscripted('k', segment.index + 1) };
  const u = codeNumber(segment.u, U_DECIMALS);
  const uf = csFloat(segment.u, U_DECIMALS);
  const order = state.order;
  const rotationThree = [THREE_DEG, threeOrderNote(order)];
  const rotationUnity = [UNITY_MIRROR_ANGLES, unityOrderNote(order)];
  const byAngles = { x: 'angles.x', y: 'angles.y', z: 'angles.z' };

  if (form.kind === 'linear') {
    const where = comment('keyframes-3d.code.linear', { ...names, u });
    return {
      three: [
        THREE_IMPORT,
        '',
        where,
        `const u = ${u};`,
        `const position = new THREE.Vector3().lerpVectors(${jsVector3(position(form.from))}, ${jsVector3(position(form.to))}, u);`,
        `const angles = new THREE.Vector3().lerpVectors(${jsAngles(form.from)}, ${jsAngles(form.to)}, u);`,
        ...rotationThree,
        `const rotation = ${jsEuler(byAngles, order)};`,
      ],
      unity: [
        UNITY_MIRROR,
        where,
        `float u = ${uf};`,
        `Vector3 position = Vector3.Lerp(${csVector3(unityVector(position(form.from)))}, ${csVector3(unityVector(position(form.to)))}, u);`,
        `Vector3 angles = Vector3.Lerp(${csAngles(form.from)}, ${csAngles(form.to)}, u);`,
        ...rotationUnity,
        csEulerDeclaration('rotation', byAngles, order),
      ],
    };
  }

  const h = codeNumber(form.h, U_DECIMALS);
  const where = comment('keyframes-3d.code.cubic', { ...names, u, h });
  const channels = comment('keyframes-3d.code.channels');
  // Positions and their slopes mirrored like any vector; the angles as they are (the rotation mirrors them).
  const unityPosition = (name: string, values: readonly number[]): CodeLine =>
    `Vector3 ${name} = ${csVector3(unityVector(position(values)))};`;
  const unityAngles = (name: string, values: readonly number[]): CodeLine => `Vector3 ${name} = ${csAngles(values)};`;
  return {
    three: [
      THREE_IMPORT,
      '',
      where,
      `const u = ${u};`,
      `const h = ${h};`,
      'const h00 = 2 * u ** 3 - 3 * u ** 2 + 1;',
      'const h10 = u ** 3 - 2 * u ** 2 + u;',
      'const h01 = -2 * u ** 3 + 3 * u ** 2;',
      'const h11 = u ** 3 - u ** 2;',
      channels,
      `const p0 = ${jsChannels(form.from)};`,
      `const m0 = ${jsChannels(form.tangentFrom)};`,
      `const p1 = ${jsChannels(form.to)};`,
      `const m1 = ${jsChannels(form.tangentTo)};`,
      'const v = p0.map((p, c) => h00 * p + h10 * h * m0[c] + h01 * p1[c] + h11 * h * m1[c]);',
      'const position = new THREE.Vector3(v[0], v[1], v[2]);',
      ...rotationThree,
      `const rotation = ${jsEuler({ x: 'v[3]', y: 'v[4]', z: 'v[5]' }, order)};`,
    ],
    unity: [
      UNITY_MIRROR,
      where,
      `float u = ${uf};`,
      `float h = ${csFloat(form.h, U_DECIMALS)};`,
      'float h00 = 2f * u * u * u - 3f * u * u + 1f;',
      'float h10 = u * u * u - 2f * u * u + u;',
      'float h01 = -2f * u * u * u + 3f * u * u;',
      'float h11 = u * u * u - u * u;',
      channels,
      unityPosition('p0', form.from),
      unityPosition('m0', form.tangentFrom),
      unityPosition('p1', form.to),
      unityPosition('m1', form.tangentTo),
      unityAngles('a0', form.from),
      unityAngles('n0', form.tangentFrom),
      unityAngles('a1', form.to),
      unityAngles('n1', form.tangentTo),
      'Vector3 position = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;',
      'Vector3 angles = h00 * a0 + h10 * h * n0 + h01 * a1 + h11 * h * n1;',
      ...rotationUnity,
      csEulerDeclaration('rotation', byAngles, order),
    ],
  };
}

/** A key's angles (degrees) as a three.js Vector3, not mirrored: the rotation is built from them per axis. */
const jsAngles = (values: readonly number[]) =>
  `new THREE.Vector3(${[3, 4, 5].map((c) => codeNumber(values[c]!, DEGREE_DECIMALS)).join(', ')})`;
/** The same for Unity (csEuler mirrors the rotation itself). */
const csAngles = (values: readonly number[]) =>
  `new Vector3(${[3, 4, 5].map((c) => csFloat(values[c]!, DEGREE_DECIMALS)).join(', ')})`;
