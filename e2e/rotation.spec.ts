/**
 * What is particular to the rotation chapter: q and p′ for a link, the axis
 * and p typed (with their notes and their bad-input messages) and the axis
 * dragged by its tip, the composition rq with the swapped qr, the double
 * cover (flip, a full turn, 360°), and its animations. What every chapter
 * must do (loading clean, idle frames, embed sizes, Korean, hostile URLs,
 * typing into every slider field, axe, views on the full page, leaks) is the
 * contract spec's.
 */
import type { Locator, Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, countAnimationFrames, typeInto, remount } from './fixtures';

const EXAMPLE = './#/rotation?axis=0,0,1&angle=90&lang=en';

interface RotationState {
  axis: { x: number; y: number; z: number };
  angle: number;
  p: { x: number; y: number; z: number };
  rangle: number | null;
  order: string;
  q: number[];
  pPrime: number[];
  result: number[];
  turn: string;
  playing: boolean;
}
const state = (page: Page) => chapterState<RotationState>(page);
const readout = (page: Page, name: string) => page.locator(`[data-readout="${name}"]`);
/** A vector's three fields (the axis u, p or the axis of r). */
const field = (page: Page, vector: string, component: 'x' | 'y' | 'z') =>
  page.locator(`input[data-vector="${vector}"][data-component="${component}"]`);
