import { describe, expect, it } from 'vitest';
import { buildHash, commonPairs, parseRoute, shownChapterId } from '../../src/app/route';

describe('shownChapterId', () => {
  it('shows a short unknown name whole, without “…”, whatever its characters', () => {
    expect(shownChapterId('no-such-chapter')).toBe('no-such-chapter');
    expect(shownChapterId('<b>x</b>')).toBe('<b>x</b>');
    expect(shownChapterId('사원수')).toBe('사원수');
    expect(shownChapterId('x'.repeat(40))).toBe('x'.repeat(40));
  });

  it('cuts a long one to 40 characters and marks the cut, never splitting a character', () => {
    expect(shownChapterId('y'.repeat(41))).toBe(`${'y'.repeat(40)}…`);
    expect(shownChapterId('😀'.repeat(50))).toBe(`${'😀'.repeat(40)}…`);
  });
});

describe('parseRoute', () => {
  it('reads the chapter and its parameters from the hash', () => {
    const route = parseRoute('', '#/euler?order=xyz&x=45');
    expect(route.chapterId).toBe('euler');
    expect(route.params.get('order')).toBe('xyz');
    expect(route.params.get('x')).toBe('45');
  });

  it('treats an empty hash and #/ as the table of contents', () => {
    expect(parseRoute('', '').chapterId).toBeNull();
    expect(parseRoute('', '#/').chapterId).toBeNull();
    expect(parseRoute('', '#').chapterId).toBeNull();
  });

  it('takes parameters from the page query string too, the hash winning', () => {
    const route = parseRoute('?embed=1&lang=ko&x=10', '#/slerp?x=20');
    expect(route.chapterId).toBe('slerp');
    expect(route.params.get('embed')).toBe('1');
    expect(route.params.get('lang')).toBe('ko');
    expect(route.params.get('x')).toBe('20');
    expect([...route.queryOnlyKeys].sort()).toEqual(['embed', 'lang']);
  });

  it('never throws on malformed text', () => {
    for (const hash of ['#/%E0%A4%A', '#/euler?%zz=1&x=%', '#//euler//', '#/<script>']) {
      expect(() => parseRoute('?%%%', hash)).not.toThrow();
    }
    expect(parseRoute('', '#//euler//').chapterId).toBe('euler');
  });
});

describe('buildHash and commonPairs', () => {
  it('writes readable commas and leaves out an empty query', () => {
    expect(
      buildHash('slerp', [
        ['q', '0,0,0.707107,0.707107'],
        ['t', '0.5'],
      ]),
    ).toBe('#/slerp?q=0,0,0.707107,0.707107&t=0.5');
    expect(buildHash('euler', [])).toBe('#/euler');
    expect(buildHash(null, [])).toBe('#/');
  });

  it('escapes what would break the query', () => {
    expect(buildHash('euler', [['x', 'a&b=c']])).toBe('#/euler?x=a%26b%3Dc');
  });

  it('keeps the common parameters given in the hash, not those from the page query', () => {
    const route = parseRoute('?embed=1', '#/euler?lang=ko&present=1&x=3');
    expect(commonPairs(route)).toEqual([
      ['lang', 'ko'],
      ['present', '1'],
    ]);
  });
});
