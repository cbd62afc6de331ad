// @vitest-environment happy-dom
/**
 * The algebra chapter mounted in a DOM, without a browser (moved here from e2e/algebra.spec.ts): the table of units
 * and its cycle, pq term by term beside qp for typed quaternions, the matrices of eqs. (11.27) and (11.28), the
 * conjugate and magnitude checks, normalizing, and the messages for bad components, with the URL and a reload. The
 * arrow keys in the table and the focus leaving the typed fields stay in the e2e spec.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { f4 } from '../helpers/lecture';
import { reloadQuery } from '../helpers/chapter-url';
import { mountedUrl } from '../helpers/mounted-url';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';

type Q = readonly [number, number, number, number];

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

let mounted: TestMount | null = null;
let opened = '';
afterEach(() => {
  mounted?.dispose();
  mounted = null;
});

async function open(query: string): Promise<TestMount> {
  mounted?.dispose();
  opened = query;
  mounted = await mountForTest('algebra', query);
  await mounted.frame();
  return mounted;
}

const field = (m: TestMount, name: 'p' | 'q', component: 'x' | 'y' | 'z' | 'w') =>
  m.find<HTMLInputElement>(`[data-quat="${name}"] input[data-component="${component}"]`);
const message = (m: TestMount, name: 'p' | 'q') => m.find(`[data-quat="${name}"] .general-quat-message`).textContent;
/** A formula's KaTeX entries of one class (what e2e's matrixEntries reads in the page). */
const numbersOf = (m: TestMount, formula: string, cls: string) =>
  texEntries(m.find(`[data-formula="${formula}"] .katex-html`), cls);
/** The URL's chapter parameters by now, as the shell writes them. */
const url = (m: TestMount) => mountedUrl('algebra', opened, m.changes);
const count = (m: TestMount, selector: string) => m.root.querySelectorAll(selector).length;
/** Clicks a control as the mouse does: the focus moves to it (a field being typed in is left), then the click. */
async function click(m: TestMount, selector: string) {
  m.find(selector).focus();
  await m.click(selector);
}

