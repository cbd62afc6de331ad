/**
 * What of the rotation chapter needs a real browser: the axis typed field by
 * field with real focus and Tab between the fields, the axis dragged by the
 * tip of u in the WebGL view (and the view orbited elsewhere), the slider's
 * keys stopping an animation, and what the embed's view switch shows. q and
 * p′ for a link, the axis and p typed (their notes and bad-input messages),
 * the composition rq with the swapped qr and its reload, the double cover and
 * the animations are tests/dom/rotation.test.ts's. What every chapter must do
 * (loading clean, idle frames, embed sizes, Korean, hostile URLs, typing into
 * every slider field, axe, views on the full page, leaks) is the contract
 * spec's.
 */
import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams } from './fixtures';

interface RotationState {
  axis: { x: number; y: number; z: number };
  q: number[];
  playing: boolean;
}
const state = (page: Page) => chapterState<RotationState>(page);
/** A vector's three fields (the axis u, p or the axis of r). */
const field = (page: Page, vector: string, component: 'x' | 'y' | 'z') =>
  page.locator(`input[data-vector="${vector}"][data-component="${component}"]`);

// One page for these (a fresh page costs seconds here): each step goes on from where the last one left the chapter;
// the embed is a page of its own.
test('the axis typed 0, 0, 1 field by field, Tab between them, is (0, 0, 1) · dragging the tip of u with the mouse turns the axis; dragging anywhere else orbits the view · the slider’s → stops two full turns · embedded, the views switch between the rotation and the figures', async ({
  page,
}) => {
  test.setTimeout(120000);
  await test.step('the axis typed 0, 0, 1 field by field, Tab between them, is (0, 0, 1)', async () => {
    // The trap of the classroom trial: from (1, 0, 0), the axis typed 0, 0, 1 field by field, Tab between them, is
    // (0, 0, 1) — the zero axis on the way stays as typed instead of taking the fields back to (1, 0, 0).
    await open(page, './#/rotation?axis=1,0,0&angle=90&lang=en');
    await field(page, 'axis', 'x').click();
    await page.keyboard.press('Control+A');
    for (const [component, text] of [
      ['x', '0'],
      ['y', '0'],
      ['z', '1'],
    ] as const) {
      const input = field(page, 'axis', component);
      await input.focus();
      await page.keyboard.press('Control+A');
      await page.keyboard.type(text);
      await expect(input).toHaveValue(text);
    }
    await page.keyboard.press('Tab');
    await expect.poll(async () => (await state(page)).axis).toEqual({ x: 0, y: 0, z: 1 });
    await expect(page.locator('[data-error="axis"]')).toBeHidden();
  });
  await test.step('dragging the tip of u with the mouse turns the axis; dragging anywhere else orbits the view', async () => {
    // Where the typing left it: 90° about (0, 0, 1), the brief's link.
    const view = page.locator('.viewport-view[data-view="scene"]');
    await view.scrollIntoViewIfNeeded();
    const box = (await view.boundingBox())!;
    // Hovering tells where the tip is on screen.
    await page.mouse.move(box.x + 10, box.y + 10);
    await expect(view).toHaveAttribute('data-tip', /,/);
    const [tx, ty] = (await view.getAttribute('data-tip'))!.split(',').map(Number) as [number, number];

    // A drag elsewhere orbits: the axis stays.
    await page.mouse.move(box.x + 30, box.y + 30);
    await page.mouse.down();
    await page.mouse.move(box.x + 110, box.y + 45, { steps: 5 });
    await page.mouse.up();
    expect((await state(page)).axis).toEqual({ x: 0, y: 0, z: 1 });

    // The orbit moved the tip on screen: find it again, grab it and pull it in towards the middle of the view.
    await page.mouse.move(box.x + 12, box.y + 12);
    const [gx, gy] = (await view.getAttribute('data-tip'))!.split(',').map(Number) as [number, number];
    expect(Math.hypot(gx - tx, gy - ty)).toBeGreaterThan(1);
    await page.mouse.move(box.x + gx, box.y + gy);
    await page.mouse.down();
    await page.mouse.move(box.x + (gx + box.width / 2) / 2, box.y + (gy + box.height / 3) / 2, { steps: 8 });
    await page.mouse.up();
    await expect.poll(async () => (await state(page)).axis.z).toBeLessThan(0.95);
    const { axis, q } = await state(page);
    expect(Math.hypot(axis.x, axis.y, axis.z)).toBeCloseTo(1, 4);
    // Still 90°: q_w = cos 45°, and q_v = sin 45°·u.
    expect(q[3]).toBe(0.7071);
    expect(q[0]).toBeCloseTo(Math.SQRT1_2 * axis.x, 3);
    await expect(page.locator('[data-note="axis"]')).toHaveText('u is already a unit vector.');
    await expect.poll(async () => (await hashParams(page)).get('axis')).not.toBe('0,0,1');
  });
  await test.step('the slider’s → stops two full turns where they are', async () => {
    await page.getByRole('button', { name: 'Two full turns, 0° to 720°' }).click();
    await expect.poll(async () => (await state(page)).playing).toBe(true);
    await page.getByRole('slider', { name: 'Angle θ about u' }).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await state(page)).playing).toBe(false);
  });
  await test.step('embedded, the views switch between the rotation and the figures', async () => {
    await page.setViewportSize({ width: 640, height: 400 });
    await open(page, './?embed=1#/rotation?rangle=90&order=qr&view=compose&lang=en');
    await expect(page.locator('[data-region="compose"]')).toBeVisible();
    await expect(page.locator('[data-region="scene"]')).toBeHidden();
    await expect(page.locator('[data-table="compare"]')).toBeVisible();
    await page.locator('.view-switch label', { hasText: 'Rotation' }).click();
    await expect(page.locator('[data-region="scene"]')).toBeVisible();
    await expect(page.locator('[data-region="dial"]')).toBeVisible();
    await expect(page.locator('[data-region="compose"]')).toBeHidden();
  });
});
