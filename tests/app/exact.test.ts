/** The number fields' parser (src/app/exact.ts): decimals as before, the lecture's exact forms, and never a throw. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseTyped, typedNumber } from '../../src/app/exact';
import { parseNumber } from '../../src/app/params';

const RUNS = { numRuns: 300 };
const close = (actual: number | null, expected: number) => {
  expect(actual).not.toBeNull();
  expect(Math.abs(actual! - expected)).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(expected)));
};

describe('parseTyped', () => {
  it('reads the lecture’s exact forms', () => {
    close(typedNumber('1/3'), 1 / 3);
    close(typedNumber('√2/2'), Math.SQRT1_2);
    close(typedNumber('sqrt(2)/2'), Math.SQRT1_2);
    close(typedNumber('−√3/2'), -Math.sqrt(3) / 2);
    close(typedNumber('-√3 / 2'), -Math.sqrt(3) / 2);
    close(typedNumber('2√3'), 2 * Math.sqrt(3));
    close(typedNumber('(1 + √5)/2'), (1 + Math.sqrt(5)) / 2);
    close(typedNumber('1 - 1/√2'), 1 - Math.SQRT1_2);
    close(typedNumber('√(1/2)'), Math.SQRT1_2);
    close(typedNumber('3·4'), 12);
    close(typedNumber('2×√2'), 2 * Math.SQRT2);
    close(typedNumber('π/4', { radians: true }), Math.PI / 4);
    close(typedNumber('3pi/4', { radians: true }), (3 * Math.PI) / 4);
    close(typedNumber('−π', { radians: true }), -Math.PI);
  });

  it('reads decimals exactly as the URL’s parser does, the Unicode minus included', () => {
    for (const text of ['0', '-0', '45', '−45', '0.7071068', '.5', '5.', '1e-3', '1e−3', '+2', '-180'])
      expect(typedNumber(text), text).toBe(parseNumber(text) === 0 ? 0 : parseNumber(text));
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        expect(typedNumber(String(x))).toBe(x === 0 ? 0 : x);
        expect(typedNumber(x.toFixed(4))).toBe(Number(x.toFixed(4)) || 0);
      }),
      RUNS,
    );
  });

  it('takes a/b and √n/d for any whole numbers, with any spacing', () => {
    const whole = fc.integer({ min: -1000, max: 1000 });
    const positive = fc.integer({ min: 1, max: 1000 });
    fc.assert(
      fc.property(whole, positive, fc.constantFrom('', ' ', '  '), (a, b, space) => {
        close(typedNumber(`${a}${space}/${space}${b}`), a / b);
        if (a >= 0) {
          close(typedNumber(`√${a}${space}/${space}${b}`), Math.sqrt(a) / b);
          close(typedNumber(`sqrt(${a})/${b}`), Math.sqrt(a) / b);
          close(typedNumber(`-√${a}/${b}`), -Math.sqrt(a) / b);
        }
      }),
      RUNS,
    );
  });

  it('refuses what is not a number, with the reason', () => {
    for (const text of [
      '',
      ' ',
      'abc',
      '1/0',
      '√-1',
      '2 3',
      '1..2',
      '0x10',
      'Infinity',
      'NaN',
      '(1',
      '1)',
      '√',
      '1/',
      '*2',
      '1e',
      'e5',
      '<b>1</b>',
      '1,5',
    ])
      expect(parseTyped(text), text).toEqual({ error: 'number' });
    // π where degrees are asked: said as such.
    expect(parseTyped('π/4')).toEqual({ error: 'pi' });
    expect(parseTyped('x'.repeat(100))).toEqual({ error: 'number' });
  });

  it('never throws and gives only finite numbers, whatever is typed', () => {
    const alphabet = fc.constantFrom(...'0123456789.+-−*/×·√()πpisqrte E '.split(''));
    fc.assert(
      fc.property(
        fc.oneof(fc.string(), fc.string({ unit: alphabet, maxLength: 40 })),
        fc.boolean(),
        (text, radians) => {
          const typed = parseTyped(text, { radians });
          if ('value' in typed) expect(Number.isFinite(typed.value)).toBe(true);
          else expect(['number', 'pi']).toContain(typed.error);
        },
      ),
      { numRuns: 2000 },
    );
  });
});
