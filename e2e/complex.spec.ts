import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, matrixEntries, typeInto, remount } from './fixtures';
import { f4 } from '../tests/helpers/lecture';

// What every chapter is checked for (loads clean, idle frames, embed sizes, Korean, hostile URLs, typing into
// every slider, axe, the full page with each view=, enter/leave cycles) is the contract spec's; this is the
// complex chapter's own behaviour: the numbers it shows after its controls and drags, and its messages.

interface ComplexState {
  p: number[];
  angle: number;
  r: number | null;
  t: number;
  q: number[];
  pq: number[];
  matrixResult: number[];
  length: number;
  extent: number;
  ratio: number | null;
  bridgeTurned: number[];
  playing: boolean;
}

const state = (page: Page) => chapterState<ComplexState>(page);
const field = (page: Page, key: string) => page.locator(`input.number-field[data-key="${key}"]`);
const fieldError = (page: Page, key: string) => page.locator(`.slider-field[data-field="${key}"] .field-error`);

/** pq as the product formula writes it: its real part, and its imaginary part with the sign written before it. */
async function productParts(page: Page): Promise<string[]> {
  const formula = page.locator('[data-formula="product"] .katex-html');
  const re = (await formula.locator('.pq-re').textContent())!.replace('\u2212', '-');
  const im = formula.locator('.pq-im');
  const negative = (await im.getAttribute('class'))!.split(' ').includes('neg');
  return [re, `${negative ? '-' : ''}${await im.textContent()}`];
}

/** Where a point of the plane is on the screen, through the figure's own transform. */
async function onScreen(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  const extent = (await state(page)).extent;
  return page.locator('svg.complex-plane').evaluate(
    (root, [px, py]) => {
      const svg = root as SVGSVGElement;
      const at = new DOMPoint(px, py).matrixTransform(svg.getScreenCTM()!);
      return { x: at.x, y: at.y };
    },
    [x / extent, -y / extent],
  );
}

