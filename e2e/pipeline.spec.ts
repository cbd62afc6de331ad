import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, seriousAxeViolations } from './fixtures';

// What every chapter is checked for is the contract spec's. The pipeline chapter's numbers (the three steps at a key
// and between keys, slerp's constant speed against squad, the negated key, the blend of matrices, keys typed in the
// editor and added or removed at t, a non-unit key in the URL) are tests/dom/pipeline.test.ts; here is what needs a
// real browser: a key set by dragging the gizmo on its teapot.

interface PipelineState {
  keys: number[][];
}
const state = (page: Page) => chapterState<PipelineState>(page);

test('a key set by dragging the gizmo across the key’s teapot stays a unit quaternion', async ({ page }) => {
  await open(page, './#/pipeline?t=0.5&lang=en');
  // The gizmo's free rotation: drag across the key's teapot.
  await page.getByRole('radio', { name: 'k₀' }).check();
  await page.locator('.viewport').scrollIntoViewIfNeeded();
  const keyView = (await page.locator('.viewport-view[data-view="key"]').boundingBox())!;
  const cx = keyView.x + keyView.width / 2,
    cy = keyView.y + keyView.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 40, cy + 10, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => (await state(page)).keys[0]).not.toEqual([0, 0, 0, 1]);
  const turned = (await state(page)).keys[0]!;
  expect(Math.hypot(...turned)).toBeCloseTo(1, 5);
});

test('the matrix-blend checkbox sits beside its label’s first line, not alone above it', async ({ page }) => {
  await open(page, './#/pipeline?lang=en');
  const checkbox = page.getByRole('checkbox', { name: /Show the key matrices/ });
  const label = page.locator(`label[for="${await checkbox.getAttribute('id')}"]`);
  const box = (await checkbox.boundingBox())!;
  const text = (await label.boundingBox())!;
  const lineHeight = await label.evaluate((e) => parseFloat(getComputedStyle(e).lineHeight));
  expect(box.x + box.width).toBeLessThanOrEqual(text.x);
  expect(box.y).toBeGreaterThanOrEqual(text.y - 2);
  expect(box.y + box.height).toBeLessThanOrEqual(text.y + lineHeight + 2);
});

test('on a phone, where the keys table scrolls sideways, axe finds no serious violation, in English and Korean', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  for (const lang of ['en', 'ko']) {
    await open(page, `./#/pipeline?lang=${lang}`);
    await page.locator(`html[lang="${lang}"] .chapter-pipeline[data-state]`).waitFor();
    const wrap = page.locator('.pipe-table-wrap');
    expect(await wrap.evaluate((e) => e.scrollWidth > e.clientWidth), 'the table scrolls').toBe(true);
    expect(await seriousAxeViolations(page), lang).toEqual([]);
  }
});
