/**
 * The chapter contract, checked once for every chapter in the registry: a new
 * chapter gets all of this by adding its id there. A chapter's own spec keeps
 * only what is particular to it.
 */
import type { Page } from '@playwright/test';
import { CHAPTER_IDS } from '../src/app/registry';
import { test, expect, open, countAnimationFrames, countWebGL, pageOverflow, seriousAxeViolations } from './fixtures';

const EMBED_SIZES = [
  { width: 320, height: 240 },
  { width: 640, height: 400 },
  { width: 1920, height: 1080 },
];

/** The views a chapter declares, primary first (the runtime lists them on the chapter's root). */
async function viewIds(page: Page): Promise<string[]> {
  return ((await page.locator('.chapter').getAttribute('data-views')) ?? '').split(' ').filter(Boolean);
}

/** The union of the boxes of the visible regions, as a share of the frame. */
async function visibleRegionShare(page: Page): Promise<number> {
  return page.evaluate(() => {
    const boxes = [...document.querySelectorAll<HTMLElement>('[data-region]')]
      .filter((e) => !e.closest('[hidden]'))
      .map((e) => e.getBoundingClientRect())
      .filter((r) => r.width > 0 && r.height > 0);
    if (boxes.length === 0) return 0;
    const left = Math.max(0, Math.min(...boxes.map((r) => r.left)));
    const top = Math.max(0, Math.min(...boxes.map((r) => r.top)));
    const right = Math.min(innerWidth, Math.max(...boxes.map((r) => r.right)));
    const bottom = Math.min(innerHeight, Math.max(...boxes.map((r) => r.bottom)));
    return (Math.max(0, right - left) * Math.max(0, bottom - top)) / (innerWidth * innerHeight);
  });
}

/** Waits for two animation frames: the runtime redraws in the next one, and layout settles after it. */
const frames = (page: Page) =>
  page.evaluate(
    () => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))),
  );

/**
 * Terms a Korean page writes in Latin letters on purpose (glossary: 구면 선형 보간(slerp)), and
 * names of things; they are not English sentences.
 */
const LATIN_TERMS = [
  'slerp',
  'nlerp',
  'lerp',
  'squad',
  'Catmull',
  'Rom',
  'three',
  'js',
  'Unity',
  'WebGL',
  'KaTeX',
  'Quaternion',
  'Lab',
  'fps',
];

/** Visible text (and accessible names) with three or more English words in a row, outside the formulas. */
async function englishSentences(page: Page): Promise<string[]> {
  return page.evaluate((terms) => {
    const termPattern = new RegExp(`\\b(?:${terms.join('|')})\\b`, 'g');
    const sentence = /[A-Za-z][a-z']+(?:[ ,]+[A-Za-z][a-z']+){2,}/;
    const isSentence = (text: string) => sentence.test(text.replace(termPattern, '·'));
    const found: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const parent = node.parentElement;
      if (!parent || parent.closest('.katex, script, style, noscript, option, [hidden]')) continue;
      const text = node.textContent ?? '';
      if (isSentence(text)) found.push(text.trim());
    }
    for (const element of document.querySelectorAll('[aria-label], [title]')) {
      for (const name of ['aria-label', 'title']) {
        const text = element.getAttribute(name);
        if (text && isSentence(text)) found.push(`${name}: ${text}`);
      }
    }
    return found;
  }, LATIN_TERMS);
}

/**
 * Cycles of the leak test. The counts are exact, so one leaked context, observer or listener a cycle shows
 * after the first cycle, and a second one catches what only a chapter entered again leaks: `npm test` runs 2 to stay
 * quick; `npm run test:leaks` (which CI runs after it) runs the full 50, where a leak would also reach Chromium's
 * limit of 16 live WebGL contexts.
 */
const LEAK_CYCLES = Number(process.env.LEAK_CYCLES) || 2;