/** The numbers a formula shows under a class prefix, components x, y, z, w, with KaTeX's minus read as "-". */
async function texNumbers(
  page: Page,
  formula: string,
  cls: string,
  components = ['x', 'y', 'z', 'w'],
): Promise<string[]> {
  const texts = await Promise.all(
    components.map((c) => page.locator(`[data-formula="${formula}"] .katex-html .${cls}-${c}`).first().textContent()),
  );
  return texts.map((t) => (t ?? '').replace(/\u2212/g, '-'));
}
/** Empties a field as a person does (select all, delete) and commits it with Enter. */
async function emptyField(page: Page, input: Locator) {
  await input.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Backspace');
  await page.keyboard.press('Enter');
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the brief’s link: 90° about z gives q = (0, 0, 0.7071, 0.7071) and turns (1, 0, 0) into (0, 1, 0) · a typed axis is divided by its length with a note; a zero, empty or non-number one gets a message and the last good axis stays · p is typed component by component; out of range, zero or not a number it keeps the last good p · dragging the tip of u with the mouse turns the axis; dragging anywhere else orbits the view · a second rotation r composes to rq; the swapped qr is another rotation; a reload keeps it all · the double cover: (−u, −θ) gives the same q, a full turn gives −q and the same p′, and 360° gives q = −1', async ({
  page,
}) => {
  test.setTimeout(180000);
  await test.step('the brief’s link: 90° about z gives q = (0, 0, 0.7071, 0.7071) and turns (1, 0, 0) into (0, 1, 0)', async () => {
    await open(page, EXAMPLE);
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 1.0000, 0.0000)');
    // The half angle, on the dial and in the formula.
    await expect(readout(page, 'angles')).toHaveText('θ = 90.00°, θ/2 = 45.00°');
    await expect(readout(page, 'w')).toHaveText('0.7071');
    expect(await texNumbers(page, 'q', 'q')).toEqual(['0.0000', '0.0000', '0.7071', '0.7071']);
    await expect(page.locator('[data-formula="q"] .katex-html .q-half')).toHaveText('45.00');
    // q p q* step by step: (q p) q* = (0, 1, 0, 0), whose imaginary part is p′.
    expect(await texNumbers(page, 'product', 'qp')).toEqual(['0.7071', '0.7071', '0.0000', '0.0000']);
    expect(await texNumbers(page, 'product', 'qpq')).toEqual(['0.0000', '1.0000', '0.0000', '0.0000']);
    await expect(page.locator('[data-text="real"]')).toHaveText(
      'Its real part is 0.0000: q p q* is a pure quaternion again, and its imaginary part (marked) is the rotated vector p′ = (0.0000, 1.0000, 0.0000).',
    );
    await expect(page.locator('[data-note="axis"]')).toHaveText('u is already a unit vector.');
    expect(await state(page)).toMatchObject({
      q: [0, 0, 0.7071, 0.7071],
      pPrime: [0, 1, 0],
      turn: 'less',
      playing: false,
    });

    // θ typed key by key: 180° about z turns (1, 0, 0) into (−1, 0, 0), and the URL follows.
    await typeInto(page, page.locator('input.number-field[data-key="angle"]'), '180');
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 1.0000, 0.0000)');
    await expect(readout(page, 'result')).toHaveText('p′ = (-1.0000, 0.0000, 0.0000)');
    await expect.poll(async () => (await hashParams(page)).get('angle')).toBe('180');
  });
  await test.step('a typed axis is divided by its length with a note; a zero, empty or non-number one gets a message and the last good axis stays', async () => {
    await remount(page, EXAMPLE);
    const z = field(page, 'axis', 'z');
    const error = page.locator('[data-error="axis"]');
    await typeInto(page, z, '2');
    await expect(page.locator('[data-note="axis"]')).toHaveText(
      'This axis has length 2.0000, not 1. It is divided by its length: u = (0.0000, 0.0000, 1.0000).',
    );
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    await expect.poll(async () => (await hashParams(page)).get('axis')).toBe('0,0,2');
    expect(await texNumbers(page, 'q', 'qu', ['x', 'y', 'z'])).toEqual(['0.0000', '0.0000', '1.0000']);
    await expect(page.locator('[data-formula="q"] .katex-html .q-length')).toHaveText('2.0000');

    // What is not good yet stays in the field as typed, with its message; the last good axis stays in use.
    const kept = 'Kept (0.0000, 0.0000, 2.0000).';
    await typeInto(page, z, '0');
    await expect(error).toHaveText(
      `An axis of length 0 points nowhere, and it cannot be divided by its length. ${kept}`,
    );
    await expect(z).toHaveValue('0');
    await expect(page.locator('fieldset[data-vector="axis"]')).toHaveAttribute('data-pending', 'true');
    for (const bad of ['abc', 'NaN']) {
      await typeInto(page, z, bad);
      await expect(error).toHaveText(`Type a number in each of the three fields. ${kept}`);
      await expect(z).toHaveValue(bad);
    }
    await emptyField(page, z);
    await expect(error).toHaveText(`Type a number in each of the three fields. ${kept}`);
    expect((await state(page)).axis).toEqual({ x: 0, y: 0, z: 2 });
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.7071, 0.7071)');

    // A good value clears the message: the axis y turns the same p onto −z.
    await typeInto(page, field(page, 'axis', 'y'), '2');
    await typeInto(page, z, '0');
    await expect(error).toBeHidden();
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 0.0000, -1.0000)');
    await expect.poll(async () => (await hashParams(page)).get('axis')).toBe('0,2,0');
    await expect(page.locator('fieldset[data-vector="axis"]')).not.toHaveAttribute('data-pending', 'true');

    // The trap of the classroom trial: from (1, 0, 0), the axis typed 0, 0, 1 field by field, Tab between them, is
    // (0, 0, 1) — the zero axis on the way stays as typed instead of taking the fields back to (1, 0, 0).
    await remount(page, './#/rotation?axis=1,0,0&angle=90&lang=en');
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
    await expect(error).toBeHidden();
  });
  await test.step('p is typed component by component; out of range, zero or not a number it keeps the last good p', async () => {
    await remount(page, EXAMPLE);
    const x = field(page, 'p', 'x');
    const error = page.locator('[data-error="p"]');
    const kept = 'Kept (1.0000, 0.0000, 0.0000).';
    await typeInto(page, x, '9');
    await expect(error).toHaveText(`Use components from -5 to 5. ${kept}`);
    await typeInto(page, x, '0');
    await expect(error).toHaveText(`p = 0 stays where it is under every rotation: there is nothing to turn. ${kept}`);
    await typeInto(page, x, 'one');
    await expect(error).toHaveText(`Type a number in each of the three fields. ${kept}`);
    expect((await state(page)).p).toEqual({ x: 1, y: 0, z: 0 });

    // (0, 2, 3): 90° about z turns it to (−2, 0, 3) — the part along the axis stays.
    await typeInto(page, field(page, 'p', 'y'), '2');
    await typeInto(page, field(page, 'p', 'z'), '3');
    await typeInto(page, x, '0');
    await expect(error).toBeHidden();
    await expect(readout(page, 'result')).toHaveText('p′ = (-2.0000, 0.0000, 3.0000)');
    expect(await texNumbers(page, 'product', 'pq')).toEqual(['0.0000', '2.0000', '3.0000', '0.0000']);
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('0,2,3');
    // On the axis, p does not move, and the page says so.
    await typeInto(page, field(page, 'p', 'y'), '0');
    await expect(page.locator('[data-note="onAxis"]')).toBeVisible();
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 0.0000, 3.0000)');
  });
  await test.step('dragging the tip of u with the mouse turns the axis; dragging anywhere else orbits the view', async () => {
    await remount(page, EXAMPLE);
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
  await test.step('a second rotation r composes to rq; the swapped qr is another rotation; a reload keeps it all', async () => {
    await remount(page, EXAMPLE);
    await expect(page.locator('[data-region="compose"]')).toContainText('There is no second rotation yet.');
    await page.getByLabel('Turn again by r after q').check();
    await expect.poll(async () => (await hashParams(page)).get('rangle')).toBe('90');
    // r = 90° about x; rq = (0.5, −0.5, 0.5, 0.5): x → y (q), then y → z (r).
    expect(await texNumbers(page, 'r', 'r')).toEqual(['0.7071', '0.0000', '0.0000', '0.7071']);
    expect(await texNumbers(page, 'rq', 'rq')).toEqual(['0.5000', '-0.5000', '0.5000', '0.5000']);
    expect(await texNumbers(page, 'rq', 'qcrc')).toEqual(['-0.5000', '0.5000', '-0.5000', '0.5000']);
    for (const step of ['step1', 'step2', 'step3'])
      expect(await texNumbers(page, 'steps', step)).toEqual(['0.0000', '0.0000', '1.0000', '0.0000']);
    await expect(page.locator('[data-text="composed"]')).toHaveText(
      'One quaternion, rq, does both: it turns p to p″ = (0.0000, 0.0000, 1.0000), with q acting first.',
    );
    await expect(readout(page, 'result')).toHaveText('p″ = (rq) p (rq)* = (0.0000, 0.0000, 1.0000)');

    // Angle 0 for r: still a second rotation, so rangle stays in the link.
    await typeInto(page, page.locator('input.number-field[data-key="rangle"]'), '0');
    await expect(readout(page, 'result')).toHaveText('p″ = (rq) p (rq)* = (0.0000, 1.0000, 0.0000)');
    await expect.poll(async () => (await hashParams(page)).get('rangle')).toBe('0');
    await typeInto(page, page.locator('input.number-field[data-key="rangle"]'), '90');

    await page.locator('[data-control="rotation-order"] label', { hasText: 'qr: r first, then q' }).click();
    await expect.poll(async () => (await hashParams(page)).get('order')).toBe('qr');
    await expect(page.locator('[data-table="compare"] tr[data-row="rq"] td')).toHaveText([
      '(0.5000, -0.5000, 0.5000, 0.5000)',
      '(0.0000, 0.0000, 1.0000)',
    ]);
    await expect(page.locator('[data-table="compare"] tr[data-row="qr"] td')).toHaveText([
      '(0.5000, 0.5000, 0.5000, 0.5000)',
      '(0.0000, 1.0000, 0.0000)',
    ]);
    await expect(page.locator('[data-text="verdict"]')).toHaveText(
      /^rq and qr are different rotations: the teapot’s two poses are 120\.00° apart\./,
    );
    await expect(readout(page, 'result')).toHaveText('p″ = (qr) p (qr)* = (0.0000, 1.0000, 0.0000)');
    await expect(page.locator('.rotation-caption')).toHaveText('teapot: qr = (0.5000, 0.5000, 0.5000, 0.5000)');

    await page.reload();
    await page.locator('.chapter[data-state]').waitFor();
    expect(await state(page)).toMatchObject({ rangle: 90, order: 'qr', result: [0, 1, 0] });
    await page.getByLabel('Turn again by r after q').uncheck();
    await expect.poll(async () => (await hashParams(page)).has('rangle')).toBe(false);
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 1.0000, 0.0000)');
  });
  await test.step('the double cover: (−u, −θ) gives the same q, a full turn gives −q and the same p′, and 360° gives q = −1', async () => {
    await remount(page, EXAMPLE);
    await page.getByRole('button', { name: 'Flip to (−u, −θ)' }).click();
    await expect.poll(async () => (await hashParams(page)).get('axis')).toBe('0,0,-1');
    expect((await hashParams(page)).get('angle')).toBe('-90');
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 1.0000, 0.0000)');
    // Read back from q alone, it is 90° about +z again.
    await expect(page.locator('[data-text="readBack"]')).toContainText(
      'the rotation is 90.00° about (0.0000, 0.0000, 1.0000)',
    );

    await page.getByRole('button', { name: 'Change θ by a full turn (θ = -450.00°)' }).click();
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, -0.7071, -0.7071)');
    await expect(readout(page, 'result')).toHaveText('p′ = (0.0000, 1.0000, 0.0000)');
    await expect(readout(page, 'turn')).toHaveText(
      'More than a full turn: the teapot is where θ = -90.00° puts it, but q is the negative of that angle’s quaternion.',
    );
    expect(await texNumbers(page, 'neg', 'negq')).toEqual(['0.0000', '0.0000', '0.7071', '0.7071']);
    expect(await texNumbers(page, 'neg', 'negp', ['x', 'y', 'z'])).toEqual(['0.0000', '1.0000', '0.0000']);

    await typeInto(page, page.locator('input.number-field[data-key="angle"]'), '360');
    await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.0000, -1.0000)');
    await expect(readout(page, 'result')).toHaveText('p′ = (1.0000, 0.0000, 0.0000)');
    await expect(readout(page, 'turn')).toHaveText(
      'One full turn: the teapot and p are back where they started, yet q = −1. Both 1 and −1 mean no rotation.',
    );
    await expect(readout(page, 'w')).toHaveText('-1.0000');
    expect((await state(page)).turn).toBe('full');
  });
});

