/**
 * What is particular to the gimbal chapter: the lecture's numbers in and out
 * of lock, its animations (drive into lock, the turns, the slerp) and how
 * input stops them, dragging the quaternion view, and its embed views. What
 * every chapter must do (loading clean, idle frames, embed sizes, Korean,
 * hostile URLs, typing into every field, axe, views on the full page, leaks)
 * is the contract spec's.
 */
import type { Page } from '@playwright/test';
import {
  test,
  expect,
  open,
  chapterState,
  hashParams,
  matrixEntries,
  countAnimationFrames,
  typeInto as typeIntoField,
  remount,
} from './fixtures';

const LOCK = './#/gimbal?order=XYZ&x=30&y=90&z=20&lang=en';
// The lecture's R at β = 90° with α + γ = 50°: [[0, 0, 1], [sin 50°, cos 50°, 0], [−cos 50°, sin 50°, 0]].
const COLLAPSED_50 = ['0.0000', '0.0000', '1.0000', '0.7660', '0.6428', '0.0000', '-0.6428', '0.7660', '0.0000'];
// The same with α + γ = 80°.
const COLLAPSED_80 = ['0.0000', '0.0000', '1.0000', '0.9848', '0.1736', '0.0000', '-0.1736', '0.9848', '0.0000'];
const BADGE = '.gimbal-badge';
const COLLAPSED = '[data-formula="collapsed"]';
const MATRIX = '[data-formula="matrix"]';

type State = {
  x: number;
  y: number;
  z: number;
  t: number;
  drive: string;
  order: string;
  view: string;
  lock: string;
  playing: boolean;
};
const state = (page: Page) => chapterState<State>(page);

