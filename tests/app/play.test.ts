/**
 * The kit's Play of a parameter and its nudge (src/app/play.ts), with the real player on a clock the test moves:
 * the rules that the Play button and Space share in every chapter that plays t, reduced motion included.
 */
import { describe, expect, it } from 'vitest';
import { CHAPTERS } from '../../src/app/catalog';
import { parseParams } from '../../src/app/params';
import {
  nudged,
  playSeconds,
  playStart,
  playedValue,
  pressParamPlay,
  reducedPress,
  runParamPlay,
  type ParamPlay,
  type ParamRange,
} from '../../src/app/play';
import { ChapterPlayer } from '../../src/app/player';
import { chapterParams } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';

const T: ParamRange = { min: 0, max: 1, decimals: 4 };

describe('the rules', () => {
  it('a run starts where the value is, or at the minimum when the value rests at the maximum', () => {
    expect(playStart(0.3, T)).toBe(0.3);
    expect(playStart(1, T)).toBe(0);
    expect(playStart(0.99996, T)).toBe(0);
    expect(playStart(0.9999, T)).toBe(0.9999);
    expect(playSeconds(0.25, T, 4)).toBe(3);
    expect(playSeconds(0, { min: -1, max: 3, decimals: 2 }, 8)).toBe(6);
  });

  it('a played value is eased, shown, rounded as the URL writes it, and exactly the maximum at the end', () => {
    expect(playedValue(0.3, 0.35, T)).toBe(0.545);
    expect(playedValue(0, 1 / 3, T)).toBe(0.3333);
    expect(playedValue(0, 0.5, T, (p) => p * p)).toBe(0.25);
    expect(playedValue(0, 0.5, T, undefined, (v) => Math.floor(v * 10) / 10)).toBe(0.5);
    expect(playedValue(0.2, 0.999999, T)).toBe(1);
    expect(
      playedValue(
        0.2,
        1,
        T,
        () => 0.5,
        () => 0.1,
      ),
    ).toBe(1);
  });

  it('a reduced-motion press moves one step, stops at the maximum, and starts over from it', () => {
    expect(reducedPress(0.3, 0.1, T)).toBe(0.4);
    expect(reducedPress(0.95, 0.1, T)).toBe(1);
    expect(reducedPress(1, 0.1, T)).toBe(0);
    expect(reducedPress(0.7, 0.25, T)).toBe(0.95);
  });

  it('a nudge stays inside the range, in the URL’s decimals', () => {
    expect(nudged(0.5, 0.05, T)).toBe(0.55);
    expect(nudged(0.98, 0.05, T)).toBe(1);
    expect(nudged(0.02, -0.05, T)).toBe(0);
    expect(nudged(0.1 + 0.2, 0, T)).toBe(0.3);
    expect(nudged(170, 15, { min: -180, max: 180, decimals: 2 })).toBe(180);
    expect(nudged(-0.00001, 0, T)).toBe(0);
    expect(Object.is(nudged(-0.00001, 0, { min: -1, max: 1, decimals: 4 }), 0)).toBe(true);
  });
});

/** A kit as Play sees it: the state, a model, the real player on a test clock, update and input. */
function fakeHost(initial: Record<string, unknown>, reducedMotion = false, model: unknown = null) {
  let now = 0;
  let state = initial;
  let redraws = 0;
  const chapterPlayer = new ChapterPlayer({ now: () => now, wake: () => undefined, reducedMotion });
  const update = (patch: Readonly<Record<string, unknown>>) => {
    state = { ...state, ...patch };
    redraws += 1;
  };
  const host = {
    get state() {
      return state;
    },
    model,
    reducedMotion,
    // As the kit's: stopping redraws, so that the button says Play again.
    player: {
      play: chapterPlayer.play.bind(chapterPlayer),
      stop() {
        chapterPlayer.stop();
        update({});
      },
      get playing() {
        return chapterPlayer.playing;
      },
    },
    update,
    input(patch: Readonly<Record<string, unknown>>) {
      chapterPlayer.stop();
      update(patch);
    },
  };
  return {
    host,
    at(seconds: number) {
      now = seconds * 1000;
      return chapterPlayer.tick(now);
    },
    get redraws() {
      return redraws;
    },
  };
}

/** A chapter's declared Play, its parameter's range, and the state a URL query gives it. */
async function played(id: string, query: string) {
  const c = await loadChapter(id);
  const play = c.play as ParamPlay<never, never>;
  const spec = chapterParams(c).find((s) => s.key === play.key)!;
  if (spec.kind !== 'number') throw new Error(`${id}: ${play.key} is not a number`);
  const state = { ...parseParams(chapterParams(c), new URLSearchParams(query)).state, ...c.local?.({}) };
  return { c, play, range: spec as ParamRange, state };
}

