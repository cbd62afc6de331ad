/**
 * What a lecturer does around a chapter: presenter mode and its keys, copy
 * link and copy embed code (read back from the clipboard and reopened), and
 * `cam=` carrying a 3D view's orbit.
 */
import type { Page } from '@playwright/test';
import { poseAfter } from '../src/chapters/euler/model';
import { test, expect, open, chapterState, hashParams, typeInto } from './fixtures';

interface EulerState {
  x: number;
  step: number;
  playing: boolean;
  pose: number[];
}

/** The teapot's pose after `step` of the default angles' three rotations (order xyz), as data-state rounds it. */
const defaultPoseAfter = (step: number) =>
  poseAfter({ x: 30, y: 40, z: 60 }, 'xyz', step).map((v) => Number(v.toFixed(4)) || 0);

/** The part of `selector`'s box that is on screen, as a fraction of the screen. */
async function screenShare(page: Page, selector: string): Promise<number> {
  return page.locator(selector).evaluate((element) => {
    const box = element.getBoundingClientRect();
    const width = Math.min(box.right, innerWidth) - Math.max(box.left, 0);
    const height = Math.min(box.bottom, innerHeight) - Math.max(box.top, 0);
    return (Math.max(0, width) * Math.max(0, height)) / (innerWidth * innerHeight);
  });
}

/** Drags across a 3D view as a mouse does (OrbitControls turns the camera). */
async function orbit(page: Page, view: string, dx: number): Promise<void> {
  const box = (await page.locator(`.viewport-view[data-view="${view}"]`).boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 4; i++) await page.mouse.move(x + (dx * i) / 4, y + (dx * i) / 16);
  await page.mouse.up();
}

test.describe('presenter mode', () => {
  test.use({ viewport: { width: 1280, height: 720 } });

  test('gives the view half a projector screen, and its keys work as the overlay lists them', async ({ page }) => {
    await open(page, './#/euler?present=1&lang=en');
    await expect(page.locator('html')).toHaveClass(/present/);
    await expect(page.locator('.chapter-header .lead').first()).toBeHidden();
    await expect(page.locator('.chapter-prose')).toBeHidden();
    expect(await screenShare(page, '.chapter-views')).toBeGreaterThanOrEqual(0.5);

    // ?: the overlay lists the keys this chapter has; Escape closes it.
    await page.keyboard.press('Shift+Slash');
    const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await expect(dialog).toBeVisible();
    for (const key of ['Space', '← / →', 'R', 'P', 'Esc'])
      await expect(dialog.getByText(key, { exact: true })).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();

    // ← / →: the chapter's step (one rotation of three), and the teapot shows that step's pose.
    await page.keyboard.press('ArrowLeft');
    await expect.poll(async () => (await chapterState<EulerState>(page)).step).toBe(2);
    expect((await chapterState<EulerState>(page)).pose).toEqual(defaultPoseAfter(2));
    await expect(page.locator('.step-status')).toHaveText('Step 2 of 3: 40.00° about the fixed y axis.');
    await expect(page.getByRole('button', { name: 'Next step' })).toBeEnabled();
    await page.keyboard.press('ArrowLeft');
    await expect.poll(async () => (await chapterState<EulerState>(page)).step).toBe(1);
    expect((await chapterState<EulerState>(page)).pose).toEqual(defaultPoseAfter(1));
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await chapterState<EulerState>(page)).step).toBe(2);
    expect((await chapterState<EulerState>(page)).pose).toEqual(defaultPoseAfter(2));

    // Keys typed into a field are the field's: R and Space change nothing there; Escape leaves the field.
    const field = page.getByRole('textbox', { name: 'Angle about x' });
    await typeInto(page, field, '45');
    await expect.poll(async () => (await chapterState<EulerState>(page)).x).toBe(45);
    await field.focus();
    await page.keyboard.press('End');
    await page.keyboard.press('KeyR');
    await page.keyboard.press('Space');
    expect((await chapterState<EulerState>(page)).x).toBe(45);
    expect((await chapterState<EulerState>(page)).playing).toBe(false);
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.activeElement === document.body)).toBe(true);

    // R: back to the state the chapter was opened with.
    await page.keyboard.press('KeyR');
    await expect.poll(async () => chapterState<EulerState>(page)).toMatchObject({ x: 30, step: 3 });

    // Ctrl+Z / Ctrl+Shift+Z: back through the changes (the reset, the typed 45, the steps) and forward again.
    await page.keyboard.press('Control+KeyZ');
    await expect.poll(async () => chapterState<EulerState>(page)).toMatchObject({ x: 45, step: 2 });
    await page.keyboard.press('Control+KeyZ');
    await expect.poll(async () => chapterState<EulerState>(page)).toMatchObject({ x: 30, step: 2 });
    await page.keyboard.press('Control+Shift+KeyZ');
    await expect.poll(async () => chapterState<EulerState>(page)).toMatchObject({ x: 45, step: 2 });
    await expect.poll(async () => (await hashParams(page)).get('x')).toBe('45');
    await page.keyboard.press('KeyR');
    await expect.poll(async () => chapterState<EulerState>(page)).toMatchObject({ x: 30, step: 3 });

    // Space plays the steps and stops them.
    await page.keyboard.press('Space');
    await expect.poll(async () => (await chapterState<EulerState>(page)).playing).toBe(true);
    await page.keyboard.press('Space');
    await expect.poll(async () => (await chapterState<EulerState>(page)).playing).toBe(false);

    // P by its place on the keyboard: with Hangul input on, the key is "ㅔ" and the code is still KeyP.
    await typeInto(page, field, '12');
    await page.keyboard.press('Escape');
    await page.evaluate(() =>
      document.dispatchEvent(new KeyboardEvent('keydown', { key: 'ㅔ', code: 'KeyP', bubbles: true })),
    );
    await expect(page.locator('html')).not.toHaveClass(/present/);
    await page.locator('.chapter[data-state]').waitFor();
    expect((await chapterState<EulerState>(page)).x).toBe(12);
    await expect(page.locator('.chapter-header .lead').first()).toBeVisible();
    await page.keyboard.press('KeyP');
    await expect(page.locator('html')).toHaveClass(/present/);
    await expect.poll(async () => (await hashParams(page)).get('present')).toBe('1');
  });
});

