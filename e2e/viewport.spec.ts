import { test, expect, open, matrixEntries } from './fixtures';
import { SLIDE_MATRIX } from '../tests/helpers/lecture';

const LECTURE = './#/euler?order=xyz&x=45&y=60&z=-45&lang=en';

test('without WebGL the view says so instead of staying blank, and the numbers still work', async ({ page }) => {
  await page.addInitScript(() => {
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the patched canvas as `this`
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl' || type === 'webgl2' || type === 'experimental-webgl') return null;
      return (original as (...args: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await open(page, LECTURE);
  await expect(page.locator('.viewport-message').first()).toHaveText(/needs WebGL/);
  expect(await matrixEntries(page, '[data-formula="main"]')).toEqual(SLIDE_MATRIX);
  await page.getByRole('slider', { name: 'Angle about x' }).focus();
  await page.keyboard.press('ArrowLeft');
  await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('44.00');
});

test('a lost WebGL context shows a message and the view recovers when it is restored', async ({ page }) => {
  await open(page, LECTURE);
  const message = page.locator('.viewport-message');
  await expect(message).toBeHidden();
  // The context is taken when the view is first seen.
  await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
  await page.evaluate(() => {
    const gl = document.querySelector('canvas')!.getContext('webgl2')!;
    (window as unknown as { loser: WEBGL_lose_context }).loser = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { loser: WEBGL_lose_context }).loser.loseContext();
  });
  await expect(message).toHaveText(/lost its graphics context/);
  await page.evaluate(() => (window as unknown as { loser: WEBGL_lose_context }).loser.restoreContext());
  await expect(message).toBeHidden();
  // Drawing goes on after the restore: a change renders without errors (the fixture checks the console).
  await page.getByRole('slider', { name: 'Angle about y' }).focus();
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('input.number-field[data-key="y"]')).toHaveValue('61.00');
  const drawn = await page.evaluate(async () => {
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    return !document.querySelector('canvas')!.getContext('webgl2')!.isContextLost();
  });
  expect(drawn).toBe(true);
});
