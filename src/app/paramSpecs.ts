/**
 * URL parameters declared as data: one interface per kind, the declaration helpers that keep keys literal, and the
 * state type a list of them describes. How each kind is read, written and published is params.ts's codec table.
 */
import type { Quat } from '../math/quaternion';
import type { Vec3 } from '../math/vector';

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
