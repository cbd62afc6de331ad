// @vitest-environment happy-dom
/**
 * The slerp chapter mounted in a DOM, without a browser: the issue's s with l1 = l2 in the readout, the proof, the
 * circle and the teapot; t moved, typed and refused; p·q < 0 and the long way; the three views agreeing on s (the
 * sphere's unprojected from its pole); the pole, the p ≈ q fallback, the comparisons (reopened from the URL) and
 * nlerp's bend; typed components while Play runs; Play, Pause, play=1 and reduced motion on a faked clock; Korean;
 * the legends. What needs a browser (dragging on the circle, the S³ framing on screen, the embed's layout, frames
 * drawn) is e2e/slerp.spec.ts.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { stereographicUnproject } from '../../src/math/sphere';
import { mountForTest, type TestMount } from './mount';
import { f4 } from '../helpers/lecture';
import { urlParams } from '../helpers/chapter-url';
import { hiddenByAttribute, labelled, moveRange, setChecked } from '../helpers/dom-controls';
import { countAnimationFrames, fakePlayClock, frames, passInBackground, whileDrawing } from '../helpers/play-clock';

interface SlerpState {
  t: number;
  s: number[];
  l1: number;
  l2: number;
  flipped: boolean;
  linearFallback: boolean;
  poleUsed: number[];
  teapotQuat: number[];
  playing: boolean;
}

const ISSUE = 'p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5';
/** p = 1, q = 240° about z: p·q = −½. */
const FAR = 'q=0,0,0.866025,-0.5&t=0.5';

const sText = (s: readonly number[]) => `(${s.map(f4).join(', ')})`;

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});

const m = () => mounted!;
const readout = (name: string) => m().find(`[data-readout="${name}"]`).textContent ?? '';
const texts = (selector: string) => [...m().root.querySelectorAll(selector)].map((e) => e.textContent);
const teapotQuat = () => m().find('.viewport-view[data-view="teapot"]').dataset.teapotQuat;
/** The URL's parameters after the last change, as the shell writes them. */
const url = async () => urlParams('slerp', m().changes.at(-1)!);
const tRange = () => m().find<HTMLInputElement>('input[type="range"][data-key="t"]');
/** Moves the t slider as a drag does, and waits for the frame that draws it. */
async function setT(value: number) {
  moveRange(tRange(), value);
  await m().frame();
}
/** The state as published in the last frame drawn (with the clock faked, frames are drawn by `frames`). */
const published = () => JSON.parse(m().root.dataset.state!) as SlerpState;
const playButton = () => m().find('button[data-action="play"]');

/** slerp's turn from p minus nlerp's at t (degrees), for the angle φ on S³: nlerp's point in the plane is at atan2(t sin φ, 1 − t + t cos φ). */
const lead = (phiDeg: number, t: number) => {
  const phi = (phiDeg * Math.PI) / 180;
  return (2 * (phi * t - Math.atan2(t * Math.sin(phi), 1 - t + t * Math.cos(phi))) * 180) / Math.PI;
};
/** The largest lead at the speed plot's samples on the first half (t = 0, 0.01, …, 0.5), and where. */
const largestLead = (phiDeg: number) =>
  Array.from({ length: 51 }, (_, k) => k / 100).reduce(
    (best, t) => (lead(phiDeg, t) > best.gap ? { gap: lead(phiDeg, t), t } : best),
    { gap: 0, t: 0 },
  );

