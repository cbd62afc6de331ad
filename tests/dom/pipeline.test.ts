// @vitest-environment happy-dom
/**
 * The pipeline chapter mounted in a DOM, without a browser: the three steps at a key (the key itself, its typeset
 * quaternion and the lecture's matrix of 90° about z, the current segment's keys); the key with the other sign,
 * negated with its note; slerp's constant angular speed against squad's; a key set by axis and angle, typed key by
 * key, and a zero axis refused; a key in at t and out again; the blend of the key matrices; a non-unit key in the
 * URL. What needs a browser (dragging the gizmo on the key's teapot) is e2e/pipeline.spec.ts.
 */
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';
import { urlParams } from '../helpers/chapter-url';
import { labelled, setChecked } from '../helpers/dom-controls';

interface Quat {
  x: number;
  y: number;
  z: number;
  w: number;
}
interface PipelineState {
  keys: number[][];
  times: number[] | null;
  interp: string;
  t: number;
  key: number;
  mode: string;
  mlerp: boolean;
  segment: number;
  u: number;
  q: Quat;
  used: Quat[];
  negated: boolean[];
  matrix: number[];
  determinant: number;
  lerpedDeterminant: number;
  speeds: number[];
}

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
});
// The chapter's modules (three.js, KaTeX) load once here.
beforeAll(async () => (await mountForTest('pipeline')).dispose(), 60_000);

const m = () => mounted!;
async function open(query = '') {
  mounted = await mountForTest('pipeline', query);
  await m().frame();
}
const state = () => m().state<PipelineState>();
const text = (selector: string) => m().find(selector).textContent ?? '';
const texts = (selector: string) => [...m().root.querySelectorAll(selector)].map((e) => e.textContent);
const readout = (name: string) => text(`[data-readout="${name}"]`);
const spread = (v: readonly number[]) => Math.max(...v) - Math.min(...v);
/** The URL's parameters after the last change, as the shell writes them (what e2e's hashParams read). */
const url = async () => urlParams('pipeline', m().changes.at(-1)!);
/** Presses the button that reads `label` (as getByRole('button', { name }) finds it). */
async function press(label: string) {
  const button = [...m().root.querySelectorAll('button')].find((b) => b.textContent === label);
  if (!button) throw new Error(`no button reads “${label}”`);
  button.click();
  await m().frame();
}
/** Checks the radio or checkbox that the label reading `label` names, within `root`, as a click does. */
async function check(label: string, root: ParentNode = m().root) {
  setChecked(labelled(root, label), true);
  await m().frame();
}
/** A text file's sentence with each {placeholder} as “anything”: the sentence shown, whatever its numbers. */
const pattern = (template: string) =>
  new RegExp(
    `^${template
      .split(/\{\w+\}/)
      .map((part) => part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'))
      .join('.+')}$`,
  );

