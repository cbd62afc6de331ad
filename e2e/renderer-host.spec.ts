/**
 * The page owns the renderer (src/scene/rendererHost.ts), and the language switch (src/app/liveText.ts) and
 * presenter mode (src/app/chapterScenes.ts) change the page in place: the same chapter, the same canvas and WebGL
 * context, no shader compiled, and what plays goes on.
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
  await open(page, './#/slerp?t=0&lang=en');
  await drawn();
  // Both palettes' line programs are compiled once the page is idle after its first frame (renderer.ts).
  await expect(page.locator('.viewport')).toHaveAttribute('data-lines', 'kept');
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

  // Presenter mode makes the 3D scenes again in place, in its palette: the same chapter and canvas, and no shader
  // compiled (the palettes' materials differ only in uniforms, but for the lines, whose programs are kept). Play
  // goes on.
  for (const [present, palette] of [
    [true, 'present'],
    [false, 'light'],
  ] as const) {
    // A run of t from 0 takes 4 s: stopped, t back at the link's 0 (R), and played again from there.
    const state = page.locator('.chapter-slerp');
    if (/"playing":true/.test((await state.getAttribute('data-state')) ?? '')) await page.keyboard.press('Space');
    await page.keyboard.press('r');
    await expect(state).toHaveAttribute('data-state', /"t":0,.*"playing":false/);
    await page.keyboard.press('Space');
    await expect(state).toHaveAttribute('data-state', /"playing":true/);
    await page.keyboard.press('p');
    await expect(page.locator('html')).toHaveClass(present ? /present/ : /^(?!.*present)/);
    expect(await state.getAttribute('data-state')).toMatch(/"playing":true/);
    await expect(page.locator('.viewport')).toHaveAttribute('data-palette', palette);
    await drawn();
    expect(await marked()).toEqual({ chapter: true, canvas: true });
    expect(await gl()).toEqual(first);
  }
});

test('embedded, presenter mode keeps the chapter’s one context too, and compiles no shader', async ({ page }) => {
  await page.addInitScript(countWebGL);
  await open(page, './#/gimbal?embed=1&lang=en');
  const viewport = page.locator('.viewport');
  await expect(viewport).toHaveAttribute('data-gl', 'live');
  await expect(viewport).toHaveAttribute('data-lines', 'kept');
  const first = await webglCounts(page);
  expect(first.made).toBe(1);
  await page.evaluate(() => Object.assign(window, { canvas: document.querySelector('.viewport canvas') }));
  await page.keyboard.press('p');
  await expect(viewport).toHaveAttribute('data-palette', 'present');
  await expect(viewport).toHaveAttribute('data-gl', 'live');
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  expect(
    await page.evaluate(() => document.querySelector('.viewport canvas') === (window as { canvas?: Element }).canvas),
  ).toBe(true);
  expect(await webglCounts(page)).toEqual(first);
});
