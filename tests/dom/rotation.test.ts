// @vitest-environment happy-dom
/**
 * The rotation chapter mounted in a DOM, without a browser: q and p′ for the brief's link, the axis and p typed key
 * by key (their notes and their bad-input messages), the composition rq with the swapped qr and a reload of it, the
 * double cover, its animations played in fake time, and the embed's view switch. What needs the browser (dragging
 * the tip of u, Tab between the axis fields, the slider's keys, what the embed shows) stays in e2e/rotation.spec.ts.
 */
import { describe, expect, it } from 'vitest';
import { viewportsIn } from '../../src/scene/viewports';
import { oneMountAtATime, stateNow, type TestMount } from './mount';
import { reloadQuery, urlParams } from '../helpers/chapter-url';
import { countAnimationFrames, fakePlayClock, frames, passInBackground } from '../helpers/play-clock';

const EXAMPLE = 'axis=0,0,1&angle=90';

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

const mount = oneMountAtATime('rotation');
const state = (m: TestMount) => stateNow<RotationState>(m);
const readout = (m: TestMount, name: string) => m.find(`[data-readout="${name}"]`).textContent;
/** A vector's three fields (the axis u, p or the axis of r). */
const field = (m: TestMount, vector: string, component: 'x' | 'y' | 'z') =>
  m.find<HTMLInputElement>(`input[data-vector="${vector}"][data-component="${component}"]`);
/** The numbers a formula shows under a class prefix, components x, y, z, w, with KaTeX's minus read as "-". */
function texNumbers(m: TestMount, formula: string, cls: string, components = ['x', 'y', 'z', 'w']): string[] {
  return components.map((c) =>
    (m.find(`[data-formula="${formula}"] .katex-html .${cls}-${c}`).textContent ?? '').replace(/\u2212/g, '-'),
  );
}
/** Empties a field as a person does (select all, Backspace: one input event) and commits it with Enter. */
async function emptyField(m: TestMount, input: HTMLInputElement): Promise<void> {
  input.focus();
  input.value = '';
  input.dispatchEvent(new Event('input', { bubbles: true }));
  input.dispatchEvent(new KeyboardEvent('keydown', { key: 'Enter', bubbles: true }));
  input.dispatchEvent(new Event('change', { bubbles: true }));
  await m.frame();
}
/** The button whose text is `name` (as getByRole('button', { name }) finds it). */
function button(m: TestMount, name: string): HTMLButtonElement {
  const found = [...m.root.querySelectorAll('button')].find((b) => b.textContent === name);
  if (!found) throw new Error(`no button “${name}”`);
  return found;
}
/** The checkbox or radio a label names, as getByLabel finds it, or the one inside a label with that text. */
function labelled(m: TestMount, scope: string, text: string): HTMLInputElement {
  const label = [...m.root.querySelectorAll<HTMLLabelElement>(`${scope} label`)].find((l) => l.textContent === text);
  const input = label?.htmlFor
    ? m.root.querySelector<HTMLInputElement>(`#${label.htmlFor}`)
    : label?.querySelector('input');
  if (!input) throw new Error(`no control labelled “${text}” in ${scope}`);
  return input;
}
/** The hash's parameters as the shell would write them after the last change. */
const hash = (m: TestMount) => urlParams('rotation', m.changes.at(-1) ?? {});
const typeAngle = (m: TestMount, key: string, text: string) => m.type(`input.number-field[data-key="${key}"]`, text);

