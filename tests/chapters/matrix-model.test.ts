import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  checkRotation,
  determinantMat3,
  mat3FromMat4,
  multiplyMat3,
  nearestRotation,
  transposeMat3,
  type Mat3,
} from '../../src/math/matrix';
import {
  conjugate,
  fromAxisAngle,
  fromRotationMatrix,
  multiply,
  quat,
  rotationMatrixBranch,
  toMatrix4,
  type Quat,
} from '../../src/math/quaternion';
import {
  at4,
  branchDiagonal,
  checkTypedMatrix,
  derivation,
  entryFormulas,
  evaluateShape,
  halfTurnQuat,
  LECTURE_Q,
  lectureSteps,
  linkPatch,
  matrixLocal,
  matrixModel,
  matrixOf,
  NEAR_HALF_TURN_DEGREES,
  parseTypedMatrix,
  quatDistance,
  quatPatch,
  robustSteps,
  roundMatrix,
  SWEEP_AXES,
  SWEEP_CLOSEST,
  sweepAt,
  sweepCurve,
  TYPED_TOLERANCE,
  typedPatch,
  VISIBLE_ERROR,
  writtenMatrix,
  halfTurnExamplePatch,
  type MatrixState,
} from '../../src/chapters/matrix/model';
import { degToRad } from '../../src/math/vector';
import { expectMatClose, expectQuatClose, expectSameRotation, expectVecClose, unitQuat } from '../math/helpers';

/** 179.98° about (1, 2, 2), its matrix written with 6 decimals (the "Near 180°" example, in the sweep). */
const nearHalfTurnMatrix = () => writtenMatrix(NEAR_HALF_TURN_DEGREES, SWEEP_AXES['122'], 6);
/** The sweep's own state, at its defaults: it does not change what the other figures show. */
const SWEEP = { sweep: 170, about: '122', digits: '4' } as const;
const model = (q: Quat, m: readonly number[] | null = null) => matrixModel({ q, m, ...SWEEP });
/** The largest |entry| of MMᵀ − I, and det M − 1, for a rotation to be checked to the last bits. */
const orthonormality = (m: Mat3) => ({
  rows: Math.max(...multiplyMat3(m, transposeMat3(m)).map((v, k) => Math.abs(v - (k % 4 === 0 ? 1 : 0)))),
  det: determinantMat3(m) - 1,
});
const frobenius = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((v, k) => v - b[k]!));

/** q with q_w ≥ 0: the one both methods return. */
const canonical = (q: Quat): Quat => (q.w < 0 ? { x: -q.x, y: -q.y, z: -q.z, w: -q.w } : q);
const lectureQ = LECTURE_Q;

describe('quaternion → matrix: each entry and its formula', () => {
  it('every entry formula, evaluated with q, is the entry of toMatrix4(q)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        for (const e of entryFormulas(q)) {
          expect(e.value).toBe(at4(toMatrix4(q), e.row, e.col));
          expect(evaluateShape(e.shape, q)).toBeCloseTo(e.value, 14);
        }
      }),
    );
  });

  it('has the lecture’s shapes: 1 − 2(q_y² + q_z²) at m11, 2(q_x q_y − q_w q_z) at m12, 2(q_y q_z + q_w q_x) at m32', () => {
    const [m11, m12, , , , , , m32] = entryFormulas(lectureQ);
    expect(m11!.shape).toEqual({ kind: 'diagonal', a: 'y', b: 'z' });
    expect(m12!.shape).toEqual({ kind: 'off', a: 'x', b: 'y', sign: -1, c: 'z' });
    expect(m32!.shape).toEqual({ kind: 'off', a: 'y', b: 'z', sign: 1, c: 'x' });
  });

  it('gives the Euler slide’s matrix for the lecture example (√2/4, (2+√3)/4, …)', () => {
    const r2 = Math.SQRT2,
      r3 = Math.sqrt(3);
    const slide = [r2 / 4, (2 + r3) / 4, (-2 + r3) / 4, -r2 / 4, (2 - r3) / 4, (-2 - r3) / 4, -r3 / 2, r2 / 4, r2 / 4];
    expectMatClose(
      entryFormulas(lectureQ).map((e) => e.value),
      slide,
      1e-15 * 4,
    );
  });
});