/** Drags a handle with the mouse to a point of the plane. */
async function dragHandle(page: Page, handle: 'p' | 'q', to: { x: number; y: number }) {
  // The mouse only reaches what is on screen: after typing in the panel, the plane may be scrolled away.
  await page.locator('svg.complex-plane').scrollIntoViewIfNeeded();
  const box = (await page.locator(`[data-handle="${handle}"]`).boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const target = await onScreen(page, to.x, to.y);
  await page.mouse.move(target.x, target.y, { steps: 8 });
  await page.mouse.up();
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('opens on p = 2 + i and θ = 45°: pq equals the matrix result to the digit, in the plane, both formulas and the bridge · typing p and θ moves pq, the formulas and the URL; text, empty, NaN and out-of-range values get a message and keep the last good state · dragging p and q with the mouse sets them, snapped, and pq follows · the construction: its slider carries (0, 1, q) onto (0, p, pq), and Play animates it to the end', async ({
  page,
}) => {
  test.setTimeout(120000);
  await test.step('opens on p = 2 + i and θ = 45°: pq equals the matrix result to the digit, in the plane, both formulas and the bridge', async () => {
    await open(page, './#/complex?lang=en');
    const pq = [f4(Math.SQRT1_2), f4(3 * Math.SQRT1_2)];
    await expect(page.locator('[data-readout="pq"]')).toHaveText(`pq = ${pq[0]} + ${pq[1]}i`);
    await expect(page.locator('[data-readout="q"]')).toHaveText('q = 0.7071 + 0.7071i');
    expect(await productParts(page)).toEqual(pq);
    expect(await matrixEntries(page, '[data-formula="matrix"]', 'mv-entry')).toEqual(pq);
    // The rotation matrix of 45°, entry by entry, and (x, y) it multiplies.
    expect(await matrixEntries(page, '[data-formula="matrix"]')).toEqual(['0.7071', '-0.7071', '0.7071', '0.7071']);
    expect(await matrixEntries(page, '[data-formula="matrix"]', 'p-entry')).toEqual(['2.0000', '1.0000']);
    const now = await state(page);
    expect(now.pq).toEqual(now.matrixResult);
    expect(now.pq).toEqual(pq.map(Number));
    // The plane draws pq where the numbers say.
    await expect(page.locator('.dot-pq')).toHaveAttribute('data-x', pq[0]!);
    await expect(page.locator('.dot-pq')).toHaveAttribute('data-y', pq[1]!);
    // Same triangles, same angle at 0 and same ratio.
    await expect(page.locator('[data-readout="angle"]')).toHaveText(
      'Same shape, same angle at 0: from 1 to q it is 45.00°, from p to pq it is 45.00°.',
    );
    await expect(page.locator('[data-readout="ratio"]')).toContainText('|pq| / |p| = 1.0000, and |q| / 1 = 1.0000');
    // The bridge: 45° about z is (0, 0, sin 22.5°, cos 22.5°), and it takes (2, 1, 0) to (x′, y′, 0).
    await expect(page.locator('[data-formula="bridge"] .katex-html .b-entry')).toHaveText([
      '0.0000',
      '0.0000',
      '0.3827',
      '0.9239',
      ...pq,
      '0.0000',
    ]);
    await expect(page.getByRole('link', { name: 'Open this rotation in the 3D chapter' })).toHaveAttribute(
      'href',
      '#/rotation?axis=0,0,1&angle=45&p=2,1,0&lang=en',
    );
    await expect(page.locator('.katex-error')).toHaveCount(0);
  });
  await test.step('typing p and θ moves pq, the formulas and the URL; text, empty, NaN and out-of-range values get a message and keep the last good state', async () => {
    await remount(page, './#/complex?lang=en');
    await typeInto(page, field(page, 'px'), '1');
    await typeInto(page, field(page, 'py'), '0');
    await typeInto(page, field(page, 'angle'), '90');
    // (1 + 0i)(cos 90° + sin 90° i) = i.
    await expect(page.locator('[data-readout="pq"]')).toHaveText('pq = 0.0000 + 1.0000i');
    expect(await productParts(page)).toEqual(['0.0000', '1.0000']);
    expect(await matrixEntries(page, '[data-formula="matrix"]', 'mv-entry')).toEqual(['0.0000', '1.0000']);
    // The URL is written at most every 200 ms: the write after the last field may come after one with p alone.
    await expect
      .poll(async () => {
        const hash = await hashParams(page);
        return [hash.get('p'), hash.get('angle')];
      })
      .toEqual(['1,0', '90']);

    // 3 − 4i turned by −120°: the imaginary part comes out negative, and both ways still agree.
    await typeInto(page, field(page, 'px'), '3');
    await typeInto(page, field(page, 'py'), '-4');
    await typeInto(page, field(page, 'angle'), '\u2212120');
    const c = Math.cos((-120 * Math.PI) / 180),
      s = Math.sin((-120 * Math.PI) / 180);
    const expected = [f4(3 * c + 4 * s), f4(3 * s - 4 * c)];
    expect(Number(expected[1])).toBeLessThan(0);
    await expect(page.locator('[data-readout="pq"]')).toHaveText(`pq = ${expected[0]} - ${expected[1]!.slice(1)}i`);
    expect(await productParts(page)).toEqual(expected);
    expect(await matrixEntries(page, '[data-formula="matrix"]', 'mv-entry')).toEqual(expected);
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('3,-4');
    await expect.poll(async () => (await hashParams(page)).get('angle')).toBe('-120');

    for (const [typed, message] of [
      ['abc', 'Type a number. Kept 3.0000.'],
      ['', 'Type a number. Kept 3.0000.'],
      ['NaN', 'Type a number. Kept 3.0000.'],
      ['12', 'Use a value from -10 to 10. Kept 3.0000.'],
    ]) {
      await typeInto(page, field(page, 'px'), typed!);
      await expect(fieldError(page, 'px'), `x = "${typed}"`).toHaveText(message!);
      // ("1" on the way to "12" was good and applied: the state is back in the next frame.)
      await expect.poll(async () => (await state(page)).p, `x = "${typed}"`).toEqual([3, -4]);
    }
    await typeInto(page, field(page, 'angle'), '1000');
    await expect(fieldError(page, 'angle')).toHaveText('Use a value from -720 to 720. Kept -120.00.');
    // While typed, "100" was a good angle and applied; the refused "1000" goes back to -120 in the next frame's state.
    await expect.poll(async () => (await state(page)).angle).toBe(-120);
    const kept = await state(page);
    expect(kept.pq).toEqual(expected.map(Number));
    // The URL is written throttled: it catches up with the kept state.
    await expect
      .poll(async () => {
        const url = await hashParams(page);
        return [url.get('p'), url.get('angle')];
      })
      .toEqual(['3,-4', '-120']);
    // A good value clears the message.
    await typeInto(page, field(page, 'px'), '2.5');
    await expect(fieldError(page, 'px')).toBeHidden();
    await expect.poll(async () => (await state(page)).p).toEqual([2.5, -4]);
  });
  await test.step('dragging p and q with the mouse sets them, snapped, and pq follows', async () => {
    await remount(page, './#/complex?lang=en');
    await dragHandle(page, 'p', { x: -1, y: 2 });
    await expect.poll(async () => (await state(page)).p).toEqual([-1, 2]);
    await expect(field(page, 'px')).toHaveValue('-1.0000');
    await expect(field(page, 'py')).toHaveValue('2.0000');
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('-1,2');

    // q around the unit circle to 120°: whole degrees, on the circle still.
    await dragHandle(page, 'q', { x: Math.cos((120 * Math.PI) / 180), y: Math.sin((120 * Math.PI) / 180) });
    await expect.poll(async () => (await state(page)).angle).toBe(120);
    await expect(page.locator('[data-readout="q"]')).toHaveText('q = -0.5000 + 0.8660i');
    await expect(field(page, 'angle')).toHaveValue('120.00');
    const now = await state(page);
    expect(now.r).toBeNull();
    expect(now.pq).toEqual(now.matrixResult);
    // (−1 + 2i)(−½ + (√3/2)i) = (½ − √3) + (−√3/2 − 1)i
    expect(now.pq).toEqual([Number(f4(0.5 - Math.sqrt(3))), Number(f4(-Math.sqrt(3) / 2 - 1))]);
    await expect.poll(async () => (await hashParams(page)).get('angle')).toBe('120');
  });
  await test.step('the construction: its slider carries (0, 1, q) onto (0, p, pq), and Play animates it to the end', async () => {
    await remount(page, './#/complex?lang=en');
    await expect(page.locator('.tri-between')).toHaveCount(0);
    await typeInto(page, field(page, 't'), '0');
    // At 0 the moving triangle sits on (0, 1, q).
    await expect(page.locator('.tri-between')).toHaveCount(1);
    expect(await page.locator('.tri-between').getAttribute('points')).toBe(
      await page.locator('.tri-start').getAttribute('points'),
    );
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0');
    await typeInto(page, field(page, 't'), '0.5');
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.5');
    const halfway = await page.locator('.tri-between').getAttribute('points');
    expect(halfway).not.toBe(await page.locator('.tri-start').getAttribute('points'));
    expect(halfway).not.toBe(await page.locator('.tri-end').getAttribute('points'));

    // From 0 it plays for the whole 3 s (time enough to see it playing on a busy machine).
    await typeInto(page, field(page, 't'), '0');
    await expect.poll(async () => (await state(page)).t).toBe(0);
    await page.getByRole('button', { name: 'Play the construction' }).click();
    await expect.poll(async () => (await state(page)).playing).toBe(true);
    await expect(page.getByRole('button', { name: 'Stop' })).toHaveAttribute('aria-pressed', 'true');
    // It comes to rest at (0, p, pq).
    await expect.poll(async () => (await state(page)).t, { timeout: 15_000 }).toBe(1);
    await expect.poll(async () => (await state(page)).playing).toBe(false);
    await expect(page.locator('.tri-between')).toHaveCount(0);
    await expect(page.getByRole('button', { name: 'Play the construction' })).toHaveAttribute('aria-pressed', 'false');
    await expect.poll(async () => (await hashParams(page)).get('t')).toBeNull();

    // Played from the end it starts over, and Stop leaves the triangle where it is.
    await page.getByRole('button', { name: 'Play the construction' }).click();
    await page.getByRole('button', { name: 'Stop' }).click();
    await expect.poll(async () => (await state(page)).playing).toBe(false);
    expect((await state(page)).t).toBeLessThan(1);
    await expect(page.locator('.tri-between')).toHaveCount(1);
    await expect(page.getByRole('button', { name: 'Play the construction' })).toBeVisible();
  });
});

test('q off the unit circle: the toggle gives r, which scales pq; dragging q sets its length; an impossible r gets a message', async ({
  page,
}) => {
  await open(page, './#/complex?p=1,0&angle=90&lang=en');
  const length = page.locator('.slider-field[data-field="r"]');
  await expect(length).toBeHidden();
  await page.getByLabel('Let q leave the unit circle').check();
  await expect(length).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).get('r')).toBe('1');
  await typeInto(page, field(page, 'r'), '2');
  await expect(page.locator('[data-readout="pq"]')).toHaveText('pq = 0.0000 + 2.0000i');
  await expect(page.locator('[data-readout="turn"]')).toHaveText('θ = 90.00°, |q| = 2.0000');
  // r times the rotation matrix, and the matrix of q that it makes.
  expect(await matrixEntries(page, '[data-formula="matrix"]', 'r-entry')).toEqual([
    '0.0000',
    '-1.0000',
    '1.0000',
    '0.0000',
  ]);
  expect(await matrixEntries(page, '[data-formula="matrix"]')).toEqual(['0.0000', '-2.0000', '2.0000', '0.0000']);
  expect(await productParts(page)).toEqual(['0.0000', '2.0000']);
  await expect(page.locator('[data-readout="ratio"]')).toContainText('|pq| / |p| = 2.0000, and |q| / 1 = 2.0000');
  await expect(page.locator('[data-readout="bridge-scaled"]')).toContainText('r = 2.0000');

  for (const typed of ['0', '-1', '7']) {
    await typeInto(page, field(page, 'r'), typed);
    await expect(fieldError(page, 'r'), `r = ${typed}`).toHaveText('Use a value from 0.01 to 5. Kept 2.0000.');
  }
  expect((await state(page)).length).toBe(2);

  // Dragged out to 3 + 0i, q takes length 3 and angle 0.
  await dragHandle(page, 'q', { x: 3, y: 0 });
  await expect.poll(async () => (await state(page)).r).toBe(3);
  expect((await state(page)).angle).toBe(0);
  await expect(page.locator('[data-readout="pq"]')).toHaveText('pq = 3.0000 + 0.0000i');

  // The example 1 + i: 45° and length √2; the example i: back on the unit circle.
  await page.getByRole('button', { name: 'q = 1 + i' }).click();
  await expect(page.locator('[data-readout="q"]')).toHaveText('q = 1.0000 + 1.0000i');
  await expect.poll(async () => (await hashParams(page)).get('r')).toBe('1.414214');
  await page.getByRole('button', { name: 'q = i', exact: true }).click();
  await expect.poll(async () => (await hashParams(page)).get('r')).toBeNull();
  await expect(page.getByLabel('Let q leave the unit circle')).not.toBeChecked();
  await expect(length).toBeHidden();
  await expect(page.locator('[data-readout="pq"]')).toHaveText('pq = 0.0000 + 1.0000i');
});

