/**
 * The built site's Content-Security-Policy (vite.config.ts) is really there and strict. That it lets
 * every chapter do all it does is checked by the shared fixture (fixtures.ts) in every test: no
 * `securitypolicyviolation` event in any page, and the contract spec opens each chapter in English,
 * in Korean and embedded.
 */
import { test, expect } from './fixtures';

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