describe('matrix → quaternion: the lecture’s method step by step', () => {
  it('the 4×4 diagonal adds up to 4q_w², the 3×3 trace is 4q_w² − 1, and m21 − m12 = 4q_w q_z (and likewise)', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const s = lectureSteps(toMatrix4(q));
        expect(s.sum).toBeCloseTo(4 * q.w ** 2, 14);
        expect(s.trace).toBeCloseTo(4 * q.w ** 2 - 1, 14);
        expect(s.diagonal[3]).toBe(1);
        expect(s.differences.z.value).toBeCloseTo(4 * q.w * q.z, 14);
        expect(s.differences.x.value).toBeCloseTo(4 * q.w * q.x, 14);
        expect(s.differences.y.value).toBeCloseTo(4 * q.w * q.y, 14);
        expect([
          s.differences.z.plus.row,
          s.differences.z.plus.col,
          s.differences.z.minus.row,
          s.differences.z.minus.col,
        ]).toEqual([2, 1, 1, 2]);
      }),
    );
  });

  it('recovers q (with q_w ≥ 0) wherever q_w is not small, and says so', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        fc.pre(Math.abs(q.w) > 0.1);
        const s = lectureSteps(mat3FromMat4(toMatrix4(q)));
        expect(s.w).toBeCloseTo(Math.abs(q.w), 14);
        expectQuatClose(s.result, canonical(q), 1e-13);
        expect(s.result.w).toBeGreaterThan(0);
        expect(s.status).toBe('ok');
        expect(s.amplification).toBeCloseTo(1 / (4 * Math.abs(q.w)), 12);
      }),
    );
  });

  it('near 180°, typed with 6 decimals, it blows up: a q of length in the thousands, while the robust method is right', () => {
    const m = nearHalfTurnMatrix();
    expect(checkRotation(m), 'a rotation within the tolerance').toMatchObject({ ok: true });
    const s = lectureSteps(m);
    const truth = fromAxisAngle({ x: 1, y: 2, z: 2 }, degToRad(179.98));
    expect(s.status).toBe('wrong');
    expect(s.failure).toBeNull();
    expect(s.divisor).toBeLessThan(1e-6);
    expect(s.norm).toBeGreaterThan(1000);
    expect(s.error).toBeGreaterThan(1000);
    expectSameRotation(fromRotationMatrix(m), truth, 1e-6);
    // The true 4q_w² is below the rounding of the entries.
    expect(4 * truth.w ** 2).toBeLessThan(2e-7);
  });

  it('exactly 180°: the diagonal adds up to 0, q_w = 0 and it divides by zero (NaN)', () => {
    const q = halfTurnQuat();
    expect(q.w).toBe(0);
    const s = lectureSteps(toMatrix4(q));
    expect(s.sum).toBe(0);
    expect(s.w).toBe(0);
    expect(s.failure).toBe('zero');
    expect(s.status).toBe('fails');
    expect(s.result.x).toBeNaN();
    expect(s.error).toBeNaN();
  });

  it('a typed half turn whose rounding makes the sum negative has no square root', () => {
    // 180° about z, with m33 one unit of the 6th decimal short: still a rotation within the tolerance.
    const m: Mat3 = [-1, 0, 0, 0, -1, 0, 0, 0, 0.999999];
    expect(checkRotation(m), 'a rotation within the tolerance').toMatchObject({ ok: true });
    const s = lectureSteps(m);
    expect(s.sum).toBeLessThan(0);
    expect(s.failure).toBe('negative');
    expect(s.w).toBeNaN();
    expect(s.status).toBe('fails');
  });

  it('differs visibly (≥ VISIBLE_ERROR) from the right q at 179.9°, typed with 6 decimals', () => {
    const m = roundMatrix(mat3FromMat4(toMatrix4(fromAxisAngle({ x: 1, y: 2, z: 2 }, degToRad(179.9)))));
    const s = lectureSteps(m);
    expect(s.status).toBe('wrong');
    expect(s.error).toBeGreaterThan(VISIBLE_ERROR);
    expect(Math.abs(s.norm - 1)).toBeGreaterThan(0.1);
  });
});

