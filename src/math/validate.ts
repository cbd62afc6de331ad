/**
 * Input checks shared by every function in `src/math` that accepts data a
 * user may have typed. All of them throw a `RangeError` whose message names
 * the function, the argument and what was wrong, so the UI can show it as is.
 *
 * Hot paths (multiply, rotateVector, slerp, toMatrix4, …) do not call these:
 * they document that they assume valid input instead.
 *
 * @module
 */

/** Formats a number for an error message: short, but never hides NaN/Infinity. */
function show(value: number): string {
  return Number.isFinite(value) ? String(Number(value.toPrecision(6))) : String(value);
}

/**
 * Throws unless every named component of `value` is a finite number.
 * @param where    the public function doing the check, for the message
 * @param what     the argument's name, for the message
 * @param value    the object whose fields are checked
 * @param fields   the field names to check, e.g. `['x', 'y', 'z', 'w']`
 * @param index    when the argument is one element of an array, its index
 * @throws RangeError naming the first non-finite component
 */
export function requireFiniteFields<K extends string>(
  where: string,
  what: string,
  value: { readonly [P in K]: number },
  fields: readonly K[],
  index?: number,
): void {
  for (const f of fields) {
    const v = value[f];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      const name = index === undefined ? what : `${what}[${index}]`;
      throw new RangeError(`${where}: ${name}.${f} is ${String(v)}; every component must be a finite number`);
    }
  }
}

/** The fields of a Vec3, in order. */
const VEC3_FIELDS = ['x', 'y', 'z'] as const;
/** The fields of a Quat, in order (w last, as in the lecture). */
const QUAT_FIELDS = ['x', 'y', 'z', 'w'] as const;

// The two checks below run on every call of a validated function, so their
// passing path reads the fields directly (the generic loop above is several
// times slower); only a failure goes through requireFiniteFields for the message.

/** requireFiniteFields for a Vec3 (or Euler angles). */
export function requireFiniteVec3(
  where: string,
  what: string,
  v: { readonly x: number; readonly y: number; readonly z: number },
  index?: number,
): void {
  if (!(Number.isFinite(v.x) && Number.isFinite(v.y) && Number.isFinite(v.z)))
    requireFiniteFields(where, what, v, VEC3_FIELDS, index);
}

/** requireFiniteFields for a Quat. */
export function requireFiniteQuat(
  where: string,
  what: string,
  q: { readonly x: number; readonly y: number; readonly z: number; readonly w: number },
  index?: number,
): void {
  if (!(Number.isFinite(q.x) && Number.isFinite(q.y) && Number.isFinite(q.z) && Number.isFinite(q.w))) {
    requireFiniteFields(where, what, q, QUAT_FIELDS, index);
  }
}

/**
 * Throws unless `value` is a finite number.
 * @param index  when the value is one element of an array, its index
 * @throws RangeError naming the argument
 */
export function requireFinite(where: string, what: string, value: number, index?: number): void {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    const name = index === undefined ? what : `${what}[${index}]`;
    throw new RangeError(`${where}: ${name} is ${String(value)}; it must be a finite number`);
  }
}

/**
 * Throws unless `m` is an array of finite numbers whose length is one of
 * `lengths` (9 for a Mat3, 16 for a Mat4).
 * @throws RangeError naming the wrong length or the first non-finite entry
 */
export function requireMatrix(where: string, m: readonly number[], lengths: readonly number[]): void {
  if (!Array.isArray(m) || !lengths.includes(m.length)) {
    const got = Array.isArray(m) ? `${m.length} entries` : typeof m;
    throw new RangeError(`${where}: expected a matrix of ${lengths.join(' or ')} numbers (row-major), got ${got}`);
  }
  for (let i = 0; i < m.length; i++) {
    const v: unknown = m[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new RangeError(
        `${where}: matrix entry ${i} (row ${Math.floor(i / Math.sqrt(m.length))}) is ${String(v)}; every entry must be a finite number`,
      );
    }
  }
}

/** Formats a vector for an error message. */
export function showVec(v: { readonly x: number; readonly y: number; readonly z: number }): string {
  return `(${show(v.x)}, ${show(v.y)}, ${show(v.z)})`;
}
