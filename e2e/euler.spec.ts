import { test, expect, open, chapterState, hashParams, matrixEntries, remount } from './fixtures';
import { SLIDE_MATRIX } from '../tests/helpers/lecture';

const LECTURE = './#/euler?order=xyz&x=45&y=60&z=-45&lang=en';
// √2/4, (2+√3)/4, (−2+√3)/4, −√2/4, (2−√3)/4, (−2−√3)/4, −√3/2, √2/4, √2/4 — the slide's matrix, to 4 decimals.
const SLIDE = SLIDE_MATRIX;
const MAIN = '[data-formula="main"]';

// What needs a browser: a key pressed on the focused slider, the axes' letters and numbers the 3D views draw, and the
// views' cameras orbited by the mouse. The rest (the matrix and its factors, typed angles, the orders, the steps, a
// reload, the lecture example, malformed parameters, play=1) is tests/dom/euler.test.ts and tests/dom/shell.test.ts.
// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('moving a slider with the keyboard changes the matrix and the URL · the teapot’s own axes show for every order, lowercase too, and carry their matrix columns at the tips when asked · linked cameras: orbiting one teapot’s view turns the other alike; unlinked, the other stays where it was', async ({
  page,
}) => {
  test.setTimeout(150000);
  await test.step('moving a slider with the keyboard changes the matrix and the URL', async () => {
    await open(page, LECTURE);
    const slider = page.getByRole('slider', { name: 'Angle about x' });
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('46.00');
    await expect.poll(async () => (await chapterState<{ x: number }>(page)).x).toBe(46);
    expect(await matrixEntries(page, MAIN)).not.toEqual(SLIDE);
    await expect.poll(async () => (await hashParams(page)).get('x')).toBe('46');
  });
  await test.step('the teapot’s own axes show for every order, lowercase too, and carry their matrix columns at the tips when asked', async () => {
    await remount(page, LECTURE);
    const axes = (view: string) => page.locator(`[data-view="${view}"] .body-axis-label`);
    // xyz is a lowercase order (about the fixed axes): the teapot's own X, Y, Z are drawn all the same.
    await expect(axes('main')).toHaveText(['X', 'Y', 'Z']);
    await expect(axes('compare')).toHaveText(['X', 'Y', 'Z']);
    await expect(page.locator('.axis-column').first()).toBeHidden();
    await page.getByLabel('Show each column of the matrix at the tip of its axis').check();
    await expect.poll(async () => (await hashParams(page)).get('columns')).toBe('1');
    // Column j of M at axis j's tip: X is (√2/4, −√2/4, −√3/2), the slide's first column.
    const column = (view: string, axis: string) =>
      page.locator(`[data-view="${view}"] .body-axis-label.axis-${axis} .axis-column span`);
    await expect(column('main', 'x')).toHaveText([SLIDE[0]!, SLIDE[3]!, SLIDE[6]!]);
    await expect(column('main', 'y')).toHaveText([SLIDE[1]!, SLIDE[4]!, SLIDE[7]!]);
    await expect(column('main', 'z')).toHaveText([SLIDE[2]!, SLIDE[5]!, SLIDE[8]!]);
    const compare = await matrixEntries(page, '[data-formula="compare"]');
    await expect(column('compare', 'x')).toHaveText([compare[0]!, compare[3]!, compare[6]!]);
    // The numbers follow the pose while stepping: before any rotation the axes are the world's.
    await page.getByRole('button', { name: 'Start over' }).click();
    await expect(column('main', 'x')).toHaveText(['1.0000', '0.0000', '0.0000']);
    await expect(column('main', 'z')).toHaveText(['0.0000', '0.0000', '1.0000']);
  });
  await test.step('linked cameras: orbiting one teapot’s view turns the other alike; unlinked, the other stays where it was', async () => {
    await remount(page, './#/euler?lang=en');
    const region = (view: string) => page.locator(`.viewport-view[data-view="${view}"]`);
    // Where the world's x letter is in a view: it moves on screen as that view's camera orbits (y's would not, for a turn about y).
    const place = async (view: string) => {
      // Scrolled away (to reach the checkbox below), a view draws nothing until it is back.
      await region(view).scrollIntoViewIfNeeded();
      const label = await page.locator(`[data-view="${view}"] .axis-label.axis-x:not(.body-axis-label)`).boundingBox();
      const box = await region(view).boundingBox();
      return { x: label!.x - box!.x, y: label!.y - box!.y };
    };
    const apart = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);
    // The same place, up to the pixel the two views' widths may differ by.
    const SAME = 2;
    const orbit = async (view: string, dx: number, dy: number) => {
      await region(view).scrollIntoViewIfNeeded();
      const box = (await region(view).boundingBox())!;
      const x = box.x + box.width / 2,
        y = box.y + box.height / 2;
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + dx, y + dy, { steps: 8 });
      await page.mouse.up();
    };
    // Linked by default: the two views have one camera, so the letters sit alike in both.
    await expect.poll(async () => apart(await place('main'), await place('compare'))).toBeLessThan(SAME);
    const start = await place('compare');
    await orbit('main', 120, 30);
    await expect.poll(async () => apart(await place('compare'), start)).toBeGreaterThan(20);
    await expect.poll(async () => apart(await place('main'), await place('compare'))).toBeLessThan(SAME);
    // Either view leads.
    const turned = await place('main');
    await orbit('compare', -90, 0);
    await expect.poll(async () => apart(await place('main'), turned)).toBeGreaterThan(20);
    await expect.poll(async () => apart(await place('main'), await place('compare'))).toBeLessThan(SAME);

    // Unlinked, orbiting the first leaves the second as it is.
    await page.getByLabel('Link the two cameras (orbit one, the other follows)').uncheck();
    await expect.poll(async () => (await hashParams(page)).get('link')).toBe('0');
    const [main, compare] = [await place('main'), await place('compare')];
    await orbit('main', -150, 40);
    await expect.poll(async () => apart(await place('main'), main)).toBeGreaterThan(20);
    expect(apart(await place('compare'), compare)).toBeLessThan(SAME);
    // Linked again, the second takes the first one's camera.
    await page.getByLabel('Link the two cameras (orbit one, the other follows)').check();
    await expect.poll(async () => apart(await place('main'), await place('compare'))).toBeLessThan(SAME);
    await expect.poll(async () => (await hashParams(page)).has('link')).toBe(false);
  });
});

// One page for these (a fresh page costs seconds here).
test('embedded with view=, one teapot shows and the switch shows both · in a 320×240 frame the view switch and tools have a strip of their own above the teapots', async ({
  page,
}) => {
  await test.step('embedded with view=, one teapot shows and the switch shows both', async () => {
    await page.setViewportSize({ width: 640, height: 400 });
    await open(page, './#/euler?embed=1&view=compare&lang=en');
    await expect(page.locator('.viewport-view[data-view="main"]')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="compare"]')).toBeVisible();
    await page.locator('.view-switch label', { hasText: 'Both' }).click();
    await expect(page.locator('.viewport-view[data-view="main"]')).toBeVisible();
  });
  await test.step('in a 320×240 frame the view switch and tools have a strip of their own above the teapots', async () => {
    await page.setViewportSize({ width: 320, height: 240 });
    await open(page, './?embed=1#/euler?lang=en');
    const tools = (await page.locator('.chapter-tools').boundingBox())!;
    const views = (await page.locator('.viewport').boundingBox())!;
    expect(tools.y + tools.height).toBeLessThanOrEqual(views.y);
    expect(views.height).toBeGreaterThan(240 * 0.7);
  });
});
