/**
 * The app shell: reads the URL, picks the language and mode, renders the
 * header and the table of contents, loads and mounts the chapter in view, and
 * writes the chapter's state back to the URL as it changes.
 *
 * Flow: URL → parseRoute → parseParams (validated state + notices) → chapter.mount
 * → ctx.setState → serializeParams → history.replaceState.
 */
import { chooseLang, loadShellTexts, translator, type Lang, type Translate } from '../i18n';
import { CHAPTERS, findChapter } from './catalog';
import type { Chapter } from './chapter';
import { boolParam, enumParam, parseParams, serializeParams, type Notice, type ParamSpec } from './params';
import { thumbnailPath } from './registry';
import { chapterParams, loadTexts, mountChapter } from './runtime';
import { createRendererHost, provideRendererHost } from '../scene/rendererHost';
import { buildHash, commonPairs, parseRoute, shownChapterId, type Route } from './route';
import { throttle } from './throttle';
import { mountClassroom } from './classroom';
import { clear, el } from '../ui/dom';

/** The shell's own parameters. `lang` has no fixed default: absent means "the browser's language". */
const COMMON_SPECS = [boolParam('embed', false), boolParam('play', false), boolParam('present', false)] as const;
const LANG_SPEC = enumParam('lang', ['en', 'ko'], 'en');
/** The common parameters a page switches in place (the language switch, presenter mode). */
const SWITCHED_IN_PLACE = ['lang', 'present'];
/** URL writes while a slider is dragged: at most this often (ms). */
const URL_WRITE_INTERVAL = 200;

interface Mounted {
  dispose(): void;
  flushUrl(): void;
  /**
   * The page the address now names is this one in another language or presenter mode (the language switch, P):
   * switched in place, and true; false when the address names another page (a link, the back button).
   */
  switchModes(route: Route, lang: Lang, present: boolean): Promise<boolean>;
}

