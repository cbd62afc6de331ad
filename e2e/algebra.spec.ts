/**
 * What is particular to the algebra chapter: the table of units and its
 * cycle, pq term by term beside qp for typed quaternions, the matrices of
 * eqs. (11.27) and (11.28), the conjugate and magnitude checks, normalizing,
 * and the messages for bad components. Loading, embedding, hostile URLs,
 * axe, Korean and leaks are contract.spec.ts, for every chapter.
 */
import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, matrixEntries, typeInto, remount } from './fixtures';
import { f4 } from '../tests/helpers/lecture';

type Q = readonly [number, number, number, number];

/** 4 decimals, never "-0.0000" (as the page prints numbers). */

/** pq as the lecture's eq. (11.8) writes it, here from the slide (independent of the app's code). */
function lectureProduct([px, py, pz, pw]: Q, [qx, qy, qz, qw]: Q): Q {
  return [
    px * qw + py * qz - pz * qy + pw * qx,
    -px * qz + py * qw + pz * qx + pw * qy,
    px * qy - py * qx + pz * qw + pw * qz,
    -px * qx - py * qy - pz * qz + pw * qw,
  ];
}
const conj = ([x, y, z, w]: Q): Q => [-x, -y, -z, w];

interface AlgebraState {
  p: { x: number; y: number; z: number; w: number };
  q: { x: number; y: number; z: number; w: number };
  a: string;
  b: string;
  product: string;
  pq: { x: number; y: number; z: number; w: number };
  unit: { p: boolean; q: boolean };
}

const equation = (page: Page) => page.locator('.algebra-equation');
const field = (page: Page, name: 'p' | 'q', component: 'x' | 'y' | 'z' | 'w') =>
  page.locator(`[data-quat="${name}"] input[data-component="${component}"]`);
const message = (page: Page, name: 'p' | 'q') => page.locator(`[data-quat="${name}"] .general-quat-message`);
const numbersOf = (page: Page, formula: string, cls: string) => matrixEntries(page, `[data-formula="${formula}"]`, cls);
/** Empties a field as a person does: select all, delete. */
async function clear(page: Page, input: ReturnType<typeof field>) {
  await input.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Backspace');
}

