import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, matrixEntries, typeInto, remount } from './fixtures';

// What every chapter is checked for is the contract spec's; this is the pipeline chapter's own behaviour:
// the three steps at a key and between keys, slerp's constant speed against squad, the negated key, the blend of
// matrices, and the keys set by the editor and by the gizmo.

interface Quat {
  x: number;
  y: number;
  z: number;
  w: number;
}
interface PipelineState {
  keys: number[][];
  times: number[] | null;
  interp: string;
  t: number;
  key: number;
  mode: string;
  mlerp: boolean;
  segment: number;
  u: number;
  q: Quat;
  used: Quat[];
  negated: boolean[];
  matrix: number[];
  determinant: number;
  lerpedDeterminant: number;
  speeds: number[];
}
const state = (page: Page) => chapterState<PipelineState>(page);
const readout = (page: Page, name: string) => page.locator(`[data-readout="${name}"]`);
const spread = (v: readonly number[]) => Math.max(...v) - Math.min(...v);

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('at a key the quaternion is that key, step 2 and step 3 show it, and the segment that starts there is current · a key with a negative dot product is negated for the short way, with a note', async ({
  page,
}) => {
  test.setTimeout(60000);
  await test.step('at a key the quaternion is that key, step 2 and step 3 show it, and the segment that starts there is current', async () => {
    await open(page, './#/pipeline?lang=en');
    await page.getByRole('button', { name: 'Next key' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(0.3333);
    const now = await state(page);
    expect(now.q).toEqual(now.used[1]);
    expect(now.segment).toBe(1);
    await expect(readout(page, 'q')).toHaveText('(0.0000, 0.0000, 0.7071, 0.7071)');
    await expect(page.locator('[data-formula="interpolated"] .katex-html .q-entry')).toHaveText([
      '0.0000',
      '0.0000',
      '0.7071',
      '0.7071',
    ]);
    // The lecture's matrix of 90° about z.
    expect(await matrixEntries(page, '[data-formula="matrix"]')).toEqual([
      '0.0000',
      '-1.0000',
      '0.0000',
      '0.0000',
      '1.0000',
      '0.0000',
      '0.0000',
      '0.0000',
      '0.0000',
      '0.0000',
      '1.0000',
      '0.0000',
      '0.0000',
      '0.0000',
      '0.0000',
      '1.0000',
    ]);
    await expect(readout(page, 'determinant')).toHaveText(
      'Its determinant is 1.0000: every in-between matrix is a rotation.',
    );
    // k₁ and k₂ are the current segment's keys in step 1.
    await expect(page.locator('table.pipe-keys tr.current th')).toHaveText(['q₁', 'q₂']);
  });
  await test.step('a key with a negative dot product is negated for the short way, with a note', async () => {
    await remount(page, './#/pipeline?lang=en');
    await page.getByRole('button', { name: 'A key with the other sign' }).click();
    await expect.poll(async () => (await state(page)).negated).toEqual([false, false, true]);
    await expect(page.locator('[data-flip="2"]')).toHaveText(
      'q₁·q₂ = -0.9239 < 0: q₂ is used as −q₂, the same orientation, so the path between them takes the short way, as slerp does with −q.',
    );
    await expect(page.locator('table.pipe-keys tr[data-key="2"] .pipe-q')).toHaveText(
      '−q₂ = (0.0000, 0.9239, 0.0000, 0.3827)',
    );
    await page.getByRole('button', { name: 'Next key' }).click();
    await page.getByRole('button', { name: 'Next key' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(1);
    await expect(readout(page, 'q')).toHaveText('(0.0000, 0.9239, 0.0000, 0.3827)');
  });
});

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('slerp turns at a constant angular speed to 1e-6 across the segment’s samples; squad does not, and still meets the keys · a key set by axis and angle, and by dragging the gizmo; a key in at t and out again', async ({
  page,
}) => {
  test.setTimeout(60000);
  await test.step('slerp turns at a constant angular speed to 1e-6 across the segment’s samples; squad does not, and still meets the keys', async () => {
    await open(page, './#/pipeline?t=0.5&lang=en');
    const slerp = await state(page);
    expect(slerp.speeds.length).toBeGreaterThan(10);
    expect(spread(slerp.speeds)).toBeLessThan(1e-6);
    await expect(readout(page, 'speed')).toContainText('at every sample, constant');

    await page.getByRole('radio', { name: 'squad' }).check();
    await expect.poll(async () => (await hashParams(page)).get('interp')).toBe('squad');
    const squad = await state(page);
    expect(spread(squad.speeds)).toBeGreaterThan(1e-3);
    expect(squad.q).not.toEqual(slerp.q);
    await expect(readout(page, 'speed')).toContainText('from');
    await page.getByRole('button', { name: 'Next key' }).click();
    await expect.poll(async () => (await state(page)).t).toBe(0.6667);
    expect((await state(page)).q).toEqual((await state(page)).used[2]);
  });
  await test.step('a key set by axis and angle, and by dragging the gizmo; a key in at t and out again', async () => {
    await remount(page, './#/pipeline?t=0.5&lang=en');
    await page.getByRole('radio', { name: 'k₂' }).check();
    await expect(page.locator('.quat-editor > legend')).toHaveText('Quaternion q₂');
    await page.getByRole('radio', { name: 'Axis and angle' }).check();
    await expect.poll(async () => (await hashParams(page)).get('mode')).toBe('axis');
    const editor = page.locator('.quat-editor');
    await typeInto(page, editor.getByLabel('Axis x'), '0', { enter: false });
    await typeInto(page, editor.getByLabel('Axis y'), '1', { enter: false });
    await typeInto(page, editor.getByLabel('Axis z'), '0', { enter: false });
    await typeInto(page, editor.getByLabel('Angle (°)'), '90');
    await expect.poll(async () => (await state(page)).keys[2]).toEqual([0, 0.707107, 0, 0.707107]);
    // A zero axis is no direction: a message, and the key stays.
    await typeInto(page, editor.getByLabel('Axis y'), '0');
    await expect(editor.locator('.quat-message')).toHaveText(
      'An axis of length zero names no direction; kept the last quaternion.',
    );
    expect((await state(page)).keys[2]).toEqual([0, 0.707107, 0, 0.707107]);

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

    // A key in at t = 0.5, with the quaternion there: the motion stays.
    const before = (await state(page)).q;
    await page.getByRole('button', { name: 'Add a key at t' }).click();
    await expect.poll(async () => (await state(page)).keys).toHaveLength(5);
    expect((await state(page)).q).toEqual(before);
    await expect.poll(async () => (await hashParams(page)).get('times')).toBe('0,0.3333,0.5,0.6667,1');
    await page.getByRole('button', { name: 'Remove k₂' }).click();
    await expect.poll(async () => (await state(page)).keys).toHaveLength(4);
  });
});

test('blending the key matrices instead: its determinant falls below 1 in the middle of a segment, and the teapot’s stays 1', async ({
  page,
}) => {
  await open(page, './#/pipeline?t=0.1667&lang=en');
  await page.getByRole('checkbox', { name: /Show the key matrices blended/ }).check();
  await expect.poll(async () => (await hashParams(page)).get('mlerp')).toBe('1');
  const mid = await state(page);
  // Identity to 90° about z, halfway: the 2×2 block averages to ½(1 + R), det = cos²45° = ½.
  expect(mid.lerpedDeterminant).toBeCloseTo(0.5, 3);
  expect(mid.determinant).toBe(1);
  await expect(page.locator('[data-formula="lerped"] .det-entry')).toHaveText('0.5000');
  await expect(readout(page, 'lerped')).toContainText('less than 1');
  await page.getByRole('button', { name: 'Previous key' }).click();
  await expect.poll(async () => (await state(page)).lerpedDeterminant).toBe(1);
  await expect(readout(page, 'lerped')).toContainText('so nearly a rotation that four decimals cannot tell');
});

test('a non-unit key in the URL is normalized with a notice', async ({ page }) => {
  await open(page, './#/pipeline?keys=0,0,0,2;0,0,1,1;1,0,0,0&lang=en');
  await expect(page.locator('.notices .notice')).toContainText('“keys” was not a unit quaternion; normalized');
  const now = await state(page);
  expect(now.keys).toEqual([
    [0, 0, 0, 1],
    [0, 0, 0.707107, 0.707107],
    [1, 0, 0, 0],
  ]);
  await expect(page.locator('table.pipe-keys tbody tr')).toHaveCount(3);
});
