import AxeBuilder from '@axe-core/playwright';
import { test, expect, open, chapterState, hashParams, matrixEntries, countAnimationFrames, pageOverflow } from './fixtures';
import type { Page } from '@playwright/test';

/** 4 decimals, never "-0.0000" (as the page prints numbers). */
const f4 = (v: number) => {
  const s = v.toFixed(4);
  return s === '-0.0000' ? '0.0000' : s;
};

/** The lecture's 4×4 matrix of a unit q, written out here from the slide (independent of the app's code). */
function lectureMatrix(q: readonly number[]): number[] {
  const [x, y, z, w] = q as [number, number, number, number];
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0,
    2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0,
    2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0,
    0, 0, 0, 1,
  ];
}

/** 170° about (0.2, 0.3, 0.9): q_w = cos 85° is small, q_z the largest component. */
const AXIS = [0.2, 0.3, 0.9].map((c) => c / Math.hypot(0.2, 0.3, 0.9));
const HALF = (170 / 2) * (Math.PI / 180);
const Q170 = [...AXIS.map((c) => Number((c * Math.sin(HALF)).toFixed(6))), Number(Math.cos(HALF).toFixed(6))];
const Q170_URL = Q170.join(',');

interface MatrixState {
  q: { x: number; y: number; z: number; w: number };
  m: number[] | null;
  branch: string;
  entry: string;
  view: string;
  mode: string;
  lecture: { status: string };
}

const MATRIX = '[data-formula="matrix"]';

/** The numbers in the elements a selector finds, as text, with KaTeX's minus sign (U+2212) read as "-". */
async function numbers(page: Page, selector: string): Promise<string[]> {
  return (await page.locator(selector).allTextContents()).map((s) => s.replace(/\u2212/g, '-'));
}

async function noKatexErrors(page: Page) {
  await expect(page.locator('.katex-error')).toHaveCount(0);
}

async function typeMatrix(page: Page, values: readonly (number | string)[]) {
  const entries = ['11', '12', '13', '21', '22', '23', '31', '32', '33'];
  for (const [k, rc] of entries.entries()) await page.locator(`input[data-entry="${rc}"]`).fill(String(values[k]));
  await page.locator('[data-action="apply-matrix"]').click();
}

test('#/matrix?q=… shows the lecture’s matrix with its numbers, the steps, and the branch the robust method uses', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  const expected = lectureMatrix(Q170).map(f4);
  expect(await matrixEntries(page, MATRIX)).toEqual(expected);
  // The entry picked (m11 by default) with its formula and number.
  expect(await numbers(page, '[data-formula="entry"] .katex-html .entry-value')).toEqual([expected[0]!]);
  // The lecture's method: the sum of the diagonal is 4q_w².
  const w = Q170[3]!;
  expect(await numbers(page, '[data-formula="sum"] .katex-html .lecture-sum')).toEqual([f4(4 * w * w)]);
  expect(await numbers(page, '[data-formula="root"] .katex-html .lecture-w')).toEqual([f4(w)]);
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
  await expect(page.locator('.lecture-status')).toContainText('Right to the digits shown');
  // q_z is the largest component: the robust method takes its root, marked on m33.
  expect((await chapterState<MatrixState>(page)).branch).toBe('z');
  await expect(page.locator('[data-figure="robust"]')).toHaveAttribute('data-branch', 'z');
  expect(await numbers(page, '[data-formula="robust-matrix"] .katex-html .boxpad .r-entry')).toEqual([expected[10]!]);
  expect(await numbers(page, '[data-formula="squares"] .katex-html .boxpad .square-z')).toEqual([f4(4 * Q170[2]! ** 2)]);
  expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual(Q170.map(f4));
  await noKatexErrors(page);
});

test('picking an entry shows its formula with the numbers of q, and the URL keeps it', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  await page.locator('[data-control="matrix-entry"] label', { hasText: 'm₂₃' }).click();
  const m23 = lectureMatrix(Q170)[6]!;
  await expect.poll(() => numbers(page, '[data-formula="entry"] .katex-html .entry-value')).toEqual([f4(m23)]);
  await expect(page.locator('[data-formula="entry"] annotation')).toContainText('2(q_y q_z - q_w q_x)');
  await expect.poll(async () => (await hashParams(page)).get('entry')).toBe('23');
  // The marked entry of the numeric matrix moved with it.
  expect(await numbers(page, `${MATRIX} .katex-html .boxpad .m-entry`)).toEqual([f4(m23)]);
});