// One page for these (a fresh page costs seconds here): each step opens the chapter afresh from its URL.
test('the table: ij = k with the arrows, ji = −k against them, by click and by keyboard, and the cell in the URL · bad components get a message naming the field, and p stays as it was; the zero quaternion is taken', async ({
  page,
}) => {
  test.setTimeout(60000);
  await test.step('the table: ij = k with the arrows, ji = −k against them, by click and by keyboard, and the cell in the URL', async () => {
    await open(page, './#/algebra?lang=en');
    await expect(equation(page)).toHaveText('ij = k');
    await expect(page.locator('.algebra-rule')).toHaveText(
      'From i to j follows the arrows, so the third unit comes with a plus sign.',
    );
    // The path drawn from i to j goes with the arrows, and k is the result.
    await expect(page.locator('.algebra-cycle .path-forward')).toHaveCount(1);
    await expect(page.locator('.algebra-cycle [data-unit="k"]')).toHaveClass(/result/);

    await page.locator('input[data-cell="ji"]').click();
    await expect(equation(page)).toHaveText('ji = −k');
    await expect(page.locator('.algebra-rule')).toHaveText(
      'From j to i goes against the arrows, so the third unit comes with a minus sign.',
    );
    await expect(page.locator('.algebra-cycle .path-backward')).toHaveCount(1);
    await expect(page.locator('.algebra-cycle [data-unit="k"] text')).toHaveText('−k');
    await expect.poll(async () => (await hashParams(page)).toString()).toContain('a=j&b=i');
    expect(await chapterState<AlgebraState>(page)).toMatchObject({ a: 'j', b: 'i', product: '−k' });

    // The cells are one radio group: the arrow keys walk along the row.
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('j² = −1');
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('jk = i');
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('j·1 = j');
    await expect.poll(async () => (await hashParams(page)).toString()).toContain('a=j&b=1');

    // The chosen cell is one of the sixteen terms of pq: jk = i is p_y q_z, in the row of i.
    await page.locator('input[data-cell="jk"]').click();
    await expect(page.locator('.term.chosen')).toHaveAttribute('data-term', 'yz');
    await expect(page.locator('.term.chosen')).toHaveAttribute('data-sign', 'plus');
    await expect(page.locator('tr[data-feeds="x"] .term.chosen')).toHaveCount(1);
  });
  await test.step('bad components get a message naming the field, and p stays as it was; the zero quaternion is taken', async () => {
    await remount(page, './#/algebra?lang=en');
    const before = await chapterState<AlgebraState>(page);
    const pqBefore = await numbersOf(page, 'compare', 'pq-entry');
    const cases: [string, string][] = [
      ['abc', 'p_x is not a number: “abc”. Kept p = (1.0000, 2.0000, 0.0000, 1.0000).'],
      ['NaN', 'p_x is not a number: “NaN”. Kept p = (1.0000, 2.0000, 0.0000, 1.0000).'],
      ['', 'p_x is empty. Kept p = (1.0000, 2.0000, 0.0000, 1.0000).'],
      ['5000', 'p_x = 5000 is outside -1000 to 1000. Kept p = (1.0000, 2.0000, 0.0000, 1.0000).'],
    ];
    for (const [text, said] of cases) {
      if (text === '') {
        await clear(page, field(page, 'p', 'x'));
        await page.keyboard.press('Enter');
      } else await typeInto(page, field(page, 'p', 'x'), text);
      await expect(message(page, 'p')).toHaveText(said);
      await expect(field(page, 'p', 'x')).toHaveAttribute('aria-invalid', 'true');
      expect((await chapterState<AlgebraState>(page)).p, text).toEqual(before.p);
      expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(pqBefore);
    }
    expect((await hashParams(page)).get('p')).toBeNull();
    // Two bad fields are both named; the Apply button does what Enter does.
    await typeInto(page, field(page, 'q', 'y'), 'x', { enter: false });
    await clear(page, field(page, 'q', 'w'));
    await page.locator('[data-action="apply-q"]').click();
    await expect(message(page, 'q')).toHaveText(
      'q_y is not a number: “x”. q_w is empty. Kept q = (0.0000, 1.0000, 1.0000, 2.0000).',
    );

    // A good value clears the message. The zero quaternion is a number: taken, but it cannot be normalized.
    for (const c of ['x', 'y', 'z'] as const) await typeInto(page, field(page, 'p', c), '0', { enter: false });
    await typeInto(page, field(page, 'p', 'w'), '0');
    await expect(message(page, 'p')).toHaveText('');
    await expect(field(page, 'p', 'x')).not.toHaveAttribute('aria-invalid', 'true');
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('0,0,0,0');
    await expect(page.locator('[data-unit-status="p"]')).toHaveText(
      'p is the zero quaternion: it has no direction, so it cannot be normalized.',
    );
    await expect(page.locator('[data-action="normalize-p"]')).toBeDisabled();
    expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(['0.0000', '0.0000', '0.0000', '0.0000']);

    // The trap of the classroom trial: typed components no longer wait silently for Apply. While typed they say
    // they are pending; Tab to the next component keeps waiting; leaving the four applies them.
    await typeInto(page, field(page, 'p', 'x'), '3', { enter: false });
    await expect(message(page, 'p')).toHaveText('Not applied yet: press Enter, or leave these fields.');
    await expect(page.locator('.general-quat[data-quat="p"]')).toHaveAttribute('data-pending', 'true');
    await page.keyboard.press('Tab');
    expect((await chapterState<AlgebraState>(page)).p).toEqual({ x: 0, y: 0, z: 0, w: 0 });
    await field(page, 'q', 'x').focus();
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('3,0,0,0');
    await expect(message(page, 'p')).toHaveText('');
    await expect(page.locator('.general-quat[data-quat="p"]')).not.toHaveAttribute('data-pending', 'true');
  });
});

