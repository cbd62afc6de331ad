import fc from 'fast-check';
import { typeset } from '../helpers/katex';
import { describe, expect, it } from 'vitest';
import { fromRotationMatrix, quat, toMatrix4, type Quat } from '../../src/math/quaternion';
import {
  halfTurnQuat,
  matrixModel,
  NEAR_HALF_TURN_DEGREES,
  SWEEP_AXES,
  writtenMatrix,
  type MatrixModel,
} from '../../src/chapters/matrix/model';
import * as tex from '../../src/chapters/matrix/tex';
import { mat3FromMat4 } from '../../src/math/matrix';
import { fmtPow10 } from '../../src/ui/format';
import { unitQuat } from '../math/helpers';

const LECTURE_Q_FOR_SWEEP = quat(0, 0, 0, 1);
const nearHalfTurnMatrix = () => writtenMatrix(NEAR_HALF_TURN_DEGREES, SWEEP_AXES['122'], 6);
/** The chapter's model with the sweep at an angle (default: its own default). */
const modelOf = (q: Quat, m: readonly number[] | null, sweep = 170, digits: '4' | '6' = '4') =>
  matrixModel({ q, m, sweep, about: '122', digits });

/** Every formula the chapter typesets for a model, as it builds them. */
function formulas(model: MatrixModel): string[] {
  const s = model.lecture,
    r = model.robust,
    d = model.derivation;
  const m3 = mat3FromMat4(model.source);
  return [
    ...[0, 4, 8].map((k) => tex.symbolicMatrixTex(model.entries, k)),
    ...[0, 4, 8].map((k) => tex.numericMatrixTex(model.matrix, k)),
    ...model.entries.map((e) => tex.entryTex(e, model.q)),
    tex.quatTex(model.q, 'q-entry'),
    tex.sumTex(s),
    tex.rootTex(s),
    tex.zTex(s),
    tex.xyTex(s),
    tex.resultTex(s.result, s.norm, 'lecture-q'),
    tex.squaresTex(r, [m3[0], m3[4], m3[8]]),
    tex.robustRootTex(r),
    tex.robustTermsTex(r),
    tex.resultTex(r.result, 1, 'robust-q'),
    tex.CHAIN_TEX,
    tex.SYMBOLIC_PRODUCT_TEX,
    tex.leftFactorTex(d.left),
    tex.rightFactorTex(d.right),
    tex.productTex(d.product),
    tex.firstElementTex(model.q, d.first.expanded, d.first.unitForm),
    // The sweep's divisor, and the size of a typed matrix's correction, go into sentences' inline math.
    tex.numTex(model.sweep.at.divisor),
    tex.numTex(model.correction?.correction ?? 0, 'correction-size'),
  ];
}

describe('matrix chapter TeX', () => {
  it('typesets without a KaTeX error for any q, including the tiny, huge and NaN numbers near 180°', () => {
    const cases: MatrixModel[] = [
      modelOf(quat(0, 0, 0, 1), null),
      modelOf(halfTurnQuat(), null),
      modelOf(quat(1, 0, 0, 6.123233995736766e-17), null),
      modelOf(fromRotationMatrix(nearHalfTurnMatrix()), nearHalfTurnMatrix()),
      modelOf(quat(0, 0, 1, 0), [-1, 0, 0, 0, -1, 0, 0, 0, 0.999999]),
      modelOf(quat(-0.1, 0.2, 0.3, -0.9), null),
      // The sweep where the lecture's method gives NaN, and where it divides by a tiny number.
      modelOf(LECTURE_Q_FOR_SWEEP, null, 179.9, '4'),
      modelOf(LECTURE_Q_FOR_SWEEP, null, 180, '6'),
    ];
    for (const model of cases) for (const f of formulas(model)) expect(() => typeset(f), f).not.toThrow();
    fc.assert(
      fc.property(unitQuat(), (q: Quat) => {
        for (const f of formulas(modelOf(q, null))) typeset(f);
      }),
      { numRuns: 12 },
    );
    // KaTeX typesets some 500 formulas here: allow for a busy machine.
  }, 20_000);

  it('writes tiny and huge numbers as powers of ten, NaN and ∞ as such, and the rest with 4 decimals', () => {
    expect(tex.numTex(0.123456)).toBe('0.1235');
    expect(tex.numTex(-0.00001)).toBe('-1.00\\times10^{-5}');
    expect(tex.numTex(0)).toBe('0.0000');
    expect(tex.numTex(47453132.8)).toBe('4.75\\times10^{7}');
    expect(tex.numTex(Number.NaN)).toBe('\\text{NaN}');
    expect(tex.numTex(-Infinity)).toBe('-\\infty');
    // The same in a sentence, from src/ui/format.
    expect(fmtPow10(1.11e-16)).toBe('1.11×10⁻¹⁶');
    expect(fmtPow10(-2.67e-6)).toBe('-2.67×10⁻⁶');
    expect(fmtPow10(22065.70676)).toBe('22065.7068');
    expect(fmtPow10(47453132.8)).toBe('4.75×10⁷');
    expect(fmtPow10(-0)).toBe('0.0000');
    expect(fmtPow10(Number.NaN)).toBe('NaN');
    expect(fmtPow10(Infinity)).toBe('∞');
  });

  it('puts the live numbers of q into an entry’s formula', () => {
    const q = { x: 0.5, y: 0.5, z: 0.5, w: 0.5 };
    const m12 = modelOf(q, null).entries[1]!;
    expect(tex.entryTex(m12, q)).toBe(
      'm_{12} = 2(q_x q_y - q_w q_z) = 2\\left(0.5000 \\cdot 0.5000 - 0.5000 \\cdot 0.5000\\right) = \\htmlClass{entry-value}{0.0000}',
    );
    expect(toMatrix4(q)[1]).toBe(0);
  });
});
