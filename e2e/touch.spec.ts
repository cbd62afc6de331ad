/**
 * A phone, used as a new student would (390 × 844, touch): a vertical swipe
 * over a 3D view scrolls the page and leaves the camera be; a sideways swipe
 * orbits, two fingers orbit and pinch to zoom, and the view's reset button
 * brings the camera back. On a 2D figure only the handles take the finger.
 * The ± button stands in for the minus key a decimal keypad lacks, and no
 * chapter scrolls sideways. Playwright's touchscreen only taps: swipes are
 * sent through CDP (Input.dispatchTouchEvent).
 */
import type { CDPSession, Locator, Page } from '@playwright/test';
import { CHAPTER_IDS } from '../src/app/registry';
import { test, expect, open, chapterState } from './fixtures';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 1 });

type Point = { x: number; y: number };

/** Fingers down at `from`, moved in steps to `to`, lifted: one finger per pair of points. */
async function gesture(cdp: CDPSession, from: readonly Point[], to: readonly Point[], steps = 10): Promise<void> {
  const at = (i: number) =>
    from.map((start, id) => ({
      id,
      x: start.x + ((to[id]!.x - start.x) * i) / steps,
      y: start.y + ((to[id]!.y - start.y) * i) / steps,
    }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let i = 1; i <= steps; i++)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(i) });
  // The fingers rest before they lift, as a careful swipe does: the page is not flung on after the test's moves.
  await new Promise((resolve) => setTimeout(resolve, 120));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

const swipe = (cdp: CDPSession, from: Point, to: Point) => gesture(cdp, [from], [to]);

const scrollY = (page: Page) => page.evaluate(() => Math.round(window.scrollY));

/** Scrolls the page so that `locator`'s top is `top` px below the top of the screen; returns its box then. */
async function placeAt(page: Page, locator: Locator, top: number) {
  await locator.evaluate((element, offset) => {
    window.scrollTo(0, window.scrollY + element.getBoundingClientRect().top - offset);
  }, top);
  await expect.poll(async () => Math.abs((await locator.boundingBox())!.y - top)).toBeLessThanOrEqual(1);
  return (await locator.boundingBox())!;
}

/** The camera position a view publishes (data-camera). */
async function camera(view: Locator): Promise<number[]> {
  return ((await view.getAttribute('data-camera')) ?? '').split(',').map(Number);
}

test('a 3D view: a vertical swipe scrolls the page, sideways and two fingers orbit, a pinch zooms, reset brings the camera back', async ({
  page,
}) => {
  await open(page, './#/euler?lang=en');
  await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
  const main = page.locator('.viewport-view[data-view="main"]');
  const compare = page.locator('.viewport-view[data-view="compare"]');
  const reset = page.locator('.viewport-reset[data-for="main"]');
  const cdp = await page.context().newCDPSession(page);
  const start = await camera(main);
  expect(start).toHaveLength(3);
  await expect(reset).toBeDisabled();

  // Up the middle of the view: the page scrolls, the teapot stays as it was.
  let box = await placeAt(page, main, 120);
  const before = await scrollY(page);
  const x = box.x + box.width / 2;
  await swipe(cdp, { x, y: box.y + box.height - 30 }, { x, y: box.y + 40 });
  await expect.poll(() => scrollY(page)).toBeGreaterThan(before + 100);
  expect(await camera(main)).toEqual(start);
  await expect(reset).toBeDisabled();

  // Sideways: the camera orbits, the page stays where it is, and the linked view follows.
  box = await placeAt(page, main, 120);
  const still = await scrollY(page);
  const y = box.y + box.height / 2;
  await swipe(cdp, { x: x - 60, y }, { x: x + 60, y: y + 10 });
  await expect.poll(async () => (await camera(main))[0]).not.toBe(start[0]);
  expect(await scrollY(page)).toBe(still);
  await expect(reset).toBeEnabled();
  await expect.poll(() => camera(compare)).toEqual(await camera(main));
  const orbited = await camera(main);
  // The orbit keeps the distance: the camera went round the teapot.
  expect(Math.hypot(...orbited)).toBeCloseTo(Math.hypot(...start), 3);

  // Two fingers up: the camera turns over the top (its height changes), and the page does not scroll.
  await gesture(
    cdp,
    [
      { x: x - 60, y: y + 50 },
      { x: x + 60, y: y + 50 },
    ],
    [
      { x: x - 60, y: y - 50 },
      { x: x + 60, y: y - 50 },
    ],
  );
  await expect.poll(async () => (await camera(main))[1]).not.toBe(orbited[1]);
  expect(await scrollY(page)).toBe(still);

  // Fingers apart: the camera comes closer.
  const turned = await camera(main);
  await gesture(
    cdp,
    [
      { x: x - 30, y },
      { x: x + 30, y },
    ],
    [
      { x: x - 120, y },
      { x: x + 120, y },
    ],
  );
  await expect.poll(async () => Math.hypot(...(await camera(main)))).toBeLessThan(Math.hypot(...turned) * 0.8);
  expect(await scrollY(page)).toBe(still);

  // The reset button: big enough for a finger, and it brings the camera back to where the view started.
  const target = (await reset.boundingBox())!;
  expect(target.width).toBeGreaterThanOrEqual(44);
  expect(target.height).toBeGreaterThanOrEqual(44);
  await expect(reset).toHaveAccessibleName('Reset camera');
  await reset.tap();
  await expect.poll(() => camera(main)).toEqual(start);
  await expect(reset).toBeDisabled();
  await expect.poll(() => camera(compare)).toEqual(start);
});

