import { test, expect, open, countAnimationFrames, seriousAxeViolations } from './fixtures';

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

test('an unknown chapter shows the contents and a notice', async ({ page }) => {
  await open(page, './#/no-such-chapter?lang=en');
  await expect(page.locator('.toc')).toBeVisible();
  await expect(page.getByRole('status').first()).toContainText('no-such-chapter');
});

test('hostile text in the route is shown as text, never as markup', async ({ page }) => {
  await page.goto(`./#/${encodeURIComponent('<img src=x onerror="window.__pwned=1">')}?lang=en`);
  await expect(page.locator('.toc')).toBeVisible();
  expect(await page.locator('.notices img').count()).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
});

test('Korean: lang=ko, <html lang>, and the switch back to English', async ({ page }) => {
  await open(page, './#/euler?lang=ko');
  await expect(page.locator('html')).toHaveAttribute('lang', 'ko');
  await expect(page.locator('.chapter-header h1')).toHaveText('오일러 변환');
  await expect(page.locator('.chapter-panel .panel-section h2').first()).toHaveText('오일러 각');
  await page.locator('#lang-switch').selectOption('en');
  await expect(page.locator('.chapter-header h1')).toHaveText('Euler transforms');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  expect(page.url()).toContain('lang=en');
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

test('an invalid common parameter gets a notice and is rewritten', async ({ page }) => {
  await open(page, './#/euler?embed=2&lang=fr');
  await expect(page.getByRole('status').first()).toContainText('embed');
  await expect(page.locator('.app-header')).toBeVisible();
  const hash = await page.evaluate(() => location.hash);
  expect(hash).not.toContain('embed=2');
  expect(hash).not.toContain('lang=fr');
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

test('editing the hash by hand remounts the chapter with the new state', async ({ page }) => {
  await open(page, './#/euler?x=10&lang=en');
  await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('10.00');
  await page.evaluate(() => (location.hash = '#/euler?x=-20&order=YXZ&lang=en'));
  await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('-20.00');
  await expect(page.locator('[data-control="euler-order"] input[value="YXZ"]')).toBeChecked();
});

test('with reduced motion, play=1 does not animate', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await open(page, './#/euler?play=1&lang=en');
  await expect(page.locator('.step-status')).toHaveText(/^Step 3 of 3/);
  await page.waitForTimeout(500);
  expect(await countAnimationFrames(page, 1500)).toBe(0);
});

test('a link followed right after a change goes where it leads: the chapter’s pending URL write does not pull the page back', async ({
  page,
}) => {
  await open(page, './#/euler?lang=en');
  // Two changes and the link within the 200 ms throttle (in one go, so that the machine's speed cannot spread them
  // out): the second change's write is still waiting when the address moves on.
  await page.getByRole('slider', { name: 'Angle about x' }).evaluate((slider: HTMLInputElement) => {
    for (const step of [1, 2]) {
      slider.value = String(30 + step);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    }
    location.hash = '#/keyframes-2d?lang=en';
  });
  await expect(page.locator('.chapter-keyframes-2d')).toBeVisible();
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#\/keyframes-2d/);
});