/** Types a value into the number field of a state key, key by key as a student does, and commits it with Enter. */
const typeInto = (page: Page, key: string, text: string) =>
  typeIntoField(page, page.locator(`input.number-field[data-key="${key}"]`), text);

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the lecture’s case shows the lock badge and the collapsed matrix with sin 50° and cos 50° · moving β away from 90° removes the badge: near lock at 89°, free at 60° · a bad typed angle or t keeps the last good one, with a message · the quaternion view says what its red rings and teal line are, for the order’s axes; the shared line is labelled in lock', async ({
  page,
}) => {
  test.setTimeout(120000);
  await test.step('the lecture’s case shows the lock badge and the collapsed matrix with sin 50° and cos 50°', async () => {
    await open(page, LOCK);
    await expect(page.locator(BADGE)).toBeVisible();
    await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
    expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
    // The full product gives the same numbers, after the lecture's R = Rx(α) Ry(β) Rz(γ) = Rx(30.00°) Ry(90.00°) Rz(20.00°).
    expect(await matrixEntries(page, MATRIX)).toEqual(COLLAPSED_50);
    await expect(page.locator(`${MATRIX} .katex-mathml annotation`)).toContainText(
      'R &= R_x(\\alpha)\\,R_y(\\beta)\\,R_z(\\gamma) \\\\ &= R_x(30.00^\\circ)\\,R_y(90.00^\\circ)\\,R_z(20.00^\\circ)',
    );
    await expect(page.locator('.gimbal-collapsed-value')).toHaveText(
      'α + γ = 30.00° + 20.00° = 50.00°; sin(α + γ) = sin(50.00°) = 0.7660; cos(α + γ) = cos(50.00°) = 0.6428',
    );
    // Symbolically, the lecture's last line: sin(α+γ) and cos(α+γ) entries.
    await expect(page.locator(`${COLLAPSED} .katex-mathml`)).toContainText('sin');
    await expect(page.locator('[data-text="lock"]')).toHaveText(
      'The outer ring (x) and the inner ring (z) now turn about the same line. α and γ no longer count one by one: only α + γ = 50.00° does.',
    );
    // The turn no ring can make: 1° about the blocked axis needs a 90° jump of α and γ.
    const row = (i: number) => page.locator('[data-table="jump"] tbody tr').nth(i).locator('th, td');
    await expect(row(0)).toHaveText(['α (x)', '30.00°', '-60.00°', '-90.00°']);
    await expect(row(1)).toHaveText(['β (y)', '90.00°', '89.00°', '-1.00°']);
    await expect(row(2)).toHaveText(['γ (z)', '20.00°', '110.00°', '+90.00°']);
    await expect(page.locator('[data-text="blocked"]')).toHaveText(
      'No ring can turn the teapot about the axis marked by an arrow in the rig, (0.0000, -0.5000, 0.8660). To turn it just 1° about that axis, the Euler angles must jump: at least 90.00° in the outermost or innermost angle, whichever way the rig chooses.',
    );
    expect(await state(page)).toMatchObject({ lock: 'locked', playing: false });
  });
  await test.step('moving β away from 90° removes the badge: near lock at 89°, free at 60°', async () => {
    await remount(page, LOCK);
    const beta = page.getByRole('slider', { name: 'β, about y' });
    await beta.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(page.locator('input.number-field[data-key="y"]')).toHaveValue('89.00');
    await expect(page.locator(BADGE)).toHaveText('Near lock: β is 1.00° from 90°');
    await expect(page.locator(BADGE)).toHaveAttribute('data-lock', 'near');
    await expect(page.locator(COLLAPSED)).toBeHidden();
    await expect.poll(async () => (await hashParams(page)).get('y')).toBe('89');
    await typeInto(page, 'y', '60');
    await expect(page.locator(BADGE)).toBeHidden();
    await expect(page.locator('[data-status="lock"]')).toHaveText(
      'Free: the middle angle β is 30.00° from ±90°, and the three rings turn about three different axes.',
    );
    await expect(page.locator('[data-text="collapsedHint"]')).toHaveText(
      'Not in lock. When β reaches +90°, this matrix depends only on α + γ; at −90°, only on α − γ.',
    );
    await expect.poll(async () => (await state(page)).lock).toBe('free');
    await expect.poll(async () => (await hashParams(page)).get('y')).toBe('60');
    // Out of lock every ring has its own label again (drawn once the rig is back in sight: the field was below it).
    await page.locator('.viewport-view[data-view="rig"]').scrollIntoViewIfNeeded();
    // (In the order they were first drawn: the outer and inner labels joined the page after the middle one.)
    await expect
      .poll(async () => (await page.locator('.ring-label:visible').allTextContents()).sort())
      .toEqual(['x · α', 'y · β', 'z · γ']);
  });
  await test.step('a bad typed angle or t keeps the last good one, with a message', async () => {
    await remount(page, LOCK);
    await typeInto(page, 'x', 'ninety');
    await expect(page.locator('[data-field="x"] .field-error')).toHaveText('Type a number. Kept 30.00.');
    await typeInto(page, 't', '2');
    await expect(page.locator('[data-field="t"] .field-error')).toHaveText('Use a value from 0 to 1. Kept 0.0000.');
    expect(await state(page)).toMatchObject({ x: 30, t: 0, drive: 'euler' });
    expect(await matrixEntries(page, MATRIX)).toEqual(COLLAPSED_50);
  });
  await test.step('the quaternion view says what its red rings and teal line are, for the order’s axes; the shared line is labelled in lock', async () => {
    await remount(page, LOCK);
    const legend = page.locator('[data-view="quat"] [data-text="legend"]');
    await expect(legend.locator('.gimbal-key-lock')).toHaveText(
      'Red rings: the rig locks when Z points at one, along ±x',
    );
    await expect(legend.locator('.gimbal-key-trace')).toHaveText('Teal line: where Z goes along the slerp');
    // In lock the rig names the one line the outer and inner axes now share, in three short lines, in place of the
    // two rings' own labels, which would stand on one spot.
    await expect(page.locator('.gimbal-lost-label span')).toHaveText(['x · α ≡', 'z · γ', 'one axis']);
    await expect(page.locator('.ring-label:visible')).toHaveText(['y · β']);
    // "Turn α by +30°" keeps the lock (and the label) while the outer ring turns.
    await page.getByRole('button', { name: 'Turn α by +30°' }).click();
    await expect.poll(async () => (await state(page)).x).toBe(60);
    await expect(page.locator('.gimbal-lost-label span')).toHaveText(['x · α ≡', 'z · γ', 'one axis']);
    // In YXZ the outermost ring turns about y and the innermost about z: the legend follows.
    await page.locator('[data-control="gimbal-order"] label', { hasText: /^YXZ$/ }).click();
    await expect(legend.locator('.gimbal-key-lock')).toHaveText(
      'Red rings: the rig locks when Z points at one, along ±y',
    );
  });
});

