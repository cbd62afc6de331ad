/**
 * URL parameters declared as data, and the pure functions that turn a query
 * string into validated chapter state and back.
 *
 * Nothing here throws on user input: every value is validated, and an invalid
 * one is replaced by its default (or clamped, or normalized) and reported as a
 * Notice, which the shell shows in a `role="status"` element and uses to
 * rewrite the URL to the values actually in use.
 */
import { quat, norm, type Quat } from '../math/quaternion';
import { lengthVec3, type Vec3 } from '../math/vector';

export interface NumberParam<K extends string = string, D extends number | null = number> {
  readonly kind: 'number';
  readonly key: K;
  /** null: absent unless given (e.g. a second rotation's angle); then it is always written, even at 0. */
  readonly default: D;
  readonly min: number;
  readonly max: number;
  /** Decimals written back to the URL (angles 2, components 6, t 4). */
  readonly decimals: number;
  /** When true, only whole numbers are accepted (e.g. a step index). */
  readonly integer?: boolean;
}
export interface EnumParam<K extends string = string, V extends string = string> {
  readonly kind: 'enum';
  readonly key: K;
  readonly values: readonly V[];
  readonly default: V;
}
export interface BoolParam<K extends string = string> {
  readonly kind: 'bool';
  readonly key: K;
  readonly default: boolean;
}
export interface QuatParam<K extends string = string> {
  readonly kind: 'quat';
  readonly key: K;
  readonly default: Quat;
  /**
   * A general quaternion (a number, not a rotation): taken as given, zero
   * allowed, each component clamped to this range. Absent: a unit
   * quaternion, normalized with a notice.
   */
  readonly general?: Range;
}
export interface Vec3Param<K extends string = string> {
  readonly kind: 'vec3';
  readonly key: K;
  readonly default: Vec3;
  /** A zero vector is rejected (e.g. a rotation axis). */
  readonly nonZero?: boolean;
  /** Each component clamped to this range (e.g. Euler angles in degrees). */
  readonly range?: Range;
  /** Decimals written back (default 6, as components). */
  readonly decimals?: number;
}
export interface NumberListParam<K extends string = string> {
  readonly kind: 'numbers';
  readonly key: K;
  readonly length: number;
  /** null: absent unless given (e.g. a typed matrix `m`). */
  readonly default: readonly number[] | null;
  readonly decimals: number;
  /** Each number clamped to this range. */
  readonly range?: Range;
}
export interface ListParam<K extends string = string, V extends string = string> {
  readonly kind: 'list';
  readonly key: K;
  readonly values: readonly V[];
  readonly default: readonly V[];
}

/**
 * Keyframes: `x,y,angle;x,y,angle;…`, one list of numbers per key, each
 * component with its own range and decimals (e.g. position, then angles).
 */
export interface KeysParam<K extends string = string> {
  readonly kind: 'keys';
  readonly key: K;
  readonly components: readonly Component[];
  readonly minKeys: number;
  readonly maxKeys: number;
  readonly default: readonly (readonly number[])[];
  /** Each key is a unit quaternion x,y,z,w: a non-unit one is normalized with a notice, a zero one refused. */
  readonly unit?: boolean;
}
/**
 * Key times on the whole track: strictly increasing, first 0, last 1, one per
 * key of the `keys` parameter named by `of` (declared before this one). null
 * (the default) means evenly spaced; a wrong list falls back to it, with a notice.
 */
export interface TimesParam<K extends string = string> {
  readonly kind: 'times';
  readonly key: K;
  readonly of: string;
  readonly default: null;
}

export type ParamSpec =
  | NumberParam<string, number | null>
  | EnumParam
  | BoolParam
  | QuatParam
  | Vec3Param
  | NumberListParam
  | ListParam
  | KeysParam
  | TimesParam;

/** The number parameter `key` among `specs` (its range and decimals), or null when `key` is not one. */
export function numberSpec(specs: readonly ParamSpec[], key: string): NumberParam<string, number | null> | null {
  const spec = specs.find((s) => s.key === key);
  return spec?.kind === 'number' ? spec : null;
}

/** A closed range of allowed numbers. */
export interface Range {
  readonly min: number;
  readonly max: number;
}
/** One component of a keyframe: its range and the decimals written back. */
export interface Component extends Range {
  readonly decimals: number;
}

