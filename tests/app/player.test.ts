import { describe, expect, it } from 'vitest';
import { ChapterPlayer } from '../../src/app/player';

function setup(reducedMotion = false) {
  let now = 1000;
  let wakes = 0;
  const changes: (string | null)[] = [];
  const player = new ChapterPlayer({
    now: () => now,
    wake: () => void wakes++,
    reducedMotion,
    changed: (playing) => changes.push(playing),
  });
  const steps: number[] = [];
  return {
    player,
    steps,
    changes,
    step: (p: number) => void steps.push(p),
    at: (ms: number) => (now = ms),
    get wakes() {
      return wakes;
    },
  };
}

describe('ChapterPlayer', () => {
  it('plays at ½× or 2× from where the animation is when the speed changes', () => {
    const s = setup();
    s.player.play('t', 2, s.step);
    s.player.tick(1500);
    s.at(1500);
    s.player.setSpeed(2);
    s.player.tick(2000);
    expect(s.steps).toEqual([0, 0.25, 0.75]);
    s.at(2000);
    s.player.setSpeed(0.5);
    s.player.tick(2400);
    expect(s.steps.at(-1)).toBeCloseTo(0.85, 12);
  });

  it('steps one frame: with nothing playing it starts the animation held on its first frame on; Play goes on', () => {
    const s = setup();
    expect(s.player.frame(() => s.player.play('t', 1, s.step))).toBe(true);
    expect(s.steps).toEqual([0, 1 / 30]);
    expect(s.player.playing).toBeNull();
    expect(s.player.held).toBe(true);
    // Held: the clock moves nothing.
    expect(s.player.tick(5000)).toBe(false);
    s.player.frame();
    expect(s.steps.at(-1)).toBeCloseTo(2 / 30, 12);
    s.at(6000);
    expect(s.player.resume()).toBe(true);
    expect(s.player.playing).toBe('t');
    s.player.tick(6500);
    expect(s.steps.at(-1)).toBeCloseTo(2 / 30 + 0.5, 12);
    // Held, nothing played; the resume is the first that plays.
    expect(s.changes).toEqual(['t']);
    // Nothing to step and nothing to start: no frame.
    s.player.stop();
    expect(s.player.frame()).toBe(false);
  });

  it('with reduced motion, a play that says how far one press goes moves that far and holds; others jump to the end', () => {
    const s = setup(true);
    s.player.play('t', 2, s.step, { reducedStep: 0.5 });
    expect(s.steps).toEqual([0, 0.25]);
    expect(s.player.held).toBe(true);
    expect(s.player.resume()).toBe(false);
    expect(s.wakes).toBe(0);
    s.player.play('turn', 2, s.step);
    expect(s.steps.slice(2)).toEqual([1]);
    expect(s.player.held).toBe(false);
  });

  it('tells its host what plays: the name on play, null once stopped or at the end, nothing for a stop of nothing', () => {
    const s = setup();
    s.player.stop();
    s.player.play('t', 1, s.step);
    s.player.play('steps', 1, s.step);
    s.player.stop();
    s.player.play('t', 1, s.step);
    s.player.tick(3000);
    expect(s.changes).toEqual(['t', null, 'steps', null, 't', null]);
  });

  it('plays from p = 0 to p = 1 over the given seconds, by the clock, and then stops asking for frames', () => {
    const s = setup();
    s.player.play('t', 2, s.step);
    expect(s.steps).toEqual([0]);
    expect(s.player.playing).toBe('t');
    expect(s.wakes).toBe(1);
    expect(s.player.tick(1500)).toBe(true);
    expect(s.player.tick(2000)).toBe(true);
    expect(s.player.tick(3000)).toBe(false);
    expect(s.steps).toEqual([0, 0.25, 0.5, 1]);
    expect(s.player.playing).toBeNull();
    expect(s.player.tick(3100)).toBe(false);
    expect(s.steps).toHaveLength(4);
  });

  it('catches up after frames were missed (the view was scrolled away): the next tick is where the clock is', () => {
    const s = setup();
    s.player.play('steps', 1, s.step);
    expect(s.player.tick(1100)).toBe(true);
    // No frames for 5 s, then one: it lands on the end.
    expect(s.player.tick(6100)).toBe(false);
    expect(s.steps).toEqual([0, 0.1, 1]);
  });

  it('with reduced motion, or zero seconds, jumps to the end at once and asks for no frame', () => {
    const reduced = setup(true);
    reduced.player.play('drive', 3, reduced.step);
    const instant = setup();
    instant.player.play('drive', 0, instant.step);
    for (const s of [reduced, instant]) {
      expect(s.steps).toEqual([1]);
      expect(s.player.playing).toBeNull();
      expect(s.wakes).toBe(0);
    }
  });

  it('stops where it is, telling the animation (onStop), and a new play stops the old one', () => {
    const s = setup();
    const stopped: string[] = [];
    s.player.play('a', 1, s.step, { onStop: () => stopped.push('a') });
    s.player.tick(1500);
    s.player.play('b', 1, s.step, { onStop: () => stopped.push('b') });
    expect(stopped).toEqual(['a']);
    expect(s.player.playing).toBe('b');
    s.player.stop();
    expect(stopped).toEqual(['a', 'b']);
    expect(s.player.playing).toBeNull();
    expect(s.player.tick(9999)).toBe(false);
    // A finished animation is not "stopped".
    s.player.play('c', 1, s.step, { onStop: () => stopped.push('c') });
    s.player.tick(99999);
    s.player.stop();
    expect(stopped).toEqual(['a', 'b']);
  });

  it('never reports progress outside [0, 1], even with a clock that runs behind the start', () => {
    const s = setup();
    s.player.play('t', 1, s.step);
    s.player.tick(900);
    s.player.tick(5000);
    expect(Math.min(...s.steps)).toBe(0);
    expect(Math.max(...s.steps)).toBe(1);
  });
});
