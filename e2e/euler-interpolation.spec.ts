/**
 * What is particular to the Euler-interpolation chapter: the three methods'
 * numbers at t (quaternions, angle from slerp, angular speed, det M), driven
 * by the t slider, Play, the pairs that show the problem, the key fields, the
 * order and the methods shown; slerp's constant speed; the blend's collapse;
 * the sign slerp flips. What every chapter must do (loading clean, idle
 * frames, embed sizes, Korean, hostile URLs, typing into every field, axe,
 * views on the full page, leaks) is the contract spec's.
 */
import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, matrixEntries, typeInto, remount } from './fixtures';

type Q = [number, number, number, number];
interface MethodState {
  q: Q | null;
  off: number | null;
  speed: number | null;
}
interface State {
  t: number;
  order: string;
  from: { x: number; y: number; z: number };
  to: { x: number; y: number; z: number };
  show: string[];
  playing: boolean;
  keys: { p: Q; q: Q; flipped: boolean; theta: number };
  euler: MethodState & { angles: { x: number; y: number; z: number } };
  slerp: MethodState;
  matrix: MethodState & { det: number; correction: number | null };
  speeds: { euler: (number | null)[]; slerp: number[]; matrix: (number | null)[] };
  preset: string | null;
}
const state = (page: Page) => chapterState<State>(page);
const DEFAULT = './#/euler-interpolation?lang=en';

const row = (page: Page, method: string) => page.locator(`.ei-table tr[data-method="${method}"]`);
const cells = (page: Page, method: string) => row(page, method).locator('td');
const caption = (page: Page, method: string) =>
  page.locator(`.viewport-view[data-view="${method}"] .ei-caption-detail`);
const tSlider = (page: Page) => page.locator('input[type="range"][data-key="t"]');
const keyField = (page: Page, key: 'from' | 'to', axis: 'x' | 'y' | 'z') =>
  page.locator(`[data-keyframe="${key}"] input.number-field[data-key="${axis}"]`);