test.describe('share', () => {
  test.use({ viewport: { width: 800, height: 600 } });

  test('the Undo and Redo tools step through the student’s changes, a dragged slider as one step; a field keeps its own Ctrl+Z', async ({
    page,
  }) => {
    await open(page, './#/euler?lang=en');
    const undo = page.getByRole('button', { name: 'Undo' });
    const redo = page.getByRole('button', { name: 'Redo' });
    await expect(undo).toBeDisabled();
    await expect(redo).toBeDisabled();
    // The x slider moved by six arrow presses in a row: one change.
    const slider = page.getByRole('slider', { name: 'Angle about x' });
    await slider.focus();
    for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await chapterState<EulerState>(page)).x).toBe(36);
    await page.getByRole('radio', { name: 'yxz' }).first().check();
    await expect(undo).toBeEnabled();
    await undo.click();
    await expect.poll(async () => (await hashParams(page)).get('order')).toBeNull();
    await undo.click();
    await expect.poll(async () => (await chapterState<EulerState>(page)).x).toBe(30);
    await expect(undo).toBeDisabled();
    await redo.click();
    await expect.poll(async () => (await chapterState<EulerState>(page)).x).toBe(36);
    // In a text field Ctrl+Z is the field's: the chapter's state stays.
    const field = page.getByRole('textbox', { name: 'Angle about x' });
    await typeInto(page, field, '50');
    await expect.poll(async () => (await chapterState<EulerState>(page)).x).toBe(50);
    await field.focus();
    await page.keyboard.press('Control+KeyZ');
    // Two frames later (a chapter's undo would have redrawn by then) x is still the typed value, and Undo is there.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    expect((await chapterState<EulerState>(page)).x).toBe(50);
    await expect(undo).toBeEnabled();
  });

  test('copy link and copy embed code reopen the exact view, camera included', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await open(page, './#/euler?x=45&y=60&z=-45&lang=en');
    expect((await hashParams(page)).get('cam')).toBeNull();
    await orbit(page, 'main', 120);
    await expect.poll(async () => (await hashParams(page)).get('cam') ?? '').toMatch(/^main,/);
    const cam = (await hashParams(page)).get('cam')!;
    // The two views orbit together, so both are in the link.
    expect(cam).toMatch(/^main,[-\d.]+,[-\d.]+,[-\d.]+,compare,[-\d.]+,[-\d.]+,[-\d.]+$/);

    await page.getByRole('button', { name: 'Copy link' }).click();
    await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toBeVisible();
    const link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toBe(page.url());

    await page.getByRole('button', { name: 'Copy embed code' }).click();
    await expect(page.getByRole('status').filter({ hasText: 'Embed code copied' })).toBeVisible();
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    // Read as the lecturer's page would (in Node: parsed in this page, its style attribute would break our own CSP).
    const attribute = (name: string) => new RegExp(`\\s${name}(?:="([^"]*)")?[\\s>]`).exec(snippet);
    const frame = {
      src: attribute('src')?.[1]?.replace(/&amp;/g, '&'),
      title: attribute('title')?.[1],
      loading: attribute('loading')?.[1],
      allowfullscreen: attribute('allowfullscreen') !== null,
      allow: attribute('allow')?.[1],
      width: Number(attribute('width')?.[1]),
      height: Number(attribute('height')?.[1]),
    };
    expect(snippet).toMatch(/^<iframe [^<]*><\/iframe>$/);
    expect(frame).toMatchObject({
      title: 'Euler transforms · Quaternion Lab',
      loading: 'lazy',
      allowfullscreen: true,
      allow: 'clipboard-write; fullscreen',
      width: 960,
      height: 540,
    });
    const state = await chapterState(page);

    // The link, reopened, shows the same state and keeps the same camera.
    await page.goto('about:blank');
    await open(page, link);
    expect(await chapterState(page)).toEqual(state);
    expect((await hashParams(page)).get('cam')).toBe(cam);

    // The embed shows it too, embedded.
    await page.goto('about:blank');
    await open(page, frame.src!);
    await expect(page.locator('html')).toHaveClass(/embed/);
    expect(await chapterState(page)).toEqual({ ...state, view: 'both' });
    expect((await hashParams(page)).get('cam')).toBe(cam);

    // R brings the camera back to where the link opened it; the tools' reset goes to the chapter's own start.
    await orbit(page, 'main', -150);
    await expect.poll(async () => (await hashParams(page)).get('cam')).not.toBe(cam);
    await page.keyboard.press('KeyR');
    await expect.poll(async () => (await hashParams(page)).get('cam')).toBe(cam);
  });

  test('copy embed code offers the dark palette (chosen already in presenter mode) and other sizes', async ({
    page,
    context,
  }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await open(page, './#/slerp?t=0.25&present=1&lang=en');
    // Dark (the presenter palette) is chosen already in presenter mode.
    const choice = page.getByRole('combobox', { name: 'What the embed code frames: palette and size' });
    await expect(choice.locator('option:checked')).toHaveText('Dark, 960 × 540');
    await choice.selectOption({ label: 'Dark, 640 × 400' });
    await page.getByRole('button', { name: 'Copy embed code' }).click();
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    expect(snippet).toContain('width="640" height="400"');
    const src = /src="([^"]*)"/.exec(snippet)![1]!.replace(/&amp;/g, '&');
    expect(new URLSearchParams(src.slice(src.indexOf('?') + 1)).get('present')).toBe('1');
    // The frame opens in the presenter palette.
    await page.goto('about:blank');
    await open(page, src);
    await expect(page.locator('html')).toHaveClass(/\bembed\b/);
    await expect(page.locator('html')).toHaveClass(/\bpresent\b/);
    // Light again: no present=1 in the frame's link.
    await open(page, './#/slerp?t=0.25&present=1&lang=en');
    await page
      .getByRole('combobox', { name: 'What the embed code frames: palette and size' })
      .selectOption({ label: 'Light, 960 × 540' });
    await page.getByRole('button', { name: 'Copy embed code' }).click();
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).not.toContain('present=1');
  });

  test('a cam= that names no view or holds no numbers is reported and left out', async ({ page }) => {
    await open(page, './#/euler?lang=en&cam=main,1,NaN,2,rig,1,2,3');
    // An entry runs to the next word that is not a number: "main,1", "NaN,2" and "rig,1,2,3".
    const notices = page.getByRole('status').filter({ hasText: '“cam” could not use' });
    await expect(notices).toContainText('“cam” could not use “main,1”; showing the view’s own camera instead.');
    await expect(notices).toContainText('“cam” could not use “NaN,2”');
    await expect(notices).toContainText('“cam” could not use “rig,1,2,3”');
    await expect.poll(async () => (await hashParams(page)).get('cam')).toBeNull();
    await page.getByRole('button', { name: 'Reset to defaults' }).click();
    await expect.poll(async () => (await hashParams(page)).toString()).toBe('lang=en');
    // Previous and next chapter at the end of the page.
    await expect(page.getByRole('link', { name: /^Next: / })).toHaveAttribute('href', /#\/keyframes-2d/);
  });
});
