import { test, expect, open, chapterState, hashParams, countAnimationFrames, typeInto, remount } from './fixtures';
import { f4 } from '../tests/helpers/lecture';
import type { Locator, Page } from '@playwright/test';
import { stereographicUnproject } from '../src/math/sphere';
import meta from '../src/chapters/slerp/meta';

// What every chapter is checked for (loads clean, idle frames, embed sizes, Korean, hostile URLs, typing into
// every slider, axe, the full page with each view=, enter/leave cycles) is the contract spec's; this is the
// slerp chapter's own behaviour. Every test names `problems`, so the fixture's checks run for it.

interface SlerpState {
  t: number;
  s: number[];
  l1: number;
  l2: number;
  long: boolean;
  flipped: boolean;
  farSide: boolean;
  linearFallback: boolean;
  poleUsed: number[];
  teapotQuat: number[];
  circleS: number[];
  playing: boolean;
  view: string;
}

const ISSUE = './#/slerp?p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5';
/** p = 1, q = 240° about z: p·q = −½. */
const FAR = './#/slerp?q=0,0,0.866025,-0.5&t=0.5';

const sText = (s: readonly number[]) => `(${s.map(f4).join(', ')})`;
const state = (page: Page) => chapterState<SlerpState>(page);

async function readout(page: Page, name: string) {
  return (await page.locator(`[data-readout="${name}"]`).textContent()) ?? '';
}
async function teapotQuat(page: Page): Promise<string> {
  return (await page.locator('.viewport-view[data-view="teapot"]').getAttribute('data-teapot-quat')) ?? '';
}
/** Moves the t slider (a range input: set as a drag would). */
async function setT(page: Page, value: number) {
  await page.locator('input[type="range"][data-key="t"]').fill(String(value));
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the issue’s URL shows s = (0, 0.3827, 0, 0.9239) with l1 = l2 in every view · moving t moves s in the readout, the state, the teapot and the URL; a bad typed t keeps the last good one · scrubbing along the arc of the circle sets t', async ({
  page,
}) => {
  test.setTimeout(90000);
  await test.step('the issue’s URL shows s = (0, 0.3827, 0, 0.9239) with l1 = l2 in every view', async () => {
    await open(page, `${ISSUE}&lang=en`);
    await expect(page.locator('[data-readout="s"]')).toHaveText('(0.0000, 0.3827, 0.0000, 0.9239)');
    const now = await state(page);
    expect(now.s).toEqual([0, 0.3827, 0, 0.9239]);
    expect(now.l1).toBe(now.l2);
    expect(now.l1).toBe(0.5412);
    // The proof typesets the same numbers: l1 and l2 and the column of s.
    await expect(page.locator('[data-formula="proof"] .katex-html .l-entry')).toHaveText(['0.5412', '0.5412']);
    await expect(page.locator('[data-formula="sum"] .katex-html .s-entry')).toHaveText([
      '0.0000',
      '0.3827',
      '0.0000',
      '0.9239',
    ]);
    await expect(page.locator('[data-readout="coefficients"]')).toHaveText('φ = 45.00° · l₁ = 0.5412 · l₂ = 0.5412');
    // The great circle puts s at angle φt = 22.5°, the teapot uses s itself.
    const sDot = page.locator('.slerp-circle [data-role="s"]');
    await expect(sDot).toHaveAttribute('data-x', f4(Math.cos(Math.PI / 8)));
    await expect(sDot).toHaveAttribute('data-y', f4(Math.sin(Math.PI / 8)));
    expect(await teapotQuat(page)).toBe('0.0000,0.3827,0.0000,0.9239');
    await expect(page.locator('.katex-error')).toHaveCount(0);
  });
  await test.step('moving t moves s in the readout, the state, the teapot and the URL; a bad typed t keeps the last good one', async () => {
    await remount(page, `${ISSUE}&lang=en`);
    await setT(page, 0.25);
    // 90° about y at t = ¼ is 22.5° about y: (0, sin 11.25°, 0, cos 11.25°).
    const expected = [0, Math.sin(Math.PI / 16), 0, Math.cos(Math.PI / 16)];
    await expect(page.locator('[data-readout="s"]')).toHaveText(sText(expected));
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.25');
    await expect.poll(async () => (await state(page)).s).toEqual(expected.map((v) => Number(f4(v))));
    expect(await teapotQuat(page)).toBe(expected.map(f4).join(','));
    // l1 ≠ l2 now: sin(33.75°)/sin 45° and sin(11.25°)/sin 45°.
    await expect(page.locator('[data-formula="proof"] .katex-html .l-entry')).toHaveText([
      f4(Math.sin((33.75 * Math.PI) / 180) / Math.SQRT1_2),
      f4(Math.sin((11.25 * Math.PI) / 180) / Math.SQRT1_2),
    ]);
    // Typed key by key: a good value is taken as it is typed, one out of range gets a message on Enter and t stays.
    const field = page.locator('input.number-field[data-key="t"]');
    await typeInto(page, field, '0.75', { enter: false });
    await expect.poll(async () => (await state(page)).t).toBe(0.75);
    await page.keyboard.press('Enter');
    await expect(page.locator('[data-readout="coefficients"]')).toContainText(
      `l₂ = ${f4(Math.sin((33.75 * Math.PI) / 180) / Math.SQRT1_2)}`,
    );
    await typeInto(page, field, '2');
    await expect(page.locator('.slider-field[data-field="t"] .field-error')).toHaveText(
      'Use a value from 0 to 1. Kept 0.7500.',
    );
    expect((await state(page)).t).toBe(0.75);
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.75');
  });
  await test.step('scrubbing along the arc of the circle sets t', async () => {
    await remount(page, `${ISSUE}&lang=en`);
    // Drag from p towards q: p is at angle 0, q at 45°; let go at about 36° (t ≈ 0.8).
    await page.locator('svg.slerp-circle').scrollIntoViewIfNeeded();
    const box = (await page.locator('svg.slerp-circle').boundingBox())!;
    const circle = (await page.locator('svg.slerp-circle circle.great-circle').boundingBox())!;
    const cx = circle.x + circle.width / 2,
      cy = circle.y + circle.height / 2,
      r = circle.width / 2;
    expect(box.width).toBeGreaterThan(100);
    await page.mouse.move(cx + r, cy);
    await page.mouse.down();
    const a = (36 * Math.PI) / 180;
    await page.mouse.move(cx + r * Math.cos(a), cy - r * Math.sin(a), { steps: 4 });
    await page.mouse.up();
    await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0.7);
    const now = await state(page);
    expect(now.t).toBeLessThan(0.9);
    await expect(page.locator('input.number-field[data-key="t"]')).toHaveValue(f4(now.t));
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe(String(now.t));
  });
});