type ValueOf<P> =
  P extends NumberParam<string, infer D>
    ? D extends null
      ? number | null
      : number
    : P extends EnumParam<string, infer V>
      ? V
      : P extends BoolParam
        ? boolean
        : P extends QuatParam
          ? Quat
          : P extends Vec3Param
            ? Vec3
            : P extends NumberListParam
              ? readonly number[] | null
              : P extends ListParam<string, infer V>
                ? readonly V[]
                : P extends KeysParam
                  ? readonly (readonly number[])[]
                  : P extends TimesParam
                    ? readonly number[] | null
                    : never;

/** The state object described by a list of parameter specs. */
export type StateOf<Ps extends readonly ParamSpec[]> = {
  readonly [P in Ps[number] as P['key']]: ValueOf<P>;
};

/** Euler angles in the URL and the UI: degrees in [−180, 180], written back with 2 decimals (DESIGN). */
export const EULER_ANGLE_RANGE = { min: -180, max: 180, decimals: 2 } as const;

/** Declaration helpers: keep the key (and enum values) as literal types. */
export const numberParam = <K extends string, const D extends number | null = number>(
  key: K,
  o: Omit<NumberParam<K, D>, 'kind' | 'key'>,
): NumberParam<K, D> => ({ kind: 'number', key, ...o });
export const enumParam = <K extends string, V extends string>(
  key: K,
  values: readonly V[],
  def: NoInfer<V>,
): EnumParam<K, V> => ({ kind: 'enum', key, values, default: def });
export const boolParam = <K extends string>(key: K, def: boolean): BoolParam<K> => ({
  kind: 'bool',
  key,
  default: def,
});
export const quatParam = <K extends string>(key: K, def: Quat, o: { general?: Range } = {}): QuatParam<K> => ({
  kind: 'quat',
  key,
  default: def,
  ...o,
});
export const vec3Param = <K extends string>(
  key: K,
  def: Vec3,
  o: { nonZero?: boolean; range?: Range; decimals?: number } = {},
): Vec3Param<K> => ({ kind: 'vec3', key, default: def, ...o });
export const numbersParam = <K extends string>(
  key: K,
  length: number,
  def: readonly number[] | null,
  decimals: number,
  range?: Range,
): NumberListParam<K> => ({ kind: 'numbers', key, length, default: def, decimals, ...(range ? { range } : {}) });
export const listParam = <K extends string, V extends string>(
  key: K,
  values: readonly V[],
  def: readonly NoInfer<V>[],
): ListParam<K, V> => ({ kind: 'list', key, values, default: def });
export const keysParam = <K extends string>(key: K, o: Omit<KeysParam<K>, 'kind' | 'key'>): KeysParam<K> => ({
  kind: 'keys',
  key,
  ...o,
});
export const timesParam = <K extends string>(key: K, of: string): TimesParam<K> => ({
  kind: 'times',
  key,
  of,
  default: null,
});

/** Evenly spaced key times from 0 to 1 for `count` keys (what `times` means when absent). */
export function evenTimes(count: number): number[] {
  return Array.from({ length: count }, (_, i) => (count > 1 ? i / (count - 1) : 0));
}

export type NoticeKind = 'invalid' | 'clamped' | 'normalized';
/** A value from the URL that could not be used as given. `value` is the raw text, shortened; never inserted as HTML. */
export interface Notice {
  readonly kind: NoticeKind;
  readonly name: string;
  readonly value: string;
  readonly used: string;
}

/** Longest raw value echoed back in a notice. */
const MAX_ECHO = 40;
/** A unit quaternion from the URL may be off by this much before it is normalized with a notice (6 written decimals). */
const UNIT_TOLERANCE = 1e-5;
const NUMBER_PATTERN = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

/**
 * Parses one decimal number strictly: no hex, no blanks, no `Infinity`; null when it is not a finite number.
 * The minus sign may also be U+2212 (−45), as the lecture and the app's own formulas write it.
 */
export function parseNumber(text: string): number | null {
  const trimmed = text
    .trim()
    .replace(/^\u2212/, '-')
    .replace(/([eE])\u2212/, '$1-');
  if (!NUMBER_PATTERN.test(trimmed)) return null;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : null;
}

function parseNumberList(text: string, length: number): number[] | null {
  const parts = text.split(',');
  if (parts.length !== length) return null;
  const values: number[] = [];
  for (const part of parts) {
    const value = parseNumber(part);
    if (value === null) return null;
    values.push(value);
  }
  return values;
}