test('eq. 11.29: M_{q*}·N_q is filled in and equals the rotation matrix', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  const [x, y, z, w] = Q170 as [number, number, number, number];
  const left = await matrixEntries(page, '[data-formula="factors"]', 'd-left');
  expect(left.slice(0, 4)).toEqual([w, -z, y, -x].map(f4));
  const right = await matrixEntries(page, '[data-formula="factors"]', 'd-right');
  expect(right.slice(0, 4)).toEqual([w, -z, y, x].map(f4));
  expect(await matrixEntries(page, '[data-formula="product"]', 'd-product')).toEqual(await matrixEntries(page, MATRIX));
  await expect(page.locator('.deriv-equal')).toContainText('It is the matrix M above');
  expect(await numbers(page, '[data-formula="first"] .katex-html .first-expanded')).toEqual([f4(1 - 2 * (y * y + z * z))]);
});

test('“Near 180°” shows the lecture’s method blowing up, and the robust method right, on branch y', async ({ page }) => {
  await open(page, './#/matrix?lang=en');
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
  await page.getByRole('button', { name: 'Near 180°' }).click();
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'wrong');
  await expect(page.locator('.lecture-status')).toContainText('Wrong: this q is off by up to');
  const state = await chapterState<MatrixState & { lecture: { norm: number } }>(page);
  expect(state.branch).toBe('y');
  expect(state.lecture.norm).toBeGreaterThan(1000);
  expect(state.m).toEqual([-0.777778, 0.444212, 0.444677, 0.444677, -0.111111, 0.888773, 0.444212, 0.889005, -0.111111]);
  // The lecture's q_z is in the ten thousands; the robust q is (1, 2, 2)/3 with a tiny q_w.
  expect(await numbers(page, '[data-formula="z"] .katex-html .lecture-z')).toEqual([expect.stringMatching(/^2\d{4}\.\d{4}$/)]);
  expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual(['0.3333', '0.6667', '0.6667', '1.74×10-4']);
  await expect(page.locator('[data-formula="source"]')).toContainText('typed');
  await expect.poll(async () => (await hashParams(page)).get('m')).toBe('-0.777778,0.444212,0.444677,0.444677,-0.111111,0.888773,0.444212,0.889005,-0.111111');
  await noKatexErrors(page);
  // A reload converts the same typed matrix again.
  await page.reload();
  await page.locator('.chapter[data-state]').waitFor();
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'wrong');
  await expect(page.locator('.typed-message')).toHaveText('The matrix you typed is in use; changing q replaces it.');
});