test('two full turns play to 720°, q back to 1; Stop and a moved slider stop them where they are; then no frames', async ({
  page,
}) => {
  await open(page, EXAMPLE);
  const twice = page.getByRole('button', { name: 'Two full turns, 0° to 720°' });
  await twice.click();
  await page.getByRole('button', { name: 'Stop' }).click();
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  const stopped = (await state(page)).angle;
  expect(stopped).toBeLessThan(720);
  await expect.poll(async () => Number((await hashParams(page)).get('angle'))).toBe(stopped);

  // A student's change stops it too.
  await twice.click();
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await page.getByRole('slider', { name: 'Angle θ about u' }).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await state(page)).playing).toBe(false);

  await twice.click();
  await expect.poll(async () => (await state(page)).angle, { timeout: 20_000 }).toBe(720);
  await expect.poll(async () => (await state(page)).playing).toBe(false);
  await expect(readout(page, 'q')).toHaveText('q = (0.0000, 0.0000, 0.0000, 1.0000)');
  await expect(readout(page, 'turn')).toHaveText('Two full turns: q is back to 1, and the teapot is where it started.');
  expect(await countAnimationFrames(page, 1000)).toBe(0);
});

test('play=1 turns p from 0° to θ on load, then stops', async ({ page }) => {
  await open(page, './#/rotation?axis=0,0,1&angle=300&play=1&lang=en');
  await expect.poll(async () => (await state(page)).playing).toBe(true);
  await expect.poll(async () => (await state(page)).playing, { timeout: 15_000 }).toBe(false);
  expect((await state(page)).angle).toBe(300);
  expect(await countAnimationFrames(page, 1000)).toBe(0);
});

test('embedded, the views switch between the rotation and the figures, and the composition’s label follows the order', async ({
  page,
}) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './?embed=1#/rotation?rangle=90&order=qr&view=compose&lang=en');
  await expect(page.locator('.view-switch label')).toHaveText(['Rotation', 'q p q*', 'rq and qr', 'Double cover']);
  await expect(page.locator('[data-region="compose"]')).toBeVisible();
  await expect(page.locator('[data-region="scene"]')).toBeHidden();
  await expect(page.locator('[data-table="compare"]')).toBeVisible();
  await page.locator('.view-switch label', { hasText: 'Rotation' }).click();
  await expect(page.locator('[data-region="scene"]')).toBeVisible();
  await expect(page.locator('[data-region="dial"]')).toBeVisible();
  await expect(page.locator('[data-region="compose"]')).toBeHidden();
  await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
});
