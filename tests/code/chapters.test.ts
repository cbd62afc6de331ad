/**
 * Every chapter's code, run: the three.js snippet with three.js 0.187 and the
 * Unity snippet with the Unity interpreter of engines.ts, for a few states
 * of each chapter (the lecture's worked examples where the chapter has them),
 * against the numbers the chapter's own model shows — Unity's mirrored in z.
 */
import * as THREE from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import type { AlgebraModel } from '../../src/chapters/algebra/model';
import type { ComplexModel } from '../../src/chapters/complex/model';
import type { EulerInterpolationModel } from '../../src/chapters/euler-interpolation/model';
import type { GimbalModel } from '../../src/chapters/gimbal/model';
import type { Keyframes2dModel } from '../../src/chapters/keyframes-2d/model';
import type { Keyframes3dModel } from '../../src/chapters/keyframes-3d/model';
import type { MatrixModel } from '../../src/chapters/matrix/model';
import type { PipelineModel } from '../../src/chapters/pipeline/model';
import type { RotationModel } from '../../src/chapters/rotation/model';
import type { SlerpModel } from '../../src/chapters/slerp/model';
import { unityMatrix3, unityQuat, unityVector } from '../../src/code/unity';
import { mat3FromMat4 } from '../../src/math/matrix';
import { fromAxisAngle, toMatrix4 } from '../../src/math/quaternion';
import { degToRad } from '../../src/math/vector';
import { CHAPTER_IDS } from '../../src/app/registry';
import { fmt } from '../../src/ui/format';
import { chapterCode, loadChapter } from './chapter';
import { englishText, mat3Of, quatOf, runThree, runUnity, vecOf, type UVec } from './engines';
import { expectNumbersClose, expectQuat, expectSameRotation, expectVec } from './helpers';

const Z = { x: 0, y: 0, z: 1 };
/** The rotation matrix (row-major 3×3) of a three.js Euler. */
const eulerMatrix = (euler: unknown) => mat3Of(new THREE.Matrix4().makeRotationFromEuler(euler as THREE.Euler));
/** The rotation matrix of a quaternion read back from either engine. */
const quatMatrix = (q: unknown) => mat3FromMat4(toMatrix4(quatOf(q)));
const v2 = (value: unknown): number[] => (value instanceof THREE.Vector2 ? [value.x, value.y] : [...(value as UVec).c]);

// Loading the eleven chapter modules (three.js, scenes) takes seconds on a busy machine: once, before the tests.
beforeAll(async () => {
  for (const id of CHAPTER_IDS) await loadChapter(id);
}, 120_000);

it('every chapter declares its code', async () => {
  for (const id of CHAPTER_IDS) expect((await loadChapter(id)).code, id).toBeTypeOf('function');
});

describe('keyframes-2d', () => {
  const QUERIES = ['', 't=0.25', 't=0.6', 't=1', 't=0.3337&times=0,0.2,1', 'keys=1,2,30;-3.5,4.25,-400&t=0.8123'];
  it('reproduces p(t) and θ(t) of the current segment, and the turn about z', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, Keyframes2dModel>('keyframes-2d', query);
      const three = runThree(sample.three);
      expectNumbersClose(v2(three.p), [model.now.x, model.now.y]);
      expect(Math.abs((three.theta as number) - model.now.angleDeg)).toBeLessThan(1e-6);
      expectQuat(quatOf(three.rotation), fromAxisAngle(Z, degToRad(model.now.angleDeg)));
      const unity = runUnity(sample.unity);
      expectNumbersClose(v2(unity.p), [model.now.x, model.now.y]);
      expectVec(vecOf(unity.position), unityVector({ x: model.now.x, y: model.now.y, z: 0 }));
      expectQuat(quatOf(unity.rotation), unityQuat(fromAxisAngle(Z, degToRad(model.now.angleDeg))));
    }
  });
});

