import { test, expect, open, matrixEntries, chapterState, hashParams } from './fixtures';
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

test('a 3D view reached with the keyboard orbits with the arrows and zooms with + and −; a drag does not keep the focus', async ({
  page,
}) => {
  await open(page, LECTURE);
  const view = page.locator('.viewport-view[data-orbit-keys]').first();
  await expect(view).toHaveAccessibleDescription(/arrow keys turn the camera/);
  const camera = async () => (await view.getAttribute('data-camera'))!.split(',').map(Number);
  const distance = async () => Math.hypot(...(await camera()));
  const before = await camera();
  await page.keyboard.press('Tab');
  await view.focus();
  // The ring shows where the keys go.
  expect(await view.evaluate((e) => getComputedStyle(e).outlineStyle)).toBe('solid');
  await page.keyboard.press('ArrowRight');
  await expect.poll(camera).not.toEqual(before);
  expect(await distance()).toBeCloseTo(Math.hypot(...before), 2);
  await expect.poll(async () => (await hashParams(page)).get('cam')).not.toBeNull();
  // The arrows were the view's: the chapter did not step.
  expect((await chapterState<{ step: number }>(page)).step).toBe(3);
  const far = await distance();
  await page.keyboard.press('+');
  await expect.poll(distance).toBeCloseTo(far * 0.85, 2);
  await page.keyboard.press('Shift+Slash');
  await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).toContainText(
    'turn the camera round the scene',
  );
  await page.keyboard.press('Escape');

  // A drag with the mouse turns the view and leaves the focus on the page: ← then steps the chapter.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const box = (await view.boundingBox())!;
  const turned = await camera();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await expect.poll(camera).not.toEqual(turned);
  expect(await page.evaluate(() => document.activeElement === document.body)).toBe(true);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await chapterState<{ step: number }>(page)).step).toBe(2);
});
