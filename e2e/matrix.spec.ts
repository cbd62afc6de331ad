/**
 * What is particular to the matrix chapter: its numbers as q, an entry, an
 * example or a typed matrix changes, the lecture's method failing near 180°,
 * the messages for a typed matrix and a link, and the figures as views of
 * their own when embedded. Loading, embedding at every size, hostile URLs,
 * typed slider fields, axe on the default page, Korean and leaks are
 * contract.spec.ts, for every chapter.
 */
import AxeBuilder from '@axe-core/playwright';
import { test, expect, open, chapterState, hashParams, matrixEntries, pageOverflow } from './fixtures';
import type { Locator, Page } from '@playwright/test';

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

/** Types into a field key by key, as a student does (replacing what it shows). */
async function typeInto(page: Page, field: Locator, text: string) {
  await field.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type(text);
}

async function typeMatrix(page: Page, values: readonly (number | string)[]) {
  const entries = ['11', '12', '13', '21', '22', '23', '31', '32', '33'];
  for (const [k, rc] of entries.entries()) await typeInto(page, page.locator(`input[data-entry="${rc}"]`), String(values[k]));
  await page.locator('[data-action="apply-matrix"]').click();
}

/** The nine typed fields' texts. */
const typedFields = (page: Page) => page.locator('input[data-entry]').evaluateAll((fields) => fields.map((f) => (f as HTMLInputElement).value));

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
  await expect(page.locator('[data-region="robust"]')).toHaveAttribute('data-branch', 'z');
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
  await expect.poll(async () => (await chapterState<MatrixState>(page)).entry).toBe('23');
});

test('eq. 11.29: M_{q*}·N_q is filled in and equals the rotation matrix', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  const [x, y, z, w] = Q170 as [number, number, number, number];
  const left = await matrixEntries(page, '[data-formula="left-factor"]', 'd-left');
  expect(left.slice(0, 4)).toEqual([w, -z, y, -x].map(f4));
  const right = await matrixEntries(page, '[data-formula="right-factor"]', 'd-right');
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
  await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
  const state = await chapterState<MatrixState & { lecture: { norm: number } }>(page);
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
  await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0.333333,0.666667,0.666667,0');
  await noKatexErrors(page);
});

test('a typed matrix that is not a rotation gets a message saying which and by how much, and the last rotation stays', async ({ page }) => {
  await open(page, `./#/matrix?q=${Q170_URL}&lang=en`);
  const before = await matrixEntries(page, MATRIX);
  const shown = await typedFields(page);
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
  await expect(message).toHaveAttribute('data-kind', 'notNumber');

  // Nothing changed: same matrix, same q, no m in the URL; the fields keep what was typed, to be corrected.
  expect(await matrixEntries(page, MATRIX)).toEqual(before);
  const state = await chapterState<MatrixState>(page);
  expect(state.m).toBeNull();
  expect([state.q.x, state.q.y, state.q.z, state.q.w]).toEqual(Q170);
  expect((await hashParams(page)).has('m')).toBe(false);
  expect(await typedFields(page)).toEqual(['1', '0', '0', '0', '1', 'x', '0', '0', '1']);
  // An unrelated change leaves them so; "Show the current matrix" puts the matrix in use back, and the message goes.
  await page.locator('[data-control="matrix-entry"] label', { hasText: 'm₃₃' }).click();
  await expect.poll(async () => (await chapterState<MatrixState>(page)).entry).toBe('33');
  expect(await typedFields(page)).toEqual(['1', '0', '0', '0', '1', 'x', '0', '0', '1']);
  await page.locator('[data-action="reset-matrix"]').click();
  await expect.poll(() => typedFields(page)).toEqual(shown);
  await expect(message).toBeHidden();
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
  await expect(page.locator('.typed-message')).toHaveText('The matrix you typed is in use; changing q replaces it.');
  // Changing q replaces it: m leaves the URL and the fields show the matrix of the new q.
  await page.getByRole('button', { name: 'Lecture example' }).click();
  await expect.poll(async () => (await hashParams(page)).has('m')).toBe(false);
  await expect(page.locator('.typed-message')).toBeHidden();
  await expect(page.locator('input[data-entry="11"]')).toHaveValue('0.353553');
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

test('q by Euler angles: the matrix and the URL follow', async ({ page }) => {
  await open(page, './#/matrix?lang=en');
  const before = await matrixEntries(page, MATRIX);
  const shown = await typedFields(page);
  const slider = page.getByRole('slider', { name: 'About x' });
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await hashParams(page)).has('q')).toBe(true);
  await expect.poll(() => matrixEntries(page, MATRIX)).not.toEqual(before);
  // The fields of a typed matrix follow q.
  await expect.poll(() => typedFields(page)).not.toEqual(shown);
});