describe('matrix → quaternion: the robust method', () => {
  it('the four squares from the diagonal are 4q_c², the largest is chosen, and the result is fromRotationMatrix', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = toMatrix4(q);
        const r = robustSteps(m);
        for (const c of ['x', 'y', 'z', 'w'] as const) expect(r.squares[c]).toBeCloseTo(4 * q[c] ** 2, 14);
        expect(r.branch).toBe(rotationMatrixBranch(m));
        // 4q_w² is the lecture's sum of the diagonal, to the last bit (both are shown side by side).
        expect(r.squares.w).toBe(lectureSteps(m).sum);
        expect(r.squares[r.branch]).toBe(Math.max(r.squares.x, r.squares.y, r.squares.z, r.squares.w));
        expect(r.root).toBeGreaterThanOrEqual(0.5 - 1e-15);
        expect(r.divisor).toBeGreaterThanOrEqual(2 - 1e-14);
        // Before the sign rule the chosen component is positive; the others follow from it.
        expectSameRotation(r.raw, q, 1e-14);
        expect(r.flipped).toBe(r.raw.w < 0);
        expect(r.result).toEqual(fromRotationMatrix(m));
        expectSameRotation(r.result, q, 1e-14);
        expect(r.result.w).toBeGreaterThanOrEqual(0);
      }),
    );
  });

  it('takes the branch of the largest component at 180°, and marks the diagonal entries that chose it', () => {
    expect(robustSteps(toMatrix4(quat(0, 0, 1, 0))).branch).toBe('z');
    expect(robustSteps(toMatrix4(quat(1, 0, 0, 0))).branch).toBe('x');
    expect(robustSteps(nearHalfTurnMatrix()).branch).toBe('y');
    expect(robustSteps(toMatrix4(lectureQ)).branch).toBe('w');
    expect(branchDiagonal('w')).toEqual([0, 4, 8]);
    expect(branchDiagonal('x')).toEqual([0]);
    expect(branchDiagonal('y')).toEqual([4]);
    expect(branchDiagonal('z')).toEqual([8]);
  });

  it('uses the lecture’s pairs: for the y branch q_w = (m13 − m31)/4q_y, q_x = (m12 + m21)/4q_y, q_z = (m23 + m32)/4q_y', () => {
    const r = robustSteps(nearHalfTurnMatrix());
    expect(r.terms.map((t) => [t.component, t.a.row, t.a.col, t.op, t.b.row, t.b.col])).toEqual([
      ['w', 1, 3, '-', 3, 1],
      ['x', 1, 2, '+', 2, 1],
      ['z', 2, 3, '+', 3, 2],
    ]);
    for (const t of r.terms) expect(t.value).toBe(t.numerator / r.divisor);
  });
});

describe('the derivation q p q* = (M_{q*} N_q) p, eq. (11.29)', () => {
  it('M_{q*} N_q is toMatrix4(q) for a unit q', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const d = derivation(q);
        expect(d.maxDifference).toBeLessThan(1e-15 * 8);
        expect(d.first.expanded).toBeCloseTo(d.first.unitForm, 14);
      }),
    );
  });

  it('its two factors are the lecture’s printed matrices, and applied to p they give q p q*', () => {
    fc.assert(
      fc.property(unitQuat(), unitQuat(), (q, p) => {
        const { left, right } = derivation(q);
        const { x, y, z, w } = q;
        expectMatClose(left, [w, -z, y, -x, z, w, -x, -y, -y, x, w, -z, x, y, z, w], 0);
        expectMatClose(right, [w, -z, y, x, z, w, -x, y, -y, x, w, z, -x, -y, -z, w], 0);
        const apply = (m: readonly number[], v: Quat): Quat => {
          const c = [v.x, v.y, v.z, v.w];
          const r = [0, 1, 2, 3].map((i) => c.reduce((s, cj, j) => s + m[4 * i + j]! * cj, 0));
          return { x: r[0]!, y: r[1]!, z: r[2]!, w: r[3]! };
        };
        const qpqc = multiply(multiply(q, p), conjugate(q));
        expectMatClose(Object.values(apply(left, apply(right, p))), Object.values(qpqc), 1e-14);
      }),
    );
  });
});