test('p·q < 0: the flip notice, both arcs, and the long way turning 360° − θ', async ({ page }) => {
  await open(page, `${FAR}&lang=en`);
  const notice = page.locator('[data-notice="flip"]');
  await expect(notice).toBeVisible();
  await expect(notice).toHaveAttribute('role', 'status');
  await expect(notice).toContainText('p·q = -0.5000 < 0');
  await expect(notice).toContainText('slerp goes to −q instead');
  await expect(page.locator('.slerp-circle .other-arc')).toHaveCount(1);
  await expect(page.locator('[data-readout="turns"]')).toContainText('θ = 120.00°');
  await expect(page.locator('[data-readout="turns"]')).toContainText('360° − θ = 240.00°');
  const short = await state(page);
  expect(short.flipped).toBe(true);
  // Halfway the short way: 60° about z the other way round, i.e. s = −(0, 0, sin 60°·…) on −q's side.
  expect(short.s).toEqual([0, 0, -0.5, 0.866]);

  await page.getByLabel('Take the long way (do not negate q)').check();
  await expect.poll(async () => (await hashParams(page)).get('long')).toBe('1');
  await expect(notice).toContainText('you asked for the long way');
  await expect(page.locator('[data-readout="turns"]')).toContainText('Long way (shown)');
  await expect.poll(async () => (await state(page)).flipped).toBe(false);
  // Halfway the long way: 120° about z, the way q points.
  expect((await state(page)).s).toEqual([0, 0, 0.866, 0.5]);
  // The speed plot counts the turn along the path: 240° at the end.
  await setT(page, 1);
  await expect(page.locator('[data-readout="speed"]')).toContainText('turned 240.00° by slerp');
  // Same orientation at the end either way: the teapot shows q (or −q).
  await expect(page.locator('.viewport-view[data-view="teapot"]')).toHaveAttribute(
    'data-teapot-quat',
    '0.0000,0.0000,0.8660,-0.5000',
  );
});

