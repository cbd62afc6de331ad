/**
 * The full page owns the renderer (src/scene/rendererHost.ts): a language switch and presenter mode re-mount the
 * chapter on the same WebGL context, and the language switch compiles no shader again.
 */
import { test, expect, open, countWebGL, webglCounts } from './fixtures';

test('a language switch and presenter mode keep the WebGL context; the switch compiles no shader', async ({ page }) => {
  await page.addInitScript(countWebGL);
  const gl = () => webglCounts(page);
  /** The viewport holds the context again and has drawn (two frames after it is live). */
  const drawn = async () => {
    await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  };
  await open(page, './#/slerp?lang=en');
  await drawn();
  const first = await gl();
  expect(first.made).toBe(1);
  expect(first.compiles).toBeGreaterThan(0);

  await page.selectOption('#lang-switch', 'ko');
  await expect(page.locator('h1')).toHaveText('4차원 단위 구 위의 slerp');
  await drawn();
  expect(await gl()).toEqual(first);

  // Presenter mode draws its thicker lines with a material of its own: its program is the only one compiled.
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/present/);
  await drawn();
  expect((await gl()).made).toBe(1);
  expect(await page.locator('.viewport canvas').count()).toBe(1);
});