/** The same orientation: q = ±r, componentwise to the 4 decimals shown. */
function expectSameRotation(q: readonly number[] | null, r: readonly number[]) {
  expect(q).not.toBeNull();
  const diff = (sign: number) => Math.max(...q!.map((c, i) => Math.abs(c - sign * r[i]!)));
  expect(Math.min(diff(1), diff(-1)), `${JSON.stringify(q)} vs ±${JSON.stringify(r)}`).toBeLessThanOrEqual(1e-4);
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the detour at t = ½: slerp’s 45° turn about y, the Euler lerp 33.68° off it, the blend at det ½ · slerp’s angular speed is constant to 1e-6 across the samples; the Euler lerp’s and the blend’s are not · at each key every method shows that key’s orientation, and det M = 1 · 170° → −170°: the Euler lerp turns 340° the long way, half a turn from slerp halfway; slerp flips q and says so · across gimbal lock and half a turn apart: the Euler lerp swings 180° off; the blend collapses to “—” · typing a key’s angle moves that key and the URL; a bad entry is refused and the last good value stays · the order and the methods shown are in the URL; a method left out leaves the views, the table and the plots', async ({
  page,
}) => {
  test.setTimeout(210000);
  await test.step('the detour at t = ½: slerp’s 45° turn about y, the Euler lerp 33.68° off it, the blend at det ½', async () => {
    await open(page, DEFAULT);
    await expect(page.locator('.ei-table caption')).toHaveText(
      'Each method at t = 0.5000 (angular speed per unit of t)',
    );
    await expect(cells(page, 'slerp')).toHaveText(['(0.0000, 0.3827, 0.0000, 0.9239)', '0.00°', '90.00°']);
    await expect(cells(page, 'euler').nth(1)).toHaveText('33.68°');
    // The blend's nearest rotation is slerp's pose halfway, read with w ≥ 0; the blend itself has det ½.
    await expect(cells(page, 'matrix')).toHaveText(['(0.0000, 0.3827, 0.0000, 0.9239)', '0.00°', /°$/]);
    await expect(caption(page, 'matrix')).toHaveText('det M = 0.5000');
    await expect(caption(page, 'euler')).toHaveText('33.68° from slerp');
    await expect(page.locator('[data-readout="matrix-note"]')).toContainText('det M = 0.5000');
    // Squashed across y, the axis of the turn from p to q, but still square: the columns stay perpendicular.
    await expect(page.locator('[data-readout="matrix-shape"]')).toContainText(
      'to lengths 0.7071, 1.0000, 0.7071, still perpendicular, because the turn from p to q is about the teapot’s own y axis',
    );
    await expect(page.locator('[data-formula="matrix"] .det-entry').first()).toHaveText('0.5000');
    // The lerped angles halfway, typeset: (45°, 45°, 45°) between (0, 0, 0) and (90°, 90°, 90°).
    await expect(page.locator('[data-formula="euler"] .katex-html .a-entry')).toHaveText([
      '0.00',
      '0.00',
      '0.00',
      '90.00',
      '90.00',
      '90.00',
      '45.00',
      '45.00',
      '45.00',
    ]);
    // M(½) = (I + Ry(90°))/2, entry by entry.
    expect(await matrixEntries(page, '[data-formula="matrix"]')).toEqual([
      '0.5000',
      '0.0000',
      '0.5000',
      '0.0000',
      '1.0000',
      '0.0000',
      '-0.5000',
      '0.0000',
      '0.5000',
    ]);
    const now = await state(page);
    expect(now.matrix.det).toBe(0.5);
    expect(now.euler.off).toBeCloseTo(33.68, 2);
    expect(now.keys.theta).toBe(90);
    expect(now.preset).toBe('detour');
    await expect(page.locator('button[data-preset="detour"]')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.katex-error')).toHaveCount(0);
  });
  await test.step('slerp’s angular speed is constant to 1e-6 across the samples; the Euler lerp’s and the blend’s are not', async () => {
    await remount(page, DEFAULT);
    const { speeds, keys } = await state(page);
    expect(speeds.slerp).toHaveLength(100);
    const spread = (values: readonly (number | null)[]) =>
      Math.max(...values.map(Number)) - Math.min(...values.map(Number));
    expect(spread(speeds.slerp)).toBeLessThan(1e-6);
    expect(speeds.slerp[0]).toBeCloseTo(keys.theta, 6);
    expect(spread(speeds.euler)).toBeGreaterThan(50);
    expect(spread(speeds.matrix)).toBeGreaterThan(20);
    // Moving t moves the dot along slerp's flat line, and the readout keeps saying θ per unit of t.
    await tSlider(page).focus();
    await page.keyboard.press('Home');
    await expect(page.locator('[data-readout="speeds"]')).toContainText('at t = 0.0000');
    await expect(page.locator('[data-readout="speeds"]')).toContainText('slerp 90.00°');
    await expect(cells(page, 'slerp').nth(2)).toHaveText('90.00°');
    expect((await state(page)).slerp.speed).toBe(90);
  });
  await test.step('at each key every method shows that key’s orientation, and det M = 1', async () => {
    await remount(page, DEFAULT);
    const slider = tSlider(page);
    await slider.focus();
    await page.keyboard.press('Home');
    await expect.poll(async () => (await state(page)).t).toBe(0);
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0');
    let now = await state(page);
    for (const method of ['euler', 'slerp', 'matrix'] as const) expectSameRotation(now[method].q, now.keys.p);
    expect(now.matrix.det).toBe(1);
    await expect(caption(page, 'matrix')).toHaveText('det M = 1.0000');
    await page.keyboard.press('End');
    await expect.poll(async () => (await state(page)).t).toBe(1);
    now = await state(page);
    for (const method of ['euler', 'slerp', 'matrix'] as const) expectSameRotation(now[method].q, now.keys.q);
    expect(now.matrix.det).toBe(1);
    // Between the keys the blend is no rotation: its determinant is below 1, lowest in the middle.
    await page.keyboard.press('PageDown');
    await expect.poll(async () => (await state(page)).t).toBeLessThan(1);
    const between = await state(page);
    expect(between.matrix.det).toBeLessThan(1);
    expect(between.matrix.det).toBeGreaterThan(0.5);
  });
  await test.step('170° → −170°: the Euler lerp turns 340° the long way, half a turn from slerp halfway; slerp flips q and says so', async () => {
    await remount(page, DEFAULT);
    await page.getByRole('button', { name: 'Wrapping: 170° → −170°' }).click();
    await expect.poll(async () => (await hashParams(page)).get('from')).toBe('0,40,170');
    expect((await hashParams(page)).get('to')).toBe('0,40,-170');
    await expect(cells(page, 'euler').nth(1)).toHaveText('180.00°');
    await expect(cells(page, 'euler').nth(2)).toHaveText('340.00°');
    await expect(cells(page, 'slerp').nth(2)).toHaveText('20.00°');
    await expect(page.locator('[data-readout="apart"]')).toContainText('20.00° apart');
    const sign = page.locator('[data-readout="sign"]');
    await expect(sign).toHaveAttribute('data-flipped', 'true');
    await expect(sign).toContainText('slerp heads for −q');
    await expect(page.locator('[data-formula="slerp"] .katex-mathml annotation')).toContainText('(-\\mathbf q)');
    // The turn from p to q is about a tilted axis here, so the blend's columns are out of square too.
    await expect(page.locator('[data-readout="matrix-shape"]')).toHaveAttribute('data-shape', 'oblique');
    await expect(page.locator('[data-readout="matrix-shape"]')).toContainText('no longer perpendicular');
    // The sign is the lesson here: at t = 1 slerp shows −q, the Euler lerp q itself — one orientation.
    await tSlider(page).focus();
    await page.keyboard.press('End');
    await expect.poll(async () => (await state(page)).t).toBe(1);
    const now = await state(page);
    expect(now.keys.flipped).toBe(true);
    expect(now.slerp.q).toEqual(now.keys.q.map((c) => (c === 0 ? 0 : -c)));
    expect(now.euler.q).toEqual(now.keys.q);
    expect(now.matrix.q![3]).toBeGreaterThanOrEqual(0);
  });
  await test.step('across gimbal lock and half a turn apart: the Euler lerp swings 180° off; the blend collapses to “—”', async () => {
    await remount(page, DEFAULT);
    await page.getByRole('button', { name: 'Across gimbal lock' }).click();
    await expect.poll(async () => (await hashParams(page)).get('to')).toBe('180,80,-150');
    await expect(cells(page, 'euler').nth(1)).toHaveText('180.00°');
    await expect(page.locator('[data-readout="preset"]')).toContainText('(180°, 80°, −150°)');
    await page.getByRole('button', { name: 'Half a turn apart' }).click();
    await expect.poll(async () => (await hashParams(page)).get('to')).toBe('0,180,0');
    await expect(cells(page, 'matrix')).toHaveText(['—', '—', '—']);
    await expect(caption(page, 'matrix')).toHaveText('det M = 0.0000: collapsed');
    await expect(page.locator('[data-readout="matrix-note"]')).toContainText(
      'collapsed onto a line. R_p followed by any turn about that line is equally near it',
    );
    await expect(page.locator('[data-readout="matrix-shape"]')).toBeHidden();
    await expect(page.locator('[data-formula="nearest"]')).toBeHidden();
    // Here the lerped angles are a plain turn about y: the Euler lerp is slerp.
    await expect(cells(page, 'euler').nth(1)).toHaveText('0.00°');
    expect((await state(page)).matrix.q).toBeNull();
    // A step of t later the blend is a (squashed) rotation again.
    await tSlider(page).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await state(page)).matrix.q).not.toBeNull();
    expect((await state(page)).matrix.det).toBeLessThan(1e-5);
  });
  await test.step('typing a key’s angle moves that key and the URL; a bad entry is refused and the last good value stays', async () => {
    await remount(page, DEFAULT);
    const field = keyField(page, 'to', 'x');
    await typeInto(page, field, '45');
    await expect.poll(async () => (await hashParams(page)).get('to')).toBe('45,90,90');
    await expect(page.locator('[data-readout="key-q"]')).not.toHaveText('q = (0.0000, 0.7071, 0.0000, 0.7071)');
    expect((await state(page)).preset).toBeNull();
    await expect(page.locator('button[data-preset="detour"]')).toHaveAttribute('aria-pressed', 'false');
    await expect(page.locator('[data-readout="preset"]')).toContainText('Your own keys');
    // The halfway angles follow: x is lerped from 0 to 45.
    await expect(page.locator('[data-formula="euler"] .katex-html .a-entry').nth(6)).toHaveText('22.50');
    await typeInto(page, field, 'abc');
    await expect(page.locator('[data-keyframe="to"] .slider-field[data-field="x"] .field-error')).toHaveText(
      'Type a number. Kept 45.00.',
    );
    await typeInto(page, keyField(page, 'from', 'z'), '200');
    await expect(page.locator('[data-keyframe="from"] .slider-field[data-field="z"] .field-error')).toHaveText(
      'Use a value from -180 to 180. Kept 0.00.',
    );
    // The good prefix 20 was applied on the way to 200; the refusal puts 0 back in the next frame's state.
    await expect.poll(async () => (await state(page)).from).toEqual({ x: 0, y: 0, z: 0 });
    expect((await state(page)).to).toEqual({ x: 45, y: 90, z: 90 });
  });
  await test.step('the order and the methods shown are in the URL; a method left out leaves the views, the table and the plots', async () => {
    await remount(page, DEFAULT);
    await page.locator('.segment', { hasText: /^XYZ$/ }).click();
    await expect.poll(async () => (await hashParams(page)).get('order')).toBe('XYZ');
    // In XYZ, (90°, 90°, 90°) is another orientation: Rx·Ry·Rz.
    await expect(cells(page, 'slerp').first()).not.toHaveText('(0.0000, 0.3827, 0.0000, 0.9239)');
    const matrix = page.getByRole('checkbox', { name: 'Matrices, lerped' });
    await matrix.uncheck();
    await expect.poll(async () => (await hashParams(page)).get('show')).toBe('euler,slerp');
    await expect(page.locator('.viewport-view[data-view="matrix"]')).toBeHidden();
    await expect(row(page, 'matrix')).toBeHidden();
    await expect(page.locator('[data-plot="det"]')).toBeHidden();
    await expect(page.locator('[data-plot="speed"] .curve-matrix')).toHaveCount(0);
    await expect(page.locator('[data-plot="speed"] polyline.curve-euler')).not.toHaveCount(0);
    for (const name of ['Euler angles, lerped', 'Quaternions, slerped'])
      await page.getByRole('checkbox', { name }).uncheck();
    await expect(page.locator('.ei-empty')).toBeVisible();
    await expect.poll(async () => (await hashParams(page)).get('show')).toBe('');
    await page.getByRole('checkbox', { name: 'Quaternions, slerped' }).check();
    await expect(page.locator('.ei-empty')).toBeHidden();
    await expect(page.locator('.viewport-view[data-view="slerp"]')).toBeVisible();
  });
});

