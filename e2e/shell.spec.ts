import { test, expect, open, seriousAxeViolations } from './fixtures';

// What needs a real browser: the scripts the page loads, the thumbnails, markup that would run, the browser's locale,
// back and forward, axe, and the presenter theme's colours. What the shell does with a chapter (notices, the URL
// rewritten, the language switch, a hash edited by hand, play=1 under reduced motion, a link right after a change)
// is tests/dom/shell.test.ts.

test('the table of contents lists the chapters and opens one, with no three.js loaded', async ({ page }) => {
  const scripts: string[] = [];
  page.on('request', (r) => {
    if (r.resourceType() === 'script') scripts.push(r.url());
  });
  await open(page, './#/?lang=en');
  const cards = page.locator('.toc-card');
  await expect(cards.first()).toBeVisible();
  await expect(page.locator('.toc-card h3', { hasText: 'Euler transforms' })).toBeVisible();
  // The thumbnails load lazily: each is scrolled into sight, as a reader scrolling the contents brings it.
  for (const img of await page.locator('.toc-card img').all()) {
    await img.scrollIntoViewIfNeeded();
    await expect(img).toHaveJSProperty('complete', true);
    expect(await img.evaluate((i: HTMLImageElement) => i.naturalWidth)).toBeGreaterThan(0);
  }
  // The home page carries only the shell: one small entry script, and the service worker's registration
  // (workbox-window, loaded once the page is idle). No three.js, no KaTeX.
  expect(scripts.filter((s) => !/\/assets\/(index|workbox-window\.prod\.es5)-[\w-]+\.js$/.test(s))).toEqual([]);
  await page.locator('.toc-card', { hasText: 'Euler transforms' }).click();
  await expect(page.locator('.chapter-euler')).toBeVisible();
  expect(page.url()).toContain('#/euler');
});

test('hostile text in the route is shown as text, never as markup', async ({ page }) => {
  await page.goto(`./#/${encodeURIComponent('<img src=x onerror="window.__pwned=1">')}?lang=en`);
  await expect(page.locator('.toc')).toBeVisible();
  expect(await page.locator('.notices img').count()).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
});

test('the browser language is used when lang= is absent', async ({ browser }) => {
  const context = await browser.newContext({ locale: 'ko-KR' });
  const page = await context.newPage();
  await open(page, './#/');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  await expect(page.locator('.toc h2')).toHaveText('단원');
  await context.close();
});

test('back and forward move between the contents and a chapter', async ({ page }) => {
  await open(page, './#/?lang=en');
  await page.locator('.toc-card').first().click();
  await expect(page.locator('.chapter-euler')).toBeVisible();
  await page.goBack();
  await expect(page.locator('.toc')).toBeVisible();
  await page.goForward();
  await expect(page.locator('.chapter-euler')).toBeVisible();
});

// The contract spec scans every chapter's full page in both languages; here the contents and an embed.
test('accessibility: no serious violations on the contents and an embedded chapter in Korean', async ({ page }) => {
  for (const url of ['./#/?lang=en', './?embed=1#/euler?lang=ko']) {
    await open(page, url);
    expect(await seriousAxeViolations(page), url).toEqual([]);
  }
});

test('present=1 switches to the dark presenter theme and links keep it', async ({ page }) => {
  await open(page, './#/euler?present=1&lang=en');
  await expect(page.locator('html')).toHaveClass(/present/);
  const background = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  expect(background).toBe('rgb(11, 13, 18)');
  expect(await page.locator('.brand').getAttribute('href')).toContain('present=1');
});

test('the first Tab stop skips the header: Enter on it moves the focus to the chapter, and the next Tab is inside it', async ({
  page,
}) => {
  await open(page, './#/rotation?lang=en');
  await page.locator('.chapter-rotation[data-state]').waitFor();
  await page.keyboard.press('Tab');
  const skip = page.getByRole('link', { name: 'Skip to the chapter' });
  await expect(skip).toBeFocused();
  await expect(skip).toBeInViewport();
  await page.keyboard.press('Enter');
  await expect(page.locator('main#main')).toBeFocused();
  expect(page.url()).toContain('#/rotation');
  await page.keyboard.press('Tab');
  expect(await page.evaluate(() => document.activeElement?.closest('.app-header') === null)).toBe(true);
  expect(await page.evaluate(() => document.activeElement?.closest('main') !== null)).toBe(true);
});