test('a handle inside a 3D view keeps the finger: the tip of u dragged down turns the axis, and the page stays', async ({
  page,
}) => {
  await open(page, './#/rotation?axis=0,0,1&angle=90&lang=en');
  await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
  const view = page.locator('.viewport-view[data-view="scene"]');
  const cdp = await page.context().newCDPSession(page);
  const box = await placeAt(page, view, 100);
  // A touch tells where the tip is on screen (a mouse would by hovering).
  await view.tap({ position: { x: 10, y: 10 } });
  await expect(view).toHaveAttribute('data-tip', /,/);
  const [tx, ty] = (await view.getAttribute('data-tip'))!.split(',').map(Number) as [number, number];
  const still = await scrollY(page);
  await swipe(cdp, { x: box.x + tx, y: box.y + ty }, { x: box.x + tx, y: box.y + ty + 70 });
  await expect.poll(async () => (await chapterState<{ axis: { z: number } }>(page)).axis.z).toBeLessThan(0.95);
  expect(await scrollY(page)).toBe(still);
});

test('a 2D figure: a swipe away from the handles scrolls the page, a handle dragged up and down moves its key', async ({
  page,
}) => {
  await open(page, './#/keyframes-2d?lang=en');
  const plane = page.locator('svg.kf2d-plane');
  const handle = page.locator('.kf2d-centre[data-key="1"]');
  const cdp = await page.context().newCDPSession(page);
  const keys = async () => (await chapterState<{ keys: number[][] }>(page)).keys;
  const box = await placeAt(page, plane, 100);
  const start = await keys();

  // The plane's top left corner, well away from every key.
  const corner = { x: box.x + 20, y: box.y + 20 };
  const before = await scrollY(page);
  await swipe(cdp, { x: corner.x, y: corner.y + 150 }, corner);
  await expect.poll(() => scrollY(page)).toBeGreaterThan(before + 60);
  expect(await keys()).toEqual(start);

  // A handle keeps the finger in every direction, up and down included: the key moves and the page stays.
  await placeAt(page, plane, 100);
  const still = await scrollY(page);
  const from = await handle.evaluate((element) => element.getBoundingClientRect().toJSON() as DOMRect);
  const centre = { x: from.x + from.width / 2, y: from.y + from.height / 2 };
  await swipe(cdp, centre, { x: centre.x, y: centre.y + 60 });
  await expect.poll(async () => (await keys())[1]![1]).toBeLessThan(start[1]![1]!);
  expect((await keys())[1]![0]).toBe(start[1]![0]);
  expect(await scrollY(page)).toBe(still);

  // A finger need not cover the 12-px handle: 14 px beside it, it still takes the key.
  const other = page.locator('.kf2d-centre[data-key="2"]');
  const near = await other.evaluate((element) => element.getBoundingClientRect().toJSON() as DOMRect);
  expect(near.width).toBeLessThan(16);
  const beside = { x: near.x + near.width / 2 - 14, y: near.y + near.height / 2 };
  await swipe(cdp, beside, { x: beside.x + 50, y: beside.y });
  await expect.poll(async () => (await keys())[2]![0]).toBeGreaterThan(start[2]![0]!);
  expect(await scrollY(page)).toBe(still);

  // Every handle takes a finger 21 px from its middle, each way: a reach 44 px across, on a plane this small.
  await placeAt(page, plane, 100);
  for (const handle of await page.locator('.kf2d-centre, .kf2d-knob').all()) {
    const r = await handle.evaluate((element) => element.getBoundingClientRect().toJSON() as DOMRect);
    const [cx, cy] = [r.x + r.width / 2, r.y + r.height / 2];
    for (const [dx, dy] of [
      [21, 0],
      [-21, 0],
      [0, 21],
      [0, -21],
    ] as const) {
      const hit = await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.closest('[data-drag]') !== null, [
        cx + dx,
        cy + dy,
      ] as const);
      expect(
        hit,
        `${await handle.getAttribute('class')} ${dx},${dy}: ${await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.getAttribute('class') ?? '', [cx + dx, cy + dy] as const)}`,
      ).toBe(true);
    }
  }
});

