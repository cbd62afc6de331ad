/**
 * The lecture's equation numbers in the chapters' formulas: each formula that is
 * one of the notes' numbered equations carries its number as a KaTeX \tag, on
 * its own line, and typesets with it; formulas that are not the lecture's carry
 * none. Read from the TeX builders' output and from KaTeX's rendering of it.
 */
import { typeset } from '../helpers/katex';
import { describe, expect, it } from 'vitest';
import { parseParams } from '../../src/app/params';
import { algebraModel, DEFAULT_P, DEFAULT_Q } from '../../src/chapters/algebra/model';
import * as algebraTex from '../../src/chapters/algebra/tex';
import {
  eulerInterpolationModel,
  PRESETS as EULER_PRESETS,
  type EulerInterpolationState,
} from '../../src/chapters/euler-interpolation/model';
import { slerpTex as eulerSlerpTex } from '../../src/chapters/euler-interpolation/tex';
import { matrixModel } from '../../src/chapters/matrix/model';
import * as matrixTex from '../../src/chapters/matrix/tex';
import { params as pipelineParams, pipelineModel, type PipelineState } from '../../src/chapters/pipeline/model';
import { matrixStepTex, slerpTex as pipelineSlerpTex, squadTex } from '../../src/chapters/pipeline/tex';
import { params as slerpParams, slerpLocal, slerpModel, type SlerpState } from '../../src/chapters/slerp/model';
import { proofTex, sumTex } from '../../src/chapters/slerp/tex';
import { quat } from '../../src/math/quaternion';

/** The numbers the notes print beside an equation or refer to one by (11.15 and 11.26 are only referred to). */
const LECTURE_EQUATIONS = ['11.8', '11.15', '11.22', '11.23', '11.24', '11.25', '11.26', '11.27', '11.28', '11.29'];

/** The numbers \tag gives, in the order they appear. */
const tagsOf = (tex: string) => [...tex.matchAll(/\\tag\{([^}]*)\}/g)].map((m) => m[1]);

/** The line of an aligned formula that carries `tag` (lines split at top-level "\\"; no tagged line nests one). */
const lineTagged = (tex: string, tag: string) => tex.split(' \\\\ ').find((line) => line.includes(`\\tag{${tag}}`));

/** The equation numbers KaTeX sets at the right, as the reader sees them: "(11.22)" (its tag column ends the HTML). */
function renderedTags(tex: string): string[] {
  const html = typeset(tex);
  const column = html.indexOf('class="katex-tag"');
  if (column < 0) return [];
  return (
    html
      .slice(column)
      .replace(/<[^>]*>/g, '')
      .match(/\(\d+\.\d+\)/g) ?? []
  );
}

const slerpState = (query: string): SlerpState => ({
  ...parseParams(slerpParams, new URLSearchParams(query)).state,
  ...slerpLocal(),
});
const pipelineState = (query: string): PipelineState => parseParams(pipelineParams, new URLSearchParams(query)).state;
const eulerState = (t: number): EulerInterpolationState => {
  const preset = EULER_PRESETS[0];
  return { order: preset.order, from: preset.from, to: preset.to, t, show: ['euler', 'slerp', 'matrix'] };
};