describe('algebra in a DOM', () => {
  it('the table: ij = k with the arrows, ji = −k against them, by click, and the cell in the URL; each cell is one of the sixteen terms of pq', async () => {
    const m = await open('');
    const equation = () => m.find('.algebra-equation').textContent;
    const rule = () => m.find('.algebra-rule').textContent;
    expect(equation()).toBe('ij = k');
    expect(rule()).toBe(m.text('algebra.cycle.forward', { a: 'i', b: 'j' }));
    // The path drawn from i to j goes with the arrows, and k is the result.
    expect(count(m, '.algebra-cycle .path-forward')).toBe(1);
    expect(m.find('.algebra-cycle [data-unit="k"]').classList.contains('result')).toBe(true);

    await click(m, 'input[data-cell="ji"]');
    expect(equation()).toBe('ji = −k');
    expect(rule()).toBe(m.text('algebra.cycle.backward', { a: 'j', b: 'i' }));
    expect(count(m, '.algebra-cycle .path-backward')).toBe(1);
    expect(m.find('.algebra-cycle [data-unit="k"] text').textContent).toBe('−k');
    expect((await url(m)).toString()).toContain('a=j&b=i');
    expect(await m.state<AlgebraState>()).toMatchObject({ a: 'j', b: 'i', product: '−k' });

    // Along the row of j (the e2e spec walks it with the arrow keys).
    for (const [cell, shown] of [
      ['jj', 'j² = −1'],
      ['jk', 'jk = i'],
      ['j1', 'j·1 = j'],
    ] as const) {
      await click(m, `input[data-cell="${cell}"]`);
      expect(equation()).toBe(shown);
    }
    expect((await url(m)).toString()).toContain('a=j&b=1');

    // The chosen cell is one of the sixteen terms of pq: jk = i is p_y q_z, in the row of i.
    await click(m, 'input[data-cell="jk"]');
    expect(m.find('.term.chosen').dataset.term).toBe('yz');
    expect(m.find('.term.chosen').dataset.sign).toBe('plus');
    expect(count(m, 'tr[data-feeds="x"] .term.chosen')).toBe(1);
  });

  it('bad components get a message naming the field, and p stays as it was; the zero quaternion is taken; typed components say they wait', async () => {
    const m = await open('');
    const before = await m.state<AlgebraState>();
    const pqBefore = numbersOf(m, 'compare', 'pq-entry');
    const keptP = m.text('gquat.kept', { name: 'p', value: '(1.0000, 2.0000, 0.0000, 1.0000)' });
    const cases: [string, string][] = [
      ['abc', `${m.text('gquat.notNumber', { field: 'p_x', text: 'abc' })} ${keptP}`],
      ['NaN', `${m.text('gquat.notNumber', { field: 'p_x', text: 'NaN' })} ${keptP}`],
      ['', `${m.text('gquat.empty', { field: 'p_x' })} ${keptP}`],
      ['5000', `${m.text('gquat.outOfRange', { field: 'p_x', value: '5000', min: -1000, max: 1000 })} ${keptP}`],
    ];
    for (const [text, said] of cases) {
      // An empty field: emptied, then Enter.
      await m.type(field(m, 'p', 'x'), text);
      expect(message(m, 'p'), text).toBe(said);
      expect(field(m, 'p', 'x').getAttribute('aria-invalid')).toBe('true');
      expect((await m.state<AlgebraState>()).p, text).toEqual(before.p);
      expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(pqBefore);
    }
    expect((await url(m)).get('p')).toBeNull();
    // Two bad fields are both named; the Apply button does what Enter does.
    await m.type(field(m, 'q', 'y'), 'x');
    await m.type(field(m, 'q', 'w'), '');
    await click(m, '[data-action="apply-q"]');
    expect(message(m, 'q')).toBe(
      `${m.text('gquat.notNumber', { field: 'q_y', text: 'x' })} ${m.text('gquat.empty', { field: 'q_w' })} ${m.text('gquat.kept', { name: 'q', value: '(0.0000, 1.0000, 1.0000, 2.0000)' })}`,
    );

    // A good value clears the message. The zero quaternion is a number: taken, but it cannot be normalized.
    for (const c of ['x', 'y', 'z', 'w'] as const) await m.type(field(m, 'p', c), '0');
    expect(message(m, 'p')).toBe('');
    expect(field(m, 'p', 'x').getAttribute('aria-invalid')).not.toBe('true');
    expect((await url(m)).get('p')).toBe('0,0,0,0');
    expect(m.find('[data-unit-status="p"]').textContent).toBe(m.text('algebra.unit.zero', { name: 'p' }));
    expect(m.find<HTMLButtonElement>('[data-action="normalize-p"]').disabled).toBe(true);
    expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(['0.0000', '0.0000', '0.0000', '0.0000']);

    // The trap of the classroom trial: typed components no longer wait silently for Apply. While typed they say
    // they are pending (leaving the four applies them: the e2e spec, with the real focus).
    const group = m.find('.general-quat[data-quat="p"]');
    await m.type(field(m, 'p', 'x'), '3', () => {
      expect(message(m, 'p')).toBe(m.text('field.pending'));
      expect(group.dataset.pending).toBe('true');
    });
    expect((await url(m)).get('p')).toBe('3,0,0,0');
    expect(message(m, 'p')).toBe('');
    expect(group.dataset.pending).toBeUndefined();
  });

  it('pq term by term beside qp, from the URL and from typed components; the URL follows and a reload keeps it', async () => {
    const p: Q = [1, 2, 3, 4];
    const q: Q = [5, 6, 7, 8];
    let m = await open(`p=${p.join(',')}&q=${q.join(',')}`);
    const pq = lectureProduct(p, q);
    const qp = lectureProduct(q, p);
    expect(pq).toEqual([24, 48, 48, -6]);
    expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(pq.map(f4));
    expect(numbersOf(m, 'compare', 'qp-entry')).toEqual(qp.map(f4));
    expect(numbersOf(m, 'compare', 'diff-entry')).toEqual(pq.map((v, i) => f4(v - qp[i]!)));
    expect(m.find('[data-commute]').dataset.commute).toBe('false');
    // Each term shows its numbers and the value it adds to its row: −p_x q_z = −(1)(7) in the row of j.
    const term = m.find('tr[data-feeds="y"] [data-term="xz"]');
    expect(term.querySelector('.term-units')!.textContent).toBe('ik = −j');
    expect(term.querySelector('.term-numbers')!.textContent).toBe('1.0000·7.0000');
    expect(term.querySelector('.term-value')!.textContent).toBe('= -7.0000');
    expect(m.find('[data-sum="x"]').textContent).toBe('= 24.0000 i');
    expect(m.find('[data-sum="w"]').textContent).toBe('= -6.0000');

    // Typing p = (0, 0, 2, 0) key by key, applied with Enter.
    for (const [c, v] of [
      ['x', '0'],
      ['y', '0'],
      ['z', '2'],
      ['w', '0'],
    ] as const)
      await m.type(field(m, 'p', c), v);
    const typed: Q = [0, 0, 2, 0];
    expect((await url(m)).get('p')).toBe('0,0,2,0');
    expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(lectureProduct(typed, q).map(f4));
    expect(numbersOf(m, 'compare', 'qp-entry')).toEqual(lectureProduct(q, typed).map(f4));

    // Swapping p and q swaps pq and qp.
    await click(m, '[data-action="swap"]');
    expect((await url(m)).get('q')).toBe('0,0,2,0');
    expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(lectureProduct(q, typed).map(f4));
    expect(field(m, 'p', 'x').value).toBe('5');

    // A reload shows the same.
    m = await open(await reloadQuery('algebra', m.changes.at(-1)!));
    expect(field(m, 'q', 'z').value).toBe('2');
    expect(numbersOf(m, 'compare', 'pq-entry')).toEqual(lectureProduct(q, typed).map(f4));
  });

  it('conjugate and magnitude: normalize p, then (pq)* = q*p* and ‖pq‖ = ‖p‖‖q‖ side by side', async () => {
    const p: Q = [1, 2, 0, 1];
    const q: Q = [0, 1, 1, 2];
    const m = await open('');
    expect(numbersOf(m, 'p-conjugate', 'pc-entry')).toEqual(conj(p).map(f4));
    expect(m.find('[data-formula="p-norm"] .p-norm').textContent).toBe(f4(Math.sqrt(6)));
    expect(m.find('[data-unit-status="p"]').textContent).toBe(m.text('algebra.unit.no', { name: 'p' }));

    // (pq)* and q*p* computed on their own agree; p*q* does not.
    const pq = lectureProduct(p, q);
    expect(numbersOf(m, 'conjugate-check', 'pqc-entry')).toEqual(conj(pq).map(f4));
    expect(numbersOf(m, 'conjugate-check', 'qcpc-entry')).toEqual(lectureProduct(conj(q), conj(p)).map(f4));
    expect(numbersOf(m, 'conjugate-check', 'pcqc-entry')).toEqual(lectureProduct(conj(p), conj(q)).map(f4));
    expect(numbersOf(m, 'conjugate-check', 'pcqc-entry')).not.toEqual(conj(pq).map(f4));
    expect(m.find('[data-formula="norm-check"] .pq-norm').textContent).toBe('6.0000');
    expect(m.find('[data-formula="norm-check"] .pnqn').textContent).toBe('6.0000');
    expect(m.find('[data-norm="pq"]').textContent).toBe('‖pq‖ = 6.0000');
    // The two sides of each check differ only in the last bits, and the sentence says they agree up to rounding.
    for (const check of ['norm', 'conjugate'] as const) {
      const [before, after] = m.text(`algebra.checks.${check}Diff`, { diff: '@' }).split('@');
      // Not "the two sides differ by 8.88×10⁻¹⁶", which reads as a failed check.
      expect(before).toMatch(/agree up to rounding/);
      const sentence = m.find(`[data-check="${check}"]`).textContent;
      expect(sentence.startsWith(before!) && sentence.endsWith(after!), sentence).toBe(true);
      const diff = Number(
        sentence
          .slice(before!.length, sentence.length - after!.length)
          .replace('×10', 'e')
          .replace(/[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]/g, (c) => '-0123456789'['⁻⁰¹²³⁴⁵⁶⁷⁸⁹'.indexOf(c)]!),
      );
      expect(diff).toBeLessThan(1e-12);
    }

    await click(m, '[data-action="normalize-p"]');
    const n = Math.sqrt(6);
    expect((await url(m)).get('p')).toBe([1 / n, 2 / n, 0, 1 / n].map((v) => Number(v.toFixed(6))).join(','));
    expect(m.find('[data-unit-status="p"]').textContent).toBe(m.text('algebra.unit.yes', { name: 'p' }));
    expect(m.find<HTMLButtonElement>('[data-action="normalize-p"]').disabled).toBe(true);
    expect(field(m, 'p', 'y').value).toBe('0.816497');
    // Now ‖pq‖ = 1 · ‖q‖.
    expect(m.find('[data-formula="norm-check"] .pq-norm').textContent).toBe(f4(Math.sqrt(6)));
    expect((await m.state<AlgebraState>()).unit).toEqual({ p: true, q: false });
  });

  it('pq as M_q p (11.27) and N_p q (11.28): the matrices filled in with the lecture’s pattern, both giving pq', async () => {
    const p: Q = [2, -1, 0.5, 3];
    const q: Q = [-4, 1.5, 2, -0.25];
    const m = await open(`p=${p.join(',')}&q=${q.join(',')}`);
    const [qx, qy, qz, qw] = q;
    const [px, py, pz, pw] = p;
    // The slide's matrices.
    const mq = [qw, qz, -qy, qx, -qz, qw, qx, qy, qy, -qx, qw, qz, -qx, -qy, -qz, qw];
    const np = [pw, -pz, py, px, pz, pw, -px, py, -py, px, pw, pz, -px, -py, -pz, pw];
    const pq = lectureProduct(p, q).map(f4);
    expect(numbersOf(m, 'm-numbers', 'mq-entry')).toEqual(mq.map(f4));
    expect(numbersOf(m, 'm-numbers', 'mq-column')).toEqual(p.map(f4));
    expect(numbersOf(m, 'm-numbers', 'mq-result')).toEqual(pq);
    expect(numbersOf(m, 'n-numbers', 'np-entry')).toEqual(np.map(f4));
    expect(numbersOf(m, 'n-numbers', 'np-column')).toEqual(q.map(f4));
    expect(numbersOf(m, 'n-numbers', 'np-result')).toEqual(pq);

    // Using the chosen cell as p and q: ki gives p = k, q = i, and pq = j, the one term p_z q_x left.
    await click(m, 'input[data-cell="ki"]');
    await click(m, '[data-action="use-cell"]');
    expect((await url(m)).get('p')).toBe('0,0,1,0');
    expect(numbersOf(m, 'm-numbers', 'mq-result')).toEqual(['0.0000', '1.0000', '0.0000', '0.0000']);
    expect(m.find('.term.chosen .term-value').textContent).toBe('= 1.0000');
    const values = [...m.root.querySelectorAll('.term-value')].filter((e) => e.textContent.includes('= 1.0000'));
    expect(values).toHaveLength(1);
    expect((await m.state<AlgebraState>()).pq).toEqual({ x: 0, y: 1, z: 0, w: 0 });
  });
});
