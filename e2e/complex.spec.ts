import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, remount } from './fixtures';
import { f4 } from '../tests/helpers/lecture';

// What every chapter is checked for (loads clean, idle frames, embed sizes, Korean, hostile URLs, typing into
// every slider, axe, the full page with each view=, enter/leave cycles) is the contract spec's; the numbers the
// complex chapter shows after its fields, toggles, examples and Play, and its messages, are tests/dom/complex.test.ts.
// Here is what needs a real browser: dragging p and q with the mouse, through the figure's layout on the screen.

interface ComplexState {
  p: number[];
  angle: number;
  r: number | null;
  pq: number[];
  matrixResult: number[];
  extent: number;
}

const state = (page: Page) => chapterState<ComplexState>(page);
const field = (page: Page, key: string) => page.locator(`input.number-field[data-key="${key}"]`);

/** Where a point of the plane is on the screen, through the figure's own transform. */
async function onScreen(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  const extent = (await state(page)).extent;
  return page.locator('svg.complex-plane').evaluate(
    (root, [px, py]) => {
      const svg = root as SVGSVGElement;
      const at = new DOMPoint(px, py).matrixTransform(svg.getScreenCTM()!);
      return { x: at.x, y: at.y };
    },
    [x / extent, -y / extent],
  );
}

/** Drags a handle with the mouse to a point of the plane. */
async function dragHandle(page: Page, handle: 'p' | 'q', to: { x: number; y: number }) {
  // The mouse only reaches what is on screen: after typing in the panel, the plane may be scrolled away.
  await page.locator('svg.complex-plane').scrollIntoViewIfNeeded();
  const box = (await page.locator(`[data-handle="${handle}"]`).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const target = await onScreen(page, to.x, to.y);
  await page.mouse.move(target.x, target.y, { steps: 8 });
  await page.mouse.up();
}

// One page for these (a fresh page costs seconds here): the second step opens the chapter afresh from its URL.
test('dragging p and q with the mouse sets them, snapped, and pq follows · off the unit circle, dragging q sets its length', async ({
  page,
}) => {
  await test.step('dragging p and q with the mouse sets them, snapped, and pq follows', async () => {
    await open(page, './#/complex?lang=en');
    await dragHandle(page, 'p', { x: -1, y: 2 });
    await expect.poll(async () => (await state(page)).p).toEqual([-1, 2]);
    await expect(field(page, 'px')).toHaveValue('-1.0000');
    await expect(field(page, 'py')).toHaveValue('2.0000');
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('-1,2');

    // q around the unit circle to 120°: whole degrees, on the circle still.
    await dragHandle(page, 'q', { x: Math.cos((120 * Math.PI) / 180), y: Math.sin((120 * Math.PI) / 180) });
    await expect.poll(async () => (await state(page)).angle).toBe(120);
    await expect(page.locator('[data-readout="q"]')).toHaveText('q = -0.5000 + 0.8660i');
    await expect(field(page, 'angle')).toHaveValue('120.00');
    const now = await state(page);
    expect(now.r).toBeNull();
    expect(now.pq).toEqual(now.matrixResult);
    // (−1 + 2i)(−½ + (√3/2)i) = (½ − √3) + (−√3/2 − 1)i
    expect(now.pq).toEqual([Number(f4(0.5 - Math.sqrt(3))), Number(f4(-Math.sqrt(3) / 2 - 1))]);
    await expect.poll(async () => (await hashParams(page)).get('angle')).toBe('120');
  });
  await test.step('off the unit circle, dragging q sets its length', async () => {
    // q let off the unit circle with r = 2 (the toggle and the field: tests/dom/complex.test.ts).
    await remount(page, './#/complex?p=1,0&angle=90&r=2&lang=en');
    // Dragged out to 3 + 0i, q takes length 3 and angle 0.
    await dragHandle(page, 'q', { x: 3, y: 0 });
    await expect.poll(async () => (await state(page)).r).toBe(3);
    expect((await state(page)).angle).toBe(0);
    await expect(page.locator('[data-readout="pq"]')).toHaveText('pq = 3.0000 + 0.0000i');
  });
});