describe('slerp’s Play (t in 4 seconds, 0.1 a press with reduced motion)', () => {
  it('runs t from where it is to 1 at the pace of 0 → 1 in 4 s, t in the URL’s 4 decimals', async () => {
    const { play, range, state } = await played('slerp', 't=0.3');
    const s = fakeHost(state);
    runParamPlay(s.host, play, range);
    expect(s.host.player.playing).toBe('t');
    expect(s.host.state.t).toBe(0.3);
    s.at(4 * 0.35);
    expect(s.host.state.t).toBe(0.65);
    s.at(1.2345);
    expect(s.host.state.t).toBe(0.6086);
    expect(s.at(4 * 0.7)).toBe(false);
    expect(s.host.state.t).toBe(1);
    expect(s.host.player.playing).toBeNull();
  });

  it('starts again at 0 from t = 1; a second press pauses, holds t and redraws (the button says Play again)', async () => {
    const { play, range, state } = await played('slerp', 't=1');
    const s = fakeHost(state);
    pressParamPlay(s.host, play, range);
    expect(s.host.state.t).toBe(0);
    s.at(1);
    expect(s.host.state.t).toBe(0.25);
    const before = s.redraws;
    pressParamPlay(s.host, play, range);
    expect(s.host.player.playing).toBeNull();
    expect(s.redraws).toBe(before + 1);
    s.at(2);
    expect(s.host.state.t).toBe(0.25);
  });

  it('a student’s change stops it where it is', async () => {
    const { play, range, state } = await played('slerp', '');
    const s = fakeHost(state);
    runParamPlay(s.host, play, range);
    s.at(1);
    s.host.input({ pole: 'j' });
    expect(s.host.player.playing).toBeNull();
    const t = s.host.state.t;
    s.at(3);
    expect(s.host.state.t).toBe(t);
  });

  it('with reduced motion a press steps t by 0.1 (no player), and from 1 goes back to 0', async () => {
    const { play, range, state } = await played('slerp', 't=0.3');
    const s = fakeHost(state, true);
    pressParamPlay(s.host, play, range);
    expect(s.host.state.t).toBe(0.4);
    expect(s.host.player.playing).toBeNull();
    for (let i = 0; i < 6; i++) pressParamPlay(s.host, play, range);
    expect(s.host.state.t).toBe(1);
    pressParamPlay(s.host, play, range);
    expect(s.host.state.t).toBe(0);
  });
});

describe('every chapter that plays a parameter', () => {
  it('declares a number parameter, a pace and a reduced-motion step', async () => {
    const ids = [];
    for (const entry of CHAPTERS) {
      const c = await entry.load();
      if (typeof c.play !== 'object') continue;
      ids.push(entry.id);
      const play = c.play as ParamPlay<never, never>;
      expect(chapterParams(c).find((s) => s.key === play.key)?.kind, entry.id).toBe('number');
      expect(play.reducedStep, entry.id).toBeGreaterThan(0);
    }
    expect(ids.sort()).toEqual(['complex', 'euler-interpolation', 'keyframes-2d', 'keyframes-3d', 'pipeline', 'slerp']);
  });

  it('complex: the construction eases in and out over 3 s, and a reduced-motion press moves a quarter', async () => {
    const { play, range, state } = await played('complex', 't=0');
    const s = fakeHost(state);
    runParamPlay(s.host, play, range);
    expect(s.host.player.playing).toBe('construct');
    s.at(1.5);
    expect(s.host.state.t).toBe(0.5);
    s.at(0.75);
    expect(s.host.state.t).toBe(0.1464);
    const reduced = fakeHost(state, true);
    pressParamPlay(reduced.host, play, range);
    pressParamPlay(reduced.host, play, range);
    expect(reduced.host.state.t).toBe(0.5);
  });

  it('keyframes-2d: t over the animation’s duration, shown at the in-between frame at or before it', async () => {
    const { c, play, range, state } = await played('keyframes-2d', 't=0&fps=2&duration=4');
    const model = c.model(state) as { frames: { times: readonly number[] } };
    const s = fakeHost(state, false, model);
    runParamPlay(s.host, play, range);
    // 2 frames a second for 4 s: frames every 1/8 of t. At 1.3 s the time is 0.325, shown at frame 0.25.
    s.at(1.3);
    expect(model.frames.times).toContain(0.25);
    expect(s.host.state.t).toBe(0.25);
    s.at(4);
    expect(s.host.state.t).toBe(1);
  });
});