test('a turn of more than a full turn says which turn it ends on, and both computations use θ as given', async ({
  page,
}) => {
  await open(page, './#/complex?p=0,1&angle=400&lang=en');
  await expect(page.locator('[data-readout="wrapped"]')).toHaveText(
    'θ = 400.00° ends where 40.00° does: whole turns bring q back to the same place.',
  );
  await expect(page.locator('[data-readout="angle"]')).toContainText(
    'from 1 to q it is 40.00°, from p to pq it is 40.00°',
  );
  const c = Math.cos((400 * Math.PI) / 180),
    s = Math.sin((400 * Math.PI) / 180);
  const expected = [f4(-s), f4(c)];
  expect(await productParts(page)).toEqual(expected);
  expect(await matrixEntries(page, '[data-formula="matrix"]', 'mv-entry')).toEqual(expected);
  // p = 0: no triangle (0, p, pq) to speak of.
  await typeInto(page, field(page, 'py'), '0');
  await expect(page.locator('[data-readout="map"]')).toHaveText(
    'With p = 0 the product pq is 0 for every q, and the triangle (0, p, pq) shrinks to a point: drag p away from 0.',
  );
  await expect(page.locator('[data-readout="angle"]')).toBeHidden();
});

test.describe('with reduced motion', () => {
  test.use({ reducedMotion: 'reduce' });

  test('the construction button moves the triangle a quarter of the way per press, without animating', async ({
    page,
  }) => {
    await open(page, './#/complex?lang=en');
    const step = page.getByRole('button', { name: 'Move a quarter of the way' });
    await step.click();
    await expect.poll(async () => (await state(page)).t).toBe(0);
    await step.click();
    await expect.poll(async () => (await state(page)).t).toBe(0.25);
    expect((await state(page)).playing).toBe(false);
    await expect(page.locator('.tri-between')).toHaveCount(1);
    await expect.poll(async () => (await hashParams(page)).get('t')).toBe('0.25');
    // Space is the same Play: another quarter, not the end.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Space');
    await expect.poll(async () => (await state(page)).t).toBe(0.5);
    expect((await state(page)).playing).toBe(false);
  });
});
