/**
 * The full page owns the renderer (src/scene/rendererHost.ts): a language switch and presenter mode re-mount the
 * chapter on the same WebGL context, and the language switch compiles no shader again.
 */
import { test, expect, open } from './fixtures';

test('a language switch and presenter mode keep the WebGL context; the switch compiles no shader', async ({ page }) => {
  await page.addInitScript(() => {
    const counts = { compiles: 0, contexts: 0 };
    (window as unknown as { __gl: typeof counts }).__gl = counts;
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the context as `this`
    const compile = WebGL2RenderingContext.prototype.compileShader;
    WebGL2RenderingContext.prototype.compileShader = function (this: WebGL2RenderingContext, shader: WebGLShader) {
      counts.compiles += 1;
      compile.call(this, shader);
    };
    // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the canvas as `this`
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (
      this: HTMLCanvasElement & { __counted?: boolean },
      type: string,
      ...rest: unknown[]
    ) {
      const context = (getContext as (...args: unknown[]) => unknown).call(this, type, ...rest);
      if (context && /webgl/.test(type) && !this.__counted) {
        this.__counted = true;
        counts.contexts += 1;
      }
      return context;
    } as typeof getContext;
  });
  const gl = () => page.evaluate(() => (window as unknown as { __gl: { compiles: number; contexts: number } }).__gl);
  /** The viewport holds the context again and has drawn (two frames after it is live). */
  const drawn = async () => {
    await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  };
  await open(page, './#/slerp?lang=en');
  await drawn();
  const first = await gl();
  expect(first.contexts).toBe(1);
  expect(first.compiles).toBeGreaterThan(0);

  await page.selectOption('#lang-switch', 'ko');
  await expect(page.locator('h1')).toHaveText('4차원 단위 구 위의 slerp');
  await drawn();
  expect(await gl()).toEqual(first);

  // Presenter mode draws its thicker lines with a material of its own: its program is the only one compiled.
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/present/);
  await drawn();
  expect((await gl()).contexts).toBe(1);
  expect(await page.locator('.viewport canvas').count()).toBe(1);
});
