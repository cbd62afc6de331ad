import {
  test,
  expect,
  open,
  chapterState,
  hashParams,
  matrixEntries,
  countAnimationFrames,
  typeInto,
  remount,
} from './fixtures';
import { SLIDE_MATRIX } from '../tests/helpers/lecture';

const LECTURE = './#/euler?order=xyz&x=45&y=60&z=-45&lang=en';
// √2/4, (2+√3)/4, (−2+√3)/4, −√2/4, (2−√3)/4, (−2−√3)/4, −√3/2, √2/4, √2/4 — the slide's matrix, to 4 decimals.
const SLIDE = SLIDE_MATRIX;
const MAIN = '[data-formula="main"]';

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the lecture URL shows the slide matrix and its three factors · moving a slider with the keyboard changes the matrix and the URL, and a reload keeps it · a bad typed angle gets a message and the last good value stays; a good one, typed key by key, applies · the order matters: a second teapot in order yxz has another matrix, and the order can be changed · changing the order and reading it the other way keeps the matrix · stepping through the rotations one at a time · the teapot’s own axes show for every order, lowercase too, and carry their matrix columns at the tips when asked', async ({
  page,
}) => {
  test.setTimeout(210000);
  await test.step('the lecture URL shows the slide matrix and its three factors', async () => {
    await open(page, LECTURE);
    expect(await matrixEntries(page, MAIN)).toEqual(SLIDE);
    // Rz(−45°) first on the left, then Ry(60°), then Rx(45°).
    const factors = await matrixEntries(page, MAIN, 'f-entry');
    expect(factors.slice(0, 9)).toEqual([
      '0.7071',
      '0.7071',
      '0.0000',
      '-0.7071',
      '0.7071',
      '0.0000',
      '0.0000',
      '0.0000',
      '1.0000',
    ]);
    expect(factors.slice(9, 18)).toEqual([
      '0.5000',
      '0.0000',
      '0.8660',
      '0.0000',
      '1.0000',
      '0.0000',
      '-0.8660',
      '0.0000',
      '0.5000',
    ]);
    await expect(page.locator('[data-reading="fixed"]')).toHaveText('About the fixed axes: x, then y, then z');
    await expect(page.locator('[data-reading="body"]')).toHaveText('About the teapot’s own axes: Z, then Y′, then X″');
  });
  await test.step('moving a slider with the keyboard changes the matrix and the URL, and a reload keeps it', async () => {
    await remount(page, LECTURE);
    const slider = page.getByRole('slider', { name: 'Angle about x' });
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('46.00');
    await expect.poll(async () => (await chapterState<{ x: number }>(page)).x).toBe(46);
    const after = await matrixEntries(page, MAIN);
    expect(after).not.toEqual(SLIDE);
    await expect.poll(async () => (await hashParams(page)).get('x')).toBe('46');
    await page.reload();
    await page.locator('.chapter[data-state]').waitFor();
    expect((await chapterState<{ x: number }>(page)).x).toBe(46);
    expect(await matrixEntries(page, MAIN)).toEqual(after);
  });
  await test.step('a bad typed angle gets a message and the last good value stays; a good one, typed key by key, applies', async () => {
    await remount(page, LECTURE);
    const field = page.locator('input.number-field[data-key="y"]');
    await typeInto(page, field, 'abc');
    await expect(page.locator('[data-field="y"] .field-error')).toHaveText('Type a number. Kept 60.00.');
    await typeInto(page, field, '500');
    await expect(page.locator('[data-field="y"] .field-error')).toHaveText('Use a value from -180 to 180. Kept 60.00.');
    // ("5" and "50" on the way to "500" were good and applied: the state is back in the next frame.)
    await expect.poll(async () => (await chapterState<{ y: number }>(page)).y).toBe(60);
    expect(await matrixEntries(page, MAIN)).toEqual(SLIDE);
    // The lecture's own minus sign, and the digits all arrive (typing used to turn "45" into "4.00").
    await typeInto(page, page.locator('input.number-field[data-key="x"]'), '−45');
    await expect(page.locator('input.number-field[data-key="x"]')).toHaveValue('-45.00');
    await expect.poll(async () => (await chapterState<{ x: number }>(page)).x).toBe(-45);
    await typeInto(page, field, '30');
    await expect(page.locator('[data-field="y"] .field-error')).toBeHidden();
    await expect.poll(async () => (await chapterState<{ y: number }>(page)).y).toBe(30);
    // An exact form applies; π is for radians, and this field says it is in degrees.
    await typeInto(page, field, '135/2');
    await expect.poll(async () => (await chapterState<{ y: number }>(page)).y).toBe(67.5);
    await expect(field).toHaveValue('67.50');
    await typeInto(page, field, 'π/4');
    await expect(page.locator('[data-field="y"] .field-error')).toHaveText(
      'This field is in degrees: type 45, not π/4. Kept 67.50.',
    );
    expect((await chapterState<{ y: number }>(page)).y).toBe(67.5);
  });
  await test.step('the order matters: a second teapot in order yxz has another matrix, and the order can be changed', async () => {
    await remount(page, LECTURE);
    const compare = await matrixEntries(page, '[data-formula="compare"]');
    expect(compare).not.toEqual(SLIDE);
    await expect(page.locator('.compare-note')).toHaveText(
      'The two matrices differ: the order of the rotations matters.',
    );
    // ZYX is the same matrix as xyz, read about the body axes.
    await page.locator('[data-control="euler-compare"] label', { hasText: /^ZYX$/ }).click();
    expect(await matrixEntries(page, '[data-formula="compare"]')).toEqual(SLIDE);
    await expect(page.locator('.compare-note')).toHaveText('These two orders give the same matrix for these angles.');
    await expect.poll(async () => (await hashParams(page)).get('compare')).toBe('ZYX');
  });
  await test.step('changing the order and reading it the other way keeps the matrix', async () => {
    await remount(page, LECTURE);
    await page.locator('[data-control="euler-order"] label', { hasText: /^XYZ$/ }).click();
    await expect.poll(async () => (await hashParams(page)).get('order')).toBe('XYZ');
    await expect.poll(() => matrixEntries(page, MAIN)).not.toEqual(SLIDE);
    await page.locator('[data-control="euler-order"] label', { hasText: /^xyz$/ }).click();
    await page.getByRole('button', { name: 'Read it the other way (ZYX)' }).click();
    await expect.poll(async () => (await chapterState<{ order: string }>(page)).order).toBe('ZYX');
    // It replays the three turns about the body axes; they end at the same matrix.
    await expect.poll(async () => (await chapterState<{ step: number }>(page)).step, { timeout: 15_000 }).toBe(3);
    expect(await matrixEntries(page, MAIN)).toEqual(SLIDE);
  });
  await test.step('stepping through the rotations one at a time', async () => {
    await remount(page, LECTURE);
    await page.getByRole('button', { name: 'Start over' }).click();
    await expect(page.locator('.step-status')).toHaveText('Step 0 of 3: no rotation yet.');
    await expect.poll(async () => (await hashParams(page)).get('step')).toBe('0');
    await page.getByRole('button', { name: 'Next step' }).click();
    await expect(page.locator('.step-status')).toHaveText('Step 1 of 3: 45.00° about the fixed x axis.');
    await page.getByRole('button', { name: 'Next step' }).click();
    await expect(page.locator('.step-status')).toHaveText('Step 2 of 3: 60.00° about the fixed y axis.');
    await expect.poll(async () => (await hashParams(page)).get('step')).toBe('2');
    await page.reload();
    await page.locator('.chapter[data-state]').waitFor();
    await expect(page.locator('.step-status')).toHaveText('Step 2 of 3: 60.00° about the fixed y axis.');
    await page.getByRole('button', { name: 'Previous step' }).click();
    await expect(page.locator('.step-status')).toHaveText('Step 1 of 3: 45.00° about the fixed x axis.');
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
});

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('"Lecture example" is one click away · linked cameras: orbiting one teapot’s view turns the other alike; unlinked, the other stays where it was', async ({
  page,
}) => {
  test.setTimeout(60000);
  await test.step('"Lecture example" is one click away', async () => {
    await open(page, './#/euler?lang=en');
    expect(await matrixEntries(page, MAIN)).not.toEqual(SLIDE);
    await page.getByRole('button', { name: 'Lecture example' }).click();
    expect(await matrixEntries(page, MAIN)).toEqual(SLIDE);
    await expect.poll(async () => (await hashParams(page)).get('z')).toBe('-45');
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

test('malformed parameters show a notice, use defaults and are rewritten', async ({ page }) => {
  await open(page, './#/euler?order=abc&x=999&y=NaN&step=7&lang=en');
  const status = page.getByRole('status').first();
  await expect(status).toContainText('“order” could not use “abc”; showing xyz instead.');
  await expect(status).toContainText('“x” = 999 is out of range; clamped to 180.');
  await expect(status).toContainText('“y” could not use “NaN”');
  const state = await chapterState<{ order: string; x: number; y: number; step: number }>(page);
  expect(state).toMatchObject({ order: 'xyz', x: 180, y: 40, step: 3 });
  const params = await hashParams(page);
  expect(params.get('x')).toBe('180');
  expect(params.has('order')).toBe(false);
  expect(params.has('y')).toBe(false);
});

test('embed with view= shows one teapot, the switch changes it, and its labels follow the orders', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './#/euler?embed=1&view=compare&lang=en');
  await expect(page.locator('.viewport-view[data-view="main"]')).toBeHidden();
  await expect(page.locator('.viewport-view[data-view="compare"]')).toBeVisible();
  await expect(page.locator('.view-switch label')).toHaveText(['Both', 'xyz', 'yxz']);
  await page.locator('.embed-drawer > summary').click();
  await page.locator('[data-control="euler-order"] label', { hasText: /^XYZ$/ }).click();
  await expect(page.locator('.view-switch label')).toHaveText(['Both', 'XYZ', 'yxz']);
  await page.locator('.view-switch label', { hasText: 'Both' }).click();
  await expect(page.locator('.viewport-view[data-view="main"]')).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
  // "Open the full chapter" keeps the view, and the full page shows both teapots with the named one marked.
  await page.locator('.view-switch label', { hasText: 'yxz' }).click();
  await expect
    .poll(async () => (await page.getByRole('link', { name: 'Open the full chapter' }).getAttribute('href')) ?? '')
    .toContain('view=compare');
  await page.goto((await page.getByRole('link', { name: 'Open the full chapter' }).getAttribute('href'))!);
  await expect(page.locator('.viewport-view[data-view="main"]')).toBeVisible();
  await expect(page.locator('.viewport-view[data-view="compare"]')).toHaveClass(/view-named/);
});

test('in a 320×240 frame the view switch and tools have a strip of their own above the teapots', async ({ page }) => {
  await page.setViewportSize({ width: 320, height: 240 });
  await open(page, './?embed=1#/euler?lang=en');
  const tools = (await page.locator('.chapter-tools').boundingBox())!;
  const views = (await page.locator('.viewport').boundingBox())!;
  expect(tools.y + tools.height).toBeLessThanOrEqual(views.y);
  expect(views.height).toBeGreaterThan(240 * 0.7);
});

test('play=1 replays the three rotations on load and then stops', async ({ page }) => {
  await open(page, './#/euler?order=xyz&x=45&y=60&z=-45&play=1&lang=en');
  await expect(page.locator('.step-status')).toHaveText('Step 3 of 3: -45.00° about the fixed z axis.', {
    timeout: 15_000,
  });
  await page.waitForTimeout(500);
  expect(await countAnimationFrames(page, 1500)).toBe(0);
});