test('the three views agree on s at any t, the sphere included (unprojected from its pole)', async ({ page }) => {
  await open(page, './#/slerp?t=0.7&lang=en');
  for (const t of [0.7, 0.15]) {
    if (t !== 0.7) await setT(page, t);
    await expect.poll(async () => (await state(page)).t).toBe(t);
    const now = await state(page);
    expect(await readout(page, 's')).toBe(sText(now.s));
    expect(await teapotQuat(page)).toBe(now.s.map(f4).join(','));
    expect(now.teapotQuat).toEqual(now.s);
    const position = JSON.parse(
      (await page.locator('.viewport-view[data-view="sphere"]').getAttribute('data-s-position'))!,
    ) as number[];
    const [px, py, pz, pw] = now.poleUsed as [number, number, number, number];
    const u = stereographicUnproject(
      { x: position[0]!, y: position[1]!, z: position[2]! },
      { x: px, y: py, z: pz, w: pw },
    );
    expect([u.x, u.y, u.z, u.w].map(f4).join(',')).toBe(now.s.map(f4).join(','));
  }
});

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the pole is selectable; the classic −1 sends −p to infinity, and the URL keeps it · p ≈ q: slerp says it uses its fallback instead of dividing by sin φ · comparisons: nlerp and lerp are shown on request, and the URL says which · the speed plot says when nlerp’s bend is too small to see, and its preset makes it plain', async ({
  page,
}) => {
  test.setTimeout(120000);
  await test.step('the pole is selectable; the classic −1 sends −p to infinity, and the URL keeps it', async () => {
    await open(page, './#/slerp?lang=en');
    await expect(page.locator('[data-readout="pole"]')).toContainText('Chosen automatically: i');
    await expect(page.locator('[data-readout="far"]')).toHaveText('Every point shown is well away from the pole.');
    await page.locator('[data-control="slerp-pole"] label', { hasText: '−1' }).click();
    await expect.poll(async () => (await hashParams(page)).get('pole')).toBe('-1');
    await expect(page.locator('.viewport-view[data-view="sphere"] .view-caption')).toHaveText(
      'Fig. 11.11 (a): S³ projected from the pole −1',
    );
    // p = 1 is at the centre; −p = −1 is the pole itself.
    await expect(page.locator('[data-readout="far"]')).toHaveText(
      'At the pole itself (its image is the point at infinity): −p.',
    );
    await expect.poll(async () => (await state(page)).poleUsed).toEqual([0, 0, 0, -1]);
    // A point near the pole is an arrow off to infinity with its name (in the whole picture: the arc framed alone is far from it).
    await open(page, './#/slerp?q=0,0,0.087156,-0.996195&pole=-1&frame=all&lang=en');
    await expect(page.locator('[data-readout="far"]')).toContainText('drawn as arrows off to infinity: q');
    await expect(page.locator('.viewport-view[data-view="sphere"] .slerp-label', { hasText: 'q → ∞' })).toHaveCount(1);
  });
  await test.step('p ≈ q: slerp says it uses its fallback instead of dividing by sin φ', async () => {
    await remount(page, './#/slerp?lang=en');
    await expect(page.locator('[data-readout="fallback"]')).toContainText('far from zero');
    await page.locator('[data-preset="near"]').click();
    await expect(page.locator('[data-readout="fallback"]')).toContainText('slerp is using its fallback now');
    await expect(page.locator('[data-readout="fallback"]')).toContainText('p·q > 1 − 1e-12');
    await expect(page.locator('[data-readout="fallback"]')).toContainText('l₁ = 1 − t = 0.5000');
    await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,0.000001,1');
    await expect.poll(async () => (await state(page)).linearFallback).toBe(true);
    expect((await state(page)).s).toEqual([0, 0, 0, 1]);
    await expect(page.locator('[data-readout="proof-note"]')).toContainText('fallback');
    await expect(page.locator('[data-readout="near"]')).toHaveText(
      'p·q = 0.999999999999 · φ = 1.000e-6 rad · sin φ = 1.000e-6',
    );
    // The fallback divides by the length of the very sum above the bar, written out.
    const sum = page.locator('[data-formula="sum"] .katex-html');
    await expect(sum).toContainText('∥(1−t)p+tq∥');
    await expect(sum).not.toContainText('∥⋅∥');
    // q = p exactly: the naive acos version divides 0 by 0.
    await open(page, './#/slerp?q=0,0,0,1&lang=en');
    await expect(page.locator('[data-readout="naive"]')).toContainText('NaN');
    await expect(page.locator('[data-readout="s"]')).toHaveText('(0.0000, 0.0000, 0.0000, 1.0000)');
  });
  await test.step('comparisons: nlerp and lerp are shown on request, and the URL says which', async () => {
    await remount(page, './#/slerp?lang=en');
    await expect(page.locator('svg[data-plot="norm"]')).toBeHidden();
    await page.getByLabel('lerp: the straight chord, inside the sphere').check();
    await expect.poll(async () => (await hashParams(page)).get('show')).toBe('nlerp,lerp');
    await expect(page.locator('svg[data-plot="norm"]')).toBeVisible();
    await expect(page.locator('[data-readout="norm"]')).toContainText('cos(φ/2) = 0.8660');
    await expect(page.locator('.slerp-circle .chord')).toHaveCount(1);
    await page.getByLabel('nlerp: the same arc at uneven speed (rings)').uncheck();
    await expect.poll(async () => (await hashParams(page)).get('show')).toBe('lerp');
    await expect(page.locator('svg[data-plot="turn"] .plot-nlerp')).toHaveCount(0);
    await expect(page.locator('[data-readout="speed"]')).toContainText('the same at every t');
    // The reload reopens the same comparison.
    await page.reload();
    await page.locator('.chapter[data-state]').waitFor();
    await expect(page.getByLabel('lerp: the straight chord, inside the sphere')).toBeChecked();
    await expect(page.getByLabel('nlerp: the same arc at uneven speed (rings)')).not.toBeChecked();
  });
  await test.step('the speed plot says when nlerp’s bend is too small to see, and its preset makes it plain', async () => {
    await remount(page, './#/slerp?lang=en');
    const gap = page.locator('[data-readout="gap"]');
    const wide = page.locator('.slerp-gap [data-preset="wide"]');
    // The default φ = 60°: nlerp lags by about 2°, under 2% of the 120° turn.
    const small = largestLead(60);
    await expect(gap).toContainText(
      `at most ${small.gap.toFixed(2)}° (at t = ${small.t.toFixed(4)}), ${((100 * small.gap) / 120).toFixed(1)}% of the whole turn: too little to see`,
    );
    await expect(wide).toBeVisible();
    await wide.click();
    const params = await hashParams(page);
    expect([params.get('q'), params.get('long'), params.get('t')]).toEqual(['0,0,0.5,-0.866025', '1', '0.25']);
    const plain = largestLead(150);
    await expect(gap).toContainText(
      `up to ${plain.gap.toFixed(2)}° (at t = ${plain.t.toFixed(4)}), ${((100 * plain.gap) / 300).toFixed(1)}% of the whole turn: the bend is plain`,
    );
    await expect(wide).toBeHidden();
    // At t = ¼ slerp has turned a quarter of 300°; nlerp lags well behind.
    await expect(page.locator('[data-readout="speed"]')).toContainText(
      `turned 75.00° by slerp and ${(75 - lead(150, 0.25)).toFixed(2)}° by nlerp`,
    );
    // Without nlerp drawn there is no bend to speak of.
    await page.getByLabel('nlerp: the same arc at uneven speed (rings)').uncheck();
    await expect(gap).toBeHidden();
  });
});