describe('rotation in a DOM: q and p′', () => {
  it('the brief’s link: 90° about z gives q = (0, 0, 0.7071, 0.7071) and turns (1, 0, 0) into (0, 1, 0)', async () => {
    const m = await mount(EXAMPLE);
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 1.0000, 0.0000)');
    // The half angle, on the dial and in the formula.
    expect(readout(m, 'angles')).toBe('θ = 90.00°, θ/2 = 45.00°');
    expect(readout(m, 'w')).toBe('0.7071');
    expect(texNumbers(m, 'q', 'q')).toEqual(['0.0000', '0.0000', '0.7071', '0.7071']);
    expect(m.find('[data-formula="q"] .katex-html .q-half').textContent).toBe('45.00');
    // q p q* step by step: (q p) q* = (0, 1, 0, 0), whose imaginary part is p′.
    expect(texNumbers(m, 'product', 'qp')).toEqual(['0.7071', '0.7071', '0.0000', '0.0000']);
    expect(texNumbers(m, 'product', 'qpq')).toEqual(['0.0000', '1.0000', '0.0000', '0.0000']);
    expect(m.find('[data-text="real"]').textContent).toBe(
      m.text('rotation.product.real', { w: '0.0000', v: '(0.0000, 1.0000, 0.0000)' }),
    );
    expect(m.find('[data-note="axis"]').textContent).toBe(m.text('rotation.axis.unit'));
    expect(await m.state<RotationState>()).toMatchObject({
      q: [0, 0, 0.7071, 0.7071],
      pPrime: [0, 1, 0],
      turn: 'less',
      playing: false,
    });

    // θ typed key by key: 180° about z turns (1, 0, 0) into (−1, 0, 0), and the URL follows.
    await typeAngle(m, 'angle', '180');
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 1.0000, 0.0000)');
    expect(readout(m, 'result')).toBe('p′ = (-1.0000, 0.0000, 0.0000)');
    expect((await hash(m)).get('angle')).toBe('180');
  });

  it('a typed axis is divided by its length with a note; a zero, empty or non-number one gets a message and the last good axis stays', async () => {
    const m = await mount(EXAMPLE);
    const z = field(m, 'axis', 'z');
    const error = m.find('[data-error="axis"]');
    const fieldset = m.find('fieldset[data-vector="axis"]');
    await m.type(z, '2');
    expect(m.find('[data-note="axis"]').textContent).toBe(
      m.text('rotation.axis.note', { length: '2.0000', unit: '(0.0000, 0.0000, 1.0000)' }),
    );
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    expect((await hash(m)).get('axis')).toBe('0,0,2');
    expect(texNumbers(m, 'q', 'qu', ['x', 'y', 'z'])).toEqual(['0.0000', '0.0000', '1.0000']);
    expect(m.find('[data-formula="q"] .katex-html .q-length').textContent).toBe('2.0000');

    // What is not good yet stays in the field as typed, with its message; the last good axis stays in use.
    const kept = m.text('rotation.error.kept', { value: '(0.0000, 0.0000, 2.0000)' });
    await m.type(z, '0');
    expect(error.textContent).toBe(`${m.text('rotation.error.zeroAxis')} ${kept}`);
    expect(z.value).toBe('0');
    expect(fieldset.dataset.pending).toBe('true');
    for (const bad of ['abc', 'NaN']) {
      await m.type(z, bad);
      expect(error.textContent).toBe(`${m.text('rotation.error.number')} ${kept}`);
      expect(z.value).toBe(bad);
    }
    await emptyField(m, z);
    expect(error.textContent).toBe(`${m.text('rotation.error.number')} ${kept}`);
    expect((await m.state<RotationState>()).axis).toEqual({ x: 0, y: 0, z: 2 });
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.7071, 0.7071)');

    // A good value clears the message: the axis y turns the same p onto −z.
    await m.type(field(m, 'axis', 'y'), '2');
    await m.type(z, '0');
    expect(error.textContent).toBe('');
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 0.0000, -1.0000)');
    expect((await hash(m)).get('axis')).toBe('0,2,0');
    expect(fieldset.dataset.pending).toBeUndefined();
  });

  it('p is typed component by component; out of range, zero or not a number it keeps the last good p', async () => {
    const m = await mount(EXAMPLE);
    const x = field(m, 'p', 'x');
    const error = m.find('[data-error="p"]');
    const kept = m.text('rotation.error.kept', { value: '(1.0000, 0.0000, 0.0000)' });
    await m.type(x, '9');
    expect(error.textContent).toBe(`${m.text('rotation.error.range', { min: -5, max: 5 })} ${kept}`);
    await m.type(x, '0');
    expect(error.textContent).toBe(`${m.text('rotation.error.zeroP')} ${kept}`);
    await m.type(x, 'one');
    expect(error.textContent).toBe(`${m.text('rotation.error.number')} ${kept}`);
    expect((await m.state<RotationState>()).p).toEqual({ x: 1, y: 0, z: 0 });

    // (0, 2, 3): 90° about z turns it to (−2, 0, 3) — the part along the axis stays.
    await m.type(field(m, 'p', 'y'), '2');
    await m.type(field(m, 'p', 'z'), '3');
    await m.type(x, '0');
    expect(error.textContent).toBe('');
    expect(readout(m, 'result')).toBe('p′ = (-2.0000, 0.0000, 3.0000)');
    expect(texNumbers(m, 'product', 'pq')).toEqual(['0.0000', '2.0000', '3.0000', '0.0000']);
    expect((await hash(m)).get('p')).toBe('0,2,3');
    // On the axis, p does not move, and the page says so.
    const onAxis = m.find('[data-note="onAxis"]');
    expect(onAxis.hidden).toBe(true);
    await m.type(field(m, 'p', 'y'), '0');
    expect(onAxis.hidden).toBe(false);
    expect(onAxis.textContent).toBe(m.text('rotation.p.onAxis'));
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 0.0000, 3.0000)');
  });
});

