/**
 * Hash routes: `#/<id>?<params>`, with parameters also accepted from the
 * page's own query string (`index.html?embed=1#/slerp`); the hash wins.
 * Pure functions of the URL text, so they are unit-tested without a browser.
 */

/** Parameters every chapter understands; the shell reads them, chapters don't declare them. */
export const COMMON_KEYS = ['embed', 'lang', 'play', 'present'] as const;

export interface Route {
  /** Chapter id, or null for the table of contents. Not validated here. */
  readonly chapterId: string | null;
  /** Merged parameters: the page's query string, overridden by the hash's. */
  readonly params: URLSearchParams;
  /** Keys that came from the page's query string (and not from the hash). */
  readonly queryOnlyKeys: ReadonlySet<string>;
}

/** Parses `search` (e.g. `?embed=1`) and `hash` (e.g. `#/euler?x=45`). Never throws. */
export function parseRoute(search: string, hash: string): Route {
  const query = safeParams(search.replace(/^\?/, ''));
  const body = hash.replace(/^#/, '');
  const questionMark = body.indexOf('?');
  const path = questionMark < 0 ? body : body.slice(0, questionMark);
  const hashParams = safeParams(questionMark < 0 ? '' : body.slice(questionMark + 1));

  const params = new URLSearchParams();
  const queryOnlyKeys = new Set<string>();
  for (const [key, value] of query) {
    if (!hashParams.has(key)) {
      params.set(key, value);
      queryOnlyKeys.add(key);
    }
  }
  for (const [key, value] of hashParams) params.set(key, value);

  const id = path.replace(/^\/+/, '').replace(/\/+$/, '');
  return { chapterId: id === '' ? null : id, params, queryOnlyKeys };
}

function safeParams(text: string): URLSearchParams {
  try {
    return new URLSearchParams(text);
  } catch {
    return new URLSearchParams();
  }
}

/** At most this many characters of an unknown chapter's name are shown back in its notice. */
const SHOWN_ID_LENGTH = 40;

/** An unknown chapter's name as its notice shows it: cut to SHOWN_ID_LENGTH characters, with “…” only where cut. */
export function shownChapterId(id: string): string {
  const characters = [...id];
  return characters.length > SHOWN_ID_LENGTH ? `${characters.slice(0, SHOWN_ID_LENGTH).join('')}…` : id;
}

/** Builds the hash for a chapter: `#/<id>` plus `?k=v&…` when there are pairs. */
export function buildHash(chapterId: string | null, pairs: readonly (readonly [string, string])[]): string {
  const query = new URLSearchParams(pairs.map(([k, v]) => [k, v] as [string, string]))
    .toString()
    // Commas are safe in a hash and keep quaternions readable: q=0,0,0.7071068,0.7071068
    .replace(/%2C/g, ',');
  return `#/${chapterId ?? ''}${query ? `?${query}` : ''}`;
}

/** The common parameters as they stand in the route, in a fixed order, for writing back. */
export function commonPairs(route: Route): [string, string][] {
  const pairs: [string, string][] = [];
  for (const key of COMMON_KEYS) {
    const value = route.params.get(key);
    if (value !== null && !route.queryOnlyKeys.has(key)) pairs.push([key, value]);
  }
  return pairs;
}