describe('a typed 3×3 matrix', () => {
  it('names the first entry that is not a number', () => {
    expect(parseTypedMatrix(['1', '0', '0', '0', 'abc', '0', '0', '0', '1'])).toEqual({
      kind: 'notNumber',
      row: 2,
      col: 2,
    });
    expect(parseTypedMatrix(['1', '0', '0', '0', '1', '0', '0', '0'])).toEqual({ kind: 'notNumber', row: 3, col: 3 });
    expect(parseTypedMatrix(['1', '0', '0', '0', '1', '0', '0', '0', 'Infinity'])).toEqual({
      kind: 'notNumber',
      row: 3,
      col: 3,
    });
  });

  it('says by how much a matrix is not orthonormal', () => {
    const r = checkTypedMatrix([2, 0, 0, 0, 2, 0, 0, 0, 2]);
    expect(r).toEqual({ kind: 'notOrthonormal', orthonormalError: 3, determinant: 8 });
    const small = checkTypedMatrix([1, 0.001, 0, 0, 1, 0, 0, 0, 1]);
    expect(small.kind).toBe('notOrthonormal');
    if (small.kind === 'notOrthonormal') expect(small.orthonormalError).toBeGreaterThan(TYPED_TOLERANCE);
  });

  it('calls an orthonormal matrix with determinant −1 a reflection', () => {
    expect(checkTypedMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1])).toEqual({
      kind: 'reflection',
      orthonormalError: 0,
      determinant: -1,
    });
    // Not orthonormal and negative: reported as not orthonormal, with its determinant.
    expect(checkTypedMatrix([-2, 0, 0, 0, 1, 0, 0, 0, 1])).toMatchObject({ kind: 'notOrthonormal', determinant: -2 });
  });

  it('accepts a rotation, rounded to the URL’s 6 decimals, and gives its quaternion', () => {
    const texts = mat3FromMat4(toMatrix4(lectureQ)).map(String);
    const r = parseTypedMatrix(texts);
    expect(r.kind).toBe('rotation');
    if (r.kind !== 'rotation') return;
    expect(r.typed).toEqual(roundMatrix(r.typed));
    expectSameRotation(r.q, lectureQ, 1e-6);
  });

  it('the model converts the typed matrix made a rotation, and q otherwise', () => {
    const m = nearHalfTurnMatrix();
    const check = checkTypedMatrix(m);
    if (check.kind !== 'rotation') throw new Error('a rotation');
    const typed = model(check.q, m);
    expect(typed.typed).toBe(true);
    expect(typed.correction).toEqual(check);
    expect(typed.source3).toEqual(check.matrix);
    // Made a rotation first, the lecture's method gets it right: the rounding it would divide by 4q_w is gone.
    expect(typed.lecture.status).toBe('ok');
    expectSameRotation(
      typed.lecture.result,
      fromAxisAngle({ x: 1, y: 2, z: 2 }, degToRad(NEAR_HALF_TURN_DEGREES)),
      1e-6,
    );
    const fromQ = model(check.q);
    expect(fromQ.typed).toBe(false);
    expect(fromQ.correction).toBeNull();
    expect(fromQ.source).toEqual(fromQ.matrix);
  });

  it('accepts the slide’s matrix as the page prints it, 4 decimals, where 10⁻⁵ refused it (issue 12)', () => {
    const slide: Mat3 = [0.3536, 0.933, -0.067, -0.3536, 0.067, -0.933, -0.866, 0.3536, 0.3536];
    expect(roundMatrix(matrixOf(LECTURE_Q), 4)).toEqual(slide);
    expect(checkRotation(slide).ok, 'refused by the math module’s tolerance').toBe(false);
    const check = checkTypedMatrix(slide);
    expect(check).toMatchObject({ kind: 'rotation', typed: slide });
    if (check.kind !== 'rotation') return;
    expect(check.orthonormalError).toBeCloseTo(2.192e-5, 8);
    expectSameRotation(check.q, LECTURE_Q, 1e-4);
  });

  it('accepts any rotation written with 4 decimals: rounding stays under 1.8·10⁻⁴ in MMᵀ and 2.6·10⁻⁴ in det M', () => {
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = roundMatrix(matrixOf(q), 4);
        const { orthonormalError, determinant } = checkRotation(m, TYPED_TOLERANCE);
        expect(orthonormalError).toBeLessThan(1.8e-4);
        expect(Math.abs(determinant - 1)).toBeLessThan(2.6e-4);
        const check = checkTypedMatrix(m);
        expect(check.kind).toBe('rotation');
        if (check.kind === 'rotation') expectSameRotation(check.q, q, 2e-4);
      }),
    );
  });

  it('makes a typed matrix its nearest rotation: a rotation to the last bits, no farther than the rotation it was copied from', () => {
    fc.assert(
      fc.property(unitQuat(), fc.constantFrom(4, 5, 6), (q, digits) => {
        const m = roundMatrix(matrixOf(q), digits);
        const check = checkTypedMatrix(m);
        if (check.kind !== 'rotation') throw new Error('a rotation');
        const { rows, det } = orthonormality(check.matrix);
        expect(rows).toBeLessThan(1e-14);
        expect(Math.abs(det)).toBeLessThan(1e-14);
        // The size shown is the distance moved, and no other rotation is nearer: not even the one it was rounded from.
        expect(check.correction).toBeCloseTo(frobenius(check.matrix, m), 15);
        expect(check.largestChange).toBe(Math.max(...check.matrix.map((v, k) => Math.abs(v - m[k]!))));
        expect(check.correction).toBeLessThanOrEqual(frobenius(matrixOf(q), m) + 1e-15);
        expectSameRotation(check.q, fromRotationMatrix(check.matrix), 1e-15);
      }),
    );
  });

  it('leaves a rotation as it is, and reports a correction of 0', () => {
    const quarter = [0, -1, 0, 1, 0, 0, 0, 0, 1];
    expect(checkTypedMatrix(quarter)).toMatchObject({
      kind: 'rotation',
      matrix: quarter,
      correction: 0,
      largestChange: 0,
    });
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = matrixOf(q);
        const check = checkTypedMatrix(m);
        if (check.kind !== 'rotation') throw new Error('a rotation');
        expect(check.correction).toBeLessThan(1e-15);
        expectMatClose(check.matrix, m, 1e-15);
      }),
    );
  });

  it('treats the rows alike (unlike Gram–Schmidt): reordering the rows of the typed matrix reorders those of its rotation', () => {
    // A cyclic reordering of the rows is a rotation P, and the nearest rotation to P·M is P times the nearest to M.
    const cycle = (m: readonly number[]) => [...m.slice(3, 9), ...m.slice(0, 3)];
    fc.assert(
      fc.property(unitQuat(), (q) => {
        const m = roundMatrix(matrixOf(q), 4);
        const a = checkTypedMatrix(m),
          b = checkTypedMatrix(cycle(m));
        if (a.kind !== 'rotation' || b.kind !== 'rotation') throw new Error('rotations');
        expectMatClose(b.matrix, cycle(a.matrix), 1e-14);
        expect(b.correction).toBeCloseTo(a.correction, 14);
      }),
    );
  });

  it('refuses a matrix just beyond the tolerance, saying which check failed', () => {
    // m33 = 1.0003: the third row's length² is off by 6.0009·10⁻⁴, det by 3·10⁻⁴.
    const long = checkTypedMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1.0003]);
    expect(long.kind).toBe('notOrthonormal');
    if (long.kind === 'notOrthonormal') expect(long.orthonormalError).toBeCloseTo(6.0009e-4, 12);
    // Every row 1.0002 long: MMᵀ within the tolerance, but det M = 1.0006 is not.
    expect(checkTypedMatrix([1.0002, 0, 0, 0, 1.0002, 0, 0, 0, 1.0002])).toMatchObject({
      kind: 'determinant',
      determinant: 1.0002 ** 3,
    });
    // Just inside: accepted, and corrected.
    expect(checkTypedMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1.0002])).toMatchObject({
      kind: 'rotation',
      matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    });
    // The nearest rotation of the polar decomposition is the math module's, with its size.
    expect(nearestRotation([1, 0, 0, 0, 1, 0, 0, 0, 1.0002])!.correction).toBeCloseTo(2e-4, 15);
  });
});