test('typed components are normalized with a note, kept while Play runs, and a preset shows in the editor', async ({
  page,
}) => {
  await open(page, './#/slerp?t=0&lang=en');
  const editor = page.locator('[data-quat="q"]');
  await editor.locator('label', { hasText: 'Components' }).click();
  await expect.poll(async () => (await hashParams(page)).get('qmode')).toBe('components');
  // Play redraws every frame; the component being typed keeps what the student typed.
  await page.getByRole('button', { name: 'Play' }).click();
  const w = editor.locator('input[data-component="w"]');
  await typeInto(page, w, '2.5', { enter: false });
  await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0.05);
  await expect(w).toHaveValue('2.5');
  expect((await state(page)).playing).toBe(true);
  // Applied: (½, ½, ½, 2.5) has length √7; it is normalized and says so, and the student's input stops Play.
  await editor.locator('[data-action="apply-components"]').click();
  await expect(editor.locator('.quat-message')).toContainText('length 2.6458');
  const c = (v: number) => String(Number((v / Math.sqrt(7)).toFixed(6)));
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe([c(0.5), c(0.5), c(0.5), c(2.5)].join(','));
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  await expect(editor.locator('.quat-message')).toContainText('length 2.6458');
  // A preset sets q: the editor shows it, and the note about the typed value goes.
  await page.locator('[data-preset="half"]').click();
  await expect(editor.locator('input[data-component="y"]')).toHaveValue('0.7071');
  await expect(w).toHaveValue('0.7071');
  await expect(editor.locator('.quat-message')).toBeHidden();
});

