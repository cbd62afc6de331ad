import { describe, expect, it } from 'vitest';
import { RenderScheduler, type FrameSource } from '../../src/scene/scheduler';
import { throttle, type Clock } from '../../src/app/throttle';

/** A frame source driven by hand: `tick()` runs the frames requested so far. */
function manualFrames() {
  let next = 1;
  const queue = new Map<number, (time: number) => void>();
  const source: FrameSource = {
    request(cb) {
      queue.set(next, cb);
      return next++;
    },
    cancel(handle) {
      queue.delete(handle);
    },
  };
  let time = 0;
  return {
    source,
    get requested() {
      return queue.size;
    },
    tick() {
      time += 16;
      const callbacks = [...queue.values()];
      queue.clear();
      for (const cb of callbacks) cb(time);
    },
  };
}

describe('RenderScheduler (render on demand)', () => {
  it('requests no frame until something changes', () => {
    const frames = manualFrames();
    let draws = 0;
    new RenderScheduler(() => (draws++, false), frames.source);
    frames.tick();
    expect(frames.requested).toBe(0);
    expect(draws).toBe(0);
  });

  it('draws once for many changes in one frame, then goes idle', () => {
    const frames = manualFrames();
    let draws = 0;
    const s = new RenderScheduler(() => (draws++, false), frames.source);
    s.request();
    s.request();
    s.request();
    expect(frames.requested).toBe(1);
    frames.tick();
    expect(draws).toBe(1);
    frames.tick();
    expect(draws).toBe(1);
    expect(frames.requested).toBe(0);
  });

  it('keeps drawing while an animation asks for frames, and stops when it ends', () => {
    const frames = manualFrames();
    let remaining = 3;
    let draws = 0;
    const s = new RenderScheduler(() => (draws++, --remaining > 0), frames.source);
    s.request();
    for (let i = 0; i < 6; i++) frames.tick();
    expect(draws).toBe(3);
    expect(s.hasPendingFrame).toBe(false);
  });

  it('draws nothing while paused and catches up once on resume', () => {
    const frames = manualFrames();
    let draws = 0;
    const s = new RenderScheduler(() => (draws++, false), frames.source);
    s.setActive(false);
    s.request();
    s.request();
    frames.tick();
    expect(draws).toBe(0);
    expect(frames.requested).toBe(0);
    s.setActive(true);
    frames.tick();
    expect(draws).toBe(1);
  });

  it('cancels a pending frame when paused, and requests none after stop', () => {
    const frames = manualFrames();
    let draws = 0;
    const s = new RenderScheduler(() => (draws++, true), frames.source);
    s.request();
    s.setActive(false);
    expect(frames.requested).toBe(0);
    s.setActive(true);
    s.stop();
    s.request();
    frames.tick();
    expect(draws).toBe(0);
    expect(frames.requested).toBe(0);
  });
});

describe('throttle (URL writes)', () => {
  function fakeClock() {
    let now = 0;
    let timers: { at: number; fn: () => void; id: number }[] = [];
    let id = 0;
    const clock: Clock = {
      now: () => now,
      setTimeout: (fn, ms) => (timers.push({ at: now + ms, fn, id: ++id }), id),
      clearTimeout: (handle) => (timers = timers.filter((t) => t.id !== handle)),
    };
    const advance = (ms: number) => {
      now += ms;
      const due = timers.filter((t) => t.at <= now);
      timers = timers.filter((t) => t.at > now);
      for (const t of due) t.fn();
    };
    return { clock, advance };
  }

  it('runs at once, then at most once per interval, and always once after the last call', () => {
    const { clock, advance } = fakeClock();
    let runs = 0;
    const th = throttle(() => runs++, 200, clock);
    th.schedule();
    expect(runs).toBe(1);
    for (let i = 0; i < 10; i++) {
      advance(10);
      th.schedule();
    }
    expect(runs).toBe(1);
    advance(200);
    expect(runs).toBe(2);
    advance(1000);
    expect(runs).toBe(2);
  });

  it('flush runs a pending write now; cancel drops it', () => {
    const { clock, advance } = fakeClock();
    let runs = 0;
    const th = throttle(() => runs++, 200, clock);
    th.schedule();
    th.schedule();
    th.flush();
    expect(runs).toBe(2);
    th.schedule();
    th.cancel();
    advance(500);
    expect(runs).toBe(2);
  });
});
