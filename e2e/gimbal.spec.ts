/**
 * What of the gimbal chapter needs a real browser: the rig's labels as its
 * 3D view draws them (in and out of lock, and whole inside a small frame),
 * the sliders' keys on a focused slider, dragging the quaternion view, and
 * the embed's layout (what each view shows, the controls drawer's scrolling).
 * The lecture's numbers in and out of lock, every order, the animations and
 * how input stops them, Korean and the embed's view switch are
 * tests/dom/gimbal.test.ts's. What every chapter must do (loading clean, idle
 * frames, embed sizes, Korean, hostile URLs, typing into every field, axe,
 * views on the full page, leaks) is the contract spec's.
 */
import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, typeInto as typeIntoField, remount } from './fixtures';

const LOCK = './#/gimbal?order=XYZ&x=30&y=90&z=20&lang=en';
const BADGE = '.gimbal-badge';

type State = {
  x: number;
  y: number;
  z: number;
  t: number;
  drive: string;
  playing: boolean;
};
const state = (page: Page) => chapterState<State>(page);

/** Types a value into the number field of a state key, key by key as a student does, and commits it with Enter. */
const typeInto = (page: Page, key: string, text: string) =>
  typeIntoField(page, page.locator(`input.number-field[data-key="${key}"]`), text);