test('“Exactly 180°”: q_w = 0 and the lecture’s method divides by zero', async ({ page }) => {
  await open(page, './#/matrix?lang=en');
  await page.getByRole('button', { name: 'Exactly 180°' }).click();
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'fails');
  await expect(page.locator('.lecture-status')).toContainText('division by zero');
  expect(await numbers(page, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual(['NaN', 'NaN', 'NaN', '0.0000']);
  expect((await chapterState<MatrixState>(page)).branch).toBe('y');
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0.333333,0.666667,0.666667,0');
  await noKatexErrors(page);
});

test('a typed matrix that is not a rotation gets a message saying which and by how much, and the last rotation stays', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  const before = await matrixEntries(page, MATRIX);
  const message = page.locator('.typed-message');

  await typeMatrix(page, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
  await expect(message).toHaveText('Not a rotation: det M = -1.0000. This matrix is a reflection (a mirror image); a rotation has det M = +1. Kept the last rotation.');
  await expect(message).toHaveAttribute('data-kind', 'reflection');

  await typeMatrix(page, [2, 0, 0, 0, 2, 0, 0, 0, 2]);
  await expect(message).toHaveText('Not a rotation: the rows are not orthonormal. The largest entry of M Mᵀ − I is 3.0000 (a rotation has 0; up to 0.00001 is accepted), and det M = 8.0000. Kept the last rotation.');

  await typeMatrix(page, [1, 0, 0, 0, 1, 0.01, 0, 0, 1]);
  await expect(message).toContainText('The largest entry of M Mᵀ − I is 0.0100');

  await typeMatrix(page, [1, 0, 0, 0, 1, 'x', 0, 0, 1]);
  await expect(message).toHaveText('Row 2, column 3 is not a number. Kept the last rotation.');

  // Nothing changed: same matrix, same q, no m in the URL.
  expect(await matrixEntries(page, MATRIX)).toEqual(before);
  const state = await chapterState<MatrixState>(page);
  expect(state.m).toBeNull();
  expect([state.q.x, state.q.y, state.q.z, state.q.w]).toEqual(Q170);
  expect((await hashParams(page)).has('m')).toBe(false);
  await noKatexErrors(page);
});

test('a typed rotation is applied: its q, its matrix, the URL, and a reload', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  await typeMatrix(page, [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  await expect(page.locator('.typed-message')).toContainText('Applied: a rotation');
  expect(await matrixEntries(page, MATRIX)).toEqual(['0.0000', '-1.0000', '0.0000', '0.0000', '1.0000', '0.0000', '0.0000', '0.0000', '0.0000', '0.0000', '1.0000', '0.0000', '0.0000', '0.0000', '0.0000', '1.0000']);
  await expect.poll(async () => (await hashParams(page)).get('m')).toBe('0,-1,0,1,0,0,0,0,1');
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,0.707107,0.707107');
  // The quaternion editor shows the new q too.
  await page.locator('.quat-editor label', { hasText: 'Components' }).click();
  await expect(page.locator('input[data-component="z"]')).toHaveValue('0.7071');
  await page.reload();
  await page.locator('.chapter[data-state]').waitFor();
  expect((await chapterState<MatrixState>(page)).m).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
});

test('a link whose m is not a rotation says so, falls back to q and is rewritten', async ({ page }) => {
  await open(page, `./#/matrix?m=1,0,0,0,1,0,0,0,-1&q=${Q170_URL}&lang=en`);
  const notice = page.locator('.matrix-link-notice');
  await expect(notice).toBeVisible();
  await expect(notice).toHaveText('Not a rotation: det M = -1.0000. This matrix is a reflection (a mirror image); a rotation has det M = +1. The matrix m in the link was not used; q is shown instead.');
  expect(await matrixEntries(page, MATRIX)).toEqual(lectureMatrix(Q170).map(f4));
  await expect.poll(async () => (await hashParams(page)).has('m')).toBe(false);
  expect((await hashParams(page)).get('q')).toBe(Q170_URL);
  // The typed fields show what the link had, so it can be corrected.
  await expect(page.locator('input[data-entry="33"]')).toHaveValue('-1');
});

test('q by Euler angles or by components: the matrix and the URL follow, a non-unit q is normalized with a note', async ({ page }) => {
  await open(page, './#/matrix?lang=en');
  const before = await matrixEntries(page, MATRIX);
  const slider = page.getByRole('slider', { name: 'About x' });
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await hashParams(page)).has('q')).toBe(true);
  expect(await matrixEntries(page, MATRIX)).not.toEqual(before);

  // Each component field applies when it is changed: from q = (0, 0, 0.6, 0.8), q_w = 0.6 gives length 0.8485.
  await open(page, './#/matrix?q=0,0,0.6,0.8&lang=en');
  await page.locator('.quat-editor label', { hasText: 'Components' }).click();
  await expect.poll(async () => (await hashParams(page)).get('mode')).toBe('components');
  await page.locator('input[data-component="w"]').fill('0.6');
  await page.locator('input[data-component="w"]').press('Enter');
  await expect(page.locator('.quat-message')).toHaveText('Normalized: the typed quaternion had length 0.8485, so it was divided by it.');
  expect(await matrixEntries(page, MATRIX)).toEqual(lectureMatrix([0, 0, Math.SQRT1_2, Math.SQRT1_2]).map(f4));
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,0.707107,0.707107');
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');

  // Typing and then clicking Apply (the field's change fires first) applies the typed values once:
  // the note stays, and the rounded numbers the fields show afterwards are not applied again.
  await page.locator('input[data-component="x"]').fill('2');
  await page.locator('[data-action="apply-components"]').click();
  await expect(page.locator('.quat-message')).toHaveText('Normalized: the typed quaternion had length 2.2361, so it was divided by it.');
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0.894429,0,0.316225,0.316225');
});