test('pq term by term beside qp, from the URL and from typed components; the URL follows and a reload keeps it', async ({
  page,
}) => {
  const p: Q = [1, 2, 3, 4];
  const q: Q = [5, 6, 7, 8];
  await open(page, `./#/algebra?p=${p.join(',')}&q=${q.join(',')}&lang=en`);
  const pq = lectureProduct(p, q);
  const qp = lectureProduct(q, p);
  expect(pq).toEqual([24, 48, 48, -6]);
  expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(pq.map(f4));
  expect(await numbersOf(page, 'compare', 'qp-entry')).toEqual(qp.map(f4));
  expect(await numbersOf(page, 'compare', 'diff-entry')).toEqual(pq.map((v, i) => f4(v - qp[i]!)));
  await expect(page.locator('[data-commute]')).toHaveAttribute('data-commute', 'false');
  // Each term shows its numbers and the value it adds to its row: −p_x q_z = −(1)(7) in the row of j.
  const term = page.locator('tr[data-feeds="y"] [data-term="xz"]');
  await expect(term.locator('.term-units')).toHaveText('ik = −j');
  await expect(term.locator('.term-numbers')).toHaveText('1.0000·7.0000');
  await expect(term.locator('.term-value')).toHaveText('= -7.0000');
  await expect(page.locator('[data-sum="x"]')).toHaveText('= 24.0000 i');
  await expect(page.locator('[data-sum="w"]')).toHaveText('= -6.0000');

  // Typing p = (0, 0, 2, 0) key by key, applied with Enter.
  await typeInto(page, field(page, 'p', 'x'), '0', { enter: false });
  await typeInto(page, field(page, 'p', 'y'), '0', { enter: false });
  await typeInto(page, field(page, 'p', 'z'), '2', { enter: false });
  await typeInto(page, field(page, 'p', 'w'), '0');
  const typed: Q = [0, 0, 2, 0];
  await expect.poll(async () => (await hashParams(page)).get('p')).toBe('0,0,2,0');
  expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(lectureProduct(typed, q).map(f4));
  expect(await numbersOf(page, 'compare', 'qp-entry')).toEqual(lectureProduct(q, typed).map(f4));

  // Swapping p and q swaps pq and qp.
  await page.locator('[data-action="swap"]').click();
  await expect.poll(async () => (await hashParams(page)).get('q')).toBe('0,0,2,0');
  expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(lectureProduct(q, typed).map(f4));
  await expect(field(page, 'p', 'x')).toHaveValue('5');

  // A reload shows the same.
  await page.reload();
  await page.locator('.chapter[data-state]').waitFor();
  await expect(field(page, 'q', 'z')).toHaveValue('2');
  expect(await numbersOf(page, 'compare', 'pq-entry')).toEqual(lectureProduct(q, typed).map(f4));
});

