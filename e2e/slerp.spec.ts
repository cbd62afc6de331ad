import { test, expect, open, chapterState, hashParams, countAnimationFrames, remount } from './fixtures';
import { f4 } from '../tests/helpers/lecture';
import type { Locator, Page } from '@playwright/test';
import meta from '../src/chapters/slerp/meta';

// What every chapter is checked for (loads clean, idle frames, embed sizes, Korean, hostile URLs, typing into
// every slider, axe, the full page with each view=, enter/leave cycles) is the contract spec's. The slerp chapter's
// numbers, texts, URL, Play (on a faked clock) and legends are tests/dom/slerp.test.ts; here is what needs a real
// browser: dragging on the circle, frames drawn while Play runs, the guides' legend lines in sight, the S³ view's
// framing and its labels on screen, the embed's layout, and the Korean page's title.

interface SlerpState {
  t: number;
  playing: boolean;
}

const ISSUE = './#/slerp?p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5';
/** p = 1, q = 240° about z: p·q = −½. */
const FAR = './#/slerp?q=0,0,0.866025,-0.5&t=0.5';

const state = (page: Page) => chapterState<SlerpState>(page);

/** Moves the t slider (a range input: set as a drag would). */
async function setT(page: Page, value: number) {
  await page.locator('input[type="range"][data-key="t"]').fill(String(value));
}

type Box = { x: number; y: number; width: number; height: number };
/** The middle of an element on screen. */
async function middle(locator: Locator): Promise<[number, number]> {
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}
const apart = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);
const inside = (box: Box, [x, y]: readonly number[]) =>
  x! >= box.x && x! <= box.x + box.width && y! >= box.y && y! <= box.y + box.height;
