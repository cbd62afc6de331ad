/**
 * What of the matrix chapter needs a real browser: its title in the page, a focused Euler slider moved by its arrow
 * key, the figures as views of their own when embedded (shown and hidden, scrolling inside the frame, no page
 * overflow, the notice of a bad link over any view), and axe in the chapter's own states. Its numbers, messages, URL
 * and reloads are tests/dom/matrix.test.ts. Loading, embedding at every size, hostile URLs, typed slider fields, axe
 * on the default page, Korean and leaks are contract.spec.ts, for every chapter.
 */
import {
  test,
  expect,
  open,
  chapterState,
  hashParams,
  matrixEntries,
  pageOverflow,
  remount,
  seriousAxeViolations,
} from './fixtures';
import type { Page } from '@playwright/test';

interface MatrixState {
  branch: string;
}

const MATRIX = '[data-formula="matrix"]';

/** The nine typed fields' texts. */
const typedFields = (page: Page) =>
  page.locator('input[data-entry]').evaluateAll((fields) => fields.map((f) => (f as HTMLInputElement).value));

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the full page in Korean shows the chapter’s title; q by Euler angles: a focused slider’s arrow key moves the matrix, the URL and the typed fields · embedded, each figure is a view of its own: view= picks it, the switch changes it, and it scrolls inside the frame · a link whose m is not a rotation: the notice shows over any view', async ({
  page,
}) => {
  test.setTimeout(120000);
  await test.step('the full page in Korean shows the chapter’s title; q by Euler angles: a focused slider’s arrow key moves the matrix, the URL and the typed fields', async () => {
    await open(page, './#/matrix?lang=ko');
    await expect(page.locator('h1')).toHaveText('사원수와 행렬');
    const before = await matrixEntries(page, MATRIX);
    const shown = await typedFields(page);
    const slider = page.getByRole('slider', { name: 'x축 회전각' });
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await hashParams(page)).has('q')).toBe(true);
    await expect.poll(() => matrixEntries(page, MATRIX)).not.toEqual(before);
    // The fields of a typed matrix follow q.
    await expect.poll(() => typedFields(page)).not.toEqual(shown);
  });
  await page.setViewportSize({ width: 640, height: 400 });
  await test.step('each figure is a view of its own: view= picks it, the switch changes it, and it scrolls inside the frame', async () => {
    await remount(page, './#/matrix?embed=1&view=steps&lang=en');
    const region = (id: string) => page.locator(`[data-region="${id}"]`);
    await expect(region('steps')).toBeVisible();
    await expect(region('matrix')).toBeHidden();
    await expect(page.locator('.viewport')).toBeHidden();
    // Far longer than the frame: it scrolls inside it, the page does not.
    const scroll = await region('steps').evaluate((e) => ({ height: e.scrollHeight, shown: e.clientHeight }));
    expect(scroll.height).toBeGreaterThan(scroll.shown);
    expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
    await page.locator('[data-control="matrix-view"] label', { hasText: 'Teapot' }).click();
    await expect(page.locator('.viewport')).toBeVisible();
    await expect(region('steps')).toBeHidden();
    await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
    await page.locator('[data-control="matrix-view"] label', { hasText: 'Eq. 11.29' }).click();
    await expect(region('derivation')).toBeVisible();
    await expect(page.locator('.viewport')).toBeHidden();
    await expect.poll(async () => (await hashParams(page)).get('view')).toBe('derivation');
    // The controls are in the drawer; an example changes the figure shown (its numbers: tests/dom/matrix.test.ts).
    await page.getByText('Controls').click();
    await page.getByRole('button', { name: 'Exactly 180°' }).click();
    await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
    expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
  });
  await test.step('a link whose m is not a rotation: the notice shows over any view', async () => {
    await remount(page, './#/matrix?embed=1&view=robust&m=2,0,0,0,2,0,0,0,2&lang=en');
    // What it says: tests/dom/matrix.test.ts.
    await expect(page.locator('.matrix-link-notice')).toBeVisible();
    await expect(page.locator('[data-region="robust"]')).toBeVisible();
    expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
  });
});

// One page for both scans (each opens the chapter's own state from its URL); a scan of the whole chapter takes a good
// part of a minute on a busy machine.
test('no serious accessibility problems in the chapter’s own states: a typed 4-decimal matrix made a rotation, and the sweep where the lecture’s method gives no number · a bad link over the embedded sweep in Korean', async ({
  page,
}) => {
  test.setTimeout(150000);
  for (const [state, url] of [
    [
      'a typed 4-decimal matrix made a rotation, and the sweep where the lecture’s method gives no number',
      './#/matrix?lang=en&m=0.3536,0.933,-0.067,-0.3536,0.067,-0.933,-0.866,0.3536,0.3536&sweep=179.9',
    ],
    ['a bad link over the embedded sweep in Korean', './?embed=1#/matrix?lang=ko&view=sweep&m=1,0,0,0,1,0,0,0,-1'],
  ] as const)
    await test.step(state, async () => {
      await open(page, url);
      expect(await seriousAxeViolations(page)).toEqual([]);
    });
});
