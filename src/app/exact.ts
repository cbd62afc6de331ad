/**
 * What a student may type in a number field: a decimal, or the lecture's exact forms — 1/3, √2/2, sqrt(2)/2,
 * −√3/2, 2√3, (1 + √5)/2, and π/4 where a field asks for radians. A small recursive-descent parser over numbers,
 * √ / sqrt( ), π / pi, + − × · * /, parentheses and a leading sign; nothing is evaluated as code. Pure.
 *
 *   sum     = product { ("+" | "-") product }
 *   product = unary { ["*" | "×" | "·" | "/"] unary }     (no sign: 2√3 and 3π are products)
 *   unary   = ["+" | "-"] unary | power
 *   power   = "√" unary | "sqrt" "(" sum ")" | "(" sum ")" | number | "π" | "pi"
 */

/** Why a text is not a number. */
export type TypedError = 'number' | 'pi';

export type TypedValue = { readonly value: number } | { readonly error: TypedError };

export interface TypedOptions {
  /** The field asks for radians: π may be typed. */
  readonly radians?: boolean;
}

/** Longer texts are not read at all (a pasted page is not a number). */
const MAX_LENGTH = 64;
const NUMBER = /^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/;

/** Reads `text` as a number field does: a decimal or an exact form; never throws. */
export function parseTyped(text: string, options: TypedOptions = {}): TypedValue {
  const source = text
    .trim()
    // The lecture's and the app's own minus (U+2212), and the other dashes a keyboard or a paste brings.
    .replace(/[\u2212\u2013\u2014\uFE63\uFF0D]/g, '-')
    .replace(/\s+/g, ' ');
  if (source === '' || source.length > MAX_LENGTH) return { error: 'number' };
  let at = 0;
  let usedPi = false;
  const skip = () => {
    while (source[at] === ' ') at++;
  };
  const peek = () => {
    skip();
    return source[at] ?? '';
  };
  const take = (token: string) => {
    skip();
    if (!source.startsWith(token, at)) return false;
    at += token.length;
    return true;
  };

  const sum = (depth: number): number | null => {
    let value = product(depth);
    while (value !== null) {
      if (take('+')) value = combine(value, product(depth), (a, b) => a + b);
      else if (take('-')) value = combine(value, product(depth), (a, b) => a - b);
      else break;
    }
    return value;
  };
  const product = (depth: number): number | null => {
    let value = unary(depth);
    while (value !== null) {
      const next = peek();
      if (take('/')) value = combine(value, unary(depth), (a, b) => a / b);
      else if (take('*') || take('×') || take('·')) value = combine(value, unary(depth), (a, b) => a * b);
      // A product written without a sign: 2√3, 3π, 2(1 + √5), √2π; never "2 3" or a sign (that is a sum).
      else if (
        next === '√' ||
        next === 'π' ||
        next === '(' ||
        source.startsWith('sqrt', at) ||
        source.startsWith('pi', at)
      )
        value = combine(value, power(depth), (a, b) => a * b);
      else break;
    }
    return value;
  };
  const unary = (depth: number): number | null => {
    if (depth > 16) return null;
    if (take('-')) return negate(unary(depth + 1));
    if (take('+')) return unary(depth + 1);
    return power(depth);
  };
  const power = (depth: number): number | null => {
    if (depth > 16) return null;
    if (take('√')) return root(unary(depth + 1));
    if (take('sqrt')) {
      if (!take('(')) return null;
      const inner = sum(depth + 1);
      return take(')') ? root(inner) : null;
    }
    if (take('(')) {
      const inner = sum(depth + 1);
      return take(')') ? inner : null;
    }
    if (take('π') || take('pi')) {
      usedPi = true;
      return Math.PI;
    }
    skip();
    const match = NUMBER.exec(source.slice(at));
    if (!match) return null;
    at += match[0].length;
    return Number(match[0]);
  };

  const value = sum(0);
  skip();
  if (value === null || at !== source.length || !Number.isFinite(value)) return { error: 'number' };
  if (usedPi && !options.radians) return { error: 'pi' };
  // −0 is shown and written as 0.
  return { value: value === 0 ? 0 : value };
}

/** The number `text` stands for, or null: parseTyped without the reason. */
export function typedNumber(text: string, options?: TypedOptions): number | null {
  const typed = parseTyped(text, options);
  return 'value' in typed ? typed.value : null;
}

const combine = (a: number, b: number | null, op: (a: number, b: number) => number) => (b === null ? null : op(a, b));
const negate = (v: number | null) => (v === null ? null : -v);
/** The real square root: of a negative number there is none (null). */
const root = (v: number | null) => (v === null || v < 0 ? null : Math.sqrt(v));