test('"Drive into lock" turns β to 90°; then turning α or turning γ gives the same matrix', async ({ page }) => {
  await open(page, './#/gimbal?x=30&y=60&z=20&lang=en');
  await expect(page.locator(BADGE)).toBeHidden();
  await page.getByRole('button', { name: 'Drive into lock (β → 90°)' }).click();
  await expect.poll(async () => (await state(page)).y).toBe(90);
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe('90');
  await expect(page.getByRole('button', { name: 'Drive into lock (β → 90°)' })).toBeDisabled();
  expect((await state(page)).playing).toBe(false);

  await page.getByRole('button', { name: 'Turn α by +30°' }).click();
  await expect.poll(async () => (await state(page)).x).toBe(60);
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_80);
  const viaAlpha = await matrixEntries(page, MATRIX);

  // A fresh page (a hash-only goto would keep the old chapter on screen for a moment).
  await page.goto('about:blank');
  await open(page, LOCK);
  await page.getByRole('button', { name: 'Turn γ by +30°' }).click();
  await expect.poll(async () => (await state(page)).z).toBe(50);
  expect(await matrixEntries(page, MATRIX)).toEqual(viaAlpha);
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('sin(α + γ) = sin(80.00°) = 0.9848');
});

test('a playing drive shows Stop; Stop leaves β where it is, and a slider moved while the slerp plays stops it', async ({
  page,
}) => {
  await open(page, './#/gimbal?x=30&y=-90&z=20&lang=en');
  // 180° at 50°/s: 3.6 s, time enough to stop it part way.
  await page.getByRole('button', { name: 'Drive into lock (β → 90°)' }).click();
  const stop = page.getByRole('button', { name: 'Stop' });
  await expect(stop).toBeVisible();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await expect.poll(async () => (await state(page)).y).toBeGreaterThan(-80);
  await stop.click();
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  await expect(page.getByRole('button', { name: 'Drive into lock (β → 90°)' })).toBeEnabled();
  const stopped = (await state(page)).y;
  expect(stopped).toBeLessThan(90);
  await page.waitForTimeout(300);
  expect((await state(page)).y).toBe(stopped);
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe(String(stopped));

  // The slerp plays with the quaternion driving; a student's slider hands the rig back to the Euler angles.
  await page.getByRole('button', { name: 'Slerp through this pose' }).click();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  expect((await state(page)).drive).toBe('quat');
  await expect(page.getByRole('button', { name: 'Stop' })).toBeVisible();
  await page.getByRole('slider', { name: 'α, about x' }).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  expect(await state(page)).toMatchObject({ drive: 'euler', x: 31 });
  await expect(page.getByRole('button', { name: 'Slerp through this pose' })).toBeVisible();
  const t = (await state(page)).t;
  expect(t).toBeGreaterThan(0);
  expect(t).toBeLessThan(1);
  await page.waitForTimeout(300);
  expect((await state(page)).t).toBe(t);
});

test('at β = −90° the difference survives, and the inner ring’s button turns the other way', async ({ page }) => {
  await open(page, './#/gimbal?order=XYZ&x=30&y=-90&z=20&lang=en');
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('.gimbal-collapsed-value')).toHaveText(
    'α − γ = 30.00° − 20.00° = 10.00°; sin(α − γ) = sin(10.00°) = 0.1736; cos(α − γ) = cos(10.00°) = 0.9848',
  );
  expect(await matrixEntries(page, COLLAPSED)).toEqual([
    '0.0000',
    '0.0000',
    '-1.0000',
    '-0.1736',
    '0.9848',
    '0.0000',
    '0.9848',
    '0.1736',
    '0.0000',
  ]);
  await page.getByRole('button', { name: 'Turn γ by -30°' }).click();
  await expect.poll(async () => (await state(page)).z).toBe(-10);
  // α − γ went up by 30°, as turning α by +30° would have done.
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('α − γ = 30.00° − (-10.00°) = 40.00°');
});

