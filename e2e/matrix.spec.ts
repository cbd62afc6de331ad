/**
 * What is particular to the matrix chapter: its numbers as q, an entry, an
 * example or a typed matrix changes, a typed matrix made its nearest rotation
 * (the page's own 4-decimal numbers accepted), the lecture's method failing
 * near 180° and the sweep that plots it, the messages for a typed matrix and
 * a link, and the figures as views of their own when embedded. Loading, embedding at every size, hostile URLs,
 * typed slider fields, axe on the default page, Korean and leaks are
 * contract.spec.ts, for every chapter.
 */
import {
  test,
  expect,
  open,
  chapterState,
  hashParams,
  matrixEntries,
  pageOverflow,
  typeInto,
  remount,
  seriousAxeViolations,
} from './fixtures';
import { f4, SLIDE_MATRIX } from '../tests/helpers/lecture';
import type { Page } from '@playwright/test';

/** 4 decimals, never "-0.0000" (as the page prints numbers). */

/** The lecture's 4×4 matrix of a unit q, written out here from the slide (independent of the app's code). */
function lectureMatrix(q: readonly number[]): number[] {
  const [x, y, z, w] = q as [number, number, number, number];
  return [
    1 - 2 * (y * y + z * z),
    2 * (x * y - w * z),
    2 * (x * z + w * y),
    0,
    2 * (x * y + w * z),
    1 - 2 * (x * x + z * z),
    2 * (y * z - w * x),
    0,
    2 * (x * z - w * y),
    2 * (y * z + w * x),
    1 - 2 * (x * x + y * y),
    0,
    0,
    0,
    0,
    1,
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

/**
 * Types the entries that differ from what the fields show, key by key as a student corrects a matrix (Enter would
 * apply the form after the first), then presses Apply.
 */
async function typeMatrix(page: Page, values: readonly (number | string)[]) {
  const entries = ['11', '12', '13', '21', '22', '23', '31', '32', '33'];
  for (const [k, rc] of entries.entries()) {
    const field = page.locator(`input[data-entry="${rc}"]`);
    if ((await field.inputValue()) !== String(values[k]))
      await typeInto(page, field, String(values[k]), { enter: false });
  }
  await page.locator('[data-action="apply-matrix"]').click();
}

/** A number as the page writes one that may be tiny or huge: 4 decimals, or a mantissa and a power of ten (below 10⁻³, from 10⁵). */
function pow10(v: number): string {
  if (Number.isNaN(v)) return 'NaN';
  if (v !== 0 && (Math.abs(v) < 1e-3 || Math.abs(v) >= 1e5)) {
    const [mantissa, exponent] = v.toExponential(2).split('e');
    return `${mantissa}×10${String(Number(exponent)).replace(/[-0-9]/g, (c) => '⁻⁰¹²³⁴⁵⁶⁷⁸⁹'['-0123456789'.indexOf(c)]!)}`;
  }
  return f4(v);
}

/**
 * The sweep's numbers, worked out here from the lecture's slides and the robust method's formulas (independent of the
 * app's code): the matrix of θ about u written with `digits` decimals, q back both ways, and each q's largest
 * component error against the exact q, up to sign.
 */
function sweepErrors(degrees: number, axis: readonly number[], digits: number): { lecture: number; robust: number } {
  const half = (degrees * Math.PI) / 360;
  const length = Math.hypot(...axis);
  const exact = [...axis.map((c) => (c / length) * Math.sin(half)), Math.cos(half)];
  const k = 10 ** digits;
  const m = lectureMatrix(exact).map((v) => Math.round(v * k) / k);
  const at = (i: number, j: number) => m[4 * (i - 1) + (j - 1)]!;
  const distance = (q: readonly number[]) => {
    const off = (s: number) => Math.max(...q.map((c, i) => Math.abs(s * c - exact[i]!)));
    return q.every(Number.isFinite) ? Math.min(off(1), off(-1)) : NaN;
  };
  // The lecture: 4q_w² is the sum of the 4×4 diagonal; then m32 − m23, m13 − m31, m21 − m12 over 4q_w.
  const w = Math.sqrt(at(1, 1) + at(2, 2) + at(3, 3) + at(4, 4)) / 2;
  const lecture = [
    (at(3, 2) - at(2, 3)) / (4 * w),
    (at(1, 3) - at(3, 1)) / (4 * w),
    (at(2, 1) - at(1, 2)) / (4 * w),
    w,
  ];
  // The robust method: the root of the largest of 4q_w², 4q_x², 4q_y², 4q_z², the rest from off-diagonal sums and differences.
  const [a, b, c] = [at(1, 1), at(2, 2), at(3, 3)];
  const squares = [1 + a - b - c, 1 - a + b - c, 1 - a - b + c, 1 + a + b + c];
  const branch = squares.indexOf(Math.max(...squares));
  const root = Math.sqrt(squares[branch]!) / 2;
  const d = 4 * root;
  const robust = [
    [root, (at(1, 2) + at(2, 1)) / d, (at(1, 3) + at(3, 1)) / d, (at(3, 2) - at(2, 3)) / d],
    [(at(1, 2) + at(2, 1)) / d, root, (at(2, 3) + at(3, 2)) / d, (at(1, 3) - at(3, 1)) / d],
    [(at(1, 3) + at(3, 1)) / d, (at(2, 3) + at(3, 2)) / d, root, (at(2, 1) - at(1, 2)) / d],
    [(at(3, 2) - at(2, 3)) / d, (at(1, 3) - at(3, 1)) / d, (at(2, 1) - at(1, 2)) / d, root],
  ][branch]!;
  return { lecture: distance(lecture), robust: distance(robust) };
}

/** The nine typed fields' texts. */
const typedFields = (page: Page) =>
  page.locator('input[data-entry]').evaluateAll((fields) => fields.map((f) => (f as HTMLInputElement).value));

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('#/matrix?q=… shows the lecture’s matrix with its numbers, the steps, and the branch the robust method uses · picking an entry shows its formula with the numbers of q, and the URL keeps it · eq. 11.29: M_{q*}·N_q is filled in and equals the rotation matrix · a typed matrix that is not a rotation gets a message saying which and by how much, and the last rotation stays · a typed rotation is applied: its q, its matrix, the URL, and a reload', async ({
  page,
}) => {
  test.setTimeout(150000);
  await test.step('#/matrix?q=… shows the lecture’s matrix with its numbers, the steps, and the branch the robust method uses', async () => {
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
    expect(await numbers(page, '[data-formula="squares"] .katex-html .boxpad .square-z')).toEqual([
      f4(4 * Q170[2]! ** 2),
    ]);
    expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual(Q170.map(f4));
    await noKatexErrors(page);
  });
  await test.step('picking an entry shows its formula with the numbers of q, and the URL keeps it', async () => {
    await remount(page, `./#/matrix?q=${Q170_URL}&lang=en`);
    await page.locator('[data-control="matrix-entry"] label', { hasText: 'm₂₃' }).click();
    const m23 = lectureMatrix(Q170)[6]!;
    await expect.poll(() => numbers(page, '[data-formula="entry"] .katex-html .entry-value')).toEqual([f4(m23)]);
    await expect(page.locator('[data-formula="entry"] annotation')).toContainText('2(q_y q_z - q_w q_x)');
    await expect.poll(async () => (await hashParams(page)).get('entry')).toBe('23');
    // The marked entry of the numeric matrix moved with it.
    expect(await numbers(page, `${MATRIX} .katex-html .boxpad .m-entry`)).toEqual([f4(m23)]);
    await expect.poll(async () => (await chapterState<MatrixState>(page)).entry).toBe('23');
  });
  await test.step('eq. 11.29: M_{q*}·N_q is filled in and equals the rotation matrix', async () => {
    await remount(page, `./#/matrix?q=${Q170_URL}&lang=en`);
    const [x, y, z, w] = Q170 as [number, number, number, number];
    const left = await matrixEntries(page, '[data-formula="left-factor"]', 'd-left');
    expect(left.slice(0, 4)).toEqual([w, -z, y, -x].map(f4));
    const right = await matrixEntries(page, '[data-formula="right-factor"]', 'd-right');
    expect(right.slice(0, 4)).toEqual([w, -z, y, x].map(f4));
    expect(await matrixEntries(page, '[data-formula="product"]', 'd-product')).toEqual(
      await matrixEntries(page, MATRIX),
    );
    await expect(page.locator('.deriv-equal')).toContainText('It is the matrix M of eq. (11.26) above');
    expect(await numbers(page, '[data-formula="first"] .katex-html .first-expanded')).toEqual([
      f4(1 - 2 * (y * y + z * z)),
    ]);
  });
  await test.step('a typed matrix that is not a rotation gets a message saying which and by how much, and the last rotation stays', async () => {
    await remount(page, `./#/matrix?q=${Q170_URL}&lang=en`);
    const before = await matrixEntries(page, MATRIX);
    const shown = await typedFields(page);
    const message = page.locator('.typed-message');

    await typeMatrix(page, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
    await expect(message).toHaveText(
      'Not a rotation: det M = -1.0000. This matrix is a reflection (a mirror image); a rotation has det M = +1. Kept the last rotation.',
    );
    await expect(message).toHaveAttribute('data-kind', 'reflection');

    await typeMatrix(page, [2, 0, 0, 0, 2, 0, 0, 0, 2]);
    await expect(message).toHaveText(
      'Not a rotation: the rows are not orthonormal. The largest entry of M Mᵀ − I is 3.0000 (a rotation has 0; up to 5.00×10⁻⁴ is accepted), and det M = 8.0000. Kept the last rotation.',
    );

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
  await test.step('a typed rotation is applied: its q, its matrix, the URL, and a reload', async () => {
    await remount(page, `./#/matrix?q=${Q170_URL}&lang=en`);
    await typeMatrix(page, [0, -1, 0, 1, 0, 0, 0, 0, 1]);
    await expect(page.locator('.typed-message')).toContainText('Applied: a rotation');
    expect(await matrixEntries(page, MATRIX)).toEqual([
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
    // The lecture's exact forms, typed key by key: 45° about z as √2/2 and −√2/2.
    const [c, s] = ['√2/2', '√2/2'];
    await typeMatrix(page, [c, `−${s}`, 0, s, c, 0, 0, 0, 1]);
    await expect(page.locator('.typed-message')).toContainText('Applied: a rotation');
    await expect
      .poll(async () => (await hashParams(page)).get('m'))
      .toBe('0.707107,-0.707107,0,0.707107,0.707107,0,0,0,1');
    expect((await chapterState<MatrixState>(page)).q).toEqual({ x: 0, y: 0, z: 0.382683, w: 0.92388 });
  });
});

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('“Near 180°”: the lecture’s method divides by a tiny 4q_w; written with 6 decimals its q blows up, the robust one is right · the sweep towards 180°: both errors at a few angles, from the slider’s field, the axis and the decimals · the slide’s matrix typed with the 4 decimals the page prints is accepted: made its nearest rotation, the correction shown · “Exactly 180°”: q_w = 0 and the lecture’s method divides by zero · q by Euler angles: the matrix and the URL follow', async ({
  page,
}) => {
  test.setTimeout(150000);
  await test.step('“Near 180°”: the lecture’s method divides by a tiny 4q_w; written with 6 decimals its q blows up, the robust one is right', async () => {
    await open(page, './#/matrix?lang=en');
    await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
    await page.getByRole('button', { name: 'Near 180°' }).click();
    // From q's own matrix the lecture's way is still right, but every error in the entries grows some 1400 times.
    await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
    await expect(page.locator('.lecture-status')).toContainText(/grows 1432\.\d{4} times/);
    await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
    expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual([
      '0.3333',
      '0.6667',
      '0.6667',
      '1.75×10-4',
    ]);
    // The sweep is at the same turn, its matrix written with 6 decimals: the lecture's q_z is in the ten thousands.
    await expect
      .poll(async () => hashParams(page).then((p) => [p.get('sweep'), p.get('digits'), p.has('about'), p.has('m')]))
      .toEqual(['179.98', '6', false, false]);
    const lecture = page.locator('[data-table="sweep"] tr[data-row="lecture"] td');
    // Its cells: the error, then q_x, q_y, q_z, q_w.
    await expect(lecture.nth(3)).toHaveText(/^2\d{4}\.\d{4}$/);
    await expect(page.locator('[data-table="sweep"] tr[data-row="robust"] td')).toHaveText([
      /^\d\.\d\d×10⁻⁷$/,
      '0.3333',
      '0.6667',
      '0.6667',
      /^1\.7\d×10⁻⁴$/,
    ]);
    await expect(page.locator('.sweep-verdict[data-method="lecture"]')).toHaveAttribute('data-verdict', 'wrong');
    await expect(page.locator('.sweep-verdict[data-method="robust"]')).toHaveAttribute('data-verdict', 'ok');
    await noKatexErrors(page);
  });
  await test.step('the sweep towards 180°: both errors at a few angles, from the slider’s field, the axis and the decimals', async () => {
    await remount(page, './#/matrix?lang=en');
    const errorCell = (method: string) => page.locator(`[data-table="sweep"] td[data-error="${method}"]`);
    const published = async () =>
      (await chapterState<{ sweep: { lecture: number | null; robust: number | null } }>(page)).sweep;
    const u = [1, 2, 2];
    const check = async (degrees: number, axis: readonly number[], digits: number) => {
      const expected = sweepErrors(degrees, axis, digits);
      // Below 10⁻¹² an error is the last bit of a double, computed in another order here: it only has to be that small.
      const text = (v: number) => (v < 1e-12 ? /^(0\.0000|\d\.\d\d×10⁻1\d)$/ : pow10(v));
      await expect(errorCell('lecture')).toHaveText(text(expected.lecture));
      await expect(errorCell('robust')).toHaveText(text(expected.robust));
      const shown = await published();
      // data-state carries them unrounded (NaN as null).
      for (const method of ['lecture', 'robust'] as const) {
        const [want, got] = [expected[method], shown[method]];
        if (Number.isNaN(want)) expect(got).toBeNull();
        else if (want < 1e-12) expect(got).toBeLessThan(1e-12);
        else expect(got! / want).toBeCloseTo(1, 6);
      }
      return expected;
    };
    // 170° about (1, 2, 2), 4 decimals (the defaults): the lecture's q is already wrong in the digits shown.
    const at170 = await check(170, u, 4);
    expect(at170.lecture).toBeGreaterThan(5e-5);
    await expect(page.locator('.sweep-verdict[data-method="lecture"]')).toHaveText(
      `Lecture’s: wrong in the 4 decimals shown (error ${pow10(at170.lecture)}).`,
    );
    const field = page.locator('input.number-field[data-key="sweep"]');
    const markerX = () => page.locator('.sweep-marker').getAttribute('x1').then(Number);
    const before = await markerX();
    await typeInto(page, field, '179');
    const at179 = await check(179, u, 4);
    expect(at179.lecture).toBeGreaterThan(10 * at170.lecture);
    expect(await markerX()).toBeGreaterThan(before);
    // Closer still, the rounded diagonal adds up to less than 0: no number at all.
    await typeInto(page, field, '179.9');
    await check(179.9, u, 4);
    await expect(page.locator('.sweep-verdict[data-method="lecture"]')).toHaveText(
      'Lecture’s: no number at all (NaN).',
    );
    // With 6 decimals it is a number again, far off; the robust error shrinks with the rounding.
    await page.locator('[data-control="matrix-digits"] label', { hasText: '6 decimals' }).click();
    const six = await check(179.9, u, 6);
    expect(six.robust).toBeLessThan(1e-6);
    // About x at 90°: the entries are 0 and ±1, written exactly, and both ways back are exact.
    await page.locator('[data-control="matrix-about"] label', { hasText: /^x$/ }).click();
    await typeInto(page, field, '90');
    await check(90, [1, 0, 0], 6);
    await expect(errorCell('lecture')).toHaveText('0.0000');
    await expect
      .poll(async () => hashParams(page).then((p) => [p.get('sweep'), p.get('about'), p.get('digits'), p.has('q')]))
      .toEqual(['90', 'x', '6', false]);
    // A reload shows the same.
    await page.reload();
    await page.locator('.chapter[data-state]').waitFor();
    await expect(field).toHaveValue('90.00');
    await expect(errorCell('lecture')).toHaveText('0.0000');
    await noKatexErrors(page);
  });
  await test.step('the slide’s matrix typed with the 4 decimals the page prints is accepted: made its nearest rotation, the correction shown', async () => {
    await remount(page, './#/matrix?lang=en');
    // The matrix M the page shows for the lecture example, as a student copies it.
    const shown = (await matrixEntries(page, MATRIX)).filter((_, k) => k % 4 !== 3 && k < 12);
    expect(shown).toEqual(SLIDE_MATRIX);
    await typeMatrix(page, shown);
    const typed = shown.map(Number);
    // How far it is from orthonormal, worked out here: the largest entry of M Mᵀ − I.
    const rows = [0, 1, 2].map((i) => typed.slice(3 * i, 3 * i + 3));
    const orthonormal = Math.max(
      ...rows.flatMap((a, i) =>
        rows.map((b, j) => Math.abs(a.reduce((s, v, k) => s + v * b[k]!, 0) - (i === j ? 1 : 0))),
      ),
    );
    expect(orthonormal).toBeGreaterThan(1e-5);
    await expect(page.locator('.typed-message')).toHaveAttribute('data-kind', 'ok');
    await expect(page.locator('.typed-message')).toContainText(
      `Applied: a rotation up to rounding (largest entry of M Mᵀ − I: ${pow10(orthonormal)}, det M = 1.0000`,
    );
    await expect(page.locator('.typed-message')).toContainText(
      'It was replaced by its nearest rotation, which moves no entry by more than',
    );
    // The correction is the first step of the way back, with its size.
    const step = page.locator('[data-step="correct"]');
    await expect(step).toBeVisible();
    await expect(step).toContainText('polar decomposition');
    const { correction } = await chapterState<{ correction: { size: number; largest: number } }>(page);
    // No farther than the exact slide matrix the numbers were rounded from (the nearest rotation can only be nearer).
    const [r2, r3] = [Math.SQRT2, Math.sqrt(3)];
    const exact = [r2 / 4, (2 + r3) / 4, (-2 + r3) / 4, -r2 / 4, (2 - r3) / 4, (-2 - r3) / 4, -r3 / 2, r2 / 4, r2 / 4];
    expect(correction.size).toBeGreaterThan(0);
    expect(correction.size).toBeLessThanOrEqual(Math.hypot(...typed.map((v, k) => v - exact[k]!)));
    const [mantissa, exponent] = correction.size.toExponential(2).split('e');
    expect(await numbers(page, '[data-step="correct"] .katex-html .correction-size')).toEqual([
      `${mantissa}×10${Number(exponent)}`,
    ]);
    // The steps go on from that rotation, and get the lecture's q.
    await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');
    expect(await numbers(page, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
      '0.4830',
      '0.2999',
      '-0.4830',
      '0.6660',
    ]);
    await expect
      .poll(async () => (await hashParams(page)).get('m'))
      .toBe('0.3536,0.933,-0.067,-0.3536,0.067,-0.933,-0.866,0.3536,0.3536');
    await noKatexErrors(page);
  });
  await test.step('“Exactly 180°”: q_w = 0 and the lecture’s method divides by zero', async () => {
    await remount(page, './#/matrix?lang=en');
    await page.getByRole('button', { name: 'Exactly 180°' }).click();
    await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'fails');
    await expect(page.locator('.lecture-status')).toContainText('division by zero');
    expect(await numbers(page, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
      'NaN',
      'NaN',
      'NaN',
      '0.0000',
    ]);
    await expect.poll(async () => (await chapterState<MatrixState>(page)).branch).toBe('y');
    await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0.333333,0.666667,0.666667,0');
    await noKatexErrors(page);
  });
  await test.step('q by Euler angles: the matrix and the URL follow', async () => {
    await remount(page, './#/matrix?lang=en');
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
});

test('a typed matrix just beyond the tolerance is refused with the specific message, and the last rotation stays', async ({
  page,
}) => {
  // From the matrix of a quarter turn about z, one entry at a time.
  await open(page, './#/matrix?q=0,0,0.707107,0.707107&lang=en');
  const before = await matrixEntries(page, MATRIX);
  const message = page.locator('.typed-message');
  // m33 three parts in ten thousand long: its row's length² is off by 6·10⁻⁴, above the 5·10⁻⁴ accepted.
  await typeMatrix(page, [0, -1, 0, 1, 0, 0, 0, 0, 1.0003]);
  await expect(message).toHaveText(
    'Not a rotation: the rows are not orthonormal. The largest entry of M Mᵀ − I is 6.00×10⁻⁴ (a rotation has 0; up to 5.00×10⁻⁴ is accepted), and det M = 1.0003. Kept the last rotation.',
  );
  await expect(message).toHaveAttribute('data-kind', 'notOrthonormal');
  expect(await matrixEntries(page, MATRIX)).toEqual(before);
  expect((await hashParams(page)).has('m')).toBe(false);
  // Every row 1.0002 long: nearly orthonormal, but det M = 1.0006.
  await typeMatrix(page, [0, -1.0002, 0, 1.0002, 0, 0, 0, 0, 1.0002]);
  await expect(message).toHaveText(
    'Not a rotation: det M = 1.000600, further than 5.00×10⁻⁴ from +1. The rows are nearly orthonormal but all a little too long or too short. Kept the last rotation.',
  );
  await expect(message).toHaveAttribute('data-kind', 'determinant');
  // Just inside, it is taken: made the nearest rotation, the quarter turn itself with m33 = 1.
  await typeMatrix(page, [0, -1, 0, 1, 0, 0, 0, 0, 1.0002]);
  await expect(message).toContainText('Applied: a rotation up to rounding');
  await expect.poll(async () => (await hashParams(page)).get('m')).toBe('0,-1,0,1,0,0,0,0,1.0002');
  expect(await matrixEntries(page, '[data-formula="corrected"]', 'c-entry')).toEqual(before);
});

test('a link whose m is not a rotation says so, falls back to q and is rewritten', async ({ page }) => {
  await open(page, `./#/matrix?m=1,0,0,0,1,0,0,0,-1&q=${Q170_URL}&lang=en`);
  const notice = page.locator('.matrix-link-notice');
  await expect(notice).toBeVisible();
  await expect(notice).toHaveText(
    'Not a rotation: det M = -1.0000. This matrix is a reflection (a mirror image); a rotation has det M = +1. The matrix m in the link was not used; q is shown instead.',
  );
  expect(await matrixEntries(page, MATRIX)).toEqual(lectureMatrix(Q170).map(f4));
  await expect.poll(async () => (await hashParams(page)).has('m')).toBe(false);
  expect((await hashParams(page)).get('q')).toBe(Q170_URL);
  // The typed fields show what the link had, so it can be corrected.
  await expect(page.locator('input[data-entry="33"]')).toHaveValue('-1');
});

test('q by components: typed key by key, applied on Enter or Apply, a non-unit q normalized with a note', async ({
  page,
}) => {
  // From q = (0, 0, 0.6, 0.8), q_w = 0.6 gives length 0.8485.
  await open(page, './#/matrix?q=0,0,0.6,0.8&lang=en');
  await page.locator('.quat-editor label', { hasText: 'Components' }).click();
  await expect.poll(async () => (await hashParams(page)).get('mode')).toBe('components');
  const w = page.locator('input[data-component="w"]');
  await typeInto(page, w, '0.6', { enter: false });
  await expect(w).toHaveValue('0.6');
  await page.keyboard.press('Enter');
  await expect(page.locator('.quat-message')).toHaveText(
    'Normalized: the typed quaternion had length 0.8485, so it was divided by it.',
  );
  await expect
    .poll(() => matrixEntries(page, MATRIX))
    .toEqual(lectureMatrix([0, 0, Math.SQRT1_2, Math.SQRT1_2]).map(f4));
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,0.707107,0.707107');
  await expect(page.locator('.lecture-status')).toHaveAttribute('data-status', 'ok');

  // Typing and then clicking Apply (the field's change fires first) applies the typed values once:
  // the note stays, and the rounded numbers the fields show afterwards are not applied again.
  await typeInto(page, page.locator('input[data-component="x"]'), '2', { enter: false });
  await page.locator('[data-action="apply-components"]').click();
  await expect(page.locator('.quat-message')).toHaveText(
    'Normalized: the typed quaternion had length 2.2361, so it was divided by it.',
  );
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0.894429,0,0.316225,0.316225');
});

test('a negative q_w: the way back returns −q, the same rotation', async ({ page }) => {
  await open(page, './#/matrix?q=0,0,-0.6,-0.8&lang=en');
  await expect(page.locator('.matrix-sign')).toBeVisible();
  expect(await numbers(page, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
    '0.0000',
    '0.0000',
    '0.6000',
    '0.8000',
  ]);
  expect(await numbers(page, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual([
    '0.0000',
    '0.0000',
    '0.6000',
    '0.8000',
  ]);
});

test('embedded, each figure is a view of its own: view= picks it, the switch changes it, and it scrolls inside the frame', async ({
  page,
}) => {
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
  expect(await matrixEntries(page, '[data-formula="product"]', 'd-product')).toEqual(
    lectureMatrix([1 / 3, 2 / 3, 2 / 3, 0]).map(f4),
  );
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
  await page.getByRole('button', { name: '180° 근처 보기' }).click();
  await expect(page.locator('.sweep-verdict[data-method="lecture"]')).toContainText(
    '강의의 방법: 표시된 소수점 4자리에서 틀립니다',
  );
  await expect(page.locator('.sweep-verdict[data-method="robust"]')).toContainText(
    '강건한 방법: 표시된 소수점 4자리까지 맞습니다',
  );
  await expect(page.getByRole('button', { name: '행렬 적용' })).toBeVisible();
  await typeMatrix(page, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
  await expect(page.locator('.typed-message')).toHaveText(
    '회전 행렬이 아닙니다. det M = -1.0000이므로 이 행렬은 반사(거울상)입니다. 회전 행렬은 det M = +1입니다. 마지막 회전을 그대로 둡니다.',
  );
  await noKatexErrors(page);
});

// One scan per test: a scan of the whole chapter takes a good part of a minute on a busy machine.
for (const [state, url] of [
  [
    'a typed 4-decimal matrix made a rotation, and the sweep where the lecture’s method gives no number',
    './#/matrix?lang=en&m=0.3536,0.933,-0.067,-0.3536,0.067,-0.933,-0.866,0.3536,0.3536&sweep=179.9',
  ],
  ['a bad link over the embedded sweep in Korean', './?embed=1#/matrix?lang=ko&view=sweep&m=1,0,0,0,1,0,0,0,-1'],
] as const) {
  test(`no serious accessibility problems in the chapter’s own state: ${state}`, async ({ page }) => {
    await open(page, url);
    expect(await seriousAxeViolations(page)).toEqual([]);
  });
}