const overlap = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('scrubbing along the arc of the circle sets t · Play draws frames and Pause asks for no more · the S³ legend’s guide lines are in sight on a desktop · the S³ view frames the p–q arc: p, s and q stand apart; the whole picture backs off to every named point; a framing pressed again aims back after an orbit · a point near the pole is an arrow to infinity · embedded, the switch shows one view at a time: the circle alone takes the frame, the S³ alone too · −p and −q named apart · the warm-up’s u dragged · the Korean page’s title', async ({
  page,
}) => {
  test.setTimeout(90000);
  await test.step('scrubbing along the arc of the circle sets t', async () => {
    await open(page, `${ISSUE}&lang=en`);
    // Drag from p towards q: p is at angle 0, q at 45°; let go at about 36° (t ≈ 0.8).
    await page.locator('svg.slerp-circle').scrollIntoViewIfNeeded();
    const box = (await page.locator('svg.slerp-circle').boundingBox())!;
    const circle = (await page.locator('svg.slerp-circle circle.great-circle').boundingBox())!;
    const cx = circle.x + circle.width / 2,
      cy = circle.y + circle.height / 2,
      r = circle.width / 2;
    expect(box.width).toBeGreaterThan(100);
    await page.mouse.move(cx + r, cy);
    await page.mouse.down();
    const a = (36 * Math.PI) / 180;
    await page.mouse.move(cx + r * Math.cos(a), cy - r * Math.sin(a), { steps: 4 });
    await page.mouse.up();
    await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0.7);
    const now = await state(page);
    expect(now.t).toBeLessThan(0.9);
    await expect(page.locator('input.number-field[data-key="t"]')).toHaveValue(f4(now.t));
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe(String(now.t));
  });
  await test.step('Play draws frames in the browser, and Pause asks for no more', async () => {
    await remount(page, './#/slerp?t=0&lang=en');
    await page.getByRole('button', { name: 'Play' }).click();
    await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0.1);
    expect((await state(page)).playing).toBe(true);
    await page.getByRole('button', { name: 'Pause' }).click();
    await expect.poll(async () => (await state(page)).playing).toBe(false);
    const paused = (await state(page)).t;
    expect(await countAnimationFrames(page, 600)).toBe(0);
    expect((await state(page)).t).toBe(paused);
  });
  await test.step('on a desktop the guides’ lines of the S³ legend are in sight', async () => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await remount(page, `${FAR}&lang=en`);
    // What the coloured and grey circles are.
    await expect(page.locator('[data-legend="sphere"] li[data-key="axes"]')).toBeVisible();
    await expect(page.locator('[data-legend="sphere"] li[data-key="half"]')).toBeVisible();
  });
  await test.step('the S³ view frames the p–q arc: p, s and q stand apart; the whole picture backs off to every named point; a framing pressed again aims back after an orbit', async () => {
    await remount(page, `${ISSUE}&lang=en`);
    const sphere = page.locator('.viewport-view[data-view="sphere"]');
    const view = (await sphere.boundingBox())!;
    const legendTop = (await sphere.locator('[data-legend="sphere"]').boundingBox())!.y;
    const at = (name: string) => middle(sphere.locator(`.slerp-label-${name}`));
    type Point = [number, number];
    const labels = async (): Promise<[Point, Point, Point]> => [await at('p'), await at('q'), await at('s')];
    // The issue: 90° about y drew p, s and q in a clump about 30 px wide. Framed on the arc they stand apart, above the legend.
    await expect
      .poll(async () => {
        const [p, q] = await labels();
        return apart(p, q);
      })
      .toBeGreaterThan(0.3 * view.width);
    const framed = await labels();
    for (const at of framed) {
      expect(inside(view, at)).toBe(true);
      expect(at[1]).toBeLessThan(legendTop);
    }
    expect(apart(framed[0], framed[2])).toBeGreaterThan(0.12 * view.width);
    expect(apart(framed[1], framed[2])).toBeGreaterThan(0.12 * view.width);

    // The whole picture: ±1, ±i, ±j, ±k named where they land (i is the pole, at infinity), every name inside the view.
    const whole = page.getByRole('button', { name: 'Show the whole picture' });
    await whole.click();
    await expect.poll(async () => (await hashParams(page)).get('frame')).toBe('all');
    await expect(whole).toHaveAttribute('aria-pressed', 'true');
    await expect(page.getByRole('button', { name: 'Frame the p–q arc' })).toHaveAttribute('aria-pressed', 'false');
    // The names are placed when the view draws its next frame, after the buttons have redrawn.
    await expect
      .poll(async () => (await sphere.locator('.slerp-basis').allTextContents()).sort())
      .toEqual(['1', 'j', 'k', '−1', '−i', '−j', '−k']);
    await expect(sphere.locator('[data-legend="sphere"] li[data-key="pole"]')).toHaveText('i → ∞, −i at the centre');
    await expect
      .poll(async () => {
        const [p, q] = await labels();
        return apart(p, q);
      })
      .toBeLessThan(0.75 * apart(framed[0], framed[1]));
    // (Pressing the button below the views scrolled the page: the view is measured again.)
    const shown = (await sphere.boundingBox())!;
    for (const name of await sphere.locator('.slerp-basis, .slerp-label').all())
      expect(inside(shown, await middle(name)), (await name.textContent()) ?? '').toBe(true);
    const backed = await labels();

    // An orbit moves the picture; pressing the framing in use aims the camera back.
    await page.mouse.move(shown.x + shown.width * 0.55, shown.y + shown.height * 0.3);
    await page.mouse.down();
    await page.mouse.move(shown.x + shown.width * 0.45, shown.y + shown.height * 0.33, { steps: 4 });
    await page.mouse.up();
    await expect.poll(async () => apart((await labels())[0], backed[0])).toBeGreaterThan(5);
    await whole.click();
    await expect.poll(async () => apart((await labels())[0], backed[0])).toBeLessThan(1);
    await page.getByRole('button', { name: 'Frame the p–q arc' }).click();
    await expect.poll(async () => (await hashParams(page)).has('frame')).toBe(false);
    // Back where it was framed, within the view (the page itself has scrolled since).
    const inView = async (point: Point): Promise<Point> => {
      const box = (await sphere.boundingBox())!;
      return [point[0] - box.x, point[1] - box.y];
    };
    const framedInView: Point = [framed[1][0] - view.x, framed[1][1] - view.y];
    await expect.poll(async () => apart(await inView((await labels())[1]), framedInView)).toBeLessThan(1);
  });
  await test.step('a point near the pole is an arrow off to infinity with its name', async () => {
    // In the whole picture: the arc framed alone is far from it.
    await remount(page, './#/slerp?q=0,0,0.087156,-0.996195&pole=-1&frame=all&lang=en');
    await expect(page.locator('.viewport-view[data-view="sphere"] .slerp-label', { hasText: 'q → ∞' })).toHaveCount(1);
  });
  await test.step('embedded, the switch shows one view at a time: the circle alone takes the frame, the S³ alone too', async () => {
    await page.setViewportSize({ width: 640, height: 400 });
    await remount(page, `${ISSUE}&embed=1&lang=en`);
    const circle = page.locator('.slerp-circle-view');
    const viewport = page.locator('.viewport');
    const sphere = page.locator('.viewport-view[data-view="sphere"]');
    const teapot = page.locator('.viewport-view[data-view="teapot"]');
    for (const view of [circle, sphere, teapot]) {
      await expect(view).toBeVisible();
      expect((await view.boundingBox())!.height).toBeGreaterThan(100);
    }
    await expect(page.locator('.view-switch label')).toHaveText(['All', 'Circle', 'S³', 'Teapot', 'Warm-up']);
    await page.locator('.view-switch label', { hasText: 'S³' }).click();
    await expect.poll(async () => (await hashParams(page)).get('view')).toBe('sphere');
    await expect(circle).toBeHidden();
    await expect(teapot).toBeHidden();
    await expect.poll(async () => (await sphere.boundingBox())!.width).toBeGreaterThan(600);
    // The controls are in the drawer, and still drive the view.
    await page.locator('.embed-drawer > summary').click();
    await setT(page, 1);
    await expect(teapot).toHaveAttribute('data-teapot-quat', '0.0000,0.7071,0.0000,0.7071');
    // The circle alone: the 3D viewport takes no room, the figure has the whole frame.
    await page.locator('.embed-drawer > summary').click();
    await page.locator('.view-switch label', { hasText: 'Circle' }).click();
    await expect.poll(async () => (await hashParams(page)).get('view')).toBe('circle');
    await expect(viewport).toBeHidden();
    await expect.poll(async () => (await circle.boundingBox())!.width).toBeGreaterThan(600);
    expect((await circle.boundingBox())!.height).toBeGreaterThan(350);
    // Back to all three.
    await page.locator('.view-switch label', { hasText: 'All' }).click();
    await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
    await expect(sphere).toBeVisible();
    await expect(circle).toBeVisible();
  });
  await test.step('−p and −q keep their names apart when the two points are close, on the circle and in S³', async () => {
    await page.setViewportSize({ width: 800, height: 600 });
    // 10° about z: −p and −q are 5° apart on S³.
    await remount(page, './#/slerp?q=0,0,0.087156,0.996195&frame=all&lang=en');
    const circleName = (name: string) =>
      page.locator('.slerp-circle text.pt-label', { hasText: new RegExp(`^${name}$`) });
    expect(overlap((await circleName('−p').boundingBox())!, (await circleName('−q').boundingBox())!)).toBe(false);
    const sphere = page.locator('.viewport-view[data-view="sphere"]');
    const names = ['.slerp-label-neg-p', '.slerp-label-neg-q', '.slerp-label-p', '.slerp-label-q'].map((name) =>
      sphere.locator(name),
    );
    await expect
      .poll(async () => overlap((await names[0]!.boundingBox())!, (await names[1]!.boundingBox())!))
      .toBe(false);
    expect(overlap((await names[2]!.boundingBox())!, (await names[3]!.boundingBox())!)).toBe(false);
  });
  await test.step('the warm-up’s u dragged from the top of the circle to its right-hand point: α = 90°', async () => {
    await remount(page, './#/slerp?view=warmup&lang=en');
    const warm = page.locator('.slerp-warm');
    const field = warm.locator('input.number-field[data-key="warmangle"]');
    await warm.locator('svg.slerp-warm-figure').scrollIntoViewIfNeeded();
    const circle = (await warm.locator('circle.warm-sphere').boundingBox())!;
    await page.mouse.move(circle.x + circle.width / 2, circle.y);
    await page.mouse.down();
    await page.mouse.move(circle.x + circle.width, circle.y + circle.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect
      .poll(async () => Math.abs(((await state(page)) as unknown as { warmangle: number }).warmangle - 90))
      .toBeLessThan(2);
    await expect(field).toHaveValue(/^(8[89]|9[01])\.\d\d$/);
  });
  await test.step('in Korean, the page is titled in Korean', async () => {
    await remount(page, `${FAR}&lang=ko`);
    await expect(page.locator('h1')).toHaveText(meta.title.ko);
  });
});