/** Formats a number for the URL with at most `decimals` decimals, no trailing zeros, and no `-0`. */
export function formatUrlNumber(value: number, decimals: number): string {
  const fixed = value.toFixed(decimals);
  const trimmed = fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
  return trimmed === '-0' ? '0' : trimmed;
}

const COMPONENT_DECIMALS = 6;
const TIME_DECIMALS = 4;

const formatList = (values: readonly number[], decimals: number | ((i: number) => number)) =>
  values.map((c, i) => formatUrlNumber(c, typeof decimals === 'number' ? decimals : decimals(i))).join(',');

/** Writes one value of a spec as URL text. */
export function formatParam(spec: ParamSpec, value: unknown): string {
  switch (spec.kind) {
    case 'number':
      return value === null ? '' : formatUrlNumber(value as number, spec.decimals);
    case 'enum':
      return value as string;
    case 'bool':
      return value ? '1' : '0';
    case 'quat': {
      const q = value as Quat;
      return formatList([q.x, q.y, q.z, q.w], COMPONENT_DECIMALS);
    }
    case 'vec3': {
      const v = value as Vec3;
      return formatList([v.x, v.y, v.z], spec.decimals ?? COMPONENT_DECIMALS);
    }
    case 'numbers':
      return value === null ? '' : formatList(value as readonly number[], spec.decimals);
    case 'list':
      return (value as readonly string[]).join(',');
    case 'keys':
      return (value as readonly (readonly number[])[])
        .map((key) => formatList(key, (i) => spec.components[i]!.decimals))
        .join(';');
    case 'times':
      return value === null ? '' : formatList(value as readonly number[], TIME_DECIMALS);
  }
}

type Parsed = { value: unknown; notice?: NoticeKind };

/** Clamps each number into the range; says whether any had to be. */
function clampAll(
  values: readonly number[],
  range: (i: number) => Range | undefined,
): { values: number[]; clamped: boolean } {
  let clamped = false;
  const out = values.map((v, i) => {
    const r = range(i);
    if (!r) return v;
    const c = Math.min(r.max, Math.max(r.min, v));
    if (c !== v) clamped = true;
    return c;
  });
  return { values: out, clamped };
}

function parseUnitQuat(c: readonly number[]): { q: Quat; normalized: boolean } | null {
  const q = quat(c[0]!, c[1]!, c[2]!, c[3]!);
  const n = norm(q);
  if (!(n > 1e-12) || !Number.isFinite(n)) return null;
  if (Math.abs(n - 1) > UNIT_TOLERANCE) return { q: quat(q.x / n, q.y / n, q.z / n, q.w / n), normalized: true };
  return { q, normalized: false };
}

/** Are these key times usable for `count` keys: strictly increasing from exactly 0 to exactly 1? */
export function validTimes(times: readonly number[], count: number): boolean {
  if (times.length !== count || count < 2 || times[0] !== 0 || times[count - 1] !== 1) return false;
  return times.every((t, i) => i === 0 || t > times[i - 1]!);
}

