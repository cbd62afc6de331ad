/**
 * URL parameters (declared as data in paramSpecs.ts, re-exported here), and the pure functions that turn a query
 * string into validated chapter state and back: one codec per kind reads, writes and publishes its values.
 *
 * Nothing here throws on user input: every value is validated, and an invalid
 * one is replaced by its default (or clamped, or normalized) and reported as a
 * Notice, which the shell shows in a `role="status"` element and uses to
 * rewrite the URL to the values actually in use.
 */
import { quat, norm, type Quat } from '../math/quaternion';
import { lengthVec3, type Vec3 } from '../math/vector';
import type { ParamSpec, Range, StateOf } from './paramSpecs';

export * from './paramSpecs';

/** Evenly spaced key times from 0 to 1 for `count` keys (what `times` means when absent). */
export function evenTimes(count: number): number[] {
  return Array.from({ length: count }, (_, i) => (count > 1 ? i / (count - 1) : 0));
}

/** `invalidDefault`: an invalid value replaced by a default too long to spell out (a track's keys): named, not written. */
export type NoticeKind = 'invalid' | 'invalidDefault' | 'clamped' | 'normalized';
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

type State = Readonly<Record<string, unknown>>;

/** One kind of parameter: how URL text is read (validated, clamped, normalized), written, and published. */
interface Codec<P extends ParamSpec> {
  parse(spec: P, raw: string, state: State): Parsed;
  format(spec: P, value: unknown): string;
  /** The value as `data-state` carries it: as the URL writes it (angles 2 decimals, components 6, t 4). */
  publish(spec: P, value: unknown): unknown;
}

const round = (value: number, decimals: number) => Number(formatUrlNumber(value, decimals));
const roundList = (values: readonly number[] | null, decimals: number | ((i: number) => number)) =>
  values === null ? null : values.map((v, i) => round(v, typeof decimals === 'number' ? decimals : decimals(i)));
const roundRecord = (value: object, decimals: number) =>
  Object.fromEntries(Object.entries(value as Record<string, number>).map(([k, v]) => [k, round(v, decimals)]));
const asIs = (_spec: unknown, value: unknown) => value;

/** Every kind's codec: the one place where a kind of parameter is read, written and published. */
const CODECS: { readonly [K in ParamSpec['kind']]: Codec<Extract<ParamSpec, { kind: K }>> } = {
  number: {
    parse(spec, raw) {
      const value = parseNumber(raw);
      if (value === null || (spec.integer && !Number.isInteger(value)))
        return { value: spec.default, notice: 'invalid' };
      if (value < spec.min) return { value: spec.min, notice: 'clamped' };
      if (value > spec.max) return { value: spec.max, notice: 'clamped' };
      return { value };
    },
    format: (spec, value) => (value === null ? '' : formatUrlNumber(value as number, spec.decimals)),
    publish: (spec, value) => (value === null ? null : round(value as number, spec.decimals)),
  },
  enum: {
    parse: (spec, raw) => (spec.values.includes(raw) ? { value: raw } : { value: spec.default, notice: 'invalid' }),
    format: (_spec, value) => value as string,
    publish: asIs,
  },
  bool: {
    parse(spec, raw) {
      if (raw === '1') return { value: true };
      if (raw === '0') return { value: false };
      return { value: spec.default, notice: 'invalid' };
    },
    format: (_spec, value) => (value ? '1' : '0'),
    publish: asIs,
  },
  quat: {
    parse(spec, raw) {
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
    },
    format(_spec, value) {
      const q = value as Quat;
      return formatList([q.x, q.y, q.z, q.w], COMPONENT_DECIMALS);
    },
    publish: (_spec, value) => roundRecord(value as Quat, COMPONENT_DECIMALS),
  },
  vec3: {
    parse(spec, raw) {
      const c = parseNumberList(raw, 3);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const { values, clamped } = clampAll(c, () => spec.range);
      const v: Vec3 = { x: values[0]!, y: values[1]!, z: values[2]! };
      if (spec.nonZero && lengthVec3(v) < 1e-12) return { value: spec.default, notice: 'invalid' };
      return clamped ? { value: v, notice: 'clamped' } : { value: v };
    },
    format(spec, value) {
      const v = value as Vec3;
      return formatList([v.x, v.y, v.z], spec.decimals ?? COMPONENT_DECIMALS);
    },
    publish: (spec, value) => roundRecord(value as Vec3, spec.decimals ?? COMPONENT_DECIMALS),
  },
  numbers: {
    parse(spec, raw) {
      const c = parseNumberList(raw, spec.length);
      if (!c) return { value: spec.default, notice: 'invalid' };
      const { values, clamped } = clampAll(c, () => spec.range);
      return clamped ? { value: values, notice: 'clamped' } : { value: values };
    },
    format: (spec, value) => (value === null ? '' : formatList(value as readonly number[], spec.decimals)),
    publish: (spec, value) => roundList(value as readonly number[] | null, spec.decimals),
  },
  list: {
    parse(spec, raw) {
      if (raw === '') return { value: [] };
      const items = raw.split(',');
      const allowed = spec.values;
      const unique = [...new Set(items)];
      if (!unique.every((item) => allowed.includes(item))) return { value: spec.default, notice: 'invalid' };
      return { value: allowed.filter((v) => unique.includes(v)) };
    },
    format: (_spec, value) => (value as readonly string[]).join(','),
    publish: asIs,
  },
  keys: {
    parse(spec, raw) {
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
    },
    format: (spec, value) =>
      (value as readonly (readonly number[])[])
        .map((key) => formatList(key, (i) => spec.components[i]!.decimals))
        .join(';'),
    publish: (spec, value) =>
      (value as readonly (readonly number[])[]).map((key) => roundList(key, (i) => spec.components[i]!.decimals)),
  },
  times: {
    parse(spec, raw, state) {
      const keys = state[spec.of];
      const count = Array.isArray(keys) ? keys.length : 0;
      const times = raw.split(',').map(parseNumber);
      if (times.some((t) => t === null) || !validTimes(times as number[], count))
        return { value: null, notice: 'invalid' };
      return { value: times };
    },
    format: (_spec, value) => (value === null ? '' : formatList(value as readonly number[], TIME_DECIMALS)),
    publish: (_spec, value) => roundList(value as readonly number[] | null, TIME_DECIMALS),
  },
};

const codecOf = <P extends ParamSpec>(spec: P) => CODECS[spec.kind] as unknown as Codec<P>;

/** Writes one value of a spec as URL text. */
export function formatParam(spec: ParamSpec, value: unknown): string {
  return codecOf(spec).format(spec, value);
}

/** One value of a spec as `data-state` publishes it: rounded as the URL writes it. */
export function publishParam(spec: ParamSpec, value: unknown): unknown {
  return codecOf(spec).publish(spec, value);
}

function parseOne(spec: ParamSpec, raw: string, state: State): Parsed {
  return codecOf(spec).parse(spec, raw, state);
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
      const used = usedText(spec, parsed.value, state);
      // Even key times are still spelled out: they are what the track now does.
      const named =
        parsed.notice === 'invalid' && spec.kind !== 'times' && used.length > MAX_ECHO && isDefault(spec, parsed.value);
      notices.push({
        kind: named ? 'invalidDefault' : parsed.notice,
        name: spec.key,
        value: shown,
        used: named ? '' : used,
      });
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
