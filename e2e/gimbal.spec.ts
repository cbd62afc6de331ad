import { test, expect, open, chapterState, hashParams, matrixEntries, countAnimationFrames, pageOverflow } from './fixtures';

const LOCK = './#/gimbal?order=XYZ&x=30&y=90&z=20&lang=en';
// The lecture's R at β = 90° with α + γ = 50°: [[0, 0, 1], [sin 50°, cos 50°, 0], [−cos 50°, sin 50°, 0]].
const COLLAPSED_50 = ['0.0000', '0.0000', '1.0000', '0.7660', '0.6428', '0.0000', '-0.6428', '0.7660', '0.0000'];
// The same with α + γ = 80°.
const COLLAPSED_80 = ['0.0000', '0.0000', '1.0000', '0.9848', '0.1736', '0.0000', '-0.1736', '0.9848', '0.0000'];
const BADGE = '.gimbal-badge';
const COLLAPSED = '[data-formula="collapsed"]';
const MATRIX = '[data-formula="matrix"]';

type State = { x: number; y: number; z: number; t: number; drive: string; order: string; lock: string; readBack: { x: number; y: number; z: number } };

test('the lecture’s case shows the lock badge and the collapsed matrix with sin 50° and cos 50°', async ({ page }) => {
  await open(page, LOCK);
  await expect(page.locator(BADGE)).toBeVisible();
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
  // The full product gives the same numbers.
  expect(await matrixEntries(page, MATRIX)).toEqual(COLLAPSED_50);
  await expect(page.locator('.gimbal-collapsed-value')).toHaveText(
    'α + γ = 30.00° + 20.00° = 50.00°; sin(α + γ) = sin(50.00°) = 0.7660; cos(α + γ) = cos(50.00°) = 0.6428',
  );
  // Symbolically, the lecture's last line: sin(α+γ) and cos(α+γ) entries.
  await expect(page.locator(`${COLLAPSED} .katex-mathml`)).toContainText('sin');
  await expect(page.locator('[data-text="lock"]')).toHaveText('The outer ring (x) and the inner ring (z) now turn about the same line. α and γ no longer count one by one: only α + γ = 50.00° does.');
  // The turn no ring can make: 1° about the blocked axis needs a 90° jump of α and γ.
  const row = (i: number) => page.locator('[data-table="jump"] tbody tr').nth(i).locator('th, td');
  await expect(row(0)).toHaveText(['α (x)', '30.00°', '-60.00°', '-90.00°']);
  await expect(row(1)).toHaveText(['β (y)', '90.00°', '89.00°', '-1.00°']);
  await expect(row(2)).toHaveText(['γ (z)', '20.00°', '110.00°', '+90.00°']);
  await expect(page.locator('[data-text="blocked"]')).toHaveText('No ring can turn the teapot about the dark axis (0.0000, -0.5000, 0.8660). To turn it just 1° about that axis, the Euler angles must jump: at least 90.00° in the outer angles, whichever way the rig chooses.');
  expect((await chapterState<State>(page)).lock).toBe('locked');
});

test('moving β away from 90° removes the badge: near lock at 89°, free at 60°', async ({ page }) => {
  await open(page, LOCK);
  const beta = page.getByRole('slider', { name: 'β, about y' });
  await beta.focus();
  await page.keyboard.press('ArrowLeft');
  await expect(page.locator('input.number-field[data-key="y"]')).toHaveValue('89.00');
  await expect(page.locator(BADGE)).toHaveText('Near lock: β is 1.00° from 90°');
  await expect(page.locator(BADGE)).toHaveAttribute('data-lock', 'near');
  await expect(page.locator(COLLAPSED)).toBeHidden();
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe('89');
  const field = page.locator('input.number-field[data-key="y"]');
  await field.fill('60');
  await field.press('Enter');
  await expect(page.locator(BADGE)).toBeHidden();
  await expect(page.locator('[data-status="lock"]')).toHaveText('Free: the middle angle β is 30.00° from ±90°, and the three rings turn about three different axes.');
  await expect(page.locator('[data-text="collapsedHint"]')).toHaveText('Not in lock. When β reaches +90°, this matrix depends only on α + γ; at −90°, only on α − γ.');
  expect((await chapterState<State>(page)).lock).toBe('free');
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe('60');
});