function parseOne(spec: ParamSpec, raw: string, state: Readonly<Record<string, unknown>>): Parsed {
  switch (spec.kind) {
    case 'number': {
      const value = parseNumber(raw);
      if (value === null || (spec.integer && !Number.isInteger(value)))
        return { value: spec.default, notice: 'invalid' };
      if (value < spec.min) return { value: spec.min, notice: 'clamped' };
      if (value > spec.max) return { value: spec.max, notice: 'clamped' };
      return { value };
    }
    case 'enum':
      return spec.values.includes(raw) ? { value: raw } : { value: spec.default, notice: 'invalid' };
    case 'bool':
      if (raw === '1') return { value: true };
      if (raw === '0') return { value: false };
      return { value: spec.default, notice: 'invalid' };
    case 'quat': {
      const c = parseNumberList(raw, 4);
      if (!c) return { value: spec.default, notice: 'invalid' };
      if (spec.general) {
        const { values, clamped } = clampAll(c, () => spec.general);
        return {
          value: quat(values[0]!, values[1]!, values[2]!, values[3]!),
          ...(clamped ? { notice: 'clamped' } : {}),
        };
      }
      const unit = parseUnitQuat(c);
      if (!unit) return { value: spec.default, notice: 'invalid' };
      return unit.normalized ? { value: unit.q, notice: 'normalized' } : { value: unit.q };
    }
    case 'vec3': {
      const c = parseNumberList(raw, 3);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const { values, clamped } = clampAll(c, () => spec.range);
      const v: Vec3 = { x: values[0]!, y: values[1]!, z: values[2]! };
      if (spec.nonZero && lengthVec3(v) < 1e-12) return { value: spec.default, notice: 'invalid' };
      return clamped ? { value: v, notice: 'clamped' } : { value: v };
    }
    case 'numbers': {
      const c = parseNumberList(raw, spec.length);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const { values, clamped } = clampAll(c, () => spec.range);
      return clamped ? { value: values, notice: 'clamped' } : { value: values };
    }
    case 'list': {
      if (raw === '') return { value: [] };
      const items = raw.split(',');
      const allowed = spec.values;
      const unique = [...new Set(items)];
      if (!unique.every((item) => allowed.includes(item))) return { value: spec.default, notice: 'invalid' };
      return { value: allowed.filter((v) => unique.includes(v)) };
    }
    case 'keys': {
      const parts = raw.split(';');
      if (parts.length < spec.minKeys) return { value: spec.default, notice: 'invalid' };
      let notice: NoticeKind | undefined = parts.length > spec.maxKeys ? 'clamped' : undefined;
      const keys: (readonly number[])[] = [];
      for (const part of parts.slice(0, spec.maxKeys)) {
        const c = parseNumberList(part, spec.components.length);
        if (!c) return { value: spec.default, notice: 'invalid' };
        if (spec.unit) {
          const unit = parseUnitQuat(c);
          if (!unit) return { value: spec.default, notice: 'invalid' };
          if (unit.normalized) notice ??= 'normalized';
          keys.push([unit.q.x, unit.q.y, unit.q.z, unit.q.w]);
          continue;
        }
        const { values, clamped } = clampAll(c, (i) => spec.components[i]);
        if (clamped) notice ??= 'clamped';
        keys.push(values);
      }
      return notice ? { value: keys, notice } : { value: keys };
    }
    case 'times': {
      const keys = state[spec.of];
      const count = Array.isArray(keys) ? keys.length : 0;
      const times = raw.split(',').map(parseNumber);
      if (times.some((t) => t === null) || !validTimes(times as number[], count))
        return { value: null, notice: 'invalid' };
      return { value: times };
    }
  }
}

/** Is `value` the spec's default (so the URL can leave it out)? */
export function isDefault(spec: ParamSpec, value: unknown): boolean {
  if (spec.default === null || value === null) return value === spec.default;
  return formatParam(spec, value) === formatParam(spec, spec.default);
}

export interface ParseResult<S> {
  readonly state: S;
  readonly notices: readonly Notice[];
}

/**
 * Reads a chapter's state from URL parameters. Missing values take their
 * defaults silently; invalid ones take their defaults (or are clamped or
 * normalized) and are reported. Unknown keys are ignored. Never throws.
 */
export function parseParams<Ps extends readonly ParamSpec[]>(
  specs: Ps,
  params: { get(key: string): string | null },
): ParseResult<StateOf<Ps>> {
  const state: Record<string, unknown> = {};
  const notices: Notice[] = [];
  for (const spec of specs) {
    const raw = params.get(spec.key);
    if (raw === null) {
      state[spec.key] = spec.default;
      continue;
    }
    const parsed = parseOne(spec, raw, state);
    state[spec.key] = parsed.value;
    if (parsed.notice) {
      const shown = raw.length > MAX_ECHO ? `${raw.slice(0, MAX_ECHO)}…` : raw;
      notices.push({ kind: parsed.notice, name: spec.key, value: shown, used: usedText(spec, parsed.value, state) });
    }
  }
  return { state: state as StateOf<Ps>, notices };
}

/** What a notice says is used instead: the value as the URL writes it (even times spelled out). */
function usedText(spec: ParamSpec, value: unknown, state: Readonly<Record<string, unknown>>): string {
  if (spec.kind === 'times' && value === null) {
    const keys = state[spec.of];
    return formatParam(spec, evenTimes(Array.isArray(keys) ? keys.length : 2));
  }
  return formatParam(spec, value) || '—';
}

/** Writes the state as `key=value` pairs, in spec order, leaving defaults out. */
export function serializeParams<Ps extends readonly ParamSpec[]>(specs: Ps, state: StateOf<Ps>): [string, string][] {
  const pairs: [string, string][] = [];
  const values = state as Record<string, unknown>;
  for (const spec of specs) {
    const value = values[spec.key];
    if (value === undefined || value === null || isDefault(spec, value)) continue;
    pairs.push([spec.key, formatParam(spec, value)]);
  }
  return pairs;
}