export function startShell(root: HTMLElement): void {
  let mounted: Mounted | null = null;
  let generation = 0;
  // The page owns the WebGL renderer its chapters draw with: presenter mode makes a chapter's scenes again on the same
  // context, whose programs they find compiled, and so does the next chapter opened. An embed (one of many in a
  // deck) gives its context back when scrolled away.
  const pageHost = createRendererHost();
  const embedHost = createRendererHost({ keepWhileAway: false });
  const releaseRenderers = () => {
    pageHost.release();
    embedHost.release();
  };

  const render = async () => {
    const thisRender = ++generation;
    const route = parseRoute(location.search, location.hash);
    const common = parseParams(COMMON_SPECS, route.params);
    const langRaw = route.params.get('lang');
    const langParsed = langRaw === null ? null : parseParams([LANG_SPEC], route.params);
    let lang: Lang = chooseLang(
      langParsed && langParsed.notices.length === 0 ? langRaw : null,
      navigator.languages ?? [],
    );
    // Failing (offline, never fetched), the shell's words stay English.
    await loadShellTexts(lang).catch(() => undefined);
    // The language switch and presenter mode keep the chapter: its state, the edits to undo, what plays, its views.
    if (mounted && (await mounted.switchModes(route, lang, common.state.present))) return;
    if (thisRender !== generation) return;
    mounted?.flushUrl();
    mounted?.dispose();
    mounted = null;

    let t = translator(lang);
    const { embed, play } = common.state;
    let { present } = common.state;
    let notices: Notice[] = [...common.notices, ...(langParsed?.notices ?? []).map((n) => ({ ...n, used: lang }))];

    document.documentElement.lang = lang;
    document.documentElement.classList.toggle('embed', embed);
    document.documentElement.classList.toggle('present', present);
    document.title = t('app.title');
    clear(root);

    const main = el('main', { id: 'main', className: 'app-main', tabIndex: -1 });
    let pageHeader = embed ? null : header(t, lang, route, () => mounted?.flushUrl());
    if (pageHeader) root.append(pageHeader);
    const noticeBox = el('div', { className: 'notices', role: 'status', 'aria-live': 'polite' });
    root.append(noticeBox, main);
    provideRendererHost(main, embed ? embedHost : pageHost);
    const showNotices = (extra: readonly Notice[] = [], unknownChapter?: string) =>
      renderNotices(noticeBox, t, [...notices, ...extra], unknownChapter);

    const id = route.chapterId;
    const entry = id === null ? undefined : findChapter(id);
    if (!entry) {
      releaseRenderers();
      showNotices([], id === null ? undefined : id);
      main.append(tableOfContents(t, lang, route));
      return;
    }

    // A chapter without 3D views has no use for the context, nor for the last chapter's scenes kept for it.
    if (entry.meta.kind !== '3d') releaseRenderers();
    main.append(el('p', { className: 'loading', text: t('loading') }));
    let chapter: Chapter;
    let texts: Readonly<Record<string, string>>;
    try {
      chapter = await entry.load();
      texts = await loadTexts(chapter, lang);
    } catch {
      if (thisRender !== generation) return;
      clear(main);
      main.append(el('p', { className: 'error', role: 'alert', text: t('loadFailed') }));
      return;
    }
    if (thisRender !== generation) return;
    clear(main);

    const specs = chapterParams(chapter);
    const parsed = parseParams(specs, route.params);
    let state: Record<string, unknown> = { ...(parsed.state as Record<string, unknown>) };
    let chapterNotices: readonly Notice[] = parsed.notices;
    showNotices(chapterNotices);
    const showTitle = () => (document.title = `${entry.meta.title[lang]} · ${t('app.title')}`);
    showTitle();

    const openFull = embed
      ? el('a', { className: 'open-full', target: '_blank', rel: 'noopener', text: t('embed.openFull') })
      : null;
    // Common parameters as used (invalid ones dropped), kept where they were given.
    let commonUsed: [string, string][] = [];
    if (embed) commonUsed.push(['embed', '1']);
    if (langRaw !== null && langParsed?.notices.length === 0) commonUsed.push(['lang', lang]);
    if (play) commonUsed.push(['play', '1']);
    if (present) commonUsed.push(['present', '1']);
    let cameras: string | null = null;
    let lastWritten: string | null = null;
    const writeUrl = () => {
      // The address moved on since this chapter last wrote it (a link, the back button, the language switch): its
      // hashchange or render is on its way, and writing now would take the page back to this chapter.
      if (lastWritten !== null && location.href !== lastWritten) return;
      const url = chapterUrl(route, specs, state, entry.id, [
        ...commonUsed,
        ...(cameras === null ? [] : [['cam', cameras] as [string, string]]),
      ]);
      history.replaceState(history.state, '', url);
      lastWritten = location.href;
      if (openFull) openFull.href = fullChapterUrl(url);
    };
    const urlWriter = throttle(writeUrl, URL_WRITE_INTERVAL);
    // Invalid values are rewritten to the ones in use, so the URL never lies about the view.
    writeUrl();

    const host = el('div', { className: 'chapter-host' });
    main.append(host);
    let pagerNav = openFull ? null : pager(t, lang, route, entry.id);
    if (pagerNav) main.append(pagerNav);
    const reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
    const chapterView = mountChapter(chapter, host, {
      id: entry.id,
      title: entry.meta.title[lang],
      state,
      lang,
      texts,
      embed,
      present,
      play,
      reducedMotion,
      camera: route.params.get('cam'),
      onChange(next) {
        state = { ...next };
        urlWriter.schedule();
      },
      onCamera() {
        cameras = chapterView.cameras();
        urlWriter.schedule();
      },
      onNotices: (extra) => showNotices((chapterNotices = [...parsed.notices, ...extra])),
    });
    // In the view's corner (the stage, where the tools are), so that an open drawer never covers it.
    if (openFull) chapterView.tools.after(openFull);
    // The cameras as applied (a rejected entry dropped), so that the URL says what is on screen.
    cameras = chapterView.cameras();
    writeUrl();
    const classroom = () =>
      mountClassroom({
        chapter: chapterView,
        t,
        embed,
        present,
        title: entry.meta.title[lang],
        url: () => {
          urlWriter.flush();
          return location.href;
        },
        togglePresent: () => {
          urlWriter.flush();
          setCommonParam(root, 'present', present ? null : '1');
        },
      });
    let closeClassroom = classroom();
    /** Whether `other` names the page as this page wrote its address, but for the language and presenter mode. */
    const samePageAs = (other: Route) =>
      pageKey(parseRouteOf(lastWritten ?? location.href), SWITCHED_IN_PLACE) === pageKey(other, SWITCHED_IN_PLACE);
    mounted = {
      dispose() {
        urlWriter.cancel();
        closeClassroom();
        chapterView.dispose();
      },
      flushUrl: () => urlWriter.flush(),
      async switchModes(next, nextLang, nextPresent) {
        if ((nextLang === lang && nextPresent === present) || !samePageAs(next)) return false;
        const asked = generation;
        let nextTexts: Readonly<Record<string, string>> | null = null;
        if (nextLang !== lang)
          try {
            [nextTexts] = await Promise.all([loadTexts(chapter, nextLang), loadShellTexts(nextLang)]);
          } catch {
            return false;
          }
        // Another change came while the texts loaded: it renders the page.
        if (asked !== generation) return true;
        const presentChanged = nextPresent !== present;
        present = nextPresent;
        // The page's class first: the scenes made again read their palette from it.
        document.documentElement.classList.toggle('present', present);
        commonUsed = commonUsed.filter(([key]) => key !== 'present');
        if (present) commonUsed.push(['present', '1']);
        notices = notices.filter((notice) => notice.name !== 'present');
        if (nextTexts) {
          lang = nextLang;
          t = translator(lang);
          document.documentElement.lang = lang;
          showTitle();
          if (openFull) openFull.textContent = t('embed.openFull');
          // The language is valid now (the switch chose it), and written in the URL.
          notices = notices.filter((notice) => notice.name !== 'lang');
          commonUsed = [...commonUsed.filter(([key]) => key !== 'lang'), ['lang', lang]];
        }
        // The shell's parts before the chapter's: a chapter's draw that measures its layout (slerp frames its
        // sphere) then lays out the page once, as it will be painted. The header's and the pager's links keep both
        // modes; the tools say which presenter mode is on.
        if (pageHeader) {
          const focused = pageHeader.contains(document.activeElement);
          const replaced = header(t, lang, next, () => mounted?.flushUrl());
          pageHeader.replaceWith(replaced);
          pageHeader = replaced;
          if (focused) replaced.querySelector<HTMLElement>('#lang-switch')?.focus();
        }
        if (pagerNav) {
          const replaced = pager(t, lang, next, entry.id);
          pagerNav.replaceWith(replaced);
          pagerNav = replaced;
        }
        closeClassroom();
        closeClassroom = classroom();
        showNotices(chapterNotices);
        if (nextTexts) chapterView.setLanguage(lang, nextTexts, entry.meta.title[lang]);
        if (presentChanged) chapterView.setPresent(present);
        // The address says the modes already. Not written now: a URL written just after so much of the page
        // changed costs Chromium a whole layout on the spot (150–250 ms here), which the next frame does anyway.
        lastWritten = location.href;
        return true;
      },
    };
  };

  // A write still waiting from the chapter left behind finds the address moved on and skips itself (writeUrl).
  window.addEventListener('hashchange', () => void render());
  // The language switch rewrites the URL and re-renders without a hashchange.
  root.addEventListener('quaternion-lab:rerender', () => void render());
  window.addEventListener('pagehide', () => mounted?.flushUrl());
  void render();
}

