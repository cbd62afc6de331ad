/**
 * What "Copy link" and "Copy embed code" copy: pure functions of the page's
 * URL (the shell has written the exact state, cameras included, into it).
 */
import { buildHash, parseRoute } from './route';

/** The sizes an embed snippet offers, the first by default: 16:9 as a slide's content area, and a small frame. */
export const EMBED_SIZES = [
  { width: 960, height: 540 },
  { width: 1280, height: 720 },
  { width: 640, height: 400 },
] as const;
export type EmbedSize = (typeof EMBED_SIZES)[number];

/** Light: the page's own palette; dark: the presenter palette (`present=1` in the frame), for dark slides. */
export type EmbedPalette = 'light' | 'dark';

export interface EmbedOptions {
  readonly palette: EmbedPalette;
  readonly size: EmbedSize;
}

/** The same chapter and state as `href`, embedded (`embed=1`), in the palette asked for (light unless told). */
export function embedUrl(href: string, palette: EmbedPalette = 'light'): string {
  const url = new URL(href);
  const route = parseRoute(url.search, url.hash);
  const pairs: [string, string][] = [...route.params].filter(([key]) => key !== 'embed' && key !== 'present');
  pairs.push(['embed', '1']);
  if (palette === 'dark') pairs.push(['present', '1']);
  return `${url.origin}${url.pathname}${buildHash(route.chapterId, pairs)}`;
}

const escapeAttribute = (text: string) =>
  text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** An `<iframe>` for a slide or a course page: lazy, titled, allowed to go full screen and to copy. */
export function embedSnippet(
  href: string,
  title: string,
  { palette, size }: EmbedOptions = { palette: 'light', size: EMBED_SIZES[0] },
): string {
  const attributes = [
    `src="${escapeAttribute(embedUrl(href, palette))}"`,
    `width="${size.width}"`,
    `height="${size.height}"`,
    `title="${escapeAttribute(title)}"`,
    'loading="lazy"',
    'allowfullscreen',
    'allow="clipboard-write; fullscreen"',
    'style="border: 0; max-width: 100%"',
  ];
  return `<iframe ${attributes.join(' ')}></iframe>`;
}
