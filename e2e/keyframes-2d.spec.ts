import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, typeInto, remount } from './fixtures';

// What every chapter is checked for is the contract spec's; this is the 2D keyframe chapter's own behaviour:
// the lecture's p(t) and θ(t) with the segment's own u, the in-between frames, and the keys edited by dragging,
// by the timeline and by typing.

interface Kf2dState {
  keys: number[][];
  times: number[] | null;
  t: number;
  fps: number;
  key: number;
  playing: boolean;
  segment: number;
  u: number;
  p: number[];
  theta: number;
  frame: number;
  frames: number;
  keyTimes: number[];
}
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
test('θ(t) is halfway between its keys at the segment’s midpoint, with u and the formulas’ numbers; stepping by key and by frame · dragging a key’s knob turns it and its centre moves it; θ(t) at the midpoint follows, and the URL keeps the keys · a key goes in at the current t without changing the motion, and comes out again; the times follow in the URL', async ({
  page,
}) => {
  test.setTimeout(90000);
  await test.step('θ(t) is halfway between its keys at the segment’s midpoint, with u and the formulas’ numbers; stepping by key and by frame', async () => {
    await open(page, './#/keyframes-2d?t=0.25&lang=en');
    await expect(readout(page, 'theta')).toHaveText('45.00°');
    await expect(readout(page, 'p')).toHaveText('(-4.0000, -0.5000)');
    await expect(readout(page, 'segment')).toHaveText('Current segment k₀ → k₁, its own u = 0.5000');
    await expect(page.locator('[data-formula="u"] .u-entry')).toHaveText('0.5000');
    await expect(page.locator('[data-formula="p"] .katex-html .p-entry').last()).toHaveText('−0.5000');
    expect(await state(page)).toMatchObject({ segment: 0, u: 0.5, theta: 45, frame: 15 });

    // At a key, the segment that starts there is current.
    await page.getByRole('button', { name: 'Next key' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(0.5);
    expect(await state(page)).toMatchObject({ segment: 1, u: 0, theta: 90, p: [-1, 3] });
    await expect(readout(page, 'segment')).toHaveText('Current segment k₁ → k₂, its own u = 0.0000');
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.5');

    // One in-between frame on: 31/60 of the track.
    await page.getByRole('button', { name: 'Next frame' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(0.5167);
    await expect(readout(page, 'frame')).toHaveText('In-between frame 31 of 60, at 1.03 s');
    await page.getByRole('button', { name: 'Previous key' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(0.5);
  });
  await test.step('dragging a key’s knob turns it and its centre moves it; θ(t) at the midpoint follows, and the URL keeps the keys', async () => {
    await remount(page, './#/keyframes-2d?t=0.25&lang=en');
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
  await test.step('a key goes in at the current t without changing the motion, and comes out again; the times follow in the URL', async () => {
    await remount(page, './#/keyframes-2d?t=0.25&lang=en');
    await page.getByRole('button', { name: 'Add a key at t' }).click();
    await expect.poll(async () => (await state(page)).keys).toHaveLength(4);
    const added = await state(page);
    expect(added.keys[1]).toEqual([-4, -0.5, 45]);
    expect(added).toMatchObject({ key: 1, times: [0, 0.25, 0.5, 1], theta: 45, segment: 1, u: 0 });
    await expect.poll(async () => (await hashParams(page)).get('times')).toBe('0,0.25,0.5,1');
    // t is on the new key now: no second key there.
    await expect(page.getByRole('button', { name: 'Add a key at t' })).toBeDisabled();
    await expect(page.locator('.track-why')).toHaveText(
      'There is a key at this t already; move t between two keys to add one.',
    );

    await page.getByRole('button', { name: 'Remove k₁' }).click();
    await expect.poll(async () => (await state(page)).keys).toHaveLength(3);
    expect((await state(page)).times).toBeNull();
    await expect.poll(async () => (await hashParams(page)).has('times')).toBe(false);
    await expect(readout(page, 'theta')).toHaveText('45.00°');
  });
});

test('the timeline: a press on an inner key chooses it and goes to it, dragging moves it in time; a scrub moves t', async ({
  page,
}) => {
  await open(page, './#/keyframes-2d?lang=en');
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

test('typed key values: a bad one gets a message and the last good one stays; a good one is used', async ({ page }) => {
  await open(page, './#/keyframes-2d?t=0.75&lang=en');
  await page.getByRole('radio', { name: 'k₂' }).check();
  await expect.poll(async () => (await state(page)).key).toBe(2);
  const angle = page.locator('input.number-field[data-key="key-angle"]');
  await expect(angle).toHaveValue('-45.00');
  await typeInto(page, angle, 'abc');
  await expect(page.locator('[data-field="key-angle"] .field-error')).toHaveText('Type a number. Kept -45.00.');
  expect((await state(page)).keys[2]![2]).toBe(-45);
  await typeInto(page, angle, '900');
  await expect(page.locator('[data-field="key-angle"] .field-error')).toHaveText(
    'Use a value from -720 to 720. Kept -45.00.',
  );
  await typeInto(page, angle, '450');
  await expect.poll(async () => (await state(page)).keys[2]![2]).toBe(450);
  // Half way from 90° to 450°: the shape makes a full turn in between, and is at 270° here.
  await expect(readout(page, 'theta')).toHaveText('270.00°');
  // The inner key's time: only between its neighbours.
  await page.getByRole('radio', { name: 'k₁' }).check();
  const time = page.locator('input.number-field[data-key="key-time"]');
  await typeInto(page, time, '1.2');
  await expect(page.locator('[data-field="key-time"] .field-error')).toHaveText(
    'Use a value from 0.0001 to 0.9999. Kept 0.5000.',
  );
  await typeInto(page, time, '0.6');
  await expect.poll(async () => (await hashParams(page)).get('times')).toBe('0,0.6,1');
});

test('played at 2 fps, t only ever shows the in-between frames, and ends at 1', async ({ page }) => {
  await open(page, './#/keyframes-2d?duration=4&lang=en');
  await typeInto(page, page.locator('input.number-field[data-key="fps"]'), '2');
  await expect.poll(async () => (await state(page)).frames).toBe(9);
  await expect(readout(page, 'count')).toHaveText(
    '2.00 fps for 4.00 s makes 9 frames, every one of them interpolated from just 3 keys.',
  );
  // Every t the chapter shows while it plays, collected in the page as it publishes them.
  await page.evaluate(() => {
    const seen: number[] = [];
    (window as unknown as { __seen: number[] }).__seen = seen;
    const root = document.querySelector('.chapter')!;
    new MutationObserver(() => seen.push((JSON.parse(root.getAttribute('data-state')!) as { t: number }).t)).observe(
      root,
      {
        attributes: true,
        attributeFilter: ['data-state'],
      },
    );
  });
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await expect.poll(async () => state(page), { timeout: 15_000 }).toMatchObject({ playing: false, t: 1 });
  const seen = await page.evaluate(() => (window as unknown as { __seen: number[] }).__seen);
  const frames = [0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1];
  expect(new Set(seen.filter((t) => !frames.includes(t)))).toEqual(new Set());
  expect(
    seen.some((t) => t > 0 && t < 1),
    'an in-between frame was shown on the way',
  ).toBe(true);
});

test('a wrong times list falls back to even spacing with a notice; too many keys are cut to 8', async ({ page }) => {
  const nine = Array.from({ length: 9 }, (_, i) => `${i - 4},0,${10 * i}`).join(';');
  await open(page, `./#/keyframes-2d?keys=${nine}&times=0,0.7,0.6&lang=en`);
  await expect(page.locator('.notices .notice')).toHaveCount(2);
  await expect(page.locator('.notices')).toContainText('“times” could not use “0,0.7,0.6”; showing 0,0.1429,0.2857');
  const now = await state(page);
  expect(now.keys).toHaveLength(8);
  expect(now.times).toBeNull();
  await expect(readout(page, 'spacing')).toContainText('The keys are evenly spaced in time');
  await expect(page.getByRole('button', { name: 'Add a key at t' })).toBeDisabled();
});