test('every order: in YXZ the angle about x locks and β − γ survives; xyz is built as ZYX', async ({ page }) => {
  await open(page, './#/gimbal?order=YXZ&x=90&y=70&z=20&lang=en');
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('[data-ring="0"]')).toHaveText('Outermost ring: about the fixed world y axis, β = 70.00°');
  await expect(page.locator('[data-ring="1"]')).toContainText('Middle ring: about x');
  await expect(page.locator('.gimbal-collapsed-value')).toContainText(
    'β − γ = 70.00° − 20.00° = 50.00°; sin(β − γ) = sin(50.00°) = 0.7660',
  );
  await expect(page.getByRole('button', { name: 'Drive into lock (α → 90°)' })).toBeDisabled();
  // y = 90 locks XYZ but not YXZ.
  await page.locator('[data-control="gimbal-order"] label', { hasText: /^XYZ$/ }).click();
  await expect(page.locator(BADGE)).toBeHidden();
  await expect.poll(async () => (await hashParams(page)).get('order')).toBe(null);
  await page.locator('[data-control="gimbal-order"] label', { hasText: /^xyz$/ }).click();
  await expect(page.locator('[data-ring="0"]')).toHaveText('Outermost ring: about the fixed world z axis, γ = 20.00°');
  await expect(page.locator('[data-note="extrinsic"]')).toHaveText(
    'xyz turns about the fixed world axes. It is the same matrix Rz·Ry·Rx as ZYX, so the rig is built as ZYX: the outermost ring is still the leftmost factor.',
  );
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
  await expect(page.locator('.viewport-view[data-view="rig"] .view-caption')).toHaveText('XYZ · read back from q');
  await typeInto(page, 't', '0.5');
  await expect(readBack).toHaveText(['50.00°', '90.00°', '0.00°']);
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await typeInto(page, 't', '0.51');
  await expect(readBack).toHaveText(['-60.00°', '89.10°', '110.00°']);
  // The chart's samples: the quaternion's step is constant, the outer Euler angles' is not.
  await expect(page.locator('[data-text="chart"]')).toHaveText(
    'The quaternion turns the same 0.50° from one sample to the next. The outermost and innermost Euler angles change by as much as 110.00° between two samples: a jump at the lock, a fast swing near it.',
  );
  await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.51');

  // Played from there, it ends at t = 1 with the quaternion driving.
  await page.getByRole('button', { name: 'Slerp through this pose' }).click();
  await expect.poll(async () => (await state(page)).t, { timeout: 15_000 }).toBe(1);
  await expect(readBack).toHaveText(['-60.00°', '45.00°', '110.00°']);
  expect(await state(page)).toMatchObject({ drive: 'quat', playing: false });
  await page.getByRole('button', { name: 'Back to the Euler angles' }).click();
  await expect(page.locator(BADGE)).toHaveText('Gimbal lock');
  await expect(page.locator('.viewport-view[data-view="rig"] .view-caption')).toHaveText('XYZ · Euler angles');
  await expect.poll(async () => (await hashParams(page)).get('drive')).toBe(null);
});

