/**
 * URL parameters declared as data, and the pure functions that turn a query
 * string into validated chapter state and back.
 *
 * Nothing here throws on user input: every value is validated, and an invalid
 * one is replaced by its default (or clamped, or normalized) and reported as a
 * Notice, which the shell shows in a `role="status"` element and uses to
 * rewrite the URL to the values actually in use.
 */
import { quat, norm, type Quat, type Vec3 } from '../math/quaternion';

export interface NumberParam<K extends string = string> {
  readonly kind: 'number';
  readonly key: K;
  readonly default: number;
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
}
export interface Vec3Param<K extends string = string> {
  readonly kind: 'vec3';
  readonly key: K;
  readonly default: Vec3;
  /** A zero vector is rejected (e.g. a rotation axis). */
  readonly nonZero?: boolean;
}
export interface NumberListParam<K extends string = string> {
  readonly kind: 'numbers';
  readonly key: K;
  readonly length: number;
  /** null: absent unless given (e.g. a typed matrix `m`). */
  readonly default: readonly number[] | null;
  readonly decimals: number;
}
export interface ListParam<K extends string = string, V extends string = string> {
  readonly kind: 'list';
  readonly key: K;
  readonly values: readonly V[];
  readonly default: readonly V[];
}

export type ParamSpec =
  | NumberParam
  | EnumParam
  | BoolParam
  | QuatParam
  | Vec3Param
  | NumberListParam
  | ListParam;

type ValueOf<P> = P extends NumberParam
  ? number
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
              : never;

/** The state object described by a list of parameter specs. */
export type StateOf<Ps extends readonly ParamSpec[]> = {
  readonly [P in Ps[number] as P['key']]: ValueOf<P>;
};

/** Euler angles in the URL and the UI: degrees in [−180, 180], written back with 2 decimals (DESIGN). */
export const EULER_ANGLE_RANGE = { min: -180, max: 180, decimals: 2 } as const;

/** Declaration helpers: keep the key (and enum values) as literal types. */
export const numberParam = <K extends string>(key: K, o: Omit<NumberParam, 'kind' | 'key'>): NumberParam<K> => ({ kind: 'number', key, ...o });
export const enumParam = <K extends string, V extends string>(key: K, values: readonly V[], def: NoInfer<V>): EnumParam<K, V> => ({ kind: 'enum', key, values, default: def });
export const boolParam = <K extends string>(key: K, def: boolean): BoolParam<K> => ({ kind: 'bool', key, default: def });
export const quatParam = <K extends string>(key: K, def: Quat): QuatParam<K> => ({ kind: 'quat', key, default: def });
export const vec3Param = <K extends string>(key: K, def: Vec3, nonZero = false): Vec3Param<K> => ({ kind: 'vec3', key, default: def, nonZero });
export const numbersParam = <K extends string>(key: K, length: number, def: readonly number[] | null, decimals: number): NumberListParam<K> => ({ kind: 'numbers', key, length, default: def, decimals });
export const listParam = <K extends string, V extends string>(key: K, values: readonly V[], def: readonly NoInfer<V>[]): ListParam<K, V> => ({ kind: 'list', key, values, default: def });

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
  const trimmed = text.trim().replace(/^\u2212/, '-').replace(/([eE])\u2212/, '$1-');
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

/** Writes one value of a spec as URL text. */
export function formatParam(spec: ParamSpec, value: unknown): string {
  switch (spec.kind) {
    case 'number':
      return formatUrlNumber(value as number, spec.decimals);
    case 'enum':
      return value as string;
    case 'bool':
      return value ? '1' : '0';
    case 'quat': {
      const q = value as Quat;
      return [q.x, q.y, q.z, q.w].map((c) => formatUrlNumber(c, COMPONENT_DECIMALS)).join(',');
    }
    case 'vec3': {
      const v = value as Vec3;
      return [v.x, v.y, v.z].map((c) => formatUrlNumber(c, COMPONENT_DECIMALS)).join(',');
    }
    case 'numbers':
      return value === null ? '' : (value as readonly number[]).map((c) => formatUrlNumber(c, spec.decimals)).join(',');
    case 'list':
      return (value as readonly string[]).join(',');
  }
}

type Parsed = { value: unknown; notice?: NoticeKind };

function parseOne(spec: ParamSpec, raw: string): Parsed {
  switch (spec.kind) {
    case 'number': {
      const value = parseNumber(raw);
      if (value === null || (spec.integer && !Number.isInteger(value))) return { value: spec.default, notice: 'invalid' };
      if (value < spec.min) return { value: spec.min, notice: 'clamped' };
      if (value > spec.max) return { value: spec.max, notice: 'clamped' };
      return { value };
    }
    case 'enum':
      return (spec.values as readonly string[]).includes(raw) ? { value: raw } : { value: spec.default, notice: 'invalid' };
    case 'bool':
      if (raw === '1') return { value: true };
      if (raw === '0') return { value: false };
      return { value: spec.default, notice: 'invalid' };
    case 'quat': {
      const c = parseNumberList(raw, 4);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const q = quat(c[0]!, c[1]!, c[2]!, c[3]!);
      const n = norm(q);
      if (!(n > 1e-12) || !Number.isFinite(n)) return { value: spec.default, notice: 'invalid' };
      if (Math.abs(n - 1) > UNIT_TOLERANCE) return { value: quat(q.x / n, q.y / n, q.z / n, q.w / n), notice: 'normalized' };
      return { value: q };
    }
    case 'vec3': {
      const c = parseNumberList(raw, 3);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const v: Vec3 = { x: c[0]!, y: c[1]!, z: c[2]! };
      if (spec.nonZero && Math.hypot(v.x, v.y, v.z) < 1e-12) return { value: spec.default, notice: 'invalid' };
      return { value: v };
    }
    case 'numbers': {
      const c = parseNumberList(raw, spec.length);
      return c ? { value: c } : { value: spec.default, notice: 'invalid' };
    }
    case 'list': {
      if (raw === '') return { value: [] };
      const items = raw.split(',');
      const allowed = spec.values as readonly string[];
      const unique = [...new Set(items)];
      if (!unique.every((item) => allowed.includes(item))) return { value: spec.default, notice: 'invalid' };
      return { value: allowed.filter((v) => unique.includes(v)) };
    }
  }
}

/** Is `value` the spec's default (so the URL can leave it out)? */
export function isDefault(spec: ParamSpec, value: unknown): boolean {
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
    const parsed = parseOne(spec, raw);
    state[spec.key] = parsed.value;
    if (parsed.notice) {
      const shown = raw.length > MAX_ECHO ? `${raw.slice(0, MAX_ECHO)}…` : raw;
      notices.push({ kind: parsed.notice, name: spec.key, value: shown, used: formatParam(spec, parsed.value) || '—' });
    }
  }
  return { state: state as StateOf<Ps>, notices };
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
