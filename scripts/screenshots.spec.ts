/**
 * `npm run screenshots`: saves PNGs of the home page and every chapter —
 * desktop, a 390×844 phone, Korean, embed mode and presenter mode — into screenshots/,
 * refreshes the table-of-contents thumbnails in public/thumbs/, and the
 * README's picture in docs/screenshot.png.
 */
import { mkdirSync } from 'node:fs';
import { test, type Page } from '@playwright/test';
import { CHAPTER_METAS } from './lib/metas';

const SHOTS = 'screenshots';
mkdirSync(SHOTS, { recursive: true });
mkdirSync('public/thumbs', { recursive: true });

/** Each chapter at the view its meta.ts calls worth a first look (the lecture's own example where it has one). */
const CHAPTER_VIEWS: [string, string][] = CHAPTER_METAS.map(({ id, meta }) => [
  id,
  meta.showcase ? `#/${id}?${meta.showcase}` : `#/${id}`,
]);

async function settle(page: Page) {
  await page.waitForLoadState('networkidle');
  await page.waitForSelector('.chapter[data-state], .toc');
  // Every formula typeset (those out of sight wait for the page to be idle), and two animation frames so that the
  // on-demand render has drawn.
  await page.waitForFunction(() => document.querySelector('[data-tex-pending]') === null);
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

async function shoot(page: Page, url: string, file: string, size: { width: number; height: number }, fullPage = false) {
  await page.setViewportSize(size);
  await page.goto(url);
  await settle(page);
  await page.screenshot({ path: file, fullPage });
}

test('home page', async ({ page }) => {
  await shoot(page, './#/?lang=en', `${SHOTS}/home-desktop-en.png`, { width: 1280, height: 800 });
  await shoot(page, './#/?lang=ko', `${SHOTS}/home-phone-ko.png`, { width: 390, height: 844 }, true);
});

for (const [id, hash] of CHAPTER_VIEWS) {
  test(`chapter ${id}`, async ({ page }) => {
    const sep = hash.includes('?') ? '&' : '?';
    await shoot(page, `./${hash}${sep}lang=en`, `${SHOTS}/${id}-desktop-en.png`, { width: 1280, height: 800 }, true);
    await shoot(page, `./${hash}${sep}lang=ko`, `${SHOTS}/${id}-desktop-ko.png`, { width: 1280, height: 800 });
    await shoot(page, `./${hash}${sep}lang=en`, `${SHOTS}/${id}-phone-en.png`, { width: 390, height: 844 }, true);
    await shoot(page, `./${hash}${sep}lang=ko`, `${SHOTS}/${id}-phone-ko.png`, { width: 390, height: 844 });
    await shoot(page, `./${hash}${sep}embed=1`, `${SHOTS}/${id}-embed-640x400.png`, { width: 640, height: 400 });
    await shoot(page, `./${hash}${sep}embed=1&lang=ko`, `${SHOTS}/${id}-embed-320x240-ko.png`, {
      width: 320,
      height: 240,
    });
    await shoot(page, `./${hash}${sep}present=1&lang=en`, `${SHOTS}/${id}-present-1280x720-en.png`, {
      width: 1280,
      height: 720,
    });
    await shoot(page, `./${hash}${sep}present=1&lang=ko`, `${SHOTS}/${id}-present-1280x720-ko.png`, {
      width: 1280,
      height: 720,
    });
    await shoot(page, `./${hash}${sep}present=1&lang=ko`, `${SHOTS}/${id}-present-phone-ko.png`, {
      width: 390,
      height: 844,
    });
    // Thumbnail for the table of contents: the chapter's view alone, without the embed controls.
    await page.setViewportSize({ width: 640, height: 400 });
    await page.goto(`./${hash}${sep}embed=1&lang=en`);
    await settle(page);
    await page.addStyleTag({
      content: '.embed-drawer, .open-full, .chapter-tools, .viewport-reset, .notices { display: none !important; }',
    });
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    await page.screenshot({ path: `public/thumbs/${id}.png` });
    if (id === 'euler') {
      // A new document: the style that hid the embed controls for the thumbnail must not hide the page's tools.
      await page.goto('about:blank');
      await shoot(page, `./${hash}${sep}lang=en`, 'docs/screenshot.png', { width: 1280, height: 800 });
    }
  });
}