describe('slerp chapter: the proof numbered as in the notes', () => {
  const model = slerpModel(slerpState('p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.25'));

  it('l1 is (11.24) and l2 is (11.25), each on its own line; cos φ and the heights carry no number', () => {
    const tex = proofTex(model.path, model.point);
    expect(tagsOf(tex)).toEqual(['11.24', '11.25']);
    expect(lineTagged(tex, '11.24')).toMatch(/^l_1 &= \\frac\{\\sin\(\\phi\(1-t\)\)\}\{\\sin\\phi\}/);
    expect(lineTagged(tex, '11.25')).toMatch(/^l_2 &= \\frac\{\\sin\(\\phi t\)\}\{\\sin\\phi\}/);
    expect(renderedTags(tex)).toEqual(['(11.24)', '(11.25)']);
  });

  it('s = l1 p + l2 q is (11.23), and with l1 and l2 put in it is slerp, (11.22)', () => {
    const tex = sumTex(model.path, model.point);
    expect(tagsOf(tex)).toEqual(['11.23', '11.22']);
    expect(lineTagged(tex, '11.23')).toContain('\\mathbf{s} &= l_1\\mathbf{p} + l_2\\mathbf{q}');
    expect(lineTagged(tex, '11.22')).toContain(
      '\\frac{\\sin(\\phi(1-t))}{\\sin\\phi}\\,\\mathbf{p} + \\frac{\\sin(\\phi t)}{\\sin\\phi}\\,\\mathbf{q}',
    );
    // The live numbers stay on a line of their own, under the two formulas.
    expect(tex).toContain('\\htmlClass{s-entry');
    expect(lineTagged(tex, '11.22')).not.toContain('s-entry');
    expect(renderedTags(tex)).toEqual(['(11.23)', '(11.22)']);
  });

  it('past 90° the target is −q, in both numbered lines', () => {
    const far = slerpModel(slerpState('q=0,0,0.866025,-0.5&t=0.5'));
    expect(far.path.flipped).toBe(true);
    const tex = sumTex(far.path, far.point);
    expect(lineTagged(tex, '11.23')).toContain('l_2(-\\mathbf{q})');
    expect(lineTagged(tex, '11.22')).toContain('\\frac{\\sin(\\phi t)}{\\sin\\phi}\\,(-\\mathbf{q})');
  });

  it('the fallback (p ≈ q) and the antipodal long way use other formulas, so they carry no number', () => {
    const near = slerpModel(slerpState('q=0,0,0.000001,1&t=0.5'));
    expect(near.point.linearFallback).toBe(true);
    expect(tagsOf(proofTex(near.path, near.point))).toEqual([]);
    expect(tagsOf(sumTex(near.path, near.point))).toEqual([]);
    const antipodal = slerpModel(slerpState('q=0,0,0,-1&long=1&t=0.5'));
    expect(antipodal.point.antipodal).toBe(true);
    expect(tagsOf(proofTex(antipodal.path, antipodal.point))).toEqual([]);
    expect(tagsOf(sumTex(antipodal.path, antipodal.point))).toEqual([]);
    expect(() => typeset(sumTex(antipodal.path, antipodal.point))).not.toThrow();
  });
});

describe('algebra chapter: the product and its two matrices', () => {
  const model = algebraModel({ p: DEFAULT_P, q: DEFAULT_Q, a: 'i', b: 'j' });

  it('pq term by term is (11.8)', () => {
    const tex = algebraTex.productSymbolsTex(model.terms);
    expect(tagsOf(tex)).toEqual(['11.8']);
    expect(renderedTags(tex)).toEqual(['(11.8)']);
  });

  it('pq = M_q p is (11.27) and pq = N_p q is (11.28); the same with numbers carries none', () => {
    expect(tagsOf(algebraTex.productMatrixFormTex('M'))).toEqual(['11.27']);
    expect(algebraTex.productMatrixFormTex('M')).toContain('\\mathbf{pq} = M_{\\mathbf q}\\,\\mathbf p');
    expect(tagsOf(algebraTex.productMatrixFormTex('N'))).toEqual(['11.28']);
    expect(algebraTex.productMatrixFormTex('N')).toContain('\\mathbf{pq} = N_{\\mathbf p}\\,\\mathbf q');
    expect(renderedTags(algebraTex.productMatrixFormTex('N'))).toEqual(['(11.28)']);
    const { m, mp } = model.matrices;
    expect(tagsOf(algebraTex.productMatrixNumbersTex('M', m, DEFAULT_P, mp))).toEqual([]);
  });
});