test('q by components: typed key by key, applied on Enter or Apply, a non-unit q normalized with a note', async ({ page }) => {
  // From q = (0, 0, 0.6, 0.8), q_w = 0.6 gives length 0.8485.
  await open(page, './#/matrix?q=0,0,0.6,0.8&lang=en');
  await page.locator('.quat-editor label', { hasText: 'Components' }).click();
  await expect.poll(async () => (await hashParams(page)).get('mode')).toBe('components');
  const w = page.locator('input[data-component="w"]');
  await typeInto(page, w, '0.6');
  await expect(w).toHaveValue('0.6');
  await page.keyboard.press('Enter');
  await expect(page.locator('.quat-message')).toHaveText('Normalized: the typed quaternion had length 0.8485, so it was divided by it.');
  await expect.poll(() => matrixEntries(page, MATRIX)).toEqual(lectureMatrix([0, 0, Math.SQRT1_2, Math.SQRT1_2]).map(f4));
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,0.707107,0.707107');
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');

  // Typing and then clicking Apply (the field's change fires first) applies the typed values once:
  // the note stays, and the rounded numbers the fields show afterwards are not applied again.
  await typeInto(page, page.locator('input[data-component="x"]'), '2');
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

test('embedded, each figure is a view of its own: view= picks it, the switch changes it, and it scrolls inside the frame', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './#/matrix?embed=1&view=steps&lang=en');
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
  // The controls are in the drawer; an example changes the figure shown.
  await page.getByText('Controls').click();
  await page.getByRole('button', { name: 'Exactly 180°' }).click();
  await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
  expect(await matrixEntries(page, '[data-formula="product"]', 'd-product')).toEqual(lectureMatrix([1 / 3, 2 / 3, 2 / 3, 0]).map(f4));
  expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
});

test('embedded with a link whose m is not a rotation: the notice shows over any view', async ({ page }) => {
  await page.setViewportSize({ width: 640, height: 400 });
  await open(page, './#/matrix?embed=1&view=robust&m=2,0,0,0,2,0,0,0,2&lang=en');
  await expect(page.locator('.matrix-link-notice')).toBeVisible();
  await expect(page.locator('.matrix-link-notice')).toContainText('the rows are not orthonormal');
  await expect(page.locator('[data-region="robust"]')).toBeVisible();
  expect(await pageOverflow(page)).toEqual({ x: 0, y: 0 });
});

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

test('no serious accessibility problems in the chapter’s own states: the failing steps, and a bad link over the embedded steps in Korean', async ({ page }) => {
  for (const url of [
    './#/matrix?lang=en&m=-0.777778,0.444212,0.444677,0.444677,-0.111111,0.888773,0.444212,0.889005,-0.111111',
    // A new document (not a hash change), so that the scan never sees the page before.
    './?embed=1#/matrix?lang=ko&view=steps&m=1,0,0,0,1,0,0,0,-1',
  ]) {
    await open(page, url);
    const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa']).analyze();
    const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
    expect(serious.map((v) => `${url}: ${v.id} at ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
  }
});