/** A route as the page it names: the chapter and every parameter but those of `modes` (the language, …). */
function pageKey(route: Route, modes: readonly string[]): string {
  return JSON.stringify([route.chapterId, [...route.params].filter(([key]) => !modes.includes(key)).sort()]);
}

function parseRouteOf(href: string): Route {
  const url = new URL(href, location.href);
  return parseRoute(url.search, url.hash);
}

function chapterUrl(
  route: Route,
  specs: readonly ParamSpec[],
  state: Record<string, unknown>,
  id: string,
  common: readonly [string, string][],
): string {
  const inQuery = (key: string) => route.queryOnlyKeys.has(key);
  const pairs = [
    ...serializeParams(specs, state as never),
    ...common.filter(([key]) => key === 'cam' || !inQuery(key)),
  ];
  // Chapter keys given in the page's query string would override a default left out of the hash: drop them there,
  // and so are invalid common ones; valid common ones stay where the author of the link put them.
  const search = new URLSearchParams(location.search);
  for (const spec of specs) search.delete(spec.key);
  search.delete('cam');
  for (const key of ['embed', 'lang', 'play', 'present'])
    if (inQuery(key) && !common.some(([k]) => k === key)) search.delete(key);
  const query = search.toString();
  return `${location.pathname}${query ? `?${query}` : ''}${buildHash(id, pairs)}`;
}

/** The same view without `embed=1`, for the "open the full chapter" link. */
function fullChapterUrl(url: string): string {
  const parsed = new URL(url, location.href);
  const search = new URLSearchParams(parsed.search);
  search.delete('embed');
  const hash = parsed.hash.replace(/([?&])embed=[^&]*&?/, '$1').replace(/[?&]$/, '');
  const query = search.toString();
  return `${parsed.pathname}${query ? `?${query}` : ''}${hash}`;
}

function header(t: Translate, lang: Lang, route: Route, flushUrl: () => void): HTMLElement {
  const nav = el('nav', { className: 'chapter-nav', 'aria-label': t('nav.contents') });
  const list = el('ul');
  for (const entry of CHAPTERS) {
    const link = el('a', { href: linkTo(entry.id, route), text: entry.meta.title[lang] });
    if (entry.id === route.chapterId) link.setAttribute('aria-current', 'page');
    list.append(el('li', {}, link));
  }
  nav.append(list);

  const select = el('select', { id: 'lang-switch', 'aria-label': t('nav.language') });
  for (const [value, label] of [
    ['en', 'English'],
    ['ko', '한국어'],
  ] as const) {
    select.append(el('option', { value, text: label, selected: value === lang }));
  }
  select.addEventListener('change', () => {
    flushUrl();
    setCommonParam(select, 'lang', select.value);
  });

  return el(
    'header',
    { className: 'app-header' },
    // First, so that the header made again in another language carries it too.
    skipLink(t, route),
    el('a', { className: 'brand', href: linkTo(null, route), text: t('app.title') }),
    nav,
    el('label', { className: 'lang' }, el('span', { className: 'visually-hidden', text: t('nav.language') }), select),
  );
}