describe('rotation in a DOM: two rotations, and the double cover', () => {
  it('r’s arc in the 3D view is named θᵣ, only while there is an r', async () => {
    const m = await mount('');
    const visibleLabels = () =>
      viewportsIn(m.root).flatMap((viewport) =>
        viewport.views.flatMap((view) => {
          const found: string[] = [];
          view.scene.traverse((object) => {
            const element = (object as { element?: HTMLElement }).element;
            if ((object as { isCSS2DObject?: boolean }).isCSS2DObject && object.visible && element)
              found.push(element.textContent ?? '');
          });
          return found;
        }),
      );
    expect(visibleLabels()).not.toContain('θᵣ');
    labelled(m, '[data-control="rotation-second"]', 'Turn again by r after q').click();
    await m.frame();
    expect(visibleLabels().filter((text) => text === 'θᵣ')).toHaveLength(1);
    expect(visibleLabels()).toContain('θ');
  });

  it('r’s own default axis is z: on the chapter’s opening q and p, qr and rq both move p off p′', async () => {
    const m = await mount('');
    labelled(m, '[data-control="rotation-second"]', 'Turn again by r after q').click();
    await m.frame();
    const pPrime = (await m.state<RotationState>()).pPrime;
    for (const order of ['rq: q first, then r', 'qr: r first, then q']) {
      labelled(m, '[data-control="rotation-order"]', order).click();
      await m.frame();
      const { result } = await m.state<RotationState>();
      expect(Math.hypot(...result.map((v, i) => v - pPrime[i]!)), order).toBeGreaterThan(0.5);
    }
  });

  it('a second rotation r composes to rq; the swapped qr is another rotation; a reload keeps it all', async () => {
    // r about x, as the worked numbers below have it.
    let m = await mount(`${EXAMPLE}&raxis=1,0,0`);
    expect(m.find('[data-region="compose"]').textContent).toContain(m.text('rotation.compose.none'));
    labelled(m, '[data-control="rotation-second"]', 'Turn again by r after q').click();
    await m.frame();
    expect((await hash(m)).get('rangle')).toBe('90');
    // r = 90° about x; rq = (0.5, −0.5, 0.5, 0.5): x → y (q), then y → z (r).
    expect(texNumbers(m, 'r', 'r')).toEqual(['0.7071', '0.0000', '0.0000', '0.7071']);
    expect(texNumbers(m, 'rq', 'rq')).toEqual(['0.5000', '-0.5000', '0.5000', '0.5000']);
    expect(texNumbers(m, 'rq', 'qcrc')).toEqual(['-0.5000', '0.5000', '-0.5000', '0.5000']);
    for (const step of ['step1', 'step2', 'step3'])
      expect(texNumbers(m, 'steps', step)).toEqual(['0.0000', '0.0000', '1.0000', '0.0000']);
    expect(m.find('[data-text="composed"]').textContent).toBe(
      m.text('rotation.compose.result', { v: '(0.0000, 0.0000, 1.0000)' }),
    );
    expect(readout(m, 'result')).toBe('p″ = (rq) p (rq)* = (0.0000, 0.0000, 1.0000)');

    // Angle 0 for r: still a second rotation, so rangle stays in the link.
    await typeAngle(m, 'rangle', '0');
    expect(readout(m, 'result')).toBe('p″ = (rq) p (rq)* = (0.0000, 1.0000, 0.0000)');
    expect((await hash(m)).get('rangle')).toBe('0');
    await typeAngle(m, 'rangle', '90');

    labelled(m, '[data-control="rotation-order"]', 'qr: r first, then q').click();
    await m.frame();
    expect((await hash(m)).get('order')).toBe('qr');
    const row = (name: string) =>
      [...m.root.querySelectorAll(`[data-table="compare"] tr[data-row="${name}"] td`)].map((td) => td.textContent);
    expect(row('rq')).toEqual(['(0.5000, -0.5000, 0.5000, 0.5000)', '(0.0000, 0.0000, 1.0000)']);
    expect(row('qr')).toEqual(['(0.5000, 0.5000, 0.5000, 0.5000)', '(0.0000, 1.0000, 0.0000)']);
    const verdict = m.find('[data-text="verdict"]').textContent ?? '';
    expect(verdict.startsWith(m.text('rotation.compare.differ', { apart: '120.00°' }))).toBe(true);
    expect(readout(m, 'result')).toBe('p″ = (qr) p (qr)* = (0.0000, 1.0000, 0.0000)');
    expect(m.find('.rotation-caption').textContent).toBe('teapot: qr = (0.5000, 0.5000, 0.5000, 0.5000)');

    // A reload reads the URL the shell wrote from the last change.
    m = await mount(await reloadQuery('rotation', m.changes.at(-1)!));
    expect(await m.state<RotationState>()).toMatchObject({ rangle: 90, order: 'qr', result: [0, 1, 0] });
    const second = labelled(m, '[data-control="rotation-second"]', 'Turn again by r after q');
    expect(second.checked).toBe(true);
    second.click();
    await m.frame();
    expect((await hash(m)).has('rangle')).toBe(false);
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 1.0000, 0.0000)');
  });

  it('the double cover: (−u, −θ) gives the same q, a full turn gives −q and the same p′, and 360° gives q = −1', async () => {
    const m = await mount(EXAMPLE);
    await m.click('button[data-action="flip"]');
    expect(m.find('button[data-action="flip"]').textContent).toBe('Flip to (−u, −θ)');
    expect((await hash(m)).get('axis')).toBe('0,0,-1');
    expect((await hash(m)).get('angle')).toBe('-90');
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.7071, 0.7071)');
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 1.0000, 0.0000)');
    // Read back from q alone, it is 90° about +z again.
    expect(m.find('[data-text="readBack"]').textContent).toBe(
      m.text('rotation.cover.readBack', { angle: '90.00°', axis: '(0.0000, 0.0000, 1.0000)' }),
    );

    button(m, 'Change θ by a full turn (θ = -450.00°)').click();
    await m.frame();
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, -0.7071, -0.7071)');
    expect(readout(m, 'result')).toBe('p′ = (0.0000, 1.0000, 0.0000)');
    expect(readout(m, 'turn')).toBe(m.text('rotation.cover.past', { away: '-90.00°' }));
    expect(texNumbers(m, 'neg', 'negq')).toEqual(['0.0000', '0.0000', '0.7071', '0.7071']);
    expect(texNumbers(m, 'neg', 'negp', ['x', 'y', 'z'])).toEqual(['0.0000', '1.0000', '0.0000']);

    await typeAngle(m, 'angle', '360');
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.0000, -1.0000)');
    expect(readout(m, 'result')).toBe('p′ = (1.0000, 0.0000, 0.0000)');
    expect(readout(m, 'turn')).toBe(m.text('rotation.cover.full'));
    expect(readout(m, 'w')).toBe('-1.0000');
    expect((await m.state<RotationState>()).turn).toBe('full');
  });
});

