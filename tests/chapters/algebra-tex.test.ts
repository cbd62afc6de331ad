import { typeset } from '../helpers/katex';
import { describe, expect, it } from 'vitest';
import { algebraModel, DEFAULT_P, DEFAULT_Q, type AlgebraState } from '../../src/chapters/algebra/model';
import * as tex from '../../src/chapters/algebra/tex';
import { quat } from '../../src/math/quaternion';
import { productMatrixSymbolsTex } from '../../src/ui/tex';

const state = (over: Partial<AlgebraState> = {}): AlgebraState => ({
  p: DEFAULT_P,
  q: DEFAULT_Q,
  a: 'i',
  b: 'j',
  ...over,
});

describe('the shared matrices of a product, in symbols', () => {
  it('are the lecture’s M_q (11.27), N_p (11.28), and M_{q*} as eq. (11.29) writes it', () => {
    expect(productMatrixSymbolsTex('M', 'q')).toBe(
      '\\begin{pmatrix} q_w & q_z & -q_y & q_x \\\\ -q_z & q_w & q_x & q_y \\\\ q_y & -q_x & q_w & q_z \\\\ -q_x & -q_y & -q_z & q_w \\end{pmatrix}',
    );
    expect(productMatrixSymbolsTex('N', 'p')).toBe(
      '\\begin{pmatrix} p_w & -p_z & p_y & p_x \\\\ p_z & p_w & -p_x & p_y \\\\ -p_y & p_x & p_w & p_z \\\\ -p_x & -p_y & -p_z & p_w \\end{pmatrix}',
    );
    expect(productMatrixSymbolsTex('M', 'q', true)).toBe(
      '\\begin{pmatrix} q_w & -q_z & q_y & -q_x \\\\ q_z & q_w & -q_x & -q_y \\\\ -q_y & q_x & q_w & -q_z \\\\ q_x & q_y & q_z & q_w \\end{pmatrix}',
    );
  });
});

describe('the chapter’s TeX', () => {
  it('prints eq. (11.8) as the lecture does', () => {
    const source = tex.productSymbolsTex(algebraModel(state()).terms);
    expect(source).toContain('(p_x q_w + p_y q_z - p_z q_y + p_w q_x)\\,i');
    expect(source).toContain('(-p_x q_z + p_y q_w + p_z q_x + p_w q_y)\\,j');
    expect(source).toContain('(p_x q_y - p_y q_x + p_z q_w + p_w q_z)\\,k');
    expect(source).toContain('(-p_x q_x - p_y q_y - p_z q_z + p_w q_w)');
  });

  it('typesets every formula without a KaTeX error, for zero, huge and tiny components', () => {
    const cases = [
      state(),
      state({ p: quat(0, 0, 0, 0) }),
      state({ p: quat(1000, -1000, 1000, -1000), q: quat(-1000, 1000, 1e-6, 999.999999) }),
    ];
    for (const s of cases) {
      const m = algebraModel(s);
      const formulas = [
        tex.productSymbolsTex(m.terms),
        tex.compareTex(m),
        tex.productMatrixFormTex('M'),
        tex.productMatrixFormTex('N'),
        tex.productMatrixNumbersTex('M', m.matrices.m, s.p, m.matrices.mp),
        tex.productMatrixNumbersTex('N', m.matrices.n, s.q, m.matrices.nq),
        tex.conjugateTex('p', m.p.conjugate),
        tex.normTex('q', s.q, m.q.norm),
        tex.conjugateCheckTex(m),
        tex.normCheckTex(m),
      ];
      for (const f of formulas) {
        expect(() => typeset(f), f).not.toThrow();
        // A backslash lost in a template string turns "\begin" into a backspace and "egin", which KaTeX prints as text.
        expect(
          [...f].filter((c) => c.charCodeAt(0) < 32),
          f,
        ).toEqual([]);
      }
    }
  });
});