/**
 * The page's first Tab stop, shown when focused: past the header's links to the chapter (or the contents). The hash
 * is the route, so it moves the focus to main itself instead of following `#main`.
 */
function skipLink(t: Translate, route: Route): HTMLElement {
  const link = el('a', {
    className: 'skip-link',
    href: '#main',
    text: t(route.chapterId === null ? 'skip.contents' : 'skip.chapter'),
  });
  link.addEventListener('click', (event) => {
    event.preventDefault();
    document.getElementById('main')?.focus();
  });
  return link;
}

/**
 * Sets (or, with null, removes) a common parameter in the hash — the language switch, presenter mode — and has the
 * shell render again without a hashchange; the chapter's state stays, since it is in the URL.
 */
function setCommonParam(from: HTMLElement, key: 'lang' | 'present', value: string | null): void {
  const current = parseRoute(location.search, location.hash);
  const pairs: [string, string][] = [];
  for (const [k, v] of current.params) if (!current.queryOnlyKeys.has(k) && k !== key) pairs.push([k, v]);
  if (value !== null) pairs.push([key, value]);
  const search = new URLSearchParams(location.search);
  search.delete(key);
  const query = search.toString();
  history.replaceState(
    history.state,
    '',
    `${location.pathname}${query ? `?${query}` : ''}${buildHash(current.chapterId, pairs)}`,
  );
  from.dispatchEvent(new CustomEvent('quaternion-lab:rerender', { bubbles: true }));
}

/** Previous and next chapter, at the end of a chapter (lecture order). */
function pager(t: Translate, lang: Lang, route: Route, id: string): HTMLElement {
  const index = CHAPTERS.findIndex((entry) => entry.id === id);
  const nav = el('nav', { className: 'chapter-pager', 'aria-label': t('pager.label') });
  const previous = CHAPTERS[index - 1];
  const next = CHAPTERS[index + 1];
  if (previous)
    nav.append(
      el('a', {
        className: 'pager-previous',
        rel: 'prev',
        href: linkTo(previous.id, route),
        text: `← ${t('pager.previous', { title: previous.meta.title[lang] })}`,
      }),
    );
  if (next)
    nav.append(
      el('a', {
        className: 'pager-next',
        rel: 'next',
        href: linkTo(next.id, route),
        text: `${t('pager.next', { title: next.meta.title[lang] })} →`,
      }),
    );
  return nav;
}

/** A link inside the app keeps the language and presenter mode the user chose. */
function linkTo(id: string | null, route: Route): string {
  return buildHash(
    id,
    commonPairs(route).filter(([key]) => key === 'lang' || key === 'present'),
  );
}

function tableOfContents(t: Translate, lang: Lang, route: Route): HTMLElement {
  const list = el('ul', { className: 'toc-list' });
  for (const entry of CHAPTERS) {
    list.append(
      el(
        'li',
        {},
        el(
          'a',
          { className: 'toc-card', href: linkTo(entry.id, route) },
          el('img', { src: thumbnailPath(entry.id), alt: '', width: 320, height: 200, loading: 'lazy' }),
          el('h3', { text: entry.meta.title[lang] }),
          el('p', { text: entry.meta.summary[lang] }),
        ),
      ),
    );
  }
  return el(
    'section',
    { className: 'toc' },
    el('h1', { text: t('app.title') }),
    el('p', { className: 'tagline', text: t('app.tagline') }),
    el('h2', { text: t('toc.heading') }),
    el('p', { text: t('toc.intro') }),
    list,
  );
}

function renderNotices(box: HTMLElement, t: Translate, notices: readonly Notice[], unknownChapter?: string): void {
  clear(box);
  const messages = notices.map((n) => t(`notice.${n.kind}`, { name: n.name, value: n.value, used: n.used }));
  if (unknownChapter !== undefined) {
    // Shown as text, and shortened where it is long.
    messages.unshift(t('notice.unknownChapter', { id: shownChapterId(unknownChapter) }));
  }
  for (const message of messages) {
    const item = el('p', { className: 'notice' }, el('span', { text: message }));
    const dismiss = el('button', {
      type: 'button',
      className: 'notice-dismiss',
      text: '×',
      'aria-label': t('notice.dismiss'),
    });
    dismiss.addEventListener('click', () => item.remove());
    item.append(dismiss);
    box.append(item);
  }
}