test('Play runs t to 1 and stops; Pause stops it where it is; play=1 starts it', async ({ page }) => {
  await open(page, './#/slerp?lang=en');
  await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await expect.poll(async () => (await state(page)).t, { timeout: 15_000 }).toBe(1);
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  expect((await state(page)).playing).toBe(false);
  expect(await countAnimationFrames(page, 600)).toBe(0);
  await expect.poll(async () => (await hashParams(page)).get('t')).toBe('1');
  // From t = 1 it starts again at 0; Pause holds t and asks for no more frames.
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(async () => (await state(page)).t).toBeGreaterThan(0.1);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  const paused = (await state(page)).t;
  expect(paused).toBeLessThan(1);
  expect(await countAnimationFrames(page, 600)).toBe(0);
  expect((await state(page)).t).toBe(paused);
  // play=1 starts it on load.
  await open(page, './#/slerp?t=0.8&play=1&lang=en');
  await expect.poll(async () => (await state(page)).t, { timeout: 15_000 }).toBe(1);
});

test('with reduced motion nothing plays by itself, and Play steps t by 0.1', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await open(page, './#/slerp?t=0.3&play=1&lang=en');
  expect((await state(page)).t).toBe(0.3);
  await expect(page.locator('.chapter-primary .hint').first()).toContainText('reduced motion');
  await page.getByRole('button', { name: 'Step t by 0.1' }).click();
  await expect.poll(async () => (await state(page)).t).toBe(0.4);
  await expect(page.locator('[data-readout="coefficients"]')).toContainText(
    `l₂ = ${f4(Math.sin((24 * Math.PI) / 180) / Math.sin(Math.PI / 3))}`,
  );
  expect((await state(page)).playing).toBe(false);
  // Space is the same Play: it steps too, where it used to jump to t = 1.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('Space');
  await expect.poll(async () => (await state(page)).t).toBe(0.5);
  expect((await state(page)).playing).toBe(false);
  // Past 1 it starts over at 0.
  await open(page, './#/slerp?t=1&lang=en');
  await page.getByRole('button', { name: 'Step t by 0.1' }).click();
  await expect.poll(async () => (await state(page)).t).toBe(0);
});

test('embedded, the switch shows one view at a time: the circle alone takes the frame, the S³ alone too', async ({
  page,
}) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, `${ISSUE}&embed=1&lang=en`);
  const circle = page.locator('.slerp-circle-view');
  const viewport = page.locator('.viewport');
  const sphere = page.locator('.viewport-view[data-view="sphere"]');
  const teapot = page.locator('.viewport-view[data-view="teapot"]');
  for (const view of [circle, sphere, teapot]) {
    await expect(view).toBeVisible();
    expect((await view.boundingBox())!.height).toBeGreaterThan(100);
  }
  await expect(page.locator('.view-switch label')).toHaveText(['All', 'Circle', 'S³', 'Teapot', 'Warm-up']);
  await page.locator('.view-switch label', { hasText: 'S³' }).click();
  await expect.poll(async () => (await hashParams(page)).get('view')).toBe('sphere');
  await expect(circle).toBeHidden();
  await expect(teapot).toBeHidden();
  await expect.poll(async () => (await sphere.boundingBox())!.width).toBeGreaterThan(600);
  // The controls are in the drawer, and still drive the view.
  await page.locator('.embed-drawer > summary').click();
  await setT(page, 1);
  await expect(teapot).toHaveAttribute('data-teapot-quat', '0.0000,0.7071,0.0000,0.7071');
  // The circle alone: the 3D viewport takes no room, the figure has the whole frame.
  await page.locator('.embed-drawer > summary').click();
  await page.locator('.view-switch label', { hasText: 'Circle' }).click();
  await expect.poll(async () => (await hashParams(page)).get('view')).toBe('circle');
  await expect(viewport).toBeHidden();
  await expect.poll(async () => (await circle.boundingBox())!.width).toBeGreaterThan(600);
  expect((await circle.boundingBox())!.height).toBeGreaterThan(350);
  // Back to all three.
  await page.locator('.view-switch label', { hasText: 'All' }).click();
  await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
  await expect(sphere).toBeVisible();
  await expect(circle).toBeVisible();
});