describe('the chapter’s state and model', () => {
  it('takes q and −q for the same rotation when it measures how far a result is off, and NaN for no number', () => {
    const q = quat(0.1, -0.2, 0.3, 0.9274);
    expect(quatDistance(q, { x: -q.x, y: -q.y, z: -q.z, w: -q.w })).toBe(0);
    expect(quatDistance({ ...q, x: Number.NaN }, q)).toBeNaN();
  });

  it('gives the teapot the rotation part of M, and the axis and angle (in degrees) of q for the caption', () => {
    const quarter = model(fromAxisAngle({ x: 0, y: 0, z: 2 }, degToRad(90)));
    expectMatClose(quarter.rotation, mat3FromMat4(quarter.matrix));
    expectVecClose(quarter.axis!, { x: 0, y: 0, z: 1 });
    expect(quarter.angleDeg).toBeCloseTo(90, 12);
    // No rotation: no axis to draw.
    expect(model(quat(0, 0, 0, 1)).axis).toBeNull();
    expect(model(quat(0, 0, 0, -1)).axis).toBeNull();
    // The 3×3 block converted back is the typed matrix, made a rotation, when there is one.
    const m = nearHalfTurnMatrix();
    expect(model(fromRotationMatrix(m), m).source3).toEqual(nearestRotation(m)!.rotation);
  });

  it('checks the link’s m when the chapter opens: a rotation gives q, anything else is dropped with its reason', () => {
    const base = { q: LECTURE_Q, entry: '11', mode: 'euler', ...SWEEP } as const;
    const none = matrixLocal({ ...base, m: null });
    expect(none).toMatchObject({ link: null, typedNote: null });
    expectMatClose(none.typedFields, matrixOf(LECTURE_Q));
    expect(linkPatch(none.link)).toBeNull();

    const m = [0, -1, 0, 1, 0, 0, 0, 0, 1];
    const rotation = matrixLocal({ ...base, m });
    expect(rotation.typedNote).toEqual({ kind: 'active' });
    expect(rotation.typedFields).toBe(m);
    expectQuatClose(linkPatch(rotation.link)!.q!, { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 }, 1e-15);

    const mirror = [1, 0, 0, 0, 1, 0, 0, 0, -1];
    const reflection = matrixLocal({ ...base, m: mirror });
    expect(reflection.typedNote).toEqual({
      kind: 'fromLink',
      check: { kind: 'reflection', orthonormalError: 0, determinant: -1 },
    });
    // The fields show what the link had, so that it can be corrected.
    expect(reflection.typedFields).toBe(mirror);
    expect(linkPatch(reflection.link)).toEqual({ m: null });
  });

  it('a new q drops the typed matrix; a typed rotation sets m and q; anything else only says why', () => {
    const q = halfTurnQuat();
    const fromQ = quatPatch(q);
    expect(fromQ).toMatchObject({ q, m: null, typedNote: null });
    expectMatClose(fromQ.typedFields!, mat3FromMat4(toMatrix4(q)));

    // The URL keeps the matrix as typed (a reload corrects it again); q is that of its nearest rotation.
    const slide: Mat3 = [0.3536, 0.933, -0.067, -0.3536, 0.067, -0.933, -0.866, 0.3536, 0.3536];
    const applied = typedPatch(checkTypedMatrix(slide));
    expect(applied.m).toEqual(slide);
    expect(applied.typedFields).toEqual(slide);
    expect(applied.typedNote?.kind).toBe('applied');
    expectSameRotation(applied.q!, fromRotationMatrix(nearestRotation(slide)!.rotation), 1e-15);

    const kept = typedPatch(parseTypedMatrix(['1', '0', '0', '0', '1', 'x', '0', '0', '1']));
    expect(kept).toEqual({ typedNote: { kind: 'kept', check: { kind: 'notNumber', row: 2, col: 3 } } });
  });

  it('the half-turn examples set q and the sweep to the same angle about (1, 2, 2)', () => {
    const near: Partial<MatrixState> = halfTurnExamplePatch(NEAR_HALF_TURN_DEGREES, '6');
    expect(near).toMatchObject({ m: null, sweep: NEAR_HALF_TURN_DEGREES, about: '122', digits: '6' });
    expectQuatClose(near.q!, fromAxisAngle({ x: 1, y: 2, z: 2 }, degToRad(NEAR_HALF_TURN_DEGREES)), 1e-15);
    const half = halfTurnExamplePatch(180);
    expect(half).toMatchObject({ q: halfTurnQuat(), sweep: 180, about: '122' });
    expect(half).not.toHaveProperty('digits');
  });
});

