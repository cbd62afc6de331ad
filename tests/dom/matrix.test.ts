// @vitest-environment happy-dom
/**
 * The matrix chapter mounted in a DOM, without a browser (moved here from e2e/matrix.spec.ts): its numbers as q, an
 * entry, an example or a typed matrix changes, a typed matrix made its nearest rotation (the page's own 4-decimal
 * numbers accepted), the lecture's method failing near 180° and the sweep that plots it, the messages for a typed
 * matrix and a link, and the URL and a reload after each. What needs a real browser (a focused slider's arrow key,
 * the embedded figures' layout, axe) stays in the e2e spec.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { f4, SLIDE_MATRIX } from '../helpers/lecture';
import { reloadQuery } from '../helpers/chapter-url';
import { hiddenByAttribute } from '../helpers/dom-controls';
import { mountedUrl } from '../helpers/mounted-url';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';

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
  correction: { size: number; largest: number };
  sweep: { lecture: number | null; robust: number | null };
}

const MATRIX = '[data-formula="matrix"]';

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

let mounted: TestMount | null = null;
let opened = '';
afterEach(() => {
  mounted?.dispose();
  mounted = null;
});

/** Mounts the chapter (English unless told) and keeps it for afterEach to dispose. */
async function open(query: string, options: Parameters<typeof mountForTest>[2] = {}): Promise<TestMount> {
  mounted?.dispose();
  opened = query;
  mounted = await mountForTest('matrix', query, options);
  return mounted;
}

/** The numbers in the elements a selector finds, as text, with KaTeX's minus sign (U+2212) read as "-". */
function numbers(m: TestMount, selector: string): string[] {
  return [...m.root.querySelectorAll(selector)].map((e) => (e.textContent ?? '').replace(/\u2212/g, '-'));
}
/** The KaTeX matrices' entries of a formula (what e2e's matrixEntries reads in the page). */
const entries = (m: TestMount, formula: string, cls = 'm-entry') => texEntries(m.find(`${formula} .katex-html`), cls);
const noKatexErrors = (m: TestMount) => expect(m.root.querySelectorAll('.katex-error')).toHaveLength(0);
/** The URL's chapter parameters by now, as the shell writes them. */
const url = (m: TestMount) => mountedUrl('matrix', opened, m.changes);
/** Shown: no `hidden` attribute on it or around it (what the chapter sets; the CSS layout is the browser's). */
const shown = (e: Element) => !hiddenByAttribute(e);
/** The nine typed fields' texts. */
const typedFields = (m: TestMount) =>
  [...m.root.querySelectorAll<HTMLInputElement>('input[data-entry]')].map((f) => f.value);

/** Clicks the choice labelled `label` in a segmented control (as a click on its label does). */
async function choose(m: TestMount, control: string, label: string) {
  const labels = [...m.root.querySelectorAll<HTMLElement>(`[data-control="${control}"] label, ${control} label`)];
  const found = labels.find((l) => l.textContent === label);
  if (!found) throw new Error(`no “${label}” in ${control}: ${labels.map((l) => l.textContent).join(', ')}`);
  // A click on the label focuses its radio, as the mouse does in a browser, then checks it.
  found.querySelector('input')?.focus();
  found.click();
  await m.frame();
}

/** Clicks a button as the mouse does: the focus moves to it first (a field being typed in is left), then the click. */
async function click(m: TestMount, selector: string) {
  m.find(selector).focus();
  await m.click(selector);
}

/** Presses a button by its data-action, after checking its label against the text file. */
async function press(m: TestMount, action: string, key: Parameters<TestMount['text']>[0]) {
  expect(m.find(`[data-action="${action}"]`).textContent).toBe(m.text(key));
  await click(m, `[data-action="${action}"]`);
}

/** Types the entries that differ from what the fields show, key by key, then presses Apply. */
async function typeMatrix(m: TestMount, values: readonly (number | string)[]) {
  const rcs = ['11', '12', '13', '21', '22', '23', '31', '32', '33'];
  for (const [k, rc] of rcs.entries()) {
    const field = m.find<HTMLInputElement>(`input[data-entry="${rc}"]`);
    if (field.value !== String(values[k])) await m.type(field, String(values[k]));
  }
  await click(m, '[data-action="apply-matrix"]');
}