test('in Korean: the chapter, the flip notice and the readouts', async ({ page }) => {
  await open(page, `${FAR}&lang=ko`);
  await expect(page.locator('h1')).toHaveText(meta.title.ko);
  await expect(page.locator('[data-notice="flip"]')).toContainText('같은 자세를 나타내는 −q로 가고');
  await expect(page.locator('[data-readout="turns"]')).toContainText('360° − θ = 240.00°');
  await expect(page.getByRole('button', { name: '재생' })).toBeVisible();
  await expect(page.locator('.viewport-view[data-view="teapot"] .view-caption')).toHaveText(
    's 자세의 주전자 (왼쪽 p, 오른쪽 q)',
  );
  await expect(page.locator('[data-readout="s"]')).toHaveText('(0.0000, 0.0000, -0.5000, 0.8660)');
});

type Box = { x: number; y: number; width: number; height: number };
/** The middle of an element on screen. */
async function middle(locator: Locator): Promise<[number, number]> {
  const box = (await locator.boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
}
const apart = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);
const inside = (box: Box, [x, y]: readonly number[]) =>
  x! >= box.x && x! <= box.x + box.width && y! >= box.y && y! <= box.y + box.height;
const overlap = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
/** slerp's turn from p minus nlerp's at t (degrees), for the angle φ on S³: nlerp's point in the plane is at atan2(t sin φ, 1 − t + t cos φ). */
const lead = (phiDeg: number, t: number) => {
  const phi = (phiDeg * Math.PI) / 180;
  return (2 * (phi * t - Math.atan2(t * Math.sin(phi), 1 - t + t * Math.cos(phi))) * 180) / Math.PI;
};
/** The largest lead at the speed plot's samples on the first half (t = 0, 0.01, …, 0.5), and where. */
const largestLead = (phiDeg: number) =>
  Array.from({ length: 51 }, (_, k) => k / 100).reduce(
    (best, t) => (lead(phiDeg, t) > best.gap ? { gap: lead(phiDeg, t), t } : best),
    { gap: 0, t: 0 },
  );

test('the S³ view frames the p–q arc: p, s and q stand apart; the whole picture backs off to every named point; a framing pressed again aims back after an orbit', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page, `${ISSUE}&lang=en`);
  const sphere = page.locator('.viewport-view[data-view="sphere"]');
  const view = (await sphere.boundingBox())!;
  const legendTop = (await sphere.locator('[data-legend="sphere"]').boundingBox())!.y;
  const at = (name: string) => middle(sphere.locator(`.slerp-label-${name}`));
  type Point = [number, number];
  const labels = async (): Promise<[Point, Point, Point]> => [await at('p'), await at('q'), await at('s')];
  // The issue: 90° about y drew p, s and q in a clump about 30 px wide. Framed on the arc they stand apart, above the legend.
  await expect
    .poll(async () => {
      const [p, q] = await labels();
      return apart(p, q);
    })
    .toBeGreaterThan(0.3 * view.width);
  const framed = await labels();
  for (const at of framed) {
    expect(inside(view, at)).toBe(true);
    expect(at[1]).toBeLessThan(legendTop);
  }
  expect(apart(framed[0], framed[2])).toBeGreaterThan(0.12 * view.width);
  expect(apart(framed[1], framed[2])).toBeGreaterThan(0.12 * view.width);

  // The whole picture: ±1, ±i, ±j, ±k named where they land (i is the pole, at infinity), every name inside the view.
  const whole = page.getByRole('button', { name: 'Show the whole picture' });
  await whole.click();
  await expect.poll(async () => (await hashParams(page)).get('frame')).toBe('all');
  await expect(whole).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByRole('button', { name: 'Frame the p–q arc' })).toHaveAttribute('aria-pressed', 'false');
  expect((await sphere.locator('.slerp-basis').allTextContents()).sort()).toEqual([
    '1',
    'j',
    'k',
    '−1',
    '−i',
    '−j',
    '−k',
  ]);
  await expect(sphere.locator('[data-legend="sphere"] li[data-key="pole"]')).toHaveText('i → ∞, −i at the centre');
  await expect
    .poll(async () => {
      const [p, q] = await labels();
      return apart(p, q);
    })
    .toBeLessThan(0.75 * apart(framed[0], framed[1]));
  // (Pressing the button below the views scrolled the page: the view is measured again.)
  const shown = (await sphere.boundingBox())!;
  for (const name of await sphere.locator('.slerp-basis, .slerp-label').all())
    expect(inside(shown, await middle(name)), (await name.textContent()) ?? '').toBe(true);
  const backed = await labels();

  // An orbit moves the picture; pressing the framing in use aims the camera back.
  await page.mouse.move(shown.x + shown.width * 0.55, shown.y + shown.height * 0.3);
  await page.mouse.down();
  await page.mouse.move(shown.x + shown.width * 0.45, shown.y + shown.height * 0.33, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => apart((await labels())[0], backed[0])).toBeGreaterThan(5);
  await whole.click();
  await expect.poll(async () => apart((await labels())[0], backed[0])).toBeLessThan(1);
  await page.getByRole('button', { name: 'Frame the p–q arc' }).click();
  await expect.poll(async () => (await hashParams(page)).has('frame')).toBe(false);
  // Back where it was framed, within the view (the page itself has scrolled since).
  const inView = async (point: Point): Promise<Point> => {
    const box = (await sphere.boundingBox())!;
    return [point[0] - box.x, point[1] - box.y];
  };
  const framedInView: Point = [framed[1][0] - view.x, framed[1][1] - view.y];
  await expect.poll(async () => apart(await inView((await labels())[1]), framedInView)).toBeLessThan(1);
});

