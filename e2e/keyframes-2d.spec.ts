import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, remount } from './fixtures';
import type { Kf2dState } from '../tests/helpers/states';

// What every chapter is checked for is the contract spec's; this is the 2D keyframe chapter's own behaviour that needs
// a browser: the keys dragged in the plane and on the timeline (real layout and pointer). The rest (p(t) and θ(t)
// with the segment's own u, stepping, a key in and out, typed values, Play at 2 fps, a malformed track) is
// tests/dom/keyframes-2d.test.ts.

const state = (page: Page) => chapterState<Kf2dState>(page);
const readout = (page: Page, name: string) => page.locator(`[data-readout="${name}"]`);

/** Where a point of the plane (x, y; y up) is on the screen. */
async function planeToScreen(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.locator('svg.kf2d-plane').evaluate(
    (root, [px, py]) => {
      const m = (root as SVGSVGElement).getScreenCTM()!;
      const p = new DOMPoint(px, -py).matrixTransform(m);
      return { x: p.x, y: p.y };
    },
    [x, y] as const,
  );
}
async function centreOf(page: Page, selector: string) {
  const box = (await page.locator(selector).boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}
async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 8 });
  await page.mouse.up();
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('dragging a key’s knob turns it and its centre moves it; θ(t) at the midpoint follows, and the URL keeps the keys · the timeline: a press on an inner key chooses it and goes to it, dragging moves it in time; a scrub moves t', async ({
  page,
}) => {
  test.setTimeout(90000);
  await test.step('dragging a key’s knob turns it and its centre moves it; θ(t) at the midpoint follows, and the URL keeps the keys', async () => {
    await open(page, './#/keyframes-2d?t=0.25&lang=en');
    // As a student would, first scroll the whole plane into sight (at 800×600 its lower edge is below the fold).
    await page.locator('svg.kf2d-plane').evaluate((plane) => plane.scrollIntoView({ block: 'center' }));
    // k₁ is at (−1, 3) facing 90°: its knob is straight above. Drag it round to face −x (180°).
    const knob = await centreOf(page, 'circle.kf2d-knob[data-key="1"]');
    await drag(page, knob, await planeToScreen(page, -5, 3));
    await expect.poll(async () => (await state(page)).keys[1]![2]).toBe(180);
    expect((await state(page)).key).toBe(1);
    await expect(readout(page, 'theta')).toHaveText('90.00°');
    await expect.poll(async () => (await hashParams(page)).get('keys')).toBe('-7,-4,0;-1,3,180;7,-1,-45');
    await expect(page.locator('input.number-field[data-key="key-angle"]')).toHaveValue('180.00');

    // k₀'s centre to (−3, −2): snapped to the 0.1 grid.
    await drag(page, await centreOf(page, 'circle.kf2d-centre[data-key="0"]'), await planeToScreen(page, -3.02, -1.98));
    await expect.poll(async () => (await state(page)).keys[0]).toEqual([-3, -2, 0]);
    expect((await state(page)).key).toBe(0);
    await expect(readout(page, 'p')).toHaveText('(-2.0000, 0.5000)');
  });
  await test.step('the timeline: a press on an inner key chooses it and goes to it, dragging moves it in time; a scrub moves t', async () => {
    await remount(page, './#/keyframes-2d?lang=en');
    await page.locator('svg.timeline-svg').scrollIntoViewIfNeeded();
    const track = (await page.locator('svg.timeline-svg').boundingBox())!;
    const at = (time: number) => ({ x: track.x + time * track.width, y: track.y + 24 });
    await drag(page, at(0.5), at(0.3));
    await expect.poll(async () => (await state(page)).times).toEqual([0, 0.3, 1]);
    expect(await state(page)).toMatchObject({ key: 1, t: 0.3, segment: 1, u: 0 });
    await expect(readout(page, 'spacing')).toHaveText('The keys have their own times: 0.0000, 0.3000, 1.0000.');
    // Half way from the key at 0.3 to the end: θ is half way from 90° to −45°.
    await page.mouse.click(track.x + 0.65 * track.width, track.y + 8);
    await expect.poll(async () => (await state(page)).t).toBeCloseTo(0.65, 2);
    const { u, theta } = await state(page);
    expect(theta).toBeCloseTo(90 - 135 * u, 2);
    await page.getByRole('button', { name: 'Space them evenly' }).click();
    await expect.poll(async () => (await state(page)).times).toBeNull();
  });
});