describe('matrix chapter: the rotation matrix and its derivation', () => {
  const model = matrixModel({ q: quat(0.5, 0.5, 0.5, 0.5), m: null, sweep: 170, about: '122', digits: '4' });

  it('the 4×4 matrix of q in symbols is (11.26), whichever entry is marked; with numbers it carries none', () => {
    for (const selected of [0, 4, 8]) {
      const tex = matrixTex.symbolicMatrixTex(model.entries, selected);
      expect(tagsOf(tex)).toEqual(['11.26']);
      expect(tex).toContain('1 - 2(q_y^2 + q_z^2)');
      expect(renderedTags(tex)).toEqual(['(11.26)']);
    }
    expect(tagsOf(matrixTex.numericMatrixTex(model.matrix, 0))).toEqual([]);
  });

  it('q p q* = (qp) q* = … = (M_{q*} N_q) p is (11.29)', () => {
    expect(tagsOf(matrixTex.CHAIN_TEX)).toEqual(['11.29']);
    expect(matrixTex.CHAIN_TEX).toMatch(/^\\mathbf q\\mathbf p\\mathbf q\^\* = \(\\mathbf q\\mathbf p\)\\mathbf q\^\*/);
    expect(renderedTags(matrixTex.CHAIN_TEX)).toEqual(['(11.29)']);
  });
});

describe('slerp in the other chapters is (11.22)', () => {
  it('euler-interpolation: the line of s(t), not cos φ or the numbers', () => {
    const model = eulerInterpolationModel(eulerState(0.3));
    const tex = eulerSlerpTex(model.keys, model.slerp.pose);
    expect(tagsOf(tex)).toEqual(['11.22']);
    expect(lineTagged(tex, '11.22')).toMatch(/^\\mathbf s\(t\) &= \\frac\{\\sin\(\\phi\(1-t\)\)\}\{\\sin\\phi\}/);
    expect(renderedTags(tex)).toEqual(['(11.22)']);
  });

  it('pipeline: the weights’ line of step 2; its fallback and squad carry none, step 3 says (11.26) in its heading', () => {
    const tex = pipelineSlerpTex(pipelineModel(pipelineState('t=0.3')));
    expect(tagsOf(tex)).toEqual(['11.22']);
    expect(lineTagged(tex, '11.22')).toMatch(/^&= \\frac\{\\sin\(\(1-u\)\\phi\)\}\{\\sin\\phi\}/);
    expect(renderedTags(tex)).toEqual(['(11.22)']);
    const same = pipelineModel(pipelineState('keys=0,0,0,1;0,0,0,1&t=0.5'));
    expect(same.how.kind === 'slerp' && same.how.details.linearFallback).toBe(true);
    expect(tagsOf(pipelineSlerpTex(same))).toEqual([]);
    const squad = pipelineModel(pipelineState('interp=squad&t=0.3'));
    expect(tagsOf(squadTex(squad))).toEqual([]);
    expect(tagsOf(matrixStepTex(squad))).toEqual([]);
  });
});

describe('every number tagged is one the lecture prints', () => {
  it('no builder tags a formula with a number the notes do not have', () => {
    const slerp = slerpModel(slerpState(''));
    const all = [
      proofTex(slerp.path, slerp.point),
      sumTex(slerp.path, slerp.point),
      algebraTex.productSymbolsTex(algebraModel({ p: DEFAULT_P, q: DEFAULT_Q, a: 'i', b: 'j' }).terms),
      algebraTex.productMatrixFormTex('M'),
      algebraTex.productMatrixFormTex('N'),
      matrixTex.symbolicMatrixTex(
        matrixModel({ q: quat(0, 0, 0, 1), m: null, sweep: 170, about: '122', digits: '4' }).entries,
        0,
      ),
      matrixTex.CHAIN_TEX,
      pipelineSlerpTex(pipelineModel(pipelineState('t=0.6'))),
    ];
    const tags = all.flatMap(tagsOf);
    expect(tags.length).toBe(10);
    for (const tag of tags) expect(LECTURE_EQUATIONS).toContain(tag);
  });
});
