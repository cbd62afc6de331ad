import { describe, expect, it } from 'vitest';
import { EMBED_SIZES, embedSnippet, embedUrl } from '../../src/app/share';
import { parseRoute } from '../../src/app/route';

describe('share', () => {
  it('embeds the same chapter and state, with embed=1 and without presenter mode', () => {
    const url = embedUrl('https://lab.example/app/?present=1&lang=ko#/slerp?t=0.25&cam=teapot,1,2,3&present=1');
    const parsed = new URL(url);
    expect(parsed.origin + parsed.pathname).toBe('https://lab.example/app/');
    expect(parsed.search).toBe('');
    const route = parseRoute(parsed.search, parsed.hash);
    expect(route.chapterId).toBe('slerp');
    expect(Object.fromEntries(route.params)).toEqual({ lang: 'ko', t: '0.25', cam: 'teapot,1,2,3', embed: '1' });
  });

  it('gives an iframe a lecturer can paste: size, title, lazy, full screen and clipboard allowed', () => {
    const snippet = embedSnippet('https://lab.example/#/euler?x=45', 'Euler "transforms" <1>');
    expect(snippet).toBe(
      '<iframe src="https://lab.example/#/euler?x=45&amp;embed=1" width="960" height="540" ' +
        'title="Euler &quot;transforms&quot; &lt;1&gt;" loading="lazy" allowfullscreen ' +
        'allow="clipboard-write; fullscreen" style="border: 0; max-width: 100%"></iframe>',
    );
  });

  it('frames it dark, the presenter palette, when asked, and at the size asked for', () => {
    const url = embedUrl('https://lab.example/?present=1#/slerp?t=0.25&present=1', 'dark');
    expect(Object.fromEntries(parseRoute(new URL(url).search, new URL(url).hash).params)).toEqual({
      t: '0.25',
      embed: '1',
      present: '1',
    });
    const snippet = embedSnippet('https://lab.example/#/euler', 'Euler', { palette: 'dark', size: EMBED_SIZES[2] });
    expect(snippet).toContain('src="https://lab.example/#/euler?embed=1&amp;present=1" width="640" height="400"');
  });
});