for (const id of CHAPTER_IDS) {
  test.describe(`contract: ${id}`, () => {
    const page0 = `./#/${id}?lang=en`;

    // One page for the whole contract that needs a browser (a fresh page costs seconds here): English at the page's
    // size, each view named by a link, Korean, the leak cycles at 320×240, then the embed from there. The typed
    // fields, the hostile URL and which regions a link marks are checked without a browser, in
    // tests/dom/contract.ts; here: the console and the policy (the fixture), frames, axe, layout, leaks.
    test(`loads clean and idles, and axe finds no serious violation; the full page shows every view for each view=, the named one scrolled into sight; in Korean, no English sentence is shown and axe finds no serious violation; ${LEAK_CYCLES} cycles of entering and leaving leave no WebGL context, observer or listener behind; embedded at 320×240, 640×400 and 1920×1080: no scrollbars, the primary view covers half the frame, the drawer makes room`, async ({
      page,
    }) => {
      // Two axe scans, on a busy machine, and the cycles: each mounts the chapter and draws its first frame (shaders
      // compile in software here): about 0.4 s on an idle 2-core machine, twice that when it is busy, so 50 of them
      // get room of their own.
      test.setTimeout(150_000 + LEAK_CYCLES * 2_400);
      await page.addInitScript(countWebGL);
      await page.addInitScript(() => {
        const live = { resizeObservers: 0, intersectionObservers: 0, listeners: new Set<string>() };
        (window as unknown as { __live: typeof live }).__live = live;
        for (const [name, field] of [
          ['ResizeObserver', 'resizeObservers'],
          ['IntersectionObserver', 'intersectionObservers'],
        ] as const) {
          const Original = window[name] as unknown as new (...args: never[]) => { disconnect(): void };
          class Counted extends Original {
            private done = false;
            constructor(...args: never[]) {
              super(...args);
              live[field] += 1;
            }
            override disconnect() {
              if (!this.done) live[field] -= 1;
              this.done = true;
              super.disconnect();
            }
          }
          (window as unknown as Record<string, unknown>)[name] = Counted;
        }
        const ids = new WeakMap<object, number>();
        let next = 0;
        const keyOf = (target: string, type: string, listener: unknown, options: unknown) => {
          if (!ids.has(listener as object)) ids.set(listener as object, next++);
          const capture =
            typeof options === 'boolean' ? options : Boolean((options as { capture?: boolean } | undefined)?.capture);
          return `${target}:${type}:${ids.get(listener as object)}:${capture}`;
        };
        for (const [target, name] of [
          [window, 'window'],
          [document, 'document'],
        ] as const) {
          const add = target.addEventListener.bind(target);
          const remove = target.removeEventListener.bind(target);
          target.addEventListener = (
            type: string,
            listener: EventListenerOrEventListenerObject | null,
            options?: boolean | AddEventListenerOptions,
          ) => {
            if (!listener) return;
            if (!(typeof options === 'object' && options.once))
              live.listeners.add(keyOf(name, type, listener, options));
            add(type, listener, options);
          };
          target.removeEventListener = (
            type: string,
            listener: EventListenerOrEventListenerObject | null,
            options?: boolean | EventListenerOptions,
          ) => {
            if (!listener) return;
            live.listeners.delete(keyOf(name, type, listener, options));
            remove(type, listener, options);
          };
        }
      });
      const counts = () =>
        page.evaluate(() => {
          const { __live: live, __webgl: webgl } = window as unknown as {
            __live: { resizeObservers: number; intersectionObservers: number; listeners: Set<string> };
            __webgl: { live: number };
          };
          return {
            webgl: webgl.live,
            resizeObservers: live.resizeObservers,
            intersectionObservers: live.intersectionObservers,
            listeners: live.listeners.size,
            canvases: document.querySelectorAll('canvas').length,
          };
        });
      // Only the language shown is fetched: an English page carries no Korean sentence, and the other way round.
      const textChunks: string[] = [];
      page.on('request', (request) => {
        const name = /\/(text\.(?:en|ko))-[\w-]+\.js$/.exec(request.url())?.[1];
        if (name) textChunks.push(name);
      });
      await test.step('loads clean and idles', async () => {
        await open(page, page0);
        await expect(page.locator(`.chapter-${id}`)).toBeVisible();
        expect(textChunks, 'text chunks fetched in English').toEqual(['text.en']);
        await expect
          .poll(() => countAnimationFrames(page, 1000), { timeout: 20_000, message: 'frames in 1 s once settled' })
          .toBe(0);
      });
      await test.step('axe finds no serious violation', async () => {
        expect(await seriousAxeViolations(page), 'axe in English').toEqual([]);
      });
      const views = await viewIds(page);
      expect(views.length).toBeGreaterThan(0);
      for (const [index, view] of views.entries()) {
        await test.step(`${view}: every region shown on the full page`, async () => {
          // The page as loaded shows the primary view; a link names each other one.
          if (index > 0) await page.evaluate((hash) => (location.hash = hash), `#/${id}?view=${view}&lang=en`);
          await expect(page.locator('.chapter')).toHaveAttribute(
            'data-state',
            new RegExp(views.length > 1 ? `"view":"${view}"` : '"playing"'),
          );
          const regions = page.locator('[data-region]');
          expect(await regions.count(), 'regions').toBeGreaterThan(0);
          for (const region of await regions.all())
            await expect(region, `${view}: ${await region.getAttribute('data-region')}`).toBeVisible();
          // The page is taken to a view other than the primary one (which regions are marked: the DOM test).
          if (index > 0)
            await expect(page.locator('.view-named').first(), `${view} scrolled into sight`).toBeInViewport();
        });
      }
      await test.step('in Korean, no English sentence is shown and axe finds no serious violation', async () => {
        // Mounted afresh in Korean (the shell's own text too) through the hash, at the top as a page loads.
        await page.evaluate((hash) => (location.hash = hash), `#/${id}?lang=ko`);
        await page.locator(`html[lang="ko"] .chapter-${id}[data-state]`).waitFor();
        await page.evaluate(() => window.scrollTo(0, 0));
        expect(textChunks, 'text chunks fetched, then in Korean').toEqual(['text.en', 'text.ko']);
        expect(await englishSentences(page)).toEqual([]);
        expect(await seriousAxeViolations(page)).toEqual([]);
      });
      await test.step(`${LEAK_CYCLES} cycles of entering and leaving leave no WebGL context, observer or listener behind`, async () => {
        await page.setViewportSize(EMBED_SIZES[0]!);
        await page.evaluate(() => (location.hash = '#/?lang=en'));
        await page.locator('.toc').waitFor();
        const before = await counts();
        // The chapter's code is loaded (the pages above): the cycles, driven inside the page by hash changes.
        await page.evaluate(
          async ([chapterId, cycles]) => {
            const until = (selector: string) =>
              new Promise<void>((resolve) => {
                if (document.querySelector(selector)) return resolve();
                const observer = new MutationObserver(() => {
                  if (!document.querySelector(selector)) return;
                  observer.disconnect();
                  resolve();
                });
                observer.observe(document.body, { childList: true, subtree: true, attributes: true });
              });
            for (let i = 0; i < cycles; i++) {
              location.hash = '#/?lang=en';
              await until('.toc');
              location.hash = `#/${chapterId}?lang=en&cycle=${i}`;
              await until(`.chapter-${chapterId}[data-state]`);
            }
            location.hash = '#/?lang=en';
            await until('.toc');
          },
          [id, LEAK_CYCLES] as const,
        );
        await frames(page);
        expect(await counts()).toEqual(before);
      });
      await test.step('embedded at 320×240, 640×400 and 1920×1080: no scrollbars, the primary view covers half the frame, the drawer makes room', async () => {
        // Into the embed from the contents through the hash, as an iframe's `#/…?embed=1` link is (no new page).
        await page.evaluate((hash) => (location.hash = hash), `#/${id}?embed=1&lang=en`);
        await page.locator(`html.embed .chapter-${id}[data-state]`).waitFor();
        await expect(page.locator('.app-header, .chapter-header, .chapter-prose')).toHaveCount(0);
        const openFull = page.getByRole('link', { name: 'Open the full chapter' });
        await expect(openFull).toHaveAttribute('target', '_blank');
        expect(await openFull.getAttribute('href')).not.toContain('embed');
        // The embed opens on the primary view, the switch set to it; the sizes below end at 1920×1080 with it.
        const views = await viewIds(page);
        if (views.length > 1) await expect(page.locator(`.view-switch input[value="${views[0]}"]`)).toBeChecked();
        for (const size of EMBED_SIZES) {
          await page.setViewportSize(size);
          await frames(page);
          expect(await pageOverflow(page), `${size.width}×${size.height}`).toEqual({ x: 0, y: 0 });
          expect(await visibleRegionShare(page), `${size.width}×${size.height}`).toBeGreaterThanOrEqual(0.5);
        }
        // Open, the drawer sits beside (or below) the view rather than over it.
        await page.locator('.embed-drawer > summary').click();
        await frames(page);
        const drawer = (await page.locator('.embed-drawer').boundingBox())!;
        const stage = (await page.locator('.chapter-stage').boundingBox())!;
        const overlap =
          Math.max(0, Math.min(drawer.x + drawer.width, stage.x + stage.width) - Math.max(drawer.x, stage.x)) *
          Math.max(0, Math.min(drawer.y + drawer.height, stage.y + stage.height) - Math.max(drawer.y, stage.y));
        expect(overlap, 'drawer over the view (px²)').toBe(0);
        expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
        // Each other view alone, chosen on the switch, covers half the frame too (the primary one: as loaded, above).
        // That a link's view= sets the switch and shows that view's regions alone: the DOM test. The drawer closed
        // first, as the embed opens.
        await page.locator('.embed-drawer > summary').click();
        await expect(page.locator('.embed-drawer')).not.toHaveAttribute('open');
        for (const view of views.slice(1)) {
          await page
            .locator('.view-switch label')
            .filter({ has: page.locator(`input[value="${view}"]`) })
            .click();
          await expect(page.locator('.chapter')).toHaveAttribute('data-view', view);
          await frames(page);
          expect(await visibleRegionShare(page), view).toBeGreaterThanOrEqual(0.5);
        }
      });
    });
  });
}