describe('keyframes-3d', () => {
  const QUERIES = [
    't=0.4',
    'interp=cubic&t=0.4',
    'interp=cubic&t=0.85&order=XYZ',
    'interp=cubic&t=1',
    'order=zxy&t=0.1234',
  ];
  it('reproduces the pose at t, linear and cubic, in the chapter’s order', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, Keyframes3dModel>('keyframes-3d', query);
      const three = runThree(sample.three);
      expectVec(vecOf(three.position), model.now.position);
      expectNumbersClose(eulerMatrix(three.rotation), model.now.rotation);
      const unity = runUnity(sample.unity);
      expectVec(vecOf(unity.position), unityVector(model.now.position));
      expectNumbersClose(quatMatrix(unity.rotation), unityMatrix3(model.now.rotation));
    }
  });
});

describe('euler-interpolation', () => {
  const QUERIES = [
    '',
    'from=0,40,170&to=0,40,-170&t=0.3',
    'from=0,80,30&to=180,80,-150&t=0.5',
    'order=YXZ&t=0.7',
    'order=zyx&from=10,-20,30&to=-100,50,160&t=0.25',
  ];
  it('reproduces the Euler lerp and the slerp of the keys', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, EulerInterpolationModel>('euler-interpolation', query);
      const three = runThree(sample.three);
      expectSameRotation(quatOf(three.eulerLerp), model.euler.pose.quat);
      expectSameRotation(quatOf(three.slerped), model.slerp.pose.quat);
      const unity = runUnity(sample.unity);
      expectSameRotation(quatOf(unity.eulerLerp), unityQuat(model.euler.pose.quat));
      expectSameRotation(quatOf(unity.slerped), unityQuat(model.slerp.pose.quat));
    }
  });
});

describe('algebra', () => {
  const QUERIES = ['', 'p=1.5,-2,0.25,3&q=-1000,0.000001,7,2.5', 'p=0,0,0,0&q=1,2,3,4'];
  it('reproduces pq, qp, p* and ‖pq‖ of the numbers as typed, in both engines', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, AlgebraModel>('algebra', query);
      const scale = Math.max(1, model.norms.p * model.norms.q);
      for (const run of [runThree(sample.three), runUnity(sample.unity)]) {
        expectQuat(quatOf(run.pq), model.pq, 1e-9 * scale);
        expectQuat(quatOf(run.qp), model.qp, 1e-9 * scale);
        expectQuat(quatOf(run.pConjugate), model.p.conjugate, 1e-9);
        expect(Math.abs((run.pqLength as number) - model.norms.pq)).toBeLessThanOrEqual(1e-9 * scale);
      }
    }
    // The lecture's ij = k and the chapter's default p = 1 + 2i + k (written w last), q = i + j + 2... as numbers.
    expect(englishText((await chapterCode('algebra', '')).sample.three)).toContain(
      'const p = new THREE.Quaternion(1.0000, 2.0000, 0.0000, 1.0000);',
    );
  });
});

describe('complex', () => {
  const QUERIES = ['', 'angle=-30&p=-3.5,2.25', 'angle=45&r=1.414214', 'angle=720&p=0.1234,-5', 'angle=90&p=1,0'];
  it('reproduces pq as p turned about z (and scaled by |q|)', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, ComplexModel>('complex', query);
      const expected = { x: model.product.re, y: model.product.im, z: 0 };
      expectVec(vecOf(runThree(sample.three).pq), expected);
      expectVec(vecOf(runUnity(sample.unity).pq), unityVector(expected));
    }
    // q = i turns 1 into i.
    const { sample } = await chapterCode('complex', 'angle=90&p=1,0');
    expectVec(vecOf(runThree(sample.three).pq), { x: 0, y: 1, z: 0 }, 1e-12);
  });
});