test('the legends say what is drawn: the S³ view’s follows the comparisons and the way not taken, the circle’s names its tick marks', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await open(page, `${FAR}&lang=en`);
  const legend = page.locator('[data-legend="sphere"] li');
  const key = page.locator('.slerp-circle text.key');
  await expect(legend).toHaveText([
    'slerp, a dot per 0.1 of t',
    'nlerp, same t',
    'other way, to q',
    'turns about x, y, z',
    'w = 0: half turns',
    'i → ∞, −i at the centre',
  ]);
  // On a desktop the guides' lines are in sight too: what the coloured and grey circles are.
  await expect(page.locator('[data-legend="sphere"] li[data-key="axes"]')).toBeVisible();
  await expect(page.locator('[data-legend="sphere"] li[data-key="half"]')).toBeVisible();
  await expect(key).toHaveText(['slerp at t = 0, 0.1, …, 1 (inside)', 'nlerp at the same t (outside)']);
  // The long way ends at q: the way not taken is the short one, to −q.
  await page.getByLabel('Take the long way (do not negate q)').check();
  await expect(page.locator('[data-legend="sphere"] li[data-key="other"]')).toHaveText('other way, to −q');
  await page.getByLabel('nlerp: the same arc at uneven speed (rings)').uncheck();
  await expect(page.locator('[data-legend="sphere"] li[data-key="rings"]')).toHaveCount(0);
  await expect(key).toHaveText(['slerp at t = 0, 0.1, …, 1 (inside)']);
  await page.getByLabel('lerp: the straight chord, inside the sphere').check();
  await expect(key).toHaveText(['slerp at t = 0, 0.1, …, 1 (inside)', 'lerp at the same t, on the chord']);
  await expect.poll(async () => (await hashParams(page)).get('show')).toBe('lerp');
});

test('−p and −q keep their names apart when the two points are close, on the circle and in S³', async ({ page }) => {
  // 10° about z: −p and −q are 5° apart on S³.
  await open(page, './#/slerp?q=0,0,0.087156,0.996195&frame=all&lang=en');
  const circleName = (name: string) =>
    page.locator('.slerp-circle text.pt-label', { hasText: new RegExp(`^${name}$`) });
  expect(overlap((await circleName('−p').boundingBox())!, (await circleName('−q').boundingBox())!)).toBe(false);
  const sphere = page.locator('.viewport-view[data-view="sphere"]');
  const names = ['.slerp-label-neg-p', '.slerp-label-neg-q', '.slerp-label-p', '.slerp-label-q'].map((name) =>
    sphere.locator(name),
  );
  await expect
    .poll(async () => overlap((await names[0]!.boundingBox())!, (await names[1]!.boundingBox())!))
    .toBe(false);
  expect(overlap((await names[2]!.boundingBox())!, (await names[3]!.boundingBox())!)).toBe(false);
});

