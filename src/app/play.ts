/**
 * Playing one number parameter, declared as data (`playParam`), and nudging one: the rules every chapter's Play
 * and ← / → share. Play — its button and Space alike — runs the parameter from where it is (from its minimum when
 * it rests at its maximum) to its maximum, at the pace of `seconds` for the whole range. With reduced motion a
 * press moves it by one `reducedStep` instead, back to the minimum after the maximum: Play never jumps to the end.
 * Pure, so that the rules are unit-tested; the runtime drives the player with them.
 */
import { roundShown } from '../ui/format';
import type { Player } from './player';

/** What a played or nudged parameter's URL spec says of it. */
export interface ParamRange {
  readonly min: number;
  readonly max: number;
  /** The decimals the URL writes: every value played or nudged is rounded to them. */
  readonly decimals: number;
}

/** A number parameter the chapter's Play runs (see the module comment). */
export interface ParamPlay<S = never, M = never> {
  readonly key: string;
  /** Seconds from the parameter's minimum to its maximum (less from a value on the way). */
  readonly seconds: number | ((state: S) => number);
  /** With reduced motion, how far one press moves the value. */
  readonly reducedStep: number;
  /** What `player.playing` says while it plays (default: the key). */
  readonly name?: string;
  /** The pace through the run, 0 → 0 and 1 → 1 (default: even). */
  readonly ease?: (progress: number) => number;
  /** The value shown for a played value, e.g. the in-between frame at or before it (default: itself). */
  readonly shown?: (value: number, model: M) => number;
}

/** Declares the parameter Play runs: `play: playParam('t', { seconds: 4, reducedStep: 0.1 })`. */
export function playParam<S, M>(key: string, options: Omit<ParamPlay<S, M>, 'key'>): ParamPlay<S, M> {
  return { key, ...options };
}

/** Within half a last decimal of the maximum: the value rests at the end. */
const atMax = (value: number, range: ParamRange) => value >= range.max - 0.5 * 10 ** -range.decimals;

/** Where a run starts: the value, or the minimum when the value is at the maximum already. */
export function playStart(value: number, range: ParamRange): number {
  return atMax(value, range) ? range.min : value;
}

/** How long a run from `from` takes, in seconds, at `seconds` for the whole range. */
export function playSeconds(from: number, range: ParamRange, seconds: number): number {
  const span = range.max - range.min;
  return span > 0 ? ((range.max - from) / span) * seconds : 0;
}

/**
 * The value at `progress` (0 to 1) of a run from `from` to the maximum: eased, mapped to what is shown, and
 * rounded as the URL writes it; exactly the maximum at the end.
 */
export function playedValue(
  from: number,
  progress: number,
  range: ParamRange,
  ease: (p: number) => number = (p) => p,
  shown: (value: number) => number = (v) => v,
): number {
  if (progress >= 1) return range.max;
  return roundShown(shown(from + (range.max - from) * ease(progress)), range.decimals);
}

/** Where one reduced-motion press takes the value: a step on, and back to the minimum after the maximum. */
export function reducedPress(value: number, step: number, range: ParamRange): number {
  if (atMax(value, range)) return range.min;
  return Math.min(range.max, roundShown(value + step, range.decimals));
}

/** `value` moved by `delta`, kept inside the range and rounded as the URL writes it (← / → and ± buttons). */
export function nudged(value: number, delta: number, range: ParamRange): number {
  return Math.min(range.max, Math.max(range.min, roundShown(value + delta, range.decimals)));
}

/** What playing a parameter needs of a chapter's kit. */
export interface ParamPlayHost {
  readonly state: Readonly<Record<string, unknown>>;
  readonly model: unknown;
  readonly reducedMotion: boolean;
  readonly player: Player;
  update(patch: Readonly<Record<string, unknown>>): void;
  input(patch: Readonly<Record<string, unknown>>): void;
}

/** Runs the parameter from where it is (its minimum when it rests at its maximum) to its maximum. */
export function runParamPlay(host: ParamPlayHost, play: ParamPlay<never, never>, range: ParamRange): void {
  const from = playStart(host.state[play.key] as number, range);
  const seconds = typeof play.seconds === 'function' ? play.seconds(host.state as never) : play.seconds;
  const shown = play.shown && ((value: number) => play.shown!(value, host.model as never));
  host.player.play(play.name ?? play.key, playSeconds(from, range, seconds), (progress) =>
    host.update({ [play.key]: playedValue(from, progress, range, play.ease, shown) }),
  );
}

/**
 * Play pressed (its button or Space): pause what plays (the value stays where it is, and the kit's stop redraws
 * the button); else run the parameter, or step it with reduced motion.
 */
export function pressParamPlay(host: ParamPlayHost, play: ParamPlay<never, never>, range: ParamRange): void {
  if (host.player.playing) host.player.stop();
  else if (host.reducedMotion)
    host.input({ [play.key]: reducedPress(host.state[play.key] as number, play.reducedStep, range) });
  else runParamPlay(host, play, range);
}
