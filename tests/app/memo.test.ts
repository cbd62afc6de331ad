/** The one memo (src/app/memo.ts): the last result, kept while the arguments are the same data. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lastOf, sameData } from '../../src/app/memo';

describe('sameData', () => {
  it('is the same value, or arrays and plain objects of the same data', () => {
    expect(sameData(1, 1)).toBe(true);
    expect(sameData(Number.NaN, Number.NaN)).toBe(true);
    expect(sameData(0, -0)).toBe(false);
    expect(sameData({ x: 1, y: [2, 3] }, { x: 1, y: [2, 3] })).toBe(true);
    expect(sameData({ x: 1, y: [2, 3] }, { x: 1, y: [2, 4] })).toBe(false);
    expect(sameData({ x: 1 }, { x: 1, y: undefined })).toBe(false);
    expect(sameData({ x: undefined }, { y: undefined })).toBe(false);
    expect(sameData([1, 2], { 0: 1, 1: 2 })).toBe(false);
    expect(sameData(null, {})).toBe(false);
    expect(sameData('xyz', 'xyz')).toBe(true);
    // Not plain data (a class instance, a map): only the same object counts.
    expect(sameData(new Map(), new Map())).toBe(false);
  });

  it('counts as the same any two plain values that JSON writes alike', () => {
    const data = fc.jsonValue();
    fc.assert(
      fc.property(data, data, (a, b) => {
        // JSON writes -0 as 0: compare what survives it.
        const [x, y] = [JSON.parse(JSON.stringify(a)) as unknown, JSON.parse(JSON.stringify(b)) as unknown];
        const sameJson = JSON.stringify(x) === JSON.stringify(y);
        if (sameJson) expect(sameData(x, y)).toBe(true);
        // And a value is always the same data as its own copy, whatever its key order.
        expect(sameData(x, JSON.parse(JSON.stringify(x)))).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});

describe('lastOf', () => {
  it('computes again only when an argument is different data', () => {
    let calls = 0;
    const scaled = lastOf((list: readonly number[], k: number) => {
      calls += 1;
      return list.map((v) => v * k);
    });
    const first = scaled([1, 2], 2);
    expect(scaled([1, 2], 2)).toBe(first);
    expect(calls).toBe(1);
    scaled([1, 2], 3);
    expect(calls).toBe(2);
    scaled([1, 3], 3);
    expect(calls).toBe(3);
    // Only the last result is kept.
    scaled([1, 2], 2);
    expect(calls).toBe(4);
  });
});
