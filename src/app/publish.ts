/**
 * What `data-state` carries: the URL's state as the URL writes it, and a chapter's published numbers rounded to
 * the 4 decimals shown, unless wrapped in `exact`. Free of the runtime, so that models can mark a value; the runtime
 * writes it with `createStatePublisher`.
 */
import { roundShown } from '../ui/format';
import { readsAny } from './chapter';
import { publishParam, type ParamSpec } from './params';

type State = Record<string, unknown>;

/** A value published in `data-state` as it is, not rounded to the 4 decimals shown. */
export class Exact<T> {
  constructor(readonly value: T) {}
}
/** Publishes `value` in `data-state` unrounded (e.g. to test a speed constant to 1e-6). */
export const exact = <T>(value: T): Exact<T> => new Exact(value);

/** The URL's state as the URL writes it (angles 2 decimals, components 6, t 4), so that tests read what a link holds. */
export function publishedState(specs: readonly ParamSpec[], state: State): State {
  const out: State = {};
  for (const spec of specs) {
    const value = state[spec.key];
    out[spec.key] = publishParam(spec, value);
  }
  return out;
}

/** Numbers rounded to the 4 decimals shown (no -0), except what is wrapped in `exact`. */
export function rounded(value: unknown): unknown {
  if (value instanceof Exact) return value.value;
  if (typeof value === 'number') return Number.isFinite(value) ? roundShown(value) : value;
  if (Array.isArray(value)) return value.map(rounded);
  if (value !== null && typeof value === 'object')
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, rounded(v)]));
  return value;
}

/** A chapter's `publish`: what `data-state` carries beside the state, from the model. */
type Publish = (model: unknown, state: State) => Readonly<Record<string, unknown>>;

/**
 * Writes `data-state` on `root`: the URL's state, whether something plays, and what `publish` gives. It is built
 * again only in a frame where one of the URL's keys, `playing` or a key in `reads` (the other keys `publish` reads;
 * undefined: any key) was set, and written only when it says something new, so that its observers (the tests) see
 * a change only then.
 */
export function createStatePublisher(
  root: HTMLElement,
  specs: readonly ParamSpec[],
  publish: Publish | undefined,
  reads: readonly string[] | undefined,
): (model: unknown, state: State, set: ReadonlySet<string> | null) => void {
  const held = reads && new Set([...specs.map((spec) => spec.key), 'playing', ...reads]);
  let json = '';
  return (model, state, set) => {
    if (set && held && !readsAny(held, set)) return;
    const next = JSON.stringify({
      ...publishedState(specs, state),
      playing: state.playing !== null,
      ...(rounded(publish?.(model, state) ?? {}) as State),
    });
    if (next !== json) root.dataset.state = json = next;
  };
}