describe('slerp in a DOM', () => {
  it('the issue’s URL shows s = (0, 0.3827, 0, 0.9239) with l1 = l2 in every view', async () => {
    mounted = await mountForTest('slerp', ISSUE);
    const now = await m().state<SlerpState>();
    expect(readout('s')).toBe('(0.0000, 0.3827, 0.0000, 0.9239)');
    expect(now.s).toEqual([0, 0.3827, 0, 0.9239]);
    expect(now.l1).toBe(now.l2);
    expect(now.l1).toBe(0.5412);
    // The proof typesets the same numbers: l1 and l2 and the column of s.
    expect(texts('[data-formula="proof"] .katex-html .l-entry')).toEqual(['0.5412', '0.5412']);
    expect(texts('[data-formula="sum"] .katex-html .s-entry')).toEqual(['0.0000', '0.3827', '0.0000', '0.9239']);
    expect(readout('coefficients')).toBe('φ = 45.00° · l₁ = 0.5412 · l₂ = 0.5412');
    // The great circle puts s at angle φt = 22.5°, the teapot uses s itself.
    const sDot = m().find('.slerp-circle [data-role="s"]');
    expect(sDot.getAttribute('data-x')).toBe(f4(Math.cos(Math.PI / 8)));
    expect(sDot.getAttribute('data-y')).toBe(f4(Math.sin(Math.PI / 8)));
    expect(teapotQuat()).toBe('0.0000,0.3827,0.0000,0.9239');
    expect(m().root.querySelectorAll('.katex-error')).toHaveLength(0);
  });

  it('moving t moves s in the readout, the state, the teapot and the URL; a bad typed t keeps the last good one', async () => {
    mounted = await mountForTest('slerp', ISSUE);
    await setT(0.25);
    // 90° about y at t = ¼ is 22.5° about y: (0, sin 11.25°, 0, cos 11.25°).
    const expected = [0, Math.sin(Math.PI / 16), 0, Math.cos(Math.PI / 16)];
    expect(readout('s')).toBe(sText(expected));
    expect((await url()).get('t')).toBe('0.25');
    expect((await m().state<SlerpState>()).s).toEqual(expected.map((v) => Number(f4(v))));
    expect(teapotQuat()).toBe(expected.map(f4).join(','));
    // l1 ≠ l2 now: sin(33.75°)/sin 45° and sin(11.25°)/sin 45°.
    expect(texts('[data-formula="proof"] .katex-html .l-entry')).toEqual([
      f4(Math.sin((33.75 * Math.PI) / 180) / Math.SQRT1_2),
      f4(Math.sin((11.25 * Math.PI) / 180) / Math.SQRT1_2),
    ]);
    // Typed key by key: a good value is taken as it is typed (before Enter), one out of range gets a message on
    // Enter and t stays.
    const field = 'input.number-field[data-key="t"]';
    let beforeEnter: number | null = null;
    await m().type(field, '0.75', async (typed) => {
      if (typed === '0.75') beforeEnter = (await m().state<SlerpState>()).t;
    });
    expect(beforeEnter).toBe(0.75);
    expect(readout('coefficients')).toContain(`l₂ = ${f4(Math.sin((33.75 * Math.PI) / 180) / Math.SQRT1_2)}`);
    await m().type(field, '2');
    expect(m().find('.slider-field[data-field="t"] .field-error').textContent).toBe(
      'Use a value from 0 to 1. Kept 0.7500.',
    );
    expect((await m().state<SlerpState>()).t).toBe(0.75);
    expect((await url()).get('t')).toBe('0.75');
  });

  it('p·q < 0: the flip notice, both arcs, and the long way turning 360° − θ', async () => {
    mounted = await mountForTest('slerp', FAR);
    const notice = m().find('[data-notice="flip"]');
    expect(hiddenByAttribute(notice)).toBe(false);
    expect(notice.getAttribute('role')).toBe('status');
    expect(notice.textContent).toBe(m().text('slerp.short.flip', { dot: '-0.5000', phi: '60.00°' }));
    expect(notice.textContent).toContain('p·q = -0.5000 < 0');
    expect(m().root.querySelectorAll('.slerp-circle .other-arc')).toHaveLength(1);
    expect(readout('turns')).toBe(m().text('slerp.short.turnsShort', { theta: '120.00°', other: '240.00°' }));
    const short = await m().state<SlerpState>();
    expect(short.flipped).toBe(true);
    // Halfway the short way: 60° about z the other way round, i.e. s = −(0, 0, sin 60°·…) on −q's side.
    expect(short.s).toEqual([0, 0, -0.5, 0.866]);

    setChecked(labelled(m().root, m().text('slerp.short.toggle')), true);
    expect((await url()).get('long')).toBe('1');
    const long = await m().state<SlerpState>();
    expect(notice.textContent).toBe(m().text('slerp.short.longOn', { dot: '-0.5000', phi: '120.00°' }));
    expect(readout('turns')).toBe(m().text('slerp.short.turnsLong', { theta: '120.00°', other: '240.00°' }));
    expect(long.flipped).toBe(false);
    // Halfway the long way: 120° about z, the way q points.
    expect(long.s).toEqual([0, 0, 0.866, 0.5]);
    // The speed plot counts the turn along the path: 240° at the end.
    await setT(1);
    expect(readout('speed')).toContain('turned 240.00° by slerp');
    // Same orientation at the end either way: the teapot shows q (or −q).
    expect(teapotQuat()).toBe('0.0000,0.0000,0.8660,-0.5000');
  });

  it('the three views agree on s at any t, the sphere included (unprojected from its pole)', async () => {
    mounted = await mountForTest('slerp', 't=0.7');
    for (const t of [0.7, 0.15]) {
      if (t !== 0.7) await setT(t);
      const now = await m().state<SlerpState>();
      expect(now.t).toBe(t);
      expect(readout('s')).toBe(sText(now.s));
      expect(teapotQuat()).toBe(now.s.map(f4).join(','));
      expect(now.teapotQuat).toEqual(now.s);
      const position = JSON.parse(m().find('.viewport-view[data-view="sphere"]').dataset.sPosition!) as number[];
      const [px, py, pz, pw] = now.poleUsed as [number, number, number, number];
      const u = stereographicUnproject(
        { x: position[0]!, y: position[1]!, z: position[2]! },
        { x: px, y: py, z: pz, w: pw },
      );
      expect([u.x, u.y, u.z, u.w].map(f4).join(',')).toBe(now.s.map(f4).join(','));
    }
  });

  it('the pole is selectable; the classic −1 sends −p to infinity, and the URL keeps it', async () => {
    mounted = await mountForTest('slerp');
    expect(readout('pole')).toBe(m().text('slerp.proj.usedAuto', { pole: 'i' }));
    expect(readout('far')).toBe(m().text('slerp.proj.allNear'));
    setChecked(labelled(m().find('[data-control="slerp-pole"]'), '−1'), true);
    expect((await url()).get('pole')).toBe('-1');
    const now = await m().state<SlerpState>();
    expect(m().find('.viewport-view[data-view="sphere"] .view-caption').textContent).toBe(
      m().text('slerp.sphere.caption', { pole: '−1' }),
    );
    // p = 1 is at the centre; −p = −1 is the pole itself.
    expect(readout('far')).toBe(m().text('slerp.proj.atPole', { names: '−p' }));
    expect(now.poleUsed).toEqual([0, 0, 0, -1]);
    // A point near the pole is an arrow off to infinity (in the whole picture: the arc framed alone is far from it).
    m().dispose();
    mounted = await mountForTest('slerp', 'q=0,0,0.087156,-0.996195&pole=-1&frame=all');
    await m().frame();
    expect(readout('far')).toContain(m().text('slerp.proj.far', { names: 'q' }));
    expect(m().find('.viewport-view[data-view="sphere"]').dataset.sPosition).toBeDefined();
  });

  it('p ≈ q: slerp says it uses its fallback instead of dividing by sin φ', async () => {
    mounted = await mountForTest('slerp');
    // The default q is 120° about (1, 1, 1): φ = 60°.
    expect(readout('fallback')).toBe(m().text('slerp.near.normal', { sin: '0.8660' }));
    await m().click('[data-preset="near"]');
    expect(readout('fallback')).toBe(
      m().text('slerp.near.fallback', { threshold: '1 − 1e-12', l1: '0.5000', l2: '0.5000' }),
    );
    expect(readout('fallback')).toContain('l₁ = 1 − t = 0.5000');
    expect((await url()).get('q')).toBe('0,0,0.000001,1');
    const now = await m().state<SlerpState>();
    expect(now.linearFallback).toBe(true);
    expect(now.s).toEqual([0, 0, 0, 1]);
    expect(readout('proof-note')).toBe(m().text('slerp.proof.fallback'));
    expect(readout('near')).toBe('p·q = 0.999999999999 · φ = 1.000e-6 rad · sin φ = 1.000e-6');
    // The fallback divides by the length of the very sum above the bar, written out.
    const sum = m().find('[data-formula="sum"] .katex-html').textContent;
    expect(sum).toContain('∥(1−t)p+tq∥');
    expect(sum).not.toContain('∥⋅∥');
    // q = p exactly: the naive acos version divides 0 by 0.
    m().dispose();
    mounted = await mountForTest('slerp', 'q=0,0,0,1');
    await m().frame();
    expect(readout('naive')).toContain('NaN');
    expect(readout('s')).toBe('(0.0000, 0.0000, 0.0000, 1.0000)');
  });

  it('comparisons: nlerp and lerp are shown on request, the URL says which, and reopening it shows the same', async () => {
    mounted = await mountForTest('slerp');
    await m().frame();
    const lerp = m().text('slerp.compare.lerp');
    const nlerp = m().text('slerp.compare.nlerp');
    expect(hiddenByAttribute(m().find('svg[data-plot="norm"]'))).toBe(true);
    setChecked(labelled(m().root, lerp), true);
    expect((await url()).get('show')).toBe('nlerp,lerp');
    await m().frame();
    expect(hiddenByAttribute(m().find('svg[data-plot="norm"]'))).toBe(false);
    expect(readout('norm')).toContain('cos(φ/2) = 0.8660');
    expect(m().root.querySelectorAll('.slerp-circle .chord')).toHaveLength(1);
    setChecked(labelled(m().root, nlerp), false);
    expect((await url()).get('show')).toBe('lerp');
    await m().frame();
    expect(m().root.querySelectorAll('svg[data-plot="turn"] .plot-nlerp')).toHaveLength(0);
    // 120° in all, 36° of it at t = 0.3.
    expect(readout('speed')).toBe(m().text('slerp.speed.now', { t: '0.3000', slerp: '36.00°', rate: '120.00°' }));
    expect(readout('speed')).toContain('the same at every t');
    // A reload reopens the chapter from the URL: the same comparison.
    const query = (await url()).toString();
    m().dispose();
    mounted = await mountForTest('slerp', query);
    await m().frame();
    expect(labelled<HTMLInputElement>(m().root, lerp).checked).toBe(true);
    expect(labelled<HTMLInputElement>(m().root, nlerp).checked).toBe(false);
  });

  it('the speed plot says when nlerp’s bend is too small to see, and its preset makes it plain', async () => {
    mounted = await mountForTest('slerp');
    await m().frame();
    const gap = m().find('[data-readout="gap"]');
    const wide = m().find('.slerp-gap [data-preset="wide"]');
    // The default φ = 60°: nlerp lags by about 2°, under 2% of the 120° turn.
    const small = largestLead(60);
    expect(gap.textContent).toBe(
      m().text('slerp.speed.gapSmall', {
        gap: `${small.gap.toFixed(2)}°`,
        t: small.t.toFixed(4),
        share: `${((100 * small.gap) / 120).toFixed(1)}%`,
      }),
    );
    expect(gap.textContent).toContain(
      `at most ${small.gap.toFixed(2)}° (at t = ${small.t.toFixed(4)}), ${((100 * small.gap) / 120).toFixed(1)}% of the whole turn: too little to see`,
    );
    expect(hiddenByAttribute(wide)).toBe(false);
    await m().click('.slerp-gap [data-preset="wide"]');
    const params = await url();
    expect([params.get('q'), params.get('long'), params.get('t')]).toEqual(['0,0,0.5,-0.866025', '1', '0.25']);
    const plain = largestLead(150);
    expect(gap.textContent).toContain(
      `up to ${plain.gap.toFixed(2)}° (at t = ${plain.t.toFixed(4)}), ${((100 * plain.gap) / 300).toFixed(1)}% of the whole turn: the bend is plain`,
    );
    expect(hiddenByAttribute(wide)).toBe(true);
    // At t = ¼ slerp has turned a quarter of 300°; nlerp lags well behind.
    expect(readout('speed')).toContain(`turned 75.00° by slerp and ${(75 - lead(150, 0.25)).toFixed(2)}° by nlerp`);
    // Without nlerp drawn there is no bend to speak of.
    setChecked(labelled(m().root, m().text('slerp.compare.nlerp')), false);
    await m().frame();
    expect(hiddenByAttribute(gap)).toBe(true);
  });

  it('typed components are normalized with a note, kept while Play runs, and a preset shows in the editor', async () => {
    fakePlayClock();
    mounted = await mountForTest('slerp', 't=0');
    await frames();
    const editor = m().find('[data-quat="q"]');
    setChecked(labelled(editor, m().text('quat.mode.components')), true);
    await frames();
    expect((await url()).get('qmode')).toBe('components');
    // Play redraws every frame; the component being typed keeps what the student typed.
    playButton().click();
    await frames();
    const w = editor.querySelector<HTMLInputElement>('input[data-component="w"]')!;
    let whileTyping: { t: number; value: string; playing: boolean }[] = [];
    await whileDrawing(
      m().type(w, '2.5', async (typed) => {
        if (typed !== '2.5') return;
        // Two frames drawn while Play runs, before Enter.
        await passInBackground(300);
        const first = published().t;
        await passInBackground(100);
        whileTyping = [{ t: first, value: w.value, playing: published().playing }];
      }),
    );
    expect(whileTyping[0]!.t).toBeGreaterThan(0.05);
    expect(whileTyping[0]!.value).toBe('2.5');
    expect(whileTyping[0]!.playing).toBe(true);
    // Applied: (½, ½, ½, 2.5) has length √7; it is normalized and says so, and the student's input stops Play.
    editor.querySelector<HTMLElement>('[data-action="apply-components"]')!.click();
    await frames();
    const message = editor.querySelector('.quat-message')!;
    expect(message.textContent).toContain('length 2.6458');
    const c = (v: number) => String(Number((v / Math.sqrt(7)).toFixed(6)));
    expect((await url()).get('q')).toBe([c(0.5), c(0.5), c(0.5), c(2.5)].join(','));
    expect(published().playing).toBe(false);
    expect(message.textContent).toContain('length 2.6458');
    // A preset sets q: the editor shows it, and the note about the typed value goes.
    m().find('[data-preset="half"]').click();
    await frames();
    expect(editor.querySelector<HTMLInputElement>('input[data-component="y"]')!.value).toBe('0.7071');
    expect(w.value).toBe('0.7071');
    expect(message.textContent).toBe('');
  });

  it('Play runs t to 1 and stops; Pause stops it where it is; play=1 starts it', async () => {
    fakePlayClock();
    mounted = await mountForTest('slerp');
    await frames();
    playButton().click();
    await frames();
    expect(playButton().textContent).toBe(m().text('slerp.pause'));
    expect(published().playing).toBe(true);
    // From the default t = 0.3, 4 s for the whole range: 2.8 s to the end.
    await passInBackground(3000);
    expect(published().t).toBe(1);
    expect(playButton().textContent).toBe(m().text('slerp.play'));
    expect(published().playing).toBe(false);
    expect(await countAnimationFrames(600)).toBe(0);
    expect((await url()).get('t')).toBe('1');
    // From t = 1 it starts again at 0; Pause holds t and asks for no more frames.
    playButton().click();
    await passInBackground(1000);
    expect(published().t).toBeGreaterThan(0.1);
    playButton().click();
    await frames();
    expect(playButton().textContent).toBe(m().text('slerp.play'));
    expect(published().playing).toBe(false);
    const paused = published().t;
    expect(paused).toBeLessThan(1);
    expect(await countAnimationFrames(600)).toBe(0);
    expect(published().t).toBe(paused);
    // play=1 starts it on load.
    m().dispose();
    mounted = await mountForTest('slerp', 't=0.8', { play: true });
    await frames();
    expect(published().playing).toBe(true);
    await passInBackground(1000);
    expect(published().t).toBe(1);
  });

  it('with reduced motion nothing plays by itself, and Play steps t by 0.1', async () => {
    mounted = await mountForTest('slerp', 't=0.3', { reducedMotion: true, play: true });
    expect((await m().state<SlerpState>()).t).toBe(0.3);
    expect(m().find('.chapter-primary .hint').textContent).toBe(m().text('slerp.play.reducedHint'));
    expect(m().find('.chapter-primary .hint').textContent).toContain('reduced motion');
    expect(playButton().textContent).toBe(m().text('slerp.step'));
    await m().click('button[data-action="play"]');
    expect((await m().state<SlerpState>()).t).toBe(0.4);
    expect(readout('coefficients')).toContain(`l₂ = ${f4(Math.sin((24 * Math.PI) / 180) / Math.sin(Math.PI / 3))}`);
    expect((await m().state<SlerpState>()).playing).toBe(false);
    // Space is the same Play (the shell's Space calls playPause): it steps too, where it used to jump to t = 1.
    m().chapter.playPause();
    expect((await m().state<SlerpState>()).t).toBe(0.5);
    expect((await m().state<SlerpState>()).playing).toBe(false);
    // Past 1 it starts over at 0.
    m().dispose();
    mounted = await mountForTest('slerp', 't=1', { reducedMotion: true });
    await m().click('button[data-action="play"]');
    expect((await m().state<SlerpState>()).t).toBe(0);
  });

  it('in Korean: the flip notice, the readouts, Play and the teapot’s caption', async () => {
    mounted = await mountForTest('slerp', FAR, { lang: 'ko' });
    await m().frame();
    expect(m().find('[data-notice="flip"]').textContent).toBe(
      m().text('slerp.short.flip', { dot: '-0.5000', phi: '60.00°' }),
    );
    expect(m().find('[data-notice="flip"]').textContent).toContain('같은 자세를 나타내는 −q로 가고');
    expect(readout('turns')).toBe(m().text('slerp.short.turnsShort', { theta: '120.00°', other: '240.00°' }));
    expect(readout('turns')).toContain('360° − θ = 240.00°');
    expect(playButton().textContent).toBe('재생');
    expect(m().find('.viewport-view[data-view="teapot"] .view-caption').textContent).toBe(
      m().text('slerp.teapot.caption'),
    );
    expect(m().find('.viewport-view[data-view="teapot"] .view-caption').textContent).toBe(
      's 자세의 주전자 (왼쪽 p, 오른쪽 q)',
    );
    expect(readout('s')).toBe('(0.0000, 0.0000, -0.5000, 0.8660)');
  });

  it('the legends say what is drawn: the S³ view’s follows the comparisons and the way not taken, the circle’s names its tick marks', async () => {
    mounted = await mountForTest('slerp', FAR);
    await m().frame();
    const legend = () => texts('[data-legend="sphere"] li');
    const key = () => texts('.slerp-circle text.key');
    expect(legend()).toEqual([
      'slerp, a dot per 0.1 of t',
      'nlerp, same t',
      'other way, to q',
      'turns about x, y, z',
      'w = 0: half turns',
      'i → ∞, −i at the centre',
    ]);
    expect(key()).toEqual(['slerp at t = 0, 0.1, …, 1 (inside)', 'nlerp at the same t (outside)']);
    // The long way ends at q: the way not taken is the short one, to −q.
    setChecked(labelled(m().root, m().text('slerp.short.toggle')), true);
    await m().frame();
    expect(m().find('[data-legend="sphere"] li[data-key="other"]').textContent).toBe('other way, to −q');
    setChecked(labelled(m().root, m().text('slerp.compare.nlerp')), false);
    await m().frame();
    expect(m().root.querySelectorAll('[data-legend="sphere"] li[data-key="rings"]')).toHaveLength(0);
    expect(key()).toEqual(['slerp at t = 0, 0.1, …, 1 (inside)']);
    setChecked(labelled(m().root, m().text('slerp.compare.lerp')), true);
    await m().frame();
    expect(key()).toEqual(['slerp at t = 0, 0.1, …, 1 (inside)', 'lerp at the same t, on the chord']);
    expect((await url()).get('show')).toBe('lerp');
  });
  it('the warm-up steps from a circle to S³ with the same rule and live numbers; typed, and tied to the S³ view’s pole', async () => {
    mounted = await mountForTest('slerp', 'view=warmup');
    await m().frame();
    const warm = m().find('.slerp-warm');
    const where = () => warm.querySelector('[data-readout="warm"]')!.textContent;
    const formula = () => warm.querySelector('[data-formula="warmup"] .katex-html')!.textContent;
    const field = warm.querySelector<HTMLInputElement>('input.number-field[data-key="warmangle"]')!;
    const button = (text: string) =>
      [...warm.querySelectorAll<HTMLButtonElement>('button')].find((b) => b.textContent === text)!;
    // Step 1, u 60° from the top: x′ = x / (1 + y) = 0.8660 / 1.5000 = tan 30°.
    expect(where()).toBe('u′ lies 0.5774 from the centre: tan(α/2) = 0.5774.');
    // (KaTeX writes an aligned formula column by column, and a fraction's denominator first.)
    expect(formula()).toContain('=(x,y)=(0.8660,0.5000)');
    expect(formula()).toContain('=1+yx');
    expect(formula()).toContain('=1.50000.8660');
    expect(formula()).toContain('=0.5774');
    await m().type(field, '90');
    expect(where()).toBe('u′ lies 1.0000 from the centre: tan(α/2) = 1.0000.');
    expect((await url()).get('warmangle')).toBe('90');
    // Step 2: the same line from N, onto the plane; at 180° u is N itself.
    button(m().text('slerp.warm.next')).click();
    await m().frame();
    expect((await url()).get('warm')).toBe('2');
    expect(warm.querySelector('svg.slerp-warm-figure')!.getAttribute('data-step')).toBe('2');
    expect(formula()).toContain('=1+z(x,y)');
    await m().type(field, '180');
    expect(where()).toBe(m().text('slerp.warm.atPole'));
    expect(formula()).toContain('∞');
    expect(warm.querySelectorAll('[data-role="image"]')).toHaveLength(0);
    // Step 3: a turn by θ = 2α about x lands tan(θ/4) out; the S³ view's pole is named, and one press makes it −1.
    setChecked(labelled(warm.querySelector('[data-control="slerp-warm"]')!, '3 · S³ → space'), true);
    await m().frame();
    await m().type(field, '120');
    expect(where()).toBe('u turns by θ = 2α = 240.00° about x, and lands tan(θ/4) = 1.7321 out along x.');
    expect(formula()).toContain('(1.7321,0.0000,0.0000)');
    expect(warm.querySelector('[data-readout="warm-pole"]')!.textContent).toBe(
      m().text('slerp.warm.viewPole', { pole: 'i', centre: '−i' }),
    );
    const usePole = button(m().text('slerp.warm.usePole'));
    usePole.click();
    await m().frame();
    expect((await url()).get('pole')).toBe('-1');
    expect(warm.querySelector('[data-readout="warm-pole"]')!.textContent).toBe(
      m().text('slerp.warm.viewPole', { pole: '−1', centre: '1' }),
    );
    expect(warm.querySelector('[data-readout="warm-pole"]')!.textContent).toContain(
      'uses the pole −1, so 1 sits at its centre',
    );
    expect(usePole.disabled).toBe(true);
    expect(m().find('[data-legend="sphere"] li[data-key="pole"]').textContent).toBe('−1 → ∞, 1 at the centre');
    // Back to the start (dragging u on the circle is e2e's).
    button(m().text('slerp.warm.again')).click();
    await m().frame();
    expect((await url()).has('warm')).toBe(false);
  });
});