test('dragging the quaternion view turns the teapot, and the rig follows with the angles read back', async ({
  page,
}) => {
  await open(page, './#/gimbal?x=0&y=0&z=0&lang=en');
  const view = page.locator('.viewport-view[data-view="quat"]');
  // Below the header (which grows with the chapters) the view may start low on a small screen: bring it into sight first.
  await view.scrollIntoViewIfNeeded();
  const box = (await view.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  await expect
    .poll(async () => {
      const s = await state(page);
      return Math.abs(s.x) + Math.abs(s.y) + Math.abs(s.z);
    })
    .toBeGreaterThan(10);
  const s = await state(page);
  expect(s.drive).toBe('euler');
  await expect.poll(async () => (await hashParams(page)).get('y')).toBe(String(s.y));
});

test('play=1 drives into lock and stops', async ({ page }) => {
  await open(page, './#/gimbal?x=30&y=80&z=20&play=1&lang=en');
  await expect.poll(async () => (await state(page)).y).toBe(90);
  expect((await state(page)).playing).toBe(false);
  await page.waitForTimeout(300);
  expect(await countAnimationFrames(page, 1500)).toBe(0);
});

test('Korean: the badge, the headings and the same numbers', async ({ page }) => {
  await open(page, './#/gimbal?order=XYZ&x=30&y=90&z=20&lang=ko');
  await expect(page.locator(BADGE)).toHaveText('짐벌 락');
  await expect(page.locator('h1')).toHaveText('짐벌 락');
  await expect(page.getByRole('heading', { name: '락에서 단순해진 행렬' })).toBeVisible();
  await expect(page.getByRole('heading', { name: '자유도 하나가 사라지는 이유' })).toBeVisible();
  await expect(page.getByRole('button', { name: '락으로 보내기 (β → 90°)' })).toBeDisabled();
  expect(await matrixEntries(page, COLLAPSED)).toEqual(COLLAPSED_50);
  await expect(page.locator('.gimbal-collapsed-value')).toContainText('sin(α + γ) = sin(50.00°) = 0.7660');
  await expect(page.locator('[data-text="lock"]')).toContainText('α + γ = 50.00°만 남습니다');
});

test('embed view=rig: the rig alone with its badge; the controls drawer scrolls to the slerp’s chart and to its end', async ({
  page,
}) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './?embed=1#/gimbal?order=XYZ&x=30&y=90&z=20&view=rig&lang=en');
  await expect(page.locator('.viewport-view[data-view="quat"]')).toBeHidden();
  await expect(page.locator('.viewport-view[data-view="rig"]')).toBeVisible();
  await expect(page.locator('.chapter-gimbal')).toHaveAttribute('data-view', 'rig');
  await expect(page.locator(BADGE)).toBeVisible();
  await page.getByText('Controls').click();
  await expect(page.getByRole('button', { name: 'Drive into lock (β → 90°)' })).toBeVisible();
  // The drawer's content scrolls within it, with the wheel: the chart at the end can be reached, and the view stays.
  await page.locator('.drawer-content').hover();
  await expect
    .poll(async () => {
      await page.mouse.wheel(0, 600);
      return page.locator('.drawer-content').evaluate((e) => e.scrollTop + e.clientHeight >= e.scrollHeight - 1);
    })
    .toBe(true);
  // The end is the code lens; the chart is reached on the way back up (a wheel step at a time, each measured
  // after the next frame, so that a busy machine's late scroll is not read as the page's).
  await expect(page.locator('.code-lens')).toBeInViewport();
  await expect
    .poll(
      async () => {
        await page.mouse.wheel(0, -150);
        return page.locator('.gimbal-chart').evaluate(
          (chart) =>
            new Promise<boolean>((resolve) =>
              requestAnimationFrame(() => {
                const box = chart.getBoundingClientRect();
                resolve(box.top >= 0 && box.bottom <= innerHeight);
              }),
            ),
        );
      },
      { timeout: 20_000 },
    )
    .toBe(true);
  const view = (await page.locator('.viewport').boundingBox())!;
  expect(view.x).toBe(0);
  expect(view.y).toBe(0);
});

test('embed view switch: the quaternion view alone, then both', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './#/gimbal?embed=1&view=quat&lang=en');
  await expect(page.locator('.viewport-view[data-view="rig"]')).toBeHidden();
  await expect(page.locator('.viewport-view[data-view="quat"]')).toBeVisible();
  await page.locator('.view-switch label', { hasText: 'Both' }).click();
  await expect(page.locator('.viewport-view[data-view="rig"]')).toBeVisible();
  await expect(page.locator('.chapter-gimbal')).toHaveAttribute('data-view', 'both');
  await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
  expect((await state(page)).view).toBe('both');
});

test('in lock in a 320×240 frame showing both views, the shared line names both rings, whole inside the rig view', async ({
  page,
}) => {
  await page.setViewportSize({ width: 320, height: 240 });
  await open(page, './?embed=1#/gimbal?x=30&y=90&z=20&lang=en');
  const label = page.locator('.gimbal-lost-label');
  await expect(label.locator('span:visible')).toHaveText(['x · α ≡', 'z · γ']);
  // A label first shown is placed again once it is on the page and can be measured: its left edge was off the view.
  const view = (await page.locator('.viewport-view[data-view="rig"]').boundingBox())!;
  const box = (await label.boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(view.x);
  expect(box.x + box.width).toBeLessThanOrEqual(view.x + view.width);
});
