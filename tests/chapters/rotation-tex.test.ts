import { describe, expect, it } from 'vitest';
import { axisAngleRotation, rotationModel, params } from '../../src/chapters/rotation/model';
import { Q_NAMES, R_NAMES, flipTex, productTex, quatTex, rotationTex } from '../../src/chapters/rotation/tex';
import { parseParams } from '../../src/app/params';

const model = (query: string) => rotationModel(parseParams(params, new URLSearchParams(query)).state);

describe('the rotation chapter’s TeX', () => {
  it('divides the axis by its length only when it was not unit', () => {
    const notUnit = rotationTex(axisAngleRotation({ x: 1, y: 1, z: 0 }, 90), Q_NAMES);
    expect(notUnit).toContain('\\frac{u}{\\lVert u \\rVert}');
    expect(notUnit).toContain('\\htmlClass{q-length}{1.4142}');
    const unit = rotationTex(axisAngleRotation({ x: 0, y: 0, z: 1 }, 90), Q_NAMES);
    expect(unit).not.toContain('\\lVert');
    expect(unit).toContain('\\htmlClass{q q-z}{0.7071}');
    expect(unit).toContain('\\htmlClass{q-half}{45.00}^\\circ');
  });

  it('writes a negative angle in parentheses after sin and cos, and r with its own names', () => {
    const tex = rotationTex(axisAngleRotation({ x: 1, y: 0, z: 0 }, -60), R_NAMES);
    expect(tex).toContain('\\sin (-30.00^\\circ)');
    expect(tex).toContain('\\cos (-30.00^\\circ)');
    expect(tex).toContain('\\mathbf r &=');
    expect(tex).toContain('\\theta_r/2');
    expect(tex).toContain('\\htmlClass{r r-w}{0.8660}');
  });

  it('marks the imaginary part of (p′, 0) and tags every component', () => {
    expect(quatTex({ x: 0, y: 1, z: 0, w: 0 }, 'qpq', true)).toBe(
      '\\left(\\colorbox{#fde68a}{$\\htmlClass{qpq qpq-x}{0.0000},\\ \\htmlClass{qpq qpq-y}{1.0000},\\ \\htmlClass{qpq qpq-z}{0.0000}$},\\ \\htmlClass{qpq qpq-w}{0.0000}\\right)',
    );
    const tex = productTex(model('axis=0,0,1&angle=90'));
    expect(tex).toContain('\\htmlClass{qp qp-x}{0.7071}');
    expect(tex).toContain('\\colorbox{#fde68a}');
  });

  it('shows (−u, −θ) with the flipped axis and the same q', () => {
    const tex = flipTex(model('axis=0,0,1&angle=90').cover);
    expect(tex).toContain('\\sin (-45.00^\\circ)');
    expect(tex).toContain('\\htmlClass{flipu flipu-z}{-1.0000}');
    expect(tex).toContain('\\htmlClass{flip flip-z}{0.7071}');
    expect(tex).toContain('\\htmlClass{flip flip-w}{0.7071}');
  });
});
