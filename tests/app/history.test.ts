/** Undo and redo (src/app/history.ts): a step per change, a run of changes to the same parameters one step. */
import { describe, expect, it } from 'vitest';
import { EditHistory } from '../../src/app/history';

const make = () => new EditHistory<{ x: number; order: string }>({ limit: 3, mergeMs: 1000 });

describe('EditHistory', () => {
  it('steps back through changes and forward again, and a new change drops what could be redone', () => {
    const h = make();
    expect(h.canUndo).toBe(false);
    h.record({ x: 0, order: 'xyz' }, ['x'], 0);
    h.record({ x: 5, order: 'xyz' }, ['order'], 100);
    expect(h.undo({ x: 5, order: 'zyx' })).toEqual({ x: 5, order: 'xyz' });
    expect(h.undo({ x: 5, order: 'xyz' })).toEqual({ x: 0, order: 'xyz' });
    expect(h.undo({ x: 0, order: 'xyz' })).toBeNull();
    expect(h.redo({ x: 0, order: 'xyz' })).toEqual({ x: 5, order: 'xyz' });
    expect(h.canRedo).toBe(true);
    h.record({ x: 5, order: 'xyz' }, ['x'], 5000);
    expect(h.canRedo).toBe(false);
    expect(h.redo({ x: 7, order: 'xyz' })).toBeNull();
  });

  it('makes one step of changes to the same parameters close together (a slider dragged), and two of far ones', () => {
    const h = make();
    h.record({ x: 0, order: 'xyz' }, ['x'], 0);
    h.record({ x: 1, order: 'xyz' }, ['x'], 400);
    h.record({ x: 2, order: 'xyz' }, ['x'], 1300);
    expect(h.undo({ x: 3, order: 'xyz' })).toEqual({ x: 0, order: 'xyz' });
    expect(h.canUndo).toBe(false);
    h.record({ x: 3, order: 'xyz' }, ['x'], 10_000);
    h.record({ x: 4, order: 'xyz' }, ['x'], 11_500);
    expect(h.undo({ x: 5, order: 'xyz' })).toEqual({ x: 4, order: 'xyz' });
  });

  it('keeps a redone step apart from the next change, and at most `limit` steps', () => {
    const h = make();
    h.record({ x: 0, order: 'xyz' }, ['x'], 0);
    h.undo({ x: 1, order: 'xyz' });
    h.redo({ x: 0, order: 'xyz' });
    h.record({ x: 1, order: 'xyz' }, ['x'], 10);
    expect(h.undo({ x: 2, order: 'xyz' })).toEqual({ x: 1, order: 'xyz' });
    expect(h.undo({ x: 1, order: 'xyz' })).toEqual({ x: 0, order: 'xyz' });
    const short = make();
    for (let i = 0; i < 5; i++) short.record({ x: i, order: 'xyz' }, [i % 2 ? 'x' : 'order'], i * 2000);
    const seen = [];
    let now = { x: 5, order: 'xyz' };
    for (let s = short.undo(now); s; s = short.undo(now)) seen.push((now = s).x);
    expect(seen).toEqual([4, 3, 2]);
  });
});