test('the warm-up steps from a circle to S³ with the same rule and live numbers; typed, dragged, and tied to the S³ view’s pole', async ({
  page,
}) => {
  await open(page, './#/slerp?view=warmup&lang=en');
  const warm = page.locator('.slerp-warm');
  const where = warm.locator('[data-readout="warm"]');
  const formula = warm.locator('[data-formula="warmup"] .katex-html');
  const field = warm.locator('input.number-field[data-key="warmangle"]');
  // Step 1, u 60° from the top: x′ = x / (1 + y) = 0.8660 / 1.5000 = tan 30°.
  await expect(where).toHaveText('u′ lies 0.5774 from the centre: tan(α/2) = 0.5774.');
  // (KaTeX writes an aligned formula column by column, and a fraction's denominator first.)
  await expect(formula).toContainText('=(x,y)=(0.8660,0.5000)');
  await expect(formula).toContainText('=1+yx');
  await expect(formula).toContainText('=1.50000.8660');
  await expect(formula).toContainText('=0.5774');
  await typeInto(page, field, '90');
  await expect(where).toHaveText('u′ lies 1.0000 from the centre: tan(α/2) = 1.0000.');
  await expect.poll(async () => (await hashParams(page)).get('warmangle')).toBe('90');
  // Step 2: the same line from N, onto the plane; at 180° u is N itself.
  await warm.getByRole('button', { name: 'Next step' }).click();
  await expect.poll(async () => (await hashParams(page)).get('warm')).toBe('2');
  await expect(warm.locator('svg.slerp-warm-figure')).toHaveAttribute('data-step', '2');
  await expect(formula).toContainText('=1+z(x,y)');
  await typeInto(page, field, '180');
  await expect(where).toHaveText('u is the pole N itself: it lands nowhere, at infinity.');
  await expect(formula).toContainText('∞');
  await expect(warm.locator('[data-role="image"]')).toHaveCount(0);
  // Step 3: a turn by θ = 2α about x lands tan(θ/4) out; the S³ view's pole is named, and one press makes it −1.
  await warm.locator('[data-control="slerp-warm"] label', { hasText: '3 · S³ → space' }).click();
  await typeInto(page, field, '120');
  await expect(where).toHaveText('u turns by θ = 2α = 240.00° about x, and lands tan(θ/4) = 1.7321 out along x.');
  await expect(formula).toContainText('(1.7321,0.0000,0.0000)');
  await expect(warm.locator('[data-readout="warm-pole"]')).toHaveText(
    'The S³ view above uses the pole i, so −i sits at its centre. From the pole −1 it is this very picture.',
  );
  await warm.getByRole('button', { name: 'Use the pole −1 in the S³ view' }).click();
  await expect.poll(async () => (await hashParams(page)).get('pole')).toBe('-1');
  await expect(warm.locator('[data-readout="warm-pole"]')).toContainText('uses the pole −1, so 1 sits at its centre');
  await expect(warm.getByRole('button', { name: 'Use the pole −1 in the S³ view' })).toBeDisabled();
  await expect(page.locator('[data-legend="sphere"] li[data-key="pole"]')).toHaveText('−1 → ∞, 1 at the centre');
  // Back to the start, and u dragged from the top of the circle to its right-hand point: α = 90°.
  await warm.getByRole('button', { name: 'Start again' }).click();
  await expect.poll(async () => (await hashParams(page)).has('warm')).toBe(false);
  await warm.locator('svg.slerp-warm-figure').scrollIntoViewIfNeeded();
  const circle = (await warm.locator('circle.warm-sphere').boundingBox())!;
  await page.mouse.move(circle.x + circle.width / 2, circle.y);
  await page.mouse.down();
  await page.mouse.move(circle.x + circle.width, circle.y + circle.height / 2, { steps: 5 });
  await page.mouse.up();
  await expect
    .poll(async () => Math.abs(((await state(page)) as unknown as { warmangle: number }).warmangle - 90))
    .toBeLessThan(2);
  await expect(field).toHaveValue(/^(8[89]|9[01])\.\d\d$/);
});
