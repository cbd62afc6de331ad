/**
 * The full page owns the renderer (src/scene/rendererHost.ts): presenter mode re-mounts the chapter on the same
 * WebGL context; the language switch changes the page in place (src/app/liveText.ts): the same chapter, the same
 * canvas, no shader compiled, and what plays goes on.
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

  const marked = () =>
    page.evaluate(() => {
      const marks = window as unknown as { chapter?: Element; canvas?: Element };
      return {
        chapter: document.querySelector('.chapter') === marks.chapter,
        canvas: document.querySelector('.viewport canvas') === marks.canvas,
      };
    });
  await page.evaluate(() => {
    Object.assign(window, {
      chapter: document.querySelector('.chapter'),
      canvas: document.querySelector('.viewport canvas'),
    });
  });
  await page.keyboard.press('Space');
  await expect(page.locator('.chapter-slerp')).toHaveAttribute('data-state', /"playing":true/);
  await page.selectOption('#lang-switch', 'ko');
  await expect(page.locator('h1')).toHaveText('4차원 단위 구 위의 slerp');
  // The 3D view's own words too (its legend, written by the view's draw).
  await expect(page.locator('.slerp-legend-title')).toHaveText(/[가-힣]/);
  expect(await marked()).toEqual({ chapter: true, canvas: true });
  await expect(page.locator('.chapter-slerp')).toHaveAttribute('data-state', /"playing":true/);
  await drawn();
  expect(await gl()).toEqual(first);

  // Presenter mode draws its thicker lines with a material of its own: its program is the only one compiled.
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/present/);
  await drawn();
  expect((await gl()).made).toBe(1);
  expect(await page.locator('.viewport canvas').count()).toBe(1);
});
