/**
 * What is particular to the Euler-interpolation chapter and needs a real browser: in presenter mode no axis letter
 * lies across a view's caption, and a method left out takes its view off the page (by CSS), the empty note showing
 * when none is left. The three methods' numbers at t, slerp's constant speed, the pairs that show the problem, the
 * typed keys, the order and the methods shown in the URL, Play and the URL reopening the view are
 * tests/dom/euler-interpolation.test.ts. What every chapter must do (loading clean, idle frames, embed sizes,
 * Korean, hostile URLs, typing into every field, axe, views on the full page, leaks) is the contract spec's.
 */
import { test, expect, open, remount } from './fixtures';

// One page for these (a fresh page costs seconds here).
test('in presenter mode at 1280×720, no axis letter lies across a view’s caption · a method left out leaves the views; with none shown, the empty note shows', async ({
  page,
}) => {
  await test.step('in presenter mode at 1280×720, no axis letter lies across a view’s caption', async () => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await open(page, './#/euler-interpolation?present=1&lang=en');
    const overlaps = () =>
      page.evaluate(() =>
        [...document.querySelectorAll('.viewport-view')].flatMap((view) => {
          const caption = view.querySelector('.view-caption')!.getBoundingClientRect();
          return [...view.querySelectorAll<HTMLElement>('.axis-label')]
            .filter((label) => label.checkVisibility())
            .map((label) => ({ text: label.textContent, box: label.getBoundingClientRect() }))
            .filter(
              ({ box }) =>
                box.left < caption.right &&
                box.right > caption.left &&
                box.top < caption.bottom &&
                box.bottom > caption.top,
            )
            .map(({ text }) => `${view.getAttribute('data-view')}: ${text}`);
        }),
      );
    await expect(page.locator('.axis-label:visible')).toHaveCount(9);
    expect(await overlaps()).toEqual([]);
  });

  await test.step('a method left out leaves the views (data-off, by CSS); with none shown, the empty note shows', async () => {
    await remount(page, './#/euler-interpolation?show=slerp&lang=en');
    await expect(page.locator('.viewport-view[data-view="matrix"]')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="euler"]')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="slerp"]')).toBeVisible();
    await expect(page.locator('.ei-empty')).toBeHidden();
    await page.getByRole('checkbox', { name: 'Quaternions, slerped' }).uncheck();
    await expect(page.locator('.ei-empty')).toBeVisible();
  });
});
