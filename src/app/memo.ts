/**
 * Remembers the last result of `compute`, by a key of its inputs: a chapter's model is computed on
 * every redraw, and the parts that cost many points (paths, pictures, tracks) only change with a few
 * of its parameters. Pure: no DOM.
 */
export function lastOf<A extends unknown[], R>(
  key: (...args: A) => string,
  compute: (...args: A) => R,
): (...args: A) => R {
  let last: { key: string; value: R } | null = null;
  return (...args) => {
    const k = key(...args);
    if (last?.key !== k) last = { key: k, value: compute(...args) };
    return last.value;
  };
}