test('the slerp circle, scrubbed anywhere: a swipe up from it scrolls the page and leaves t, a tap on the arc sets t, a sideways drag scrubs it', async ({
  page,
}) => {
  // p at 0°, q at 45° around the circle, t = ½.
  await open(page, './#/slerp?p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5&lang=en');
  const figure = page.locator('svg.slerp-circle');
  const cdp = await page.context().newCDPSession(page);
  const t = async () => (await chapterState<{ t: number }>(page)).t;
  const ring = page.locator('svg.slerp-circle circle.great-circle');
  await placeAt(page, figure, 300);
  const circle = async () => {
    const box = (await ring.boundingBox())!;
    return { cx: box.x + box.width / 2, cy: box.y + box.height / 2, r: box.width / 2 };
  };
  const at = ({ cx, cy, r }: { cx: number; cy: number; r: number }, degrees: number) => ({
    x: cx + r * Math.cos((degrees * Math.PI) / 180),
    y: cy - r * Math.sin((degrees * Math.PI) / 180),
  });

  // Up from a point of the arc (t would be 0.8 there): the page scrolls and t stays.
  const before = await scrollY(page);
  const start = at(await circle(), 36);
  await swipe(cdp, start, { x: start.x, y: start.y - 200 });
  await expect.poll(() => scrollY(page)).toBeGreaterThan(before + 100);
  expect(await t()).toBe(0.5);

  // A tap at 9° sets t = 0.2.
  await placeAt(page, figure, 300);
  const tap = at(await circle(), 9);
  await page.touchscreen.tap(tap.x, tap.y);
  await expect.poll(t).toBeCloseTo(0.2, 1);

  // Sideways along the top of the arc, from 9° towards 45°: t follows, the page stays.
  const still = await scrollY(page);
  const c = await circle();
  await swipe(cdp, at(c, 40), { x: at(c, 40).x - c.r * 0.6, y: at(c, 40).y });
  await expect.poll(t).toBe(1);
  expect(await scrollY(page)).toBe(still);
});

test('a number field that takes negative values has a ± for the keypad that lacks a minus', async ({ page }) => {
  await open(page, './#/euler?x=45&lang=en');
  const field = page.locator('input.number-field[data-key="x"]');
  await expect(field).toHaveAttribute('inputmode', 'decimal');
  const flip = page.locator('.slider-field[data-field="x"]').getByRole('button', { name: 'Change sign' });
  const target = (await flip.boundingBox())!;
  expect(target.width).toBeGreaterThanOrEqual(44);
  expect(target.height).toBeGreaterThanOrEqual(44);
  await flip.tap();
  await expect(field).toHaveValue('-45.00');
  await expect.poll(async () => (await chapterState<{ x: number }>(page)).x).toBe(-45);
  // While the field is being typed in, ± is one more key: the digits go on after it.
  await field.tap();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('3');
  await flip.tap();
  await expect(field).toBeFocused();
  await page.keyboard.type('0');
  await page.keyboard.press('Enter');
  await expect.poll(async () => (await chapterState<{ x: number }>(page)).x).toBe(-30);
  await expect(field).toHaveValue('-30.00');
});

test('a quaternion editor’s ± counts as typing: the four components apply together', async ({ page }) => {
  await open(page, './#/algebra?p=1,2,0,1&lang=en');
  const editor = page.locator('.general-quat[data-quat="p"]');
  const px = editor.locator('input[data-component="x"]');
  await expect(px).toHaveAttribute('inputmode', 'decimal');
  await editor
    .locator('.quat-field', { has: page.locator('input[data-component="x"]') })
    .getByRole('button', { name: 'Change sign' })
    .tap();
  await expect(px).toHaveValue('-1');
  // Not applied yet: the fields go together, on Apply.
  expect((await chapterState<{ p: Record<string, number> }>(page)).p).toEqual({ x: 1, y: 2, z: 0, w: 1 });
  await page.locator('[data-action="apply-p"]').tap();
  await expect
    .poll(async () => (await chapterState<{ p: Record<string, number> }>(page)).p)
    .toEqual({ x: -1, y: 2, z: 0, w: 1 });
});

test('no chapter scrolls sideways at 390 px', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page, './#/?lang=en');
  for (const id of CHAPTER_IDS) {
    await page.evaluate((hash) => (location.hash = hash), `#/${id}?lang=en`);
    await page.locator(`.chapter-${id}[data-state]`).waitFor();
    const widths = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      inner: window.innerWidth,
    }));
    expect(widths.scroll, id).toBeLessThanOrEqual(widths.inner);
  }
});
