import type { Page } from '@playwright/test';
import { test, expect, open, chapterState } from './fixtures';
import type { Kf3dState } from '../tests/helpers/states';

// What every chapter is checked for is the contract spec's; this is the 3D keyframe chapter's own behaviour that
// needs a browser: a key's dot dragged on a graph (real layout and pointer). The rest (the six channels at t, the N
// samples on the graphs and as teapots, linear against Catmull–Rom, keys by the buttons and by typing, the order,
// Play and Pause) is tests/dom/keyframes-3d.test.ts.

const state = (page: Page) => chapterState<Kf3dState>(page);

test('dragging a key’s dot on a graph changes that channel of that key, and only that', async ({ page }) => {
  await open(page, './#/keyframes-3d?lang=en');
  const graph = page.locator('svg.kf3d-graph[data-channel="y"]');
  await graph.scrollIntoViewIfNeeded();
  const dot = (await graph.locator('.graph-key-target[data-key="1"]').boundingBox())!;
  const x = dot.x + dot.width / 2,
    y = dot.y + dot.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x, y + 25, { steps: 5 });
  await page.mouse.up();
  await expect.poll(async () => (await state(page)).keys[1]![1]).toBeLessThan(1.5);
  const after = await state(page);
  expect(after.key).toBe(1);
  expect(after.keys[1]!.filter((_, c) => c !== 1)).toEqual([-1, 0.5, 0, 60, 30]);
  // Snapped to tenths, as the URL writes it.
  expect(Math.round(after.keys[1]![1]! * 10) / 10).toBe(after.keys[1]![1]);
  await expect(page.locator('input.number-field[data-key="key-y"]')).toHaveValue(after.keys[1]![1]!.toFixed(2));
});