describe('rotation', () => {
  const QUERIES = [
    '',
    'axis=0,0,1&angle=90&p=1,0,0',
    'rangle=90&raxis=0,1,0&order=qr',
    'rangle=-45&raxis=1,2,3&axis=-1,0.5,2&angle=400&p=1,-2,3.5',
  ];
  it('reproduces q, p′ = q p q* and the composed rotation', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, RotationModel>('rotation', query);
      const three = runThree(sample.three);
      expectQuat(quatOf(three.q), model.rotation.q);
      expectVec(vecOf(three.rotated), model.pPrime);
      const unity = runUnity(sample.unity);
      expectQuat(quatOf(unity.q), unityQuat(model.rotation.q));
      expectVec(vecOf(unity.rotated), unityVector(model.pPrime));
      if (model.second) {
        expectVec(vecOf(three.result), model.result);
        expectVec(vecOf(unity.result), unityVector(model.result));
      } else expect(three.result).toBeUndefined();
    }
    // The brief's example: 90° about z turns (1, 0, 0) into (0, 1, 0).
    const { sample } = await chapterCode('rotation', 'axis=0,0,1&angle=90&p=1,0,0');
    expectVec(vecOf(runThree(sample.three).rotated), { x: 0, y: 1, z: 0 }, 1e-12);
  });
});

describe('slerp', () => {
  const QUERIES = [
    '',
    't=0.25',
    'p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5',
    'q=0,0,0.866025,-0.5&t=0.5',
    'q=0,0,0.5,-0.8660254&t=0.25&long=1',
    'q=0,0,0.000001,1&t=0.5',
    'q=0,0,0,-1&long=1&t=0.3',
    'p=0.2,-0.4,0.1,0.8888194&q=-0.5,0.5,-0.5,-0.5&t=0.9&long=1',
    'p=0.2,-0.4,0.1,0.8888194&q=-0.5,0.5,-0.5,-0.5&t=0.9',
  ];
  it('reproduces s = slerp(p, q, t), the short way, the long way and q = −p', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, SlerpModel>('slerp', query);
      expectQuat(quatOf(runThree(sample.three).s), model.point.s);
      expectQuat(quatOf(runUnity(sample.unity).s), unityQuat(model.point.s));
    }
    // The example: 90° about y, half way: s = (0, sin 22.5°, 0, cos 22.5°).
    const { sample } = await chapterCode('slerp', 'p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5');
    const half = Math.PI / 8;
    expectQuat(quatOf(runThree(sample.three).s), { x: 0, y: Math.sin(half), z: 0, w: Math.cos(half) });
  });

  it('writes the long way out, because slerpQuaternions takes the short way even with b negated', async () => {
    const { model, sample } = await chapterCode<unknown, SlerpModel>('slerp', 'q=0,0,0.5,-0.8660254&t=0.25&long=1');
    const short = (await chapterCode<unknown, SlerpModel>('slerp', 'q=0,0,0.5,-0.8660254&t=0.25')).model.point.s;
    const p = new THREE.Quaternion(0, 0, 0, 1);
    const q = new THREE.Quaternion(0, 0, 0.5, -0.8660254).normalize();
    const negated = new THREE.Quaternion().slerpQuaternions(p, q.clone().set(-q.x, -q.y, -q.z, -q.w), 0.25);
    expectSameRotation(quatOf(negated), short);
    expect(Math.abs(quatOf(negated).z - model.point.s.z)).toBeGreaterThan(0.1);
    expect(englishText(sample.three)).not.toMatch(/\.slerpQuaternions\(/);
    expectQuat(quatOf(runThree(sample.three).s), model.point.s);
  });
});