describe('rotation in a DOM: the animations, in fake time', () => {
  it('two full turns play to 720°, q back to 1; Stop and a moved slider stop them where they are; then no frames', async () => {
    fakePlayClock();
    const m = await mount(EXAMPLE);
    await frames();
    const twice = button(m, 'Two full turns, 0° to 720°');
    twice.click();
    await passInBackground(1000);
    expect(state(m).playing).toBe(true);
    expect(twice.textContent).toBe('Stop');
    twice.click();
    await frames();
    expect(state(m).playing).toBe(false);
    const stopped = state(m).angle;
    expect(stopped).toBeGreaterThan(0);
    expect(stopped).toBeLessThan(720);
    await frames(300);
    expect(state(m).angle).toBe(stopped);
    expect(Number((await hash(m)).get('angle'))).toBe(stopped);

    // A student's change stops it too. (The slider's → key, which the browser turns into this input event, is e2e's.)
    twice.click();
    await passInBackground(500);
    expect(state(m).playing).toBe(true);
    const slider = m.find<HTMLInputElement>('input[type="range"][aria-label="Angle θ about u"]');
    slider.value = String(Number(slider.value) + 1);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    await frames();
    expect(state(m).playing).toBe(false);

    // 720° at 100°/s: 7.2 s.
    twice.click();
    await passInBackground(7000);
    expect(state(m).playing).toBe(true);
    // The count sees the animation's frames, so that its 0 below means none.
    expect(await countAnimationFrames(50)).toBeGreaterThan(0);
    await passInBackground(500);
    expect(state(m)).toMatchObject({ angle: 720, playing: false });
    expect(readout(m, 'q')).toBe('q = (0.0000, 0.0000, 0.0000, 1.0000)');
    expect(readout(m, 'turn')).toBe(m.text('rotation.cover.double'));
    expect(await countAnimationFrames(1000)).toBe(0);
  });

  it('play=1 turns p from 0° to θ on load, then stops; then no frames', async () => {
    fakePlayClock();
    const m = await mount('axis=0,0,1&angle=300', { play: true });
    await frames();
    expect(state(m).playing).toBe(true);
    // The count sees the animation's frames, so that its 0 below means none.
    expect(await countAnimationFrames(50)).toBeGreaterThan(0);
    // 300° at 100°/s: 3 s.
    await passInBackground(3500);
    expect(state(m)).toMatchObject({ angle: 300, playing: false });
    expect(await countAnimationFrames(1000)).toBe(0);
  });
});

