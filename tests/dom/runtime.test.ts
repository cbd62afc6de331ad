// @vitest-environment happy-dom
/**
 * The runtime's redraw rule, on a chapter made for the test: a draw that declares what it reads runs only in a
 * frame where one of those keys was set; `playing` is part of the state, so the Play button follows it; data-state
 * is rewritten only when what it says changed.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { defineChapter, type Chapter } from '../../src/app/chapter';
import { numberParam } from '../../src/app/params';
import { playParam } from '../../src/app/play';
import { mountChapter, type MountedChapter } from '../../src/app/runtime';
import { OnScreen } from './mount';

const params = [
  numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 }),
  numberParam('n', { default: 3, min: 1, max: 9, decimals: 0 }),
] as const;

interface Counts {
  t: number;
  n: number;
  any: number;
}

const EN = { 'test.play': 'Play', 'test.pause': 'Pause' };

function testChapter(counts: Counts) {
  return defineChapter({
    params,
    texts: {
      en: () => Promise.resolve({ default: EN }),
      ko: () => Promise.resolve({ default: { 'test.play': '재생', 'test.pause': '일시 정지' } }),
    },
    intro: [],
    prose: [],
    views: [{ id: 'main', label: () => 'main' }],
    model: (state) => ({ twice: state.t * 2, square: state.n * state.n }),
    publish: (model) => ({ twice: model.twice, square: model.square }),
    play: playParam('t', { seconds: 1, reducedStep: 0.1 }),
    mount(kit) {
      kit.section('primary', null, (root) => {
        root.append(kit.playButton({ play: kit.t('test.play'), pause: kit.t('test.pause') }));
      });
      kit.draw(() => (counts.t += 1), ['t']);
      kit.draw(() => (counts.n += 1), ['n']);
      kit.draw(() => (counts.any += 1));
    },
  });
}

let mounted: MountedChapter | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
  vi.useRealTimers();
});

function mount(counts: Counts) {
  window.IntersectionObserver = OnScreen as unknown as typeof IntersectionObserver;
  const host = document.createElement('main');
  document.body.append(host);
  mounted = mountChapter(testChapter(counts) as unknown as Chapter, host, {
    id: 'test',
    title: 'test',
    state: { t: 0, n: 3 },
    lang: 'en',
    texts: EN,
    embed: false,
    present: false,
    play: false,
    reducedMotion: false,
    camera: null,
    onChange: () => undefined,
    onCamera: () => undefined,
    onNotices: () => undefined,
  });
  return mounted;
}

describe('the runtime redraws what changed', () => {
  it('runs a draw only when a key it reads was set; one that declares none, when anything was', () => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance'] });
    const counts: Counts = { t: 0, n: 0, any: 0 };
    const chapter = mount(counts);
    // At mount every draw runs once.
    expect(counts).toMatchObject({ t: 1, n: 1, any: 1 });
    chapter.step(1);
    vi.advanceTimersByTime(20);
    expect(counts).toMatchObject({ t: 2, n: 1, any: 2 });
    const stateBefore = chapter.root.dataset.state;
    expect(JSON.parse(stateBefore!)).toMatchObject({ t: 0.05, twice: 0.1, square: 9, playing: false });
  });

  it('keeps `playing` in the state: Play sets it, the button follows it, a second press clears it', async () => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance'] });
    const counts: Counts = { t: 0, n: 0, any: 0 };
    const chapter = mount(counts);
    const button = chapter.root.querySelector<HTMLButtonElement>('[data-action="play"]')!;
    expect(button.getAttribute('aria-pressed')).toBe('false');
    await Promise.resolve(); // the view is reported on screen
    chapter.playPause();
    vi.advanceTimersByTime(20);
    expect(button.getAttribute('aria-pressed')).toBe('true');
    expect(button.textContent).toBe('Pause');
    expect(JSON.parse(chapter.root.dataset.state!)).toMatchObject({ playing: true });
    // While t plays, the draw that reads only n never runs.
    const nBefore = counts.n;
    vi.advanceTimersByTime(300);
    expect(counts.n).toBe(nBefore);
    chapter.playPause();
    vi.advanceTimersByTime(20);
    expect(button.getAttribute('aria-pressed')).toBe('false');
    expect(JSON.parse(chapter.root.dataset.state!)).toMatchObject({ playing: false });
  });

  it('does not rewrite data-state when a frame changed nothing it says', async () => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance'] });
    const counts: Counts = { t: 0, n: 0, any: 0 };
    const chapter = mount(counts);
    let writes = 0;
    new MutationObserver((records) => (writes += records.length)).observe(chapter.root, {
      attributes: true,
      attributeFilter: ['data-state'],
    });
    // Undo with nothing to undo sets nothing: nothing redraws.
    chapter.undo();
    vi.advanceTimersByTime(20);
    expect(counts.any).toBe(1);
    // ← at t = 0 sets t to 0 again: what reads t redraws, but data-state says nothing new.
    chapter.step(-1);
    vi.advanceTimersByTime(20);
    expect(counts.t).toBe(2);
    await Promise.resolve();
    expect(writes).toBe(0);
    chapter.step(1);
    vi.advanceTimersByTime(20);
    await Promise.resolve();
    expect(writes).toBe(1);
  });

  it('gives Play a speed and a step of one frame: 2× runs t twice as fast, a frame step holds, Play goes on', async () => {
    vi.useFakeTimers({ toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance'] });
    const counts: Counts = { t: 0, n: 0, any: 0 };
    const chapter = mount(counts);
    await Promise.resolve(); // the view is reported on screen
    const tools = chapter.root.querySelector('[data-action="play"] + .play-tools')!;
    const state = () => JSON.parse(chapter.root.dataset.state!) as { t: number; playing: boolean };
    tools.querySelector<HTMLButtonElement>('[data-action="frame"]')!.click();
    vi.advanceTimersByTime(20);
    // One frame of a 1 s run from 0: t = 1/30, held there.
    expect(state()).toMatchObject({ t: 0.0333, playing: false });
    vi.advanceTimersByTime(500);
    expect(state().t).toBe(0.0333);
    tools.querySelector<HTMLInputElement>('input[value="2"]')!.click();
    chapter.playPause();
    vi.advanceTimersByTime(200);
    expect(state().playing).toBe(true);
    // 2×: about 0.4 of the range in 0.2 s, on from 1/30 (a frame's time either way).
    expect(state().t).toBeGreaterThan(0.4);
    expect(state().t).toBeLessThan(0.5);
  });
});