describe('matrix', () => {
  const QUERIES = ['', 'q=0.1,-0.7,0.3,-0.6403124', 'q=0.333333,0.666667,0.666667,0'];
  it('reproduces the matrix of q and the quaternion back (w ≥ 0, as the page shows it)', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, MatrixModel>('matrix', query);
      const three = runThree(sample.three);
      expectNumbersClose(mat3Of(three.m), model.rotation);
      expectQuat(quatOf(three.back), model.robust.result);
      const unity = runUnity(sample.unity);
      expectNumbersClose(mat3Of(unity.m), unityMatrix3(model.rotation));
      expectSameRotation(quatOf(unity.back), unityQuat(model.robust.result));
    }
  });

  it('is the lecture’s matrix for the lecture’s Euler example, and takes a typed matrix as its nearest rotation', async () => {
    const { model, sample } = await chapterCode<unknown, MatrixModel>('matrix', '');
    const s2 = Math.SQRT2,
      s3 = Math.sqrt(3);
    const lecture = [
      s2 / 4,
      (2 + s3) / 4,
      (-2 + s3) / 4,
      -s2 / 4,
      (2 - s3) / 4,
      (-2 - s3) / 4,
      -s3 / 2,
      s2 / 4,
      s2 / 4,
    ];
    expectNumbersClose(mat3Of(runThree(sample.three).m), lecture);
    const typed = model.rotation.map((v) => v.toFixed(4)).join(',');
    const fromTyped = await chapterCode<unknown, MatrixModel>('matrix', `m=${typed}`);
    expect(fromTyped.model.typed).toBe(true);
    const three = runThree(fromTyped.sample.three);
    expectNumbersClose(mat3Of(three.m), fromTyped.model.source3);
    expectQuat(quatOf(three.q), fromTyped.model.robust.result);
    const unity = runUnity(fromTyped.sample.unity);
    expectNumbersClose(mat3Of(unity.m), unityMatrix3(fromTyped.model.source3));
    expectSameRotation(quatOf(unity.q), unityQuat(fromTyped.model.robust.result));
  });
});

describe('gimbal', () => {
  const QUERIES = [
    '',
    'y=90',
    'order=zyx&x=10&y=-90&z=70',
    'order=YXZ&x=-20&y=35&z=160',
    'drive=quat&t=0.3',
    'drive=quat&t=0.5&y=90',
  ];
  it('reproduces the pose and the angles read back, gimbal lock included', async () => {
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, GimbalModel>('gimbal', query);
      const three = runThree(sample.three);
      expectSameRotation(quatOf(three.q), model.quat);
      const back = model.readBack.anglesDeg;
      const degrees = three.degrees as number[];
      // As the page shows them (2 decimals); in gimbal lock three.js's asin(m₁₃) turns the 1e-10 of a written
      // number into ~1e-5 rad of the middle angle, still far inside those decimals, so the close check is for the rest.
      expect(degrees.map((d) => fmt(d, 2))).toEqual([back.x, back.y, back.z].map((d) => fmt(d, 2)));
      if (!model.readBack.gimbalLock) expectNumbersClose(degrees, [back.x, back.y, back.z], 1e-5);
      expectSameRotation(quatOf(runUnity(sample.unity).q), unityQuat(model.quat));
    }
    // The lecture's β = 90°: only α + γ survives; read back, γ is 0 and α is the sum.
    const { sample } = await chapterCode('gimbal', 'x=30&y=90&z=20');
    expectNumbersClose(runThree(sample.three).degrees as number[], [50, 90, 0], 1e-5);
  });
});

describe('pipeline', () => {
  const FAR_KEYS =
    'keys=-0.569945,0.183719,-0.756004,-0.264324;-0.406134,0.018901,0.637653,0.654291;0.520888,-0.392353,0.694886,0.303096';
  const QUERIES = [
    '',
    't=0.6',
    'interp=squad&t=0.6',
    'keys=0,0,0,1;0,0.707107,0,0.707107;0,-0.92388,0,-0.382683&t=0.7',
    'keys=0,0,0,1;0,0.707107,0,0.707107;0,-0.92388,0,-0.382683&t=0.7&interp=squad',
    ...[0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 0.9].map((t) => `${FAR_KEYS}&interp=squad&t=${t}`),
  ];
  it('reproduces q(t) by slerp and squad and its matrix', async () => {
    let writtenOut = 0;
    for (const query of QUERIES) {
      const { model, sample } = await chapterCode<unknown, PipelineModel>('pipeline', query);
      const three = runThree(sample.three);
      expectQuat(quatOf(three.q), model.q);
      expectNumbersClose(mat3Of(three.m), model.matrix);
      const unity = runUnity(sample.unity);
      expectQuat(quatOf(unity.q), unityQuat(model.q));
      expectNumbersClose(mat3Of(unity.m), unityMatrix3(model.matrix));
      if (englishText(sample.three).includes('Math.acos')) writtenOut++;
    }
    // Keys far apart give squad's inner slerps a negative dot product: there the formula is written out.
    expect(writtenOut).toBeGreaterThan(0);
  });
});