describe('rotation in a DOM: embedded', () => {
  it('the views switch between the rotation and the figures, and the composition’s label follows the order', async () => {
    const m = await mount('rangle=90&order=qr&view=compose', { embed: true });
    expect([...m.root.querySelectorAll('.view-switch label')].map((l) => l.textContent)).toEqual([
      'Rotation',
      'q p q*',
      'rq and qr',
      'Double cover',
    ]);
    const region = (id: string) => m.find(`[data-region="${id}"]`);
    expect(region('compose').hidden).toBe(false);
    expect(region('scene').hidden).toBe(true);
    expect(region('dial').hidden).toBe(true);
    expect(m.find('[data-table="compare"]').closest('[hidden]')).toBe(null);
    labelled(m, '.view-switch', 'Rotation').click();
    await m.frame();
    expect(region('scene').hidden).toBe(false);
    expect(region('dial').hidden).toBe(false);
    expect(region('compose').hidden).toBe(true);
    expect((await hash(m)).has('view')).toBe(false);

    // The same switch as one select, for a tiny frame: it follows the choices, and choosing in it switches too.
    const compact = m.find<HTMLSelectElement>('select.view-switch-compact');
    expect(compact.getAttribute('aria-label')).toBe(m.text('embed.view'));
    expect([...compact.options].map((o) => o.text)).toEqual(['Rotation', 'q p q*', 'rq and qr', 'Double cover']);
    expect(compact.value).toBe('rotation');
    compact.value = 'cover';
    compact.dispatchEvent(new Event('change'));
    await m.frame();
    expect((await hash(m)).get('view')).toBe('cover');
    expect(region('scene').hidden).toBe(true);
    expect(m.find<HTMLInputElement>('.view-switch input:checked').value).toBe('cover');
  });
});