describe('pipeline in a DOM', () => {
  it('at a key the quaternion is that key, step 2 and step 3 show it, and the segment that starts there is current', async () => {
    await open();
    await press(m().text('pipeline.nextKey'));
    expect(m().text('pipeline.nextKey')).toBe('Next key');
    const now = await state();
    expect(now.t).toBe(0.3333);
    expect(now.q).toEqual(now.used[1]);
    expect(now.segment).toBe(1);
    expect(readout('q')).toBe('(0.0000, 0.0000, 0.7071, 0.7071)');
    expect(texts('[data-formula="interpolated"] .katex-html .q-entry')).toEqual([
      '0.0000',
      '0.0000',
      '0.7071',
      '0.7071',
    ]);
    // The lecture's matrix of 90° about z.
    expect(texEntries(m().find('[data-formula="matrix"] .katex-html'), 'm-entry')).toEqual([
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
    expect(readout('determinant')).toBe(m().text('pipeline.determinant', { det: '1.0000' }));
    // k₁ and k₂ are the current segment's keys in step 1.
    expect(texts('table.pipe-keys tr.current th')).toEqual(['q₁', 'q₂']);
  });

  it('a key with a negative dot product is negated for the short way, with a note', async () => {
    await open();
    await press(m().text('pipeline.preset.flip'));
    expect(m().text('pipeline.preset.flip')).toBe('A key with the other sign');
    expect((await state()).negated).toEqual([false, false, true]);
    expect(text('[data-flip="2"]')).toBe(m().text('pipeline.flip', { before: 'q₁', key: 'q₂', dot: '-0.9239' }));
    expect(text('[data-flip="2"]')).toContain('q₁·q₂ = -0.9239 < 0');
    expect(text('table.pipe-keys tr[data-key="2"] .pipe-q')).toBe('−q₂ = (0.0000, 0.9239, 0.0000, 0.3827)');
    await press(m().text('pipeline.nextKey'));
    await press(m().text('pipeline.nextKey'));
    expect((await state()).t).toBe(1);
    expect(readout('q')).toBe('(0.0000, 0.9239, 0.0000, 0.3827)');
  });

  it('slerp turns at a constant angular speed to 1e-6 across the segment’s samples; squad does not, and still meets the keys', async () => {
    await open('t=0.5');
    const slerp = await state();
    expect(slerp.speeds.length).toBeGreaterThan(10);
    expect(spread(slerp.speeds)).toBeLessThan(1e-6);
    expect(readout('speed')).toMatch(pattern(m().text('pipeline.speed.constant')));
    expect(readout('speed')).toContain('at every sample, constant');
    // The second the speed is per: Play's whole length and its frame rate, written beside it.
    expect(readout('playback')).toBe(m().text('pipeline.playback', { seconds: 4, rate: 30 }));

    await check('squad');
    expect((await url()).get('interp')).toBe('squad');
    const squad = await state();
    expect(spread(squad.speeds)).toBeGreaterThan(1e-3);
    expect(squad.q).not.toEqual(slerp.q);
    expect(readout('speed')).toMatch(pattern(m().text('pipeline.speed.varies')));
    expect(readout('speed')).toContain('from');
    await press(m().text('pipeline.nextKey'));
    const atKey = await state();
    expect(atKey.t).toBe(0.6667);
    expect(atKey.q).toEqual(atKey.used[2]);
  });

  it('a key set by axis and angle, typed key by key; a zero axis is refused; a key in at t and out again', async () => {
    await open('t=0.5');
    await check('k₂');
    expect(text('.quat-editor > legend')).toBe(m().text('quat.legend', { name: 'q₂' }));
    expect(text('.quat-editor > legend')).toBe('Quaternion q₂');
    const editor = m().find('.quat-editor');
    await check(m().text('quat.mode.axis'), editor);
    expect(m().text('quat.mode.axis')).toBe('Axis and angle');
    expect((await url()).get('mode')).toBe('axis');
    const field = (label: string) => labelled(m().find('.quat-editor'), label);
    const before = (await state()).keys[2];
    // Moving on to the next field of the group applies nothing; Enter in the angle applies the four.
    await m().type(field('Axis x'), '0', undefined, { enter: false });
    await m().type(field('Axis y'), '1', undefined, { enter: false });
    await m().type(field('Axis z'), '0', undefined, { enter: false });
    expect((await state()).keys[2]).toEqual(before);
    await m().type(field('Angle (°)'), '90');
    expect((await state()).keys[2]).toEqual([0, 0.707107, 0, 0.707107]);
    // A zero axis is no direction: a message, and the key stays.
    await m().type(field('Axis y'), '0');
    expect(text('.quat-editor .quat-message')).toBe(m().text('quat.zeroAxis'));
    expect(text('.quat-editor .quat-message')).toContain('length zero');
    expect((await state()).keys[2]).toEqual([0, 0.707107, 0, 0.707107]);

    // A key in at t = 0.5, with the quaternion there: the motion stays.
    await check('k₀');
    const q = (await state()).q;
    await press(m().text('pipeline.addKey'));
    expect(m().text('pipeline.addKey')).toBe('Add a key at t');
    const added = await state();
    expect(added.keys).toHaveLength(5);
    expect(added.q).toEqual(q);
    expect((await url()).get('times')).toBe('0,0.3333,0.5,0.6667,1');
    await press(m().text('pipeline.removeKey', { key: 'k₂' }));
    expect((await state()).keys).toHaveLength(4);
  });

  it('blending the key matrices instead: its determinant falls below 1 in the middle of a segment, and the teapot’s stays 1', async () => {
    await open('t=0.1667');
    await check(m().text('pipeline.compare.toggle'));
    expect(m().text('pipeline.compare.toggle')).toMatch(/^Show the key matrices blended/);
    expect((await url()).get('mlerp')).toBe('1');
    const mid = await state();
    // Identity to 90° about z, halfway: the 2×2 block averages to ½(1 + R), det = cos²45° = ½.
    expect(mid.lerpedDeterminant).toBeCloseTo(0.5, 3);
    expect(mid.determinant).toBe(1);
    expect(text('[data-formula="lerped"] .det-entry')).toBe('0.5000');
    expect(readout('lerped')).toBe(m().text('pipeline.compare.shrinks', { det: '0.5000', right: '1.0000' }));
    expect(readout('lerped')).toContain('less than 1');
    await press(m().text('pipeline.prevKey'));
    expect(m().text('pipeline.prevKey')).toBe('Previous key');
    expect((await state()).lerpedDeterminant).toBe(1);
    expect(readout('lerped')).toBe(m().text('pipeline.compare.same', { det: '1.0000', right: '1.0000' }));
    expect(readout('lerped')).toContain('so nearly a rotation that four decimals cannot tell');
  });

  it('a non-unit key in the URL is normalized with a notice', async () => {
    await open('keys=0,0,0,2;0,0,1,1;1,0,0,0');
    const notice = m().notices.find((n) => n.name === 'keys')!;
    expect(notice.kind).toBe('normalized');
    // As the shell's notices say it.
    expect(m().text(`notice.${notice.kind}`, { name: notice.name, value: notice.value, used: notice.used })).toContain(
      '“keys” was not a unit quaternion; normalized',
    );
    expect((await state()).keys).toEqual([
      [0, 0, 0, 1],
      [0, 0, 0.707107, 0.707107],
      [1, 0, 0, 0],
    ]);
    expect(m().root.querySelectorAll('table.pipe-keys tbody tr')).toHaveLength(3);
  });
});
