/**
 * Mounts a chapter as the shell does, in a DOM test environment (happy-dom: `// @vitest-environment happy-dom`
 * at the top of the test file), so that its numbers, TeX and SVG figures are asserted without a browser. WebGL is
 * not there: each 3D view shows its "needs WebGL" message at the scene boundary, and everything beside it runs.
 */
import { afterEach, vi } from 'vitest';
import { parseParams, type Notice } from '../../src/app/params';
import { chapterParams, loadTexts, mountChapter, type MountedChapter } from '../../src/app/runtime';
import { translatorWith, type Lang, type Translate } from '../../src/i18n';
import { loadChapter } from '../code/chapter';

export interface TestMount {
  readonly chapter: MountedChapter;
  readonly root: HTMLElement;
  /** The notices parsing the query gave. */
  readonly notices: readonly Notice[];
  /** The URL's state after each change, as the shell would be told it. */
  readonly changes: Readonly<Record<string, unknown>>[];
  /**
   * The chapter's (and the shell's) text in the mounted language, placeholders filled: what a whole sentence the
   * page shows is compared against, so that a copy edit in the text file needs no test edit.
   */
  readonly text: Translate<string>;
  /** The chapter's data-state, after the next frame. */
  state<T = Record<string, unknown>>(): Promise<T>;
  /** Waits for the next animation frame (the runtime redraws in it). */
  frame(): Promise<void>;
  /** The first element matching `selector` (throws when there is none). */
  find<E extends Element = HTMLElement>(selector: string): E;
  /**
   * Types `text` into an input key by key (an input event each), then commits it as Enter and leaving do.
   * `afterKey`, when given, runs (and is awaited) after each key with the text typed so far. With `enter: false`
   * the text is typed and not committed (as before moving on to the next field of a group).
   */
  type(
    selector: string | HTMLInputElement,
    text: string,
    afterKey?: (typed: string) => void | Promise<void>,
    options?: { readonly enter?: boolean },
  ): Promise<void>;
  click(selector: string): Promise<void>;
  /** P, as the shell does it: the page's class, then the chapter switched in place. */
  setPresent(present: boolean): void;
  dispose(): void;
}

/** `chapterId` mounted from `query` (its URL parameters), in `lang`, as the full page or embedded. */
export async function mountForTest(
  chapterId: string,
  query = '',
  { lang = 'en', embed = false, present = false, reducedMotion = false, play = false }: MountOptionsForTest = {},
): Promise<TestMount> {
  // KaTeX renders only in standards mode, which the app's page is in (it has a doctype); happy-dom's says quirks.
  if (document.compatMode !== 'CSS1Compat') Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat' });
  // happy-dom's IntersectionObserver never reports: here everything observed is on screen, as a chapter's view is
  // when the page opens (the runtime runs the player's frames, and play=1, only while its view is seen).
  window.IntersectionObserver = OnScreen as unknown as typeof IntersectionObserver;
  const chapter = await loadChapter(chapterId);
  const texts = await loadTexts(chapter, lang);
  const parsed = parseParams(chapterParams(chapter), new URLSearchParams(query));
  // The shell's class for presenter mode: the 3D scenes read their palette from it.
  document.documentElement.classList.toggle('present', present);
  const host = document.createElement('main');
  document.body.append(host);
  const changes: Readonly<Record<string, unknown>>[] = [];
  const mounted = mountChapter(chapter, host, {
    id: chapterId,
    title: chapterId,
    state: parsed.state,
    lang,
    texts,
    embed,
    present,
    play,
    reducedMotion,
    camera: null,
    onChange: (state) => changes.push(state),
    onCamera: () => undefined,
    onNotices: () => undefined,
  });
  const frame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
  const find = <E extends Element = HTMLElement>(selector: string): E => {
    const element = mounted.root.querySelector<E>(selector);
    if (!element) throw new Error(`${chapterId}: nothing matches ${selector}`);
    return element;
  };
  return {
    chapter: mounted,
    root: mounted.root,
    notices: parsed.notices,
    changes,
    text: translatorWith(lang, texts),
    async state<T>() {
      await frame();
      return JSON.parse(mounted.root.dataset.state ?? 'null') as T;
    },
    frame,
    find,
    async type(target, text, afterKey, { enter = true } = {}) {
      const input = typeof target === 'string' ? find<HTMLInputElement>(target) : target;
      input.focus();
      input.value = '';
      let typed = '';
      for (const key of text) {
        input.value += key;
        input.dispatchEvent(new Event('input', { bubbles: true }));
        typed += key;
        if (afterKey) await afterKey(typed);
      }
      if (enter) {
        input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
        input.dispatchEvent(new Event('change', { bubbles: true }));
      }
      await frame();
    },
    setPresent(present) {
      document.documentElement.classList.toggle('present', present);
      mounted.setPresent(present);
    },
    async click(selector) {
      find(selector).click();
      await frame();
    },
    dispose() {
      mounted.dispose();
      host.remove();
      document.documentElement.classList.remove('present');
    },
  };
}

/** Reports every element it observes as intersecting, once, soon after (as a browser does for one on screen). */
export class OnScreen {
  private stopped = false;
  constructor(private readonly callback: IntersectionObserverCallback) {}
  observe(target: Element) {
    queueMicrotask(() => {
      if (!this.stopped) this.callback([{ isIntersecting: true, target } as IntersectionObserverEntry], this as never);
    });
  }
  unobserve() {}
  disconnect() {
    this.stopped = true;
  }
  takeRecords() {
    return [];
  }
}

export interface MountOptionsForTest {
  readonly lang?: Lang;
  readonly embed?: boolean;
  readonly present?: boolean;
  readonly reducedMotion?: boolean;
  /** play=1: the chapter's animation starts once its view is seen. */
  readonly play?: boolean;
}

/**
 * A test file's chapter, mounted one at a time: each mount disposes the one before, and after every test none is
 * left mounted and the clocks are real again (a test may have faked them for Play).
 */
export function oneMountAtATime(
  chapterId: string,
): (query?: string, options?: MountOptionsForTest) => Promise<TestMount> {
  let current: TestMount | null = null;
  afterEach(() => {
    current?.dispose();
    current = null;
    vi.useRealTimers();
  });
  return async (query = '', options = {}) => {
    current?.dispose();
    current = await mountForTest(chapterId, query, { lang: 'en', ...options });
    return current;
  };
}

/** The chapter's data-state as it is now, without waiting for a frame (with a faked clock, read after advancing it). */
export const stateNow = <T>(mounted: TestMount): T => JSON.parse(mounted.root.dataset.state ?? 'null') as T;