describe('the sweep towards 180°', () => {
  const truthOf = (degrees: number) => fromAxisAngle(SWEEP_AXES['122'], degToRad(degrees));

  it('writes the turn’s matrix with the decimals asked for: 179.98° about (1, 2, 2) with 6', () => {
    expect(nearHalfTurnMatrix()).toEqual([
      -0.777778, 0.444212, 0.444677, 0.444677, -0.111111, 0.888773, 0.444212, 0.889005, -0.111111,
    ]);
    expect(writtenMatrix(90, SWEEP_AXES.x, 4)).toEqual([1, 0, 0, 0, 0, -1, 0, 1, 0]);
  });

  it('at 179.98° with 6 decimals the lecture’s q is off by thousands, the robust one by the rounding', () => {
    const at = sweepAt(NEAR_HALF_TURN_DEGREES, SWEEP_AXES['122'], 6);
    expect(at.lecture).toBeGreaterThan(1000);
    expect(at.robust).toBeLessThan(1e-6);
    expect(at.matrix).toEqual(nearHalfTurnMatrix());
    expectQuatClose(at.truth, truthOf(NEAR_HALF_TURN_DEGREES), 0);
    expect(at.lecture).toBe(quatDistance(lectureSteps(at.matrix).result, at.truth));
    expect(at.divisor).toBe(lectureSteps(at.matrix).divisor);
    // The robust q is the robust method's raw one with the sign rule (here q_w > 0 already).
    expectQuatClose(at.robustQ, robustSteps(mat3FromMat4(toMatrix4(fromRotationMatrix(at.matrix)))).result, 1e-6);
    expect(at.robustQ.w).toBeGreaterThanOrEqual(0);
  });

  it('keeps the robust method within the rounding everywhere, while the lecture’s error grows towards 180°', () => {
    for (const digits of [4, 6]) {
      for (const axis of Object.values(SWEEP_AXES)) {
        const curve = sweepCurve(axis, digits);
        for (const point of curve) expect(point.robust).toBeLessThan(1.5 * 10 ** -digits);
        // The lecture's error, where it is a number, at 10°, 1° and 0.1° from 180° (6 decimals: still numbers there).
        if (digits === 6) {
          const [far, near, nearer] = [170, 179, 179.9].map((d) => sweepAt(d, axis, digits).lecture);
          expect(near!).toBeGreaterThan(far!);
          expect(nearer!).toBeGreaterThan(10 * near!);
        }
      }
    }
    // With the 4 decimals the page prints, it is visibly wrong by 179° and gives no number by 179.9°.
    expect(sweepAt(179, SWEEP_AXES['122'], 4).lecture).toBeGreaterThan(VISIBLE_ERROR);
    expect(sweepAt(179.9, SWEEP_AXES['122'], 4).lecture).toBeNaN();
  });

  it('samples from 90° to within SWEEP_CLOSEST of 180°, each tenfold step closer alike, then the half turn', () => {
    const curve = sweepCurve(SWEEP_AXES.x, 4);
    const distances = curve.slice(0, -1).map((p) => 180 - p.degrees);
    expect(distances[0]).toBeCloseTo(90, 12);
    expect(distances[distances.length - 1]).toBeCloseTo(SWEEP_CLOSEST, 12);
    const ratios = distances.slice(1).map((d, k) => distances[k]! / d);
    for (const r of ratios) expect(r).toBeCloseTo(ratios[0]!, 10);
    expect(curve[curve.length - 1]!.degrees).toBe(180);
    // The model keeps one curve while only the angle moves.
    expect(matrixModel({ q: LECTURE_Q, m: null, ...SWEEP }).sweep.curve).toBe(
      matrixModel({ q: LECTURE_Q, m: null, ...SWEEP, sweep: 100 }).sweep.curve,
    );
  });
});
