/**
 * The built site's Content-Security-Policy (vite.config.ts) lets every chapter do all it does: no
 * `securitypolicyviolation` in English, Korean or embedded, and the policy is really there.
 */
import { CHAPTER_IDS } from '../src/app/registry';
import { test, expect, open } from './fixtures';

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __csp: string[] }).__csp = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
});

test('the built page carries a strict policy, and an inline script is refused', async ({ browser, baseURL }) => {
  // Its own page: the refusal is logged as a console error, which the shared fixture would count against it.
  const page = await browser.newPage();
  await page.goto(new URL('./#/?lang=en', baseURL).href);
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(policy).toContain("script-src 'self'");
  expect(policy).not.toMatch(/unsafe-inline|unsafe-eval|\*|data:|frame-ancestors|report-uri|sandbox/);
  const ran = await page.evaluate(() => {
    const script = document.createElement('script');
    script.textContent = 'window.__inline = 1';
    document.body.append(script);
    return (window as unknown as { __inline?: number }).__inline;
  });
  expect(ran).toBeUndefined();
  await page.close();
});

for (const id of CHAPTER_IDS) {
  test(`${id} breaks no rule of the policy, in English, in Korean and embedded`, async ({ page }) => {
    for (const url of [`./#/${id}?lang=en`, `./#/${id}?lang=ko`, `./?embed=1#/${id}?lang=en`]) {
      await open(page, url);
      await expect(page.locator(`.chapter-${id}[data-state]`)).toBeVisible();
      // Fonts arrive after the first layout: let the formulas and their fonts load before reading.
      await page.evaluate(() => document.fonts.ready);
      expect(await page.evaluate(() => (window as unknown as { __csp: string[] }).__csp), url).toEqual([]);
    }
  });
}
