/**
 * The one memo of the app: `lastOf(compute)` remembers the last result and returns it again while the arguments
 * are the same data. A chapter's model is derived on every redraw, and the parts that cost many points (paths,
 * pictures, tracks) change only with a few of its parameters. Pure: no DOM.
 */

/**
 * The same data: the same value (Object.is), or arrays and plain objects whose entries are the same data — so that
 * an equal vector or key list made afresh (a preset pressed again, a URL read again) still counts as the same.
 */
export function sameData(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  if (Array.isArray(a)) {
    const other = b as readonly unknown[];
    return a.length === other.length && a.every((v, i) => sameData(v, other[i]));
  }
  if (Object.getPrototypeOf(a) !== Object.prototype || Object.getPrototypeOf(b) !== Object.prototype) return false;
  const keys = Object.keys(a);
  const record = b as Readonly<Record<string, unknown>>;
  return (
    keys.length === Object.keys(b).length &&
    keys.every((key) => key in record && sameData((a as Readonly<Record<string, unknown>>)[key], record[key]))
  );
}

/** `compute`, remembering its last result: called again only when an argument is not the same data as before. */
export function lastOf<A extends readonly unknown[], R>(compute: (...args: A) => R): (...args: A) => R {
  let last: { readonly args: A; readonly value: R } | null = null;
  return (...args: A) => {
    if (last && last.args.length === args.length && last.args.every((a, i) => sameData(a, args[i]))) return last.value;
    last = { args, value: compute(...args) };
    return last.value;
  };
}