test('conjugate and magnitude: normalize p, then (pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖ side by side', async ({ page }) => {
  const p: Q = [1, 2, 0, 1];
  const q: Q = [0, 1, 1, 2];
  await open(page, './#/algebra?lang=en');
  expect(await numbersOf(page, 'p-conjugate', 'pc-entry')).toEqual(conj(p).map(f4));
  await expect(page.locator('[data-formula="p-norm"] .p-norm')).toHaveText(f4(Math.sqrt(6)));
  await expect(page.locator('[data-unit-status="p"]')).toHaveText(
    '‖p‖ ≠ 1: not a unit quaternion. Normalizing divides it by its magnitude.',
  );

  // (pq)* and q*p* computed on their own agree; p*q* does not.
  const pq = lectureProduct(p, q);
  expect(await numbersOf(page, 'conjugate-check', 'pqc-entry')).toEqual(conj(pq).map(f4));
  expect(await numbersOf(page, 'conjugate-check', 'qcpc-entry')).toEqual(lectureProduct(conj(q), conj(p)).map(f4));
  expect(await numbersOf(page, 'conjugate-check', 'pcqc-entry')).toEqual(lectureProduct(conj(p), conj(q)).map(f4));
  expect(await numbersOf(page, 'conjugate-check', 'pcqc-entry')).not.toEqual(conj(pq).map(f4));
  await expect(page.locator('[data-formula="norm-check"] .pq-norm')).toHaveText('6.0000');
  await expect(page.locator('[data-formula="norm-check"] .pnqn')).toHaveText('6.0000');
  await expect(page.locator('[data-norm="pq"]')).toHaveText('‖pq‖ = 6.0000');

  await page.locator('[data-action="normalize-p"]').click();
  const n = Math.sqrt(6);
  await expect
    .poll(async () => (await hashParams(page)).get('p'))
    .toBe([1 / n, 2 / n, 0, 1 / n].map((v) => Number(v.toFixed(6))).join(','));
  await expect(page.locator('[data-unit-status="p"]')).toHaveText('‖p‖ = 1: a unit quaternion.');
  await expect(page.locator('[data-action="normalize-p"]')).toBeDisabled();
  await expect(field(page, 'p', 'y')).toHaveValue('0.816497');
  // Now ‖pq‖ = 1 · ‖q‖.
  await expect(page.locator('[data-formula="norm-check"] .pq-norm')).toHaveText(f4(Math.sqrt(6)));
  expect((await chapterState<AlgebraState>(page)).unit).toEqual({ p: true, q: false });
});

test('pq as M_q p (11.27) and N_p q (11.28): the matrices filled in with the lecture’s pattern, both giving pq', async ({
  page,
}) => {
  const p: Q = [2, -1, 0.5, 3];
  const q: Q = [-4, 1.5, 2, -0.25];
  await open(page, `./#/algebra?p=${p.join(',')}&q=${q.join(',')}&lang=en`);
  const [qx, qy, qz, qw] = q;
  const [px, py, pz, pw] = p;
  // The slide's matrices.
  const mq = [qw, qz, -qy, qx, -qz, qw, qx, qy, qy, -qx, qw, qz, -qx, -qy, -qz, qw];
  const np = [pw, -pz, py, px, pz, pw, -px, py, -py, px, pw, pz, -px, -py, -pz, pw];
  const pq = lectureProduct(p, q).map(f4);
  expect(await numbersOf(page, 'm-numbers', 'mq-entry')).toEqual(mq.map(f4));
  expect(await numbersOf(page, 'm-numbers', 'mq-column')).toEqual(p.map(f4));
  expect(await numbersOf(page, 'm-numbers', 'mq-result')).toEqual(pq);
  expect(await numbersOf(page, 'n-numbers', 'np-entry')).toEqual(np.map(f4));
  expect(await numbersOf(page, 'n-numbers', 'np-column')).toEqual(q.map(f4));
  expect(await numbersOf(page, 'n-numbers', 'np-result')).toEqual(pq);

  // Using the chosen cell as p and q: ki gives p = k, q = i, and pq = j, the one term p_z q_x left.
  await page.locator('input[data-cell="ki"]').click();
  await page.locator('[data-action="use-cell"]').click();
  await expect.poll(async () => (await hashParams(page)).get('p')).toBe('0,0,1,0');
  expect(await numbersOf(page, 'm-numbers', 'mq-result')).toEqual(['0.0000', '1.0000', '0.0000', '0.0000']);
  await expect(page.locator('.term.chosen .term-value')).toHaveText('= 1.0000');
  await expect(page.locator('.term-value', { hasText: '= 1.0000' })).toHaveCount(1);
  expect((await chapterState<AlgebraState>(page)).pq).toEqual({ x: 0, y: 1, z: 0, w: 0 });
});