test('a negative q_w: the way back returns −q, the same rotation', async ({ page }) => {
  await open(page, './#/matrix?q=0,0,-0.6,-0.8&lang=en');
  await expect(page.locator('.matrix-sign')).toBeVisible();
  expect(await numbers(page, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual(['0.0000', '0.0000', '0.6000', '0.8000']);
  expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual(['0.0000', '0.0000', '0.6000', '0.8000']);
});

test('an untouched page requests no animation frames', async ({ page }) => {
  await open(page, './#/matrix?lang=en');
  await page.waitForTimeout(800);
  expect(await countAnimationFrames(page, 2000)).toBe(0);
});

for (const size of [{ width: 640, height: 400 }, { width: 320, height: 240 }]) {
  test(`embed ${size.width}×${size.height}: one view at a time, chosen by view=, with a switch, and no scrollbars`, async ({ page }) => {
    await page.setViewportSize(size);
    await open(page, './#/matrix?embed=1&view=steps&lang=en');
    await expect(page.locator('.app-header')).toHaveCount(0);
    await expect(page.locator('[data-figure="steps"]')).toBeVisible();
    await expect(page.locator('[data-figure="matrix"]')).toBeHidden();
    await expect(page.locator('.viewport')).toBeHidden();
    const overflow = () => pageOverflow(page);
    expect(await overflow()).toEqual({ x: 0, y: 0 });
    await page.locator('[data-control="matrix-view"] label', { hasText: 'Teapot' }).click();
    await expect(page.locator('.viewport')).toBeVisible();
    await expect(page.locator('[data-figure="steps"]')).toBeHidden();
    const box = await page.locator('.viewport').boundingBox();
    expect(box!.width).toBeGreaterThan(size.width * 0.9);
    expect(box!.height).toBeGreaterThan(size.height * 0.75);
    await expect.poll(async () => (await hashParams(page)).has('view')).toBe(false);
    await page.locator('[data-control="matrix-view"] label', { hasText: 'Eq. 11.29' }).click();
    await expect(page.locator('[data-figure="derivation"]')).toBeVisible();
    await expect.poll(async () => (await hashParams(page)).get('view')).toBe('derivation');
    expect(await overflow()).toEqual({ x: 0, y: 0 });
    // The controls are one click away, in the drawer.
    await page.getByText('Controls').click();
    await expect(page.getByRole('button', { name: 'Near 180°' })).toBeVisible();
    expect(await overflow()).toEqual({ x: 0, y: 0 });
  });
}

test('in Korean: the chapter, its steps and its messages', async ({ page }) => {
  await open(page, './#/matrix?lang=ko');
  await expect(page.locator('h1')).toHaveText('사원수와 행렬');
  await expect(page.locator('[data-step="sum"]')).toContainText('대각합(트레이스)');
  await expect(page.locator('.lecture-status')).toContainText('맞습니다');
  await page.getByRole('button', { name: '180° 근처' }).click();
  await expect(page.locator('.lecture-status')).toContainText('틀렸습니다');
  await expect(page.getByRole('button', { name: '행렬 적용' })).toBeVisible();
  await typeMatrix(page, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
  await expect(page.locator('.typed-message')).toHaveText('회전 행렬이 아닙니다. det M = -1.0000이므로 이 행렬은 반사(거울상)입니다. 회전 행렬은 det M = +1입니다. 마지막 회전을 그대로 유지했습니다.');
  await noKatexErrors(page);
});

test('the full page opened with view= starts at that figure', async ({ page }) => {
  await open(page, './#/matrix?view=robust&lang=en');
  await expect(page.locator('[data-figure="robust"]')).toBeInViewport();
  await expect(page.locator('.viewport')).not.toBeInViewport();
});

test('no serious accessibility problems: the failing steps, a bad link, and the embedded steps in Korean', async ({ page }) => {
  for (const url of [
    './#/matrix?lang=en&m=-0.777778,0.444212,0.444677,0.444677,-0.111111,0.888773,0.444212,0.889005,-0.111111',
    './#/matrix?lang=en&m=1,0,0,0,1,0,0,0,-1',
    './#/matrix?lang=ko&embed=1&view=steps',
  ]) {
    await open(page, url);
    const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa']).analyze();
    const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(serious.map((v) => `${url}: ${v.id} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
  }
});