test('"Drive into lock" turns β to 90°; then turning α or turning γ gives the same matrix', async ({ page }) => {
  await open(page, './#/gimbal?x=30&y=60&z=20&lang=en');
  await expect(page.locator(BADGE)).toBeHidden();
  await page.getByRole('button', { name: 'Drive into lock (β → 90°)' }).click();
  await expect.poll(async () => (await chapterState<State>(page)).y).toBe(90);
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe('90');
  await expect(page.getByRole('button', { name: 'Drive into lock (β → 90°)' })).toBeDisabled();

  await page.getByRole('button', { name: 'Turn α by +30°' }).click();
  await expect.poll(async () => (await chapterState<State>(page)).x).toBe(60);
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_80);
  const viaAlpha = await matrixEntries(page, MATRIX);

  // A fresh page (a hash-only goto would keep the old chapter on screen for a moment).
  await page.goto('about:blank');
  await open(page, LOCK);
  await page.getByRole('button', { name: 'Turn γ by +30°' }).click();
  await expect.poll(async () => (await chapterState<State>(page)).z).toBe(50);
  expect(await matrixEntries(page, MATRIX)).toEqual(viaAlpha);
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('sin(α + γ) = sin(80.00°) = 0.9848');
});

test('at β = −90° the difference survives, and the inner ring’s button turns the other way', async ({ page }) => {
  await open(page, './#/gimbal?order=XYZ&x=30&y=-90&z=20&lang=en');
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('.gimbal-collapsed-value')).toHaveText(
    'α − γ = 30.00° − 20.00° = 10.00°; sin(α − γ) = sin(10.00°) = 0.1736; cos(α − γ) = cos(10.00°) = 0.9848',
  );
  expect(await matrixEntries(page, COLLAPSED)).toEqual(['0.0000', '0.0000', '-1.0000', '-0.1736', '0.9848', '0.0000', '0.9848', '0.1736', '0.0000']);
  await expect(page.getByRole('button', { name: 'Turn γ by -30°' })).toBeVisible();
});

test('every order: in YXZ the angle about x locks and β − γ survives; xyz is built as ZYX', async ({ page }) => {
  await open(page, './#/gimbal?order=YXZ&x=90&y=70&z=20&lang=en');
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('[data-ring="0"]')).toHaveText('Outermost ring: about the fixed world y axis, β = 70.00°');
  await expect(page.locator('[data-ring="1"]')).toContainText('Middle ring: about x');
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('β − γ = 70.00° − 20.00° = 50.00°; sin(β − γ) = sin(50.00°) = 0.7660');
  await expect(page.getByRole('button', { name: 'Drive into lock (α → 90°)' })).toBeDisabled();
  // y = 90 locks XYZ but not YXZ.
  await page.locator('[data-control="gimbal-order"] label', { hasText: /^XYZ$/ }).click();
  await expect(page.locator(BADGE)).toBeHidden();
  await expect.poll(async () => (await hashParams(page)).get('order')).toBe(null);
  await page.locator('[data-control="gimbal-order"] label', { hasText: /^xyz$/ }).click();
  await expect(page.locator('[data-ring="0"]')).toHaveText('Outermost ring: about the fixed world z axis, γ = 20.00°');
  await expect(page.locator('[data-note="extrinsic"]')).toHaveText('xyz turns about the fixed world axes. It is the same matrix Rz·Ry·Rx as ZYX, so the rig is built as ZYX: the outermost ring is still the leftmost factor.');
  await expect.poll(async () => (await hashParams(page)).get('order')).toBe('xyz');
  // In lock, a lowercase order's read-back says where SciPy's rule differs.
  await page.goto('about:blank');
  await open(page, './#/gimbal?order=xyz&x=10&y=-90&z=40&lang=en');
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('[data-table="readback"] caption')).toHaveText(
    'The Euler angles read back from q (quatToEuler reports gimbal lock and sets the innermost angle to 0): SciPy reads a lowercase order the other way round in lock: it would set the outermost angle, γ, to 0 instead.',
  );
  await expect(page.locator('[data-table="readback"] tbody td')).toHaveText(['0.00°', '-90.00°', '50.00°']);
});

test('the quaternion slerps smoothly through the lock while the Euler angles read back jump', async ({ page }) => {
  await open(page, `${LOCK}&drive=quat&t=0.49`);
  const readBack = page.locator('[data-table="readback"] tbody td');
  await expect(readBack).toHaveText(['120.00°', '89.10°', '-70.00°']);
  await expect(page.locator(BADGE)).toHaveAttribute('data-lock', 'near');
  const t = page.locator('input.number-field[data-key="t"]');
  await t.fill('0.5');
  await t.press('Enter');
  await expect(readBack).toHaveText(['50.00°', '90.00°', '0.00°']);
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await t.fill('0.51');
  await t.press('Enter');
  await expect(readBack).toHaveText(['-60.00°', '89.10°', '110.00°']);
  // The chart's samples: the quaternion's step is constant, the outer Euler angles' is not.
  await expect(page.locator('[data-text="chart"]')).toHaveText('The quaternion turns the same 0.50° from one sample to the next. The outer Euler angles change by as much as 110.00° between two samples: a jump at the lock, a fast swing near it.');
  await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.51');

  // Played from the start, it ends at t = 1 with the quaternion driving.
  await page.getByRole('button', { name: 'Slerp through this pose' }).click();
  await expect.poll(async () => (await chapterState<State>(page)).t, { timeout: 15_000 }).toBe(1);
  await expect(readBack).toHaveText(['-60.00°', '45.00°', '110.00°']);
  expect((await chapterState<State>(page)).drive).toBe('quat');
  await page.getByRole('button', { name: 'Back to the Euler angles' }).click();
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect.poll(async () => (await hashParams(page)).get('drive')).toBe(null);
});

