/**
 * The page fixture every e2e test uses: it fails the test on any console
 * error, uncaught exception, request that leaves the page's own origin, or
 * breach of the built page's Content-Security-Policy (so every chapter, in
 * every language and mode some test opens it in, is checked against the policy).
 */
import AxeBuilder from '@axe-core/playwright';
import { test as base, expect, type Locator, type Page } from '@playwright/test';
import { texEntries } from '../tests/dom/tex';

export interface PageProblems {
  readonly consoleErrors: string[];
  readonly foreignRequests: string[];
}

/** Violations of the Content-Security-Policy seen in the page, recorded from its first script on. */
const recordPolicyViolations = () => {
  const seen: string[] = [];
  (window as unknown as { __csp: string[] }).__csp = seen;
  document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
};

// `auto`: every test gets these checks, whether or not it names the fixture.
export const test = base.extend<{ problems: PageProblems }>({
  problems: [
    async ({ page, baseURL }, use) => {
      const problems: PageProblems = { consoleErrors: [], foreignRequests: [] };
      const origin = new URL(baseURL ?? 'http://127.0.0.1/').origin;
      await page.addInitScript(recordPolicyViolations);
      page.on('console', (message) => {
        if (message.type() === 'error') problems.consoleErrors.push(message.text());
      });
      page.on('pageerror', (error) => problems.consoleErrors.push(`uncaught: ${error.message}`));
      page.on('request', (request) => {
        const url = request.url();
        if (!url.startsWith('data:') && !url.startsWith('blob:') && new URL(url).origin !== origin)
          problems.foreignRequests.push(url);
      });
      await use(problems);
      const policyViolations = page.isClosed()
        ? []
        : await page.evaluate(() => (window as unknown as { __csp?: string[] }).__csp ?? []).catch(() => []);
      expect(policyViolations, 'Content-Security-Policy violations').toEqual([]);
      expect(problems.consoleErrors, 'console errors').toEqual([]);
      expect(problems.foreignRequests, 'requests to other origins').toEqual([]);
    },
    { auto: true },
  ],
});
export { expect };

/** Opens a URL and waits until the chapter (or the table of contents) is on the page. */
export async function open(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.locator('.chapter[data-state], .toc').first().waitFor({ state: 'attached' });
}

/** The chapter's current state, as it publishes it in `data-state`. */
export async function chapterState<T = Record<string, unknown>>(page: Page): Promise<T> {
  const json = await page.locator('.chapter').first().getAttribute('data-state');
  return JSON.parse(json ?? '{}') as T;
}

/** The hash's query parameters. */
export async function hashParams(page: Page): Promise<URLSearchParams> {
  const hash = await page.evaluate(() => location.hash);
  const q = hash.indexOf('?');
  return new URLSearchParams(q < 0 ? '' : hash.slice(q + 1));
}

/**
 * The numbers shown in KaTeX matrices (entries tagged by src/ui/formula), row
 * by row, matrix after matrix, with KaTeX's typographic minus (U+2212) read as "-".
 */
export async function matrixEntries(page: Page, formulaSelector: string, entryClass = 'm-entry'): Promise<string[]> {
  return page.locator(`${formulaSelector} .katex-html`).first().evaluate(texEntries, entryClass);
}

/** Counts requestAnimationFrame calls over a fixed window (never waits for a count to be reached). */
export async function countAnimationFrames(page: Page, windowMs: number): Promise<number> {
  return page.evaluate(async (ms) => {
    let count = 0;
    const original = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (callback) => {
      count += 1;
      return original(callback);
    };
    await new Promise((resolve) => setTimeout(resolve, ms));
    window.requestAnimationFrame = original;
    return count;
  }, windowMs);
}

/** How far the page scrolls beyond its frame, in CSS pixels ({ x: 0, y: 0 }: no scrollbars). */
export async function pageOverflow(page: Page): Promise<{ x: number; y: number }> {
  return page.evaluate(() => ({
    x: document.documentElement.scrollWidth - document.documentElement.clientWidth,
    y: document.documentElement.scrollHeight - document.documentElement.clientHeight,
  }));
}

/** Types into a field as a person does: click, select all, then key by key (never `fill`), and Enter unless told not to. */
export async function typeInto(page: Page, field: Locator, text: string, { enter = true } = {}): Promise<void> {
  await field.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
  if (enter) await page.keyboard.press('Enter');
}

/**
 * Opens `url` afresh in the page already open: out to the contents and back through the hash, so that the chapter
 * mounts again from the URL without a new page (several seconds cheaper on this software-rendered machine).
 */
export async function remount(page: Page, url: string): Promise<void> {
  await page.evaluate(() => (location.hash = '#/'));
  await page.locator('.toc').waitFor();
  await page.goto(url);
  await page.locator('.chapter[data-state]').first().waitFor({ state: 'attached' });
}

/**
 * axe's serious and critical WCAG 2 A/AA violations on the page as it is, one line each. Legacy mode runs axe in the
 * page itself: the default opens a blank page of its own to merge the frames' results (a new window and renderer,
 * about 1 s here), and the app's pages have no frames to merge.
 */
export async function seriousAxeViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa']).setLegacyMode(true).analyze();
  return results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

/** What `countWebGL` counts in a page. */
export interface WebGLCounts {
  /** Contexts made. */
  readonly made: number;
  /** Contexts made and not lost since. */
  readonly live: number;
  /** Shaders compiled. */
  readonly compiles: number;
}

/**
 * An init script (`page.addInitScript(countWebGL)`): counts the WebGL contexts the page makes, those still alive,
 * and the shaders it compiles, in `window.__webgl` (read with `webglCounts`).
 */
export function countWebGL(): void {
  const counts = { made: 0, live: 0, compiles: 0 };
  (window as unknown as { __webgl: typeof counts }).__webgl = counts;
  // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the patched canvas as `this`
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (
    this: HTMLCanvasElement & { __counted?: boolean },
    type: string,
    ...rest: unknown[]
  ) {
    const context = (getContext as (...args: unknown[]) => unknown).call(this, type, ...rest);
    if (context && /webgl/.test(type) && !this.__counted) {
      this.__counted = true;
      counts.made += 1;
      counts.live += 1;
      this.addEventListener('webglcontextlost', () => (counts.live -= 1), { once: true });
    }
    return context;
  } as typeof getContext;
  // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the context as `this`
  const compile = WebGL2RenderingContext.prototype.compileShader;
  WebGL2RenderingContext.prototype.compileShader = function (this: WebGL2RenderingContext, shader: WebGLShader) {
    counts.compiles += 1;
    compile.call(this, shader);
  };
}

/** The page's WebGL counts (`countWebGL` must have been added as an init script). */
export const webglCounts = (page: Page): Promise<WebGLCounts> =>
  page.evaluate(() => (window as unknown as { __webgl: WebGLCounts }).__webgl);
