/**
 * The pipeline chapter as code: step 2, the current segment's two keys (each
 * on the hemisphere of the key before it, negated where the chapter negates
 * it) interpolated at the segment's own u by slerp or squad; step 3, the
 * rotation matrix of the result. squad's slerps follow their quaternions as
 * given, so where an engine's slerp would turn to the other sign the
 * lecture's formula is written out instead.
 */
import { csQuat } from '../../code/cs';
import { UNITY_MIRROR } from '../../code/notes';
import { codeNumber, csFloat } from '../../code/number';
import { csSlerpAsGiven, jsSlerpAsGiven } from '../../code/slerp';
import { comment, type CodeLine } from '../../code/text';
import { THREE_IMPORT, jsQuat } from '../../code/three';
import { unityQuat } from '../../code/unity';
import { dot, norm, quat, type Quat } from '../../math/quaternion';
import { subscripted } from '../../app/track';
import type { CodeSample } from '../../ui/codeLens';
import type { PipelineModel, PipelineState } from './model';

const U_DECIMALS = 4;
/** A key off unit length by more than this is normalized in the code, as the chapter does. */
const UNIT_WITHIN = 1e-12;

/** One slerp of squad: the engine's own where it keeps the sign (a·b ≥ 0), else the lecture's formula. */
interface SlerpStep {
  readonly a: string;
  readonly b: string;
  readonly t: string;
  readonly out: string;
  readonly dot: number;
  readonly tag: string;
}

export function pipelineCode(model: PipelineModel, state: PipelineState): CodeSample {
  const { segment, rows, how } = model;
  const i = segment.index;
  const u = codeNumber(segment.u, U_DECIMALS);
  const uf = csFloat(segment.u, U_DECIMALS);
  // The key as the URL gives it, with the sign the chapter uses; normalized by the code where the chapter normalizes it.
  const key = (k: number): { q: Quat; normalize: boolean } => {
    const [x, y, z, w] = state.keys[k]!;
    const sign = rows[k]!.negated ? -1 : 1;
    const q = quat(sign * x!, sign * y!, sign * z!, sign * w!);
    return { q, normalize: Math.abs(norm(q) - 1) > UNIT_WITHIN };
  };
  const threeKey = (name: string, k: number) => {
    const { q, normalize } = key(k);
    return `const ${name} = ${jsQuat(q)}${normalize ? '.normalize()' : ''};`;
  };
  const unityKey = (name: string, k: number) => {
    const { q, normalize } = key(k);
    return `Quaternion ${name} = ${csQuat(unityQuat(q))}${normalize ? '.normalized' : ''};`;
  };
  const segmentNote = comment('pipeline.code.segment', {
    from: subscripted('k', i),
    to: subscripted('k', i + 1),
    u,
  });
  const negated: CodeLine[] = [i, i + 1]
    .filter((k) => rows[k]!.negated)
    .map((k) => comment('pipeline.code.negated', { key: subscripted('k', k) }));

  const three: CodeLine[] = [
    THREE_IMPORT,
    '',
    segmentNote,
    ...negated,
    threeKey('a', i),
    threeKey('b', i + 1),
    `const u = ${u};`,
  ];
  const unity: CodeLine[] = [
    UNITY_MIRROR,
    segmentNote,
    ...negated,
    unityKey('a', i),
    unityKey('b', i + 1),
    `float u = ${uf};`,
  ];

  if (how.kind === 'slerp') {
    three.push('const q = new THREE.Quaternion().slerpQuaternions(a, b, u);');
    unity.push('Quaternion q = Quaternion.Slerp(a, b, u);');
  } else {
    three.push(comment('pipeline.code.squad'), `const s0 = ${jsQuat(how.s0)};`, `const s1 = ${jsQuat(how.s1)};`);
    unity.push(
      comment('pipeline.code.squad'),
      `Quaternion s0 = ${csQuat(unityQuat(how.s0))};`,
      `Quaternion s1 = ${csQuat(unityQuat(how.s1))};`,
    );
    const steps: SlerpStep[] = [
      { a: 'a', b: 'b', t: 'u', out: 'q1', dot: dot(rows[i]!.used, rows[i + 1]!.used), tag: '1' },
      { a: 's0', b: 's1', t: 'u', out: 'q2', dot: dot(how.s0, how.s1), tag: '2' },
      { a: 'q1', b: 'q2', t: 'blend', out: 'q', dot: dot(how.outer, how.inner), tag: '' },
    ];
    for (const step of steps) {
      if (step.out === 'q') {
        three.push('const blend = 2 * u * (1 - u);');
        unity.push('float blend = 2f * u * (1f - u);');
      }
      if (step.dot < 0) {
        three.push(
          comment('pipeline.code.slerpFormula'),
          ...jsSlerpAsGiven(step.a, step.b, step.t, step.out, step.tag),
        );
        unity.push(
          comment('pipeline.code.slerpFormula'),
          ...csSlerpAsGiven(step.a, step.b, step.t, step.out, step.tag),
        );
      } else {
        three.push(`const ${step.out} = new THREE.Quaternion().slerpQuaternions(${step.a}, ${step.b}, ${step.t});`);
        unity.push(`Quaternion ${step.out} = Quaternion.Slerp(${step.a}, ${step.b}, ${step.t});`);
      }
    }
  }
  three.push(comment('pipeline.code.matrix'), 'const m = new THREE.Matrix4().makeRotationFromQuaternion(q);');
  unity.push(comment('pipeline.code.matrix'), 'Matrix4x4 m = Matrix4x4.Rotate(q);');
  return { three, unity };
}