test('dragging the quaternion view turns the teapot, and the rig follows with the angles read back', async ({ page }) => {
  await open(page, './#/gimbal?x=0&y=0&z=0&lang=en');
  const view = page.locator('.viewport-view[data-view="quat"]');
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => {
    const s = await chapterState<State>(page);
    return Math.abs(s.x) + Math.abs(s.y) + Math.abs(s.z);
  }).toBeGreaterThan(10);
  const s = await chapterState<State>(page);
  expect(s.drive).toBe('euler');
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe(String(s.y));
});

test('bad URL values get a notice and the defaults; a bad typed angle keeps the last good one', async ({ page }) => {
  await open(page, './#/gimbal?order=abc&y=200&drive=fly&lang=en');
  const status = page.getByRole('status').first();
  await expect(status).toContainText('“order” could not use “abc”; showing XYZ instead.');
  await expect(status).toContainText('“y” = 200 is out of range; clamped to 180.');
  await expect(status).toContainText('“drive” could not use “fly”');
  expect(await chapterState<State>(page)).toMatchObject({ order: 'XYZ', y: 180, drive: 'euler' });
  const field = page.locator('input.number-field[data-key="x"]');
  await field.fill('ninety');
  await field.press('Enter');
  await expect(page.locator('[data-field="x"] .field-error')).toHaveText('Type a number. Kept 30.00.');
  expect((await chapterState<State>(page)).x).toBe(30);
});

test('an untouched page requests no animation frames; play=1 drives into lock and stops', async ({ page }) => {
  await open(page, LOCK);
  await page.waitForTimeout(800);
  expect(await countAnimationFrames(page, 2000)).toBe(0);
  await page.goto('about:blank');
  await open(page, './#/gimbal?x=30&y=80&z=20&play=1&lang=en');
  await expect.poll(async () => (await chapterState<State>(page)).y).toBe(90);
  await page.waitForTimeout(300);
  expect(await countAnimationFrames(page, 1500)).toBe(0);
});

test('Korean: the badge, the headings and the same numbers', async ({ page }) => {
  await open(page, './#/gimbal?order=XYZ&x=30&y=90&z=20&lang=ko');
  await expect(page.locator(BADGE)).toHaveText('짐벌 락');
  await expect(page.locator('h1')).toHaveText('짐벌 락');
  await expect(page.getByRole('heading', { name: '락에서 줄어든 행렬' })).toBeVisible();
  await expect(page.getByRole('button', { name: '락으로 보내기 (β → 90°)' })).toBeDisabled();
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('sin(α + γ) = sin(50.00°) = 0.7660');
  await expect(page.locator('[data-text="lock"]')).toContainText('α + γ = 50.00°만 남습니다');
});

for (const size of [{ width: 640, height: 400 }, { width: 320, height: 240 }]) {
  test(`embed ${size.width}×${size.height}: the rig fills the frame with its badge, no scrollbars`, async ({ page }) => {
    await page.setViewportSize(size);
    await open(page, './?embed=1#/gimbal?order=XYZ&x=30&y=90&z=20&view=rig&lang=en');
    await expect(page.locator('.app-header')).toHaveCount(0);
    await expect(page.locator('.chapter-prose')).toHaveCount(0);
    await expect(page.locator('.viewport-view[data-view="quat"]')).toBeHidden();
    await expect(page.locator(BADGE)).toBeVisible();
    const box = (await page.locator('.viewport').boundingBox())!;
    expect(box.width).toBeGreaterThan(size.width * 0.9);
    expect(box.height).toBeGreaterThan(size.height * 0.75);
    expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
    await page.getByText('Controls').click();
    await expect(page.getByRole('slider', { name: 'β, about y' })).toBeVisible();
  });
}

test('embed view switch: the quaternion view alone, then both', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './#/gimbal?embed=1&view=quat&lang=en');
  await expect(page.locator('.viewport-view[data-view="rig"]')).toBeHidden();
  await expect(page.locator('.viewport-view[data-view="quat"]')).toBeVisible();
  await page.locator('.view-switch label', { hasText: 'Both' }).click();
  await expect(page.locator('.viewport-view[data-view="rig"]')).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
});