test('Play runs t to 1, and a change of t by hand stops it', async ({ page }) => {
  await open(page, './#/euler-interpolation?t=0&lang=en');
  const play = page.locator('button[data-action="play"]');
  // What the page says and shows at one moment: whether it plays, and what the button offers.
  const snapshot = () =>
    page.evaluate(() => ({
      playing: (JSON.parse(document.querySelector<HTMLElement>('.chapter')!.dataset.state!) as { playing: boolean })
        .playing,
      label: document.querySelector('[data-action="play"]')!.textContent,
    }));
  await play.click();
  await expect.poll(snapshot).toEqual({ playing: true, label: 'Pause' });
  await expect.poll(async () => (await state(page)).t, { timeout: 20_000 }).toBe(1);
  await expect.poll(snapshot).toEqual({ playing: false, label: 'Play' });
  // From the end it starts over; the slider stops it where it is.
  await play.click();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await tSlider(page).focus();
  await page.keyboard.press('Home');
  await expect.poll(snapshot).toEqual({ playing: false, label: 'Play' });
  expect((await state(page)).t).toBe(0);
});

test('the URL reopens the view: order, keys, t and the methods shown', async ({ page }) => {
  await open(page, './#/euler-interpolation?order=zyx&from=10,20,30&to=-40,50,60&t=0.25&show=slerp,matrix&lang=en');
  const now = await state(page);
  expect(now).toMatchObject({
    order: 'zyx',
    from: { x: 10, y: 20, z: 30 },
    to: { x: -40, y: 50, z: 60 },
    t: 0.25,
    show: ['slerp', 'matrix'],
  });
  await expect(keyField(page, 'to', 'x')).toHaveValue('-40.00');
  await expect(page.locator('input.number-field[data-key="t"]')).toHaveValue('0.2500');
  await expect(row(page, 'euler')).toBeHidden();
  await expect(page.getByRole('checkbox', { name: 'Euler angles, lerped' })).not.toBeChecked();
  // The table's quaternion is the state's, to the digit.
  const q = now.slerp.q!.map((c) => c.toFixed(4).replace(/^-0\.0000$/, '0.0000'));
  await expect(cells(page, 'slerp').first()).toHaveText(`(${q.join(', ')})`);
});

test('in presenter mode at 1280×720, no axis letter lies across a view’s caption', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await open(page, './#/euler-interpolation?present=1&lang=en');
  const overlaps = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.viewport-view')].flatMap((view) => {
        const caption = view.querySelector('.view-caption')!.getBoundingClientRect();
        return [...view.querySelectorAll<HTMLElement>('.axis-label')]
          .filter((label) => label.checkVisibility())
          .map((label) => ({ text: label.textContent, box: label.getBoundingClientRect() }))
          .filter(
            ({ box }) =>
              box.left < caption.right &&
              box.right > caption.left &&
              box.top < caption.bottom &&
              box.bottom > caption.top,
          )
          .map(({ text }) => `${view.getAttribute('data-view')}: ${text}`);
      }),
    );
  await expect(page.locator('.axis-label:visible')).toHaveCount(9);
  expect(await overlaps()).toEqual([]);
});