describe('matrix in a DOM', () => {
  it('#/matrix?q=…: the lecture’s matrix, its numbers, the steps and the robust branch; eq. 11.29 filled in; picking an entry; a typed non-rotation says which and by how much, and the last rotation stays', async () => {
    const m = await open(`q=${Q170_URL}`);
    const expected = lectureMatrix(Q170).map(f4);
    await m.frame();
    expect(entries(m, MATRIX)).toEqual(expected);
    // The entry picked (m11 by default) with its formula and number.
    expect(numbers(m, '[data-formula="entry"] .katex-html .entry-value')).toEqual([expected[0]!]);
    // The lecture's method: the sum of the diagonal is 4q_w².
    const w = Q170[3]!;
    expect(numbers(m, '[data-formula="sum"] .katex-html .lecture-sum')).toEqual([f4(4 * w * w)]);
    expect(numbers(m, '[data-formula="root"] .katex-html .lecture-w')).toEqual([f4(w)]);
    expect(m.find('.lecture-status').dataset.status).toBe('ok');
    expect(m.find('.lecture-status').textContent).toContain('Right to the digits shown');
    // q_z is the largest component: the robust method takes its root, marked on m33.
    expect((await m.state<MatrixState>()).branch).toBe('z');
    expect(m.find('[data-region="robust"]').dataset.branch).toBe('z');
    expect(numbers(m, '[data-formula="robust-matrix"] .katex-html .boxpad .r-entry')).toEqual([expected[10]!]);
    expect(numbers(m, '[data-formula="squares"] .katex-html .boxpad .square-z')).toEqual([f4(4 * Q170[2]! ** 2)]);
    expect(numbers(m, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual(Q170.map(f4));
    noKatexErrors(m);

    // Eq. 11.29: M_{q*}·N_q is filled in and equals the rotation matrix.
    const [x, y, z] = Q170 as [number, number, number, number];
    expect(entries(m, '[data-formula="left-factor"]', 'd-left').slice(0, 4)).toEqual([w, -z, y, -x].map(f4));
    expect(entries(m, '[data-formula="right-factor"]', 'd-right').slice(0, 4)).toEqual([w, -z, y, x].map(f4));
    expect(entries(m, '[data-formula="product"]', 'd-product')).toEqual(entries(m, MATRIX));
    expect(m.find('.deriv-equal').textContent).toContain('It is the matrix M of eq. (11.26) above');
    expect(numbers(m, '[data-formula="first"] .katex-html .first-expanded')).toEqual([f4(1 - 2 * (y * y + z * z))]);

    // Picking an entry shows its formula with the numbers of q, and the URL keeps it.
    await choose(m, 'matrix-entry', 'm₂₃');
    const m23 = lectureMatrix(Q170)[6]!;
    expect(numbers(m, '[data-formula="entry"] .katex-html .entry-value')).toEqual([f4(m23)]);
    expect(m.find('[data-formula="entry"] annotation').textContent).toContain('2(q_y q_z - q_w q_x)');
    expect((await url(m)).get('entry')).toBe('23');
    // The marked entry of the numeric matrix moved with it.
    expect(numbers(m, `${MATRIX} .katex-html .boxpad .m-entry`)).toEqual([f4(m23)]);
    expect((await m.state<MatrixState>()).entry).toBe('23');

    // A typed matrix that is not a rotation gets a message saying which and by how much, and the last rotation stays.
    const before = entries(m, MATRIX);
    const fields = typedFields(m);
    const message = m.find('.typed-message');
    const kept = m.text('matrix.typed.kept');

    await typeMatrix(m, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
    expect(message.textContent).toBe(`${m.text('matrix.typed.reflection', { det: '-1.0000' })} ${kept}`);
    expect(message.dataset.kind).toBe('reflection');

    await typeMatrix(m, [2, 0, 0, 0, 2, 0, 0, 0, 2]);
    expect(message.textContent).toBe(
      `${m.text('matrix.typed.notOrthonormal', { error: '3.0000', tolerance: '5.00×10⁻⁴', det: '8.0000' })} ${kept}`,
    );

    await typeMatrix(m, [1, 0, 0, 0, 1, 0.01, 0, 0, 1]);
    expect(message.textContent).toContain('The largest entry of M Mᵀ − I is 0.0100');

    await typeMatrix(m, [1, 0, 0, 0, 1, 'x', 0, 0, 1]);
    expect(message.textContent).toBe(`${m.text('matrix.typed.notNumber', { row: 2, col: 3 })} ${kept}`);
    expect(message.dataset.kind).toBe('notNumber');

    // Nothing changed: same matrix, same q, no m in the URL; the fields keep what was typed, to be corrected.
    expect(entries(m, MATRIX)).toEqual(before);
    const state = await m.state<MatrixState>();
    expect(state.m).toBeNull();
    expect([state.q.x, state.q.y, state.q.z, state.q.w]).toEqual(Q170);
    expect((await url(m)).has('m')).toBe(false);
    expect(typedFields(m)).toEqual(['1', '0', '0', '0', '1', 'x', '0', '0', '1']);
    // An unrelated change leaves them so; "Show the current matrix" puts the matrix in use back, and the message goes.
    await choose(m, 'matrix-entry', 'm₃₃');
    expect((await m.state<MatrixState>()).entry).toBe('33');
    expect(typedFields(m)).toEqual(['1', '0', '0', '0', '1', 'x', '0', '0', '1']);
    await press(m, 'reset-matrix', 'matrix.typed.reset');
    expect(typedFields(m)).toEqual(fields);
    expect(message.textContent).toBe('');
    expect(message.dataset.kind).toBeUndefined();
    noKatexErrors(m);
  });

  it('a typed rotation is applied: its q, its matrix, the URL, and a reload; changing q replaces it; exact forms typed', async () => {
    let m = await open(`q=${Q170_URL}`);
    await typeMatrix(m, [0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(m.find('.typed-message').textContent).toContain('Applied: a rotation');
    // prettier-ignore
    expect(entries(m, MATRIX)).toEqual([
      '0.0000', '-1.0000', '0.0000', '0.0000',
      '1.0000', '0.0000', '0.0000', '0.0000',
      '0.0000', '0.0000', '1.0000', '0.0000',
      '0.0000', '0.0000', '0.0000', '1.0000',
    ]);
    expect((await url(m)).get('m')).toBe('0,-1,0,1,0,0,0,0,1');
    expect((await url(m)).get('q')).toBe('0,0,0.707107,0.707107');
    // The quaternion editor shows the new q too.
    await choose(m, '.quat-editor', m.text('quat.mode.components'));
    expect(m.find<HTMLInputElement>('input[data-component="z"]').value).toBe('0.7071');

    // A reload: the page opens again from the URL the shell wrote.
    m = await open(await reloadQuery('matrix', m.changes.at(-1)!));
    expect((await m.state<MatrixState>()).m).toEqual([0, -1, 0, 1, 0, 0, 0, 0, 1]);
    expect(m.find('.lecture-status').dataset.status).toBe('ok');
    expect(m.find('.typed-message').textContent).toBe(m.text('matrix.typed.active'));
    // Changing q replaces it: m leaves the URL and the fields show the matrix of the new q.
    await press(m, 'lecture', 'matrix.example.lecture');
    expect((await url(m)).has('m')).toBe(false);
    expect(m.find('.typed-message').textContent).toBe('');
    expect(m.find<HTMLInputElement>('input[data-entry="11"]').value).toBe('0.353553');
    // The lecture's exact forms, typed key by key: 45° about z as √2/2 and −√2/2.
    const [c, s] = ['√2/2', '√2/2'];
    await typeMatrix(m, [c, `−${s}`, 0, s, c, 0, 0, 0, 1]);
    expect(m.find('.typed-message').textContent).toContain('Applied: a rotation');
    expect((await url(m)).get('m')).toBe('0.707107,-0.707107,0,0.707107,0.707107,0,0,0,1');
    expect((await m.state<MatrixState>()).q).toEqual({ x: 0, y: 0, z: 0.382683, w: 0.92388 });
  });

  it('“Near 180°”: the lecture’s method divides by a tiny 4q_w, with 6 decimals its q blows up, the robust one is right; “Exactly 180°”: q_w = 0 and it divides by zero', async () => {
    const m = await open('');
    const status = m.find('.lecture-status');
    await m.frame();
    expect(status.dataset.status).toBe('ok');
    await press(m, 'near-half-turn', 'matrix.example.near');
    // From q's own matrix the lecture's way is still right, but every error in the entries grows some 1400 times.
    expect(status.dataset.status).toBe('ok');
    expect(status.textContent).toMatch(/grows 1432\.\d{4} times/);
    expect((await m.state<MatrixState>()).branch).toBe('y');
    expect(numbers(m, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual([
      '0.3333',
      '0.6667',
      '0.6667',
      '1.75×10-4',
    ]);
    // The sweep is at the same turn, its matrix written with 6 decimals: the lecture's q_z is in the ten thousands.
    const near = await url(m);
    expect([near.get('sweep'), near.get('digits'), near.has('about'), near.has('m')]).toEqual([
      '179.98',
      '6',
      false,
      false,
    ]);
    // Its cells: the error, then q_x, q_y, q_z, q_w.
    const row = (method: string) =>
      [...m.root.querySelectorAll(`[data-table="sweep"] tr[data-row="${method}"] td`)].map((td) => td.textContent);
    expect(row('lecture')[3]).toMatch(/^2\d{4}\.\d{4}$/);
    const robust = row('robust');
    expect(robust).toHaveLength(5);
    expect(robust[0]).toMatch(/^\d\.\d\d×10⁻⁷$/);
    expect(robust.slice(1, 4)).toEqual(['0.3333', '0.6667', '0.6667']);
    expect(robust[4]).toMatch(/^1\.7\d×10⁻⁴$/);
    expect(m.find('.sweep-verdict[data-method="lecture"]').dataset.verdict).toBe('wrong');
    expect(m.find('.sweep-verdict[data-method="robust"]').dataset.verdict).toBe('ok');
    noKatexErrors(m);

    await press(m, 'half-turn', 'matrix.example.half');
    expect(status.dataset.status).toBe('fails');
    expect(status.textContent).toContain('division by zero');
    expect(numbers(m, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
      'NaN',
      'NaN',
      'NaN',
      '0.0000',
    ]);
    expect((await m.state<MatrixState>()).branch).toBe('y');
    expect((await url(m)).get('q')).toBe('0.333333,0.666667,0.666667,0');
    noKatexErrors(m);
  });

  it('the sweep towards 180°: both errors at a few angles, from the slider’s field, the axis and the decimals; a reload shows the same', async () => {
    let m = await open('');
    const errorCell = (method: string) => m.find(`[data-table="sweep"] td[data-error="${method}"]`).textContent;
    const u = [1, 2, 2];
    const check = async (degrees: number, axis: readonly number[], digits: number) => {
      const expected = sweepErrors(degrees, axis, digits);
      const shown = (await m.state<MatrixState>()).sweep;
      for (const method of ['lecture', 'robust'] as const) {
        // Below 10⁻¹² an error is the last bit of a double, computed in another order here: it only has to be that small.
        const want = expected[method];
        if (want < 1e-12) expect(errorCell(method)).toMatch(/^(0\.0000|\d\.\d\d×10⁻1\d)$/);
        else expect(errorCell(method)).toBe(pow10(want));
        // data-state carries them unrounded (NaN as null).
        const got = shown[method];
        if (Number.isNaN(want)) expect(got).toBeNull();
        else if (want < 1e-12) expect(got).toBeLessThan(1e-12);
        else expect(got! / want).toBeCloseTo(1, 6);
      }
      return expected;
    };
    // 170° about (1, 2, 2), 4 decimals (the defaults): the lecture's q is already wrong in the digits shown.
    const at170 = await check(170, u, 4);
    expect(at170.lecture).toBeGreaterThan(5e-5);
    const lectureVerdict = () => m.find('.sweep-verdict[data-method="lecture"]').textContent;
    expect(lectureVerdict()).toBe(
      m.text('matrix.sweep.wrong', { method: m.text('matrix.sweep.lecture'), error: pow10(at170.lecture) }),
    );
    const field = 'input.number-field[data-key="sweep"]';
    const markerX = () => Number(m.find('.sweep-marker').getAttribute('x1'));
    const before = markerX();
    await m.type(field, '179');
    const at179 = await check(179, u, 4);
    expect(at179.lecture).toBeGreaterThan(10 * at170.lecture);
    expect(markerX()).toBeGreaterThan(before);
    // Closer still, the rounded diagonal adds up to less than 0: no number at all.
    await m.type(field, '179.9');
    await check(179.9, u, 4);
    expect(lectureVerdict()).toBe(m.text('matrix.sweep.fails', { method: m.text('matrix.sweep.lecture') }));
    // With 6 decimals it is a number again, far off; the robust error shrinks with the rounding.
    await choose(m, 'matrix-digits', m.text('matrix.sweep.digits6'));
    const six = await check(179.9, u, 6);
    expect(six.robust).toBeLessThan(1e-6);
    // About x at 90°: the entries are 0 and ±1, written exactly, and both ways back are exact.
    await choose(m, 'matrix-about', 'x');
    await m.type(field, '90');
    await check(90, [1, 0, 0], 6);
    expect(errorCell('lecture')).toBe('0.0000');
    const at90 = await url(m);
    expect([at90.get('sweep'), at90.get('about'), at90.get('digits'), at90.has('q')]).toEqual(['90', 'x', '6', false]);
    // A reload shows the same.
    m = await open(await reloadQuery('matrix', m.changes.at(-1)!));
    await m.frame();
    expect(m.find<HTMLInputElement>(field).value).toBe('90.00');
    expect(errorCell('lecture')).toBe('0.0000');
    noKatexErrors(m);
  });

  it('the slide’s matrix typed with the 4 decimals the page prints is accepted: made its nearest rotation, the correction shown', async () => {
    const m = await open('');
    await m.frame();
    // The matrix M the page shows for the lecture example, as a student copies it.
    const slide = entries(m, MATRIX).filter((_, k) => k % 4 !== 3 && k < 12);
    expect(slide).toEqual(SLIDE_MATRIX);
    await typeMatrix(m, slide);
    const typed = slide.map(Number);
    // How far it is from orthonormal, worked out here: the largest entry of M Mᵀ − I.
    const rows = [0, 1, 2].map((i) => typed.slice(3 * i, 3 * i + 3));
    const orthonormal = Math.max(
      ...rows.flatMap((a, i) =>
        rows.map((b, j) => Math.abs(a.reduce((s, v, k) => s + v * b[k]!, 0) - (i === j ? 1 : 0))),
      ),
    );
    expect(orthonormal).toBeGreaterThan(1e-5);
    const message = m.find('.typed-message');
    expect(message.dataset.kind).toBe('ok');
    expect(message.textContent).toContain(
      `Applied: a rotation up to rounding (largest entry of M Mᵀ − I: ${pow10(orthonormal)}, det M = 1.0000`,
    );
    expect(message.textContent).toContain('It was replaced by its nearest rotation, which moves no entry by more than');
    // The correction is the first step of the way back, with its size.
    const step = m.find('[data-step="correct"]');
    expect(shown(step)).toBe(true);
    expect(step.textContent).toContain('polar decomposition');
    const { correction } = await m.state<MatrixState>();
    // No farther than the exact slide matrix the numbers were rounded from (the nearest rotation can only be nearer).
    const [r2, r3] = [Math.SQRT2, Math.sqrt(3)];
    const exact = [r2 / 4, (2 + r3) / 4, (-2 + r3) / 4, -r2 / 4, (2 - r3) / 4, (-2 - r3) / 4, -r3 / 2, r2 / 4, r2 / 4];
    expect(correction.size).toBeGreaterThan(0);
    expect(correction.size).toBeLessThanOrEqual(Math.hypot(...typed.map((v, k) => v - exact[k]!)));
    const [mantissa, exponent] = correction.size.toExponential(2).split('e');
    expect(numbers(m, '[data-step="correct"] .katex-html .correction-size')).toEqual([
      `${mantissa}×10${Number(exponent)}`,
    ]);
    // The steps go on from that rotation, and get the lecture's q.
    expect(m.find('.lecture-status').dataset.status).toBe('ok');
    expect(numbers(m, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
      '0.4830',
      '0.2999',
      '-0.4830',
      '0.6660',
    ]);
    expect((await url(m)).get('m')).toBe('0.3536,0.933,-0.067,-0.3536,0.067,-0.933,-0.866,0.3536,0.3536');
    noKatexErrors(m);
  });

  it('a typed matrix just beyond the tolerance is refused with the specific message, and the last rotation stays', async () => {
    // From the matrix of a quarter turn about z, one entry at a time.
    const m = await open('q=0,0,0.707107,0.707107');
    await m.frame();
    const before = entries(m, MATRIX);
    const message = m.find('.typed-message');
    const kept = m.text('matrix.typed.kept');
    // m33 three parts in ten thousand long: its row's length² is off by 6·10⁻⁴, above the 5·10⁻⁴ accepted.
    await typeMatrix(m, [0, -1, 0, 1, 0, 0, 0, 0, 1.0003]);
    expect(message.textContent).toBe(
      `${m.text('matrix.typed.notOrthonormal', { error: '6.00×10⁻⁴', tolerance: '5.00×10⁻⁴', det: '1.0003' })} ${kept}`,
    );
    expect(message.dataset.kind).toBe('notOrthonormal');
    expect(entries(m, MATRIX)).toEqual(before);
    expect((await url(m)).has('m')).toBe(false);
    // Every row 1.0002 long: nearly orthonormal, but det M = 1.0006.
    await typeMatrix(m, [0, -1.0002, 0, 1.0002, 0, 0, 0, 0, 1.0002]);
    expect(message.textContent).toBe(
      `${m.text('matrix.typed.determinant', { det: '1.000600', tolerance: '5.00×10⁻⁴' })} ${kept}`,
    );
    expect(message.dataset.kind).toBe('determinant');
    // Just inside, it is taken: made the nearest rotation, the quarter turn itself with m33 = 1.
    await typeMatrix(m, [0, -1, 0, 1, 0, 0, 0, 0, 1.0002]);
    expect(message.textContent).toContain('Applied: a rotation up to rounding');
    expect((await url(m)).get('m')).toBe('0,-1,0,1,0,0,0,0,1.0002');
    expect(entries(m, '[data-formula="corrected"]', 'c-entry')).toEqual(before);
  });

  it('a link whose m is not a rotation says so, falls back to q and is rewritten', async () => {
    const m = await open(`m=1,0,0,0,1,0,0,0,-1&q=${Q170_URL}`);
    await m.frame();
    const notice = m.find('.matrix-link-notice');
    expect(shown(notice)).toBe(true);
    expect(notice.textContent).toBe(
      `${m.text('matrix.typed.reflection', { det: '-1.0000' })} ${m.text('matrix.typed.fromLink')}`,
    );
    expect(entries(m, MATRIX)).toEqual(lectureMatrix(Q170).map(f4));
    const rewritten = await url(m);
    expect(rewritten.has('m')).toBe(false);
    expect(rewritten.get('q')).toBe(Q170_URL);
    // The typed fields show what the link had, so it can be corrected.
    expect(m.find<HTMLInputElement>('input[data-entry="33"]').value).toBe('-1');
  });

  it('q by components: typed key by key, applied on Enter or Apply, a non-unit q normalized with a note', async () => {
    // From q = (0, 0, 0.6, 0.8), q_w = 0.6 gives length 0.8485.
    const m = await open('q=0,0,0.6,0.8');
    await choose(m, '.quat-editor', m.text('quat.mode.components'));
    expect((await url(m)).get('mode')).toBe('components');
    const w = m.find<HTMLInputElement>('input[data-component="w"]');
    // Not rewritten while typed; applied on Enter.
    await m.type(w, '0.6', (typed) => expect(w.value).toBe(typed));
    expect(m.find('.quat-message').textContent).toBe(m.text('quat.normalized', { norm: '0.8485' }));
    await m.frame();
    expect(entries(m, MATRIX)).toEqual(lectureMatrix([0, 0, Math.SQRT1_2, Math.SQRT1_2]).map(f4));
    expect((await url(m)).get('q')).toBe('0,0,0.707107,0.707107');
    expect(m.find('.lecture-status').dataset.status).toBe('ok');

    // Typed and then Apply: the typed values apply once, the note stays, and the rounded numbers the fields show
    // afterwards are not applied again.
    await m.type('input[data-component="x"]', '2');
    await click(m, '[data-action="apply-components"]');
    expect(m.find('.quat-message').textContent).toBe(m.text('quat.normalized', { norm: '2.2361' }));
    expect((await url(m)).get('q')).toBe('0.894429,0,0.316225,0.316225');
  });

  it('a negative q_w: the way back returns −q, the same rotation', async () => {
    const m = await open('q=0,0,-0.6,-0.8');
    await m.frame();
    expect(shown(m.find('.matrix-sign'))).toBe(true);
    expect(numbers(m, '[data-formula="lecture-result"] .katex-html .lecture-q')).toEqual([
      '0.0000',
      '0.0000',
      '0.6000',
      '0.8000',
    ]);
    expect(numbers(m, '[data-formula="robust-result"] .katex-html .robust-q')).toEqual([
      '0.0000',
      '0.0000',
      '0.6000',
      '0.8000',
    ]);
  });

  it('embedded on the derivation, “Exactly 180°” changes the figure shown; a link whose m is not a rotation says so over the robust view', async () => {
    const m = await open('view=derivation', { embed: true });
    await press(m, 'half-turn', 'matrix.example.half');
    expect((await m.state<MatrixState>()).branch).toBe('y');
    expect(entries(m, '[data-formula="product"]', 'd-product')).toEqual(
      lectureMatrix([1 / 3, 2 / 3, 2 / 3, 0]).map(f4),
    );
    // A link whose m is not a rotation: the notice says so over any view (here the robust one).
    const bad = await open('view=robust&m=2,0,0,0,2,0,0,0,2', { embed: true });
    expect(bad.find('.matrix-link-notice').textContent).toContain('the rows are not orthonormal');
    expect(shown(bad.find('[data-region="robust"]'))).toBe(true);
  });

  it('in Korean: the chapter, its steps and its messages', async () => {
    const m = await open('', { lang: 'ko' });
    await m.frame();
    expect(m.find('[data-step="sum"]').textContent).toContain('대각합(트레이스)');
    expect(m.find('.lecture-status').textContent).toContain('맞습니다');
    expect(m.text('matrix.example.near')).toBe('180° 근처 보기');
    await press(m, 'near-half-turn', 'matrix.example.near');
    expect(m.find('.sweep-verdict[data-method="lecture"]').textContent).toContain(
      '강의의 방법: 표시된 소수점 4자리에서 틀립니다',
    );
    expect(m.find('.sweep-verdict[data-method="robust"]').textContent).toContain(
      '강건한 방법: 표시된 소수점 4자리까지 맞습니다',
    );
    const apply = m.find('[data-action="apply-matrix"]');
    expect(apply.textContent).toBe('행렬 적용');
    expect(shown(apply)).toBe(true);
    await typeMatrix(m, [1, 0, 0, 0, 1, 0, 0, 0, -1]);
    expect(m.find('.typed-message').textContent).toBe(
      `${m.text('matrix.typed.reflection', { det: '-1.0000' })} ${m.text('matrix.typed.kept')}`,
    );
    noKatexErrors(m);
  });
});