// One page for these (a fresh page costs seconds here): the steps go on from where the last one left the chapter, the
// drag opens it afresh at the zero pose, in Korean, and the embed (a page of its own) at the frame sizes it checks.
test('in lock the rig names the one line the outer and inner axes share, also while α turns · the slider’s ← takes β to 89°, and out of lock every ring has its label again · a slider’s → while the slerp plays stops it · in Korean, the title; dragging the quaternion view turns the teapot, and the rig follows with the angles read back · embedded, view=rig shows the rig alone with its badge, and the controls drawer scrolls to the slerp’s chart and to its end · the view switch shows the quaternion view alone, then both · in lock in a 320×240 frame, the shared line names both rings, whole inside the rig view', async ({
  page,
}) => {
  test.setTimeout(180000);
  await test.step('in lock the rig names the one line the outer and inner axes share, also while α turns', async () => {
    await open(page, LOCK);
    await expect(page.locator(BADGE)).toBeVisible();
    // In lock the rig names the one line the outer and inner axes now share, in three short lines, in place of the
    // two rings' own labels, which would stand on one spot.
    await expect(page.locator('.gimbal-lost-label span')).toHaveText(['x · α ≡', 'z · γ', 'one axis']);
    await expect(page.locator('.ring-label:visible')).toHaveText(['y · β']);
    // "Turn α by +30°" keeps the lock (and the label) while the outer ring turns.
    await page.getByRole('button', { name: 'Turn α by +30°' }).click();
    await expect.poll(async () => (await state(page)).x).toBe(60);
    await expect(page.locator('.gimbal-lost-label span')).toHaveText(['x · α ≡', 'z · γ', 'one axis']);
  });
  await test.step('the slider’s ← takes β to 89°, and out of lock every ring has its label again', async () => {
    const beta = page.getByRole('slider', { name: 'β, about y' });
    await beta.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(page.locator('input.number-field[data-key="y"]')).toHaveValue('89.00');
    await expect.poll(async () => (await hashParams(page)).get('y')).toBe('89');
    await typeInto(page, 'y', '60');
    await expect(page.locator(BADGE)).toBeHidden();
    // Out of lock every ring has its own label again (drawn once the rig is back in sight: the field was below it).
    await page.locator('.viewport-view[data-view="rig"]').scrollIntoViewIfNeeded();
    // (In the order they were first drawn: the outer and inner labels joined the page after the middle one.)
    await expect
      .poll(async () => (await page.locator('.ring-label:visible').allTextContents()).sort())
      .toEqual(['x · α', 'y · β', 'z · γ']);
  });
  await test.step('a slider’s → while the slerp plays stops it, and hands the rig back to the Euler angles', async () => {
    await page.getByRole('button', { name: 'Slerp through this pose' }).click();
    await expect.poll(async () => (await state(page)).playing).toBe(true);
    await page.getByRole('slider', { name: 'α, about x' }).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await state(page)).playing).toBe(false);
    // α was 60° (the turn above): the key moved it by its step, 1°.
    expect(await state(page)).toMatchObject({ drive: 'euler', x: 61 });
  });
  await test.step('in Korean, the title; dragging the quaternion view turns the teapot, and the rig follows with the angles read back', async () => {
    await remount(page, './#/gimbal?x=0&y=0&z=0&lang=ko');
    // The shell gives the chapter its title (a DOM test mounts without the shell).
    await expect(page.locator('h1')).toHaveText('짐벌 락');
    const view = page.locator('.viewport-view[data-view="quat"]');
    // Below the header (which grows with the chapters) the view may start low on a small screen: bring it into sight first.
    await view.scrollIntoViewIfNeeded();
    const box = (await view.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 6 });
    await page.mouse.up();
    await expect
      .poll(async () => {
        const s = await state(page);
        return Math.abs(s.x) + Math.abs(s.y) + Math.abs(s.z);
      })
      .toBeGreaterThan(10);
    const s = await state(page);
    expect(s.drive).toBe('euler');
    await expect.poll(async () => (await hashParams(page)).get('y')).toBe(String(s.y));
  });
  await test.step('embedded, view=rig: the rig alone with its badge; the controls drawer scrolls to the slerp’s chart and to its end', async () => {
    await page.setViewportSize({ width: 640, height: 400 });
    await open(page, './?embed=1#/gimbal?order=XYZ&x=30&y=90&z=20&view=rig&lang=en');
    await expect(page.locator('.viewport-view[data-view="quat"]')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="rig"]')).toBeVisible();
    await expect(page.locator(BADGE)).toBeVisible();
    await page.getByText('Controls').click();
    await expect(page.getByRole('button', { name: 'Drive into lock (β → 90°)' })).toBeVisible();
    // The drawer's content scrolls within it, with the wheel: the chart at the end can be reached, and the view stays.
    // Its formulas are typeset first (those out of sight once the page is idle), so that its height holds still.
    await expect(page.locator('.drawer-content [data-tex-pending]')).toHaveCount(0);
    await page.locator('.drawer-content').hover();
    await expect
      .poll(async () => {
        await page.mouse.wheel(0, 600);
        return page.locator('.drawer-content').evaluate((e) => e.scrollTop + e.clientHeight >= e.scrollHeight - 1);
      })
      .toBe(true);
    // The end is the code lens; the chart is reached on the way back up (a wheel step at a time, each measured
    // after the next frame, so that a busy machine's late scroll is not read as the page's).
    await expect(page.locator('.code-lens')).toBeInViewport();
    await expect
      .poll(
        async () => {
          // Over the drawer each time (the wheel over the 3D view would zoom it instead).
          await page.locator('.drawer-content').hover();
          await page.mouse.wheel(0, -150);
          return page.locator('.gimbal-chart').evaluate(
            (chart) =>
              new Promise<boolean>((resolve) =>
                requestAnimationFrame(() => {
                  const box = chart.getBoundingClientRect();
                  resolve(box.top >= 0 && box.bottom <= innerHeight);
                }),
              ),
          );
        },
        { timeout: 20_000 },
      )
      .toBe(true);
    const view = (await page.locator('.viewport').boundingBox())!;
    expect(view.x).toBe(0);
    expect(view.y).toBe(0);
  });
  await test.step('the view switch: the quaternion view alone, then both', async () => {
    await page.locator('.view-switch label', { hasText: 'Quaternion' }).click();
    await expect(page.locator('.viewport-view[data-view="rig"]')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="quat"]')).toBeVisible();
    await page.locator('.view-switch label', { hasText: 'Both' }).click();
    await expect(page.locator('.viewport-view[data-view="rig"]')).toBeVisible();
    await expect(page.locator('.viewport-view[data-view="quat"]')).toBeVisible();
  });
  await test.step('in lock in a 320×240 frame showing both views, the shared line names both rings, whole inside the rig view', async () => {
    await page.setViewportSize({ width: 320, height: 240 });
    await remount(page, './?embed=1#/gimbal?x=30&y=90&z=20&lang=en');
    const label = page.locator('.gimbal-lost-label');
    await expect(label.locator('span:visible')).toHaveText(['x · α ≡', 'z · γ']);
    // A label first shown is placed again once it is on the page and can be measured: its left edge was off the view.
    const view = (await page.locator('.viewport-view[data-view="rig"]').boundingBox())!;
    const box = (await label.boundingBox())!;
    expect(box.x).toBeGreaterThanOrEqual(view.x);
    expect(box.x + box.width).toBeLessThanOrEqual(view.x + view.width);
  });
});
