/**
 * The chapter contract (DESIGN.md, "Chapter contract"). A chapter declares its
 * URL parameters as data and only mounts, listens and disposes.
 */
import type { I18nKey, Lang, Translate } from '../i18n';
import type { ParamSpec, StateOf } from './params';

export interface ChapterContext<S> {
  /** The parsed, validated state from the URL. */
  readonly state: S;
  /** Records a change: the URL is rewritten with history.replaceState (throttled, no reload). */
  setState(patch: Partial<S>): void;
  readonly t: Translate;
  readonly lang: Lang;
  /** embed=1: the chapter's view and controls only. */
  readonly embed: boolean;
  /** present=1: presenter (projector) mode. */
  readonly present: boolean;
  /** play=1: start the chapter's animation on load (nothing animates otherwise). */
  readonly play: boolean;
  /** The user asked the system for reduced motion: no autoplay, no transitions. */
  readonly reducedMotion: boolean;
}

export interface Chapter<Ps extends readonly ParamSpec[] = readonly ParamSpec[]> {
  readonly id: string;
  readonly title: I18nKey;
  readonly params: Ps;
  /** Builds the chapter inside `host`; returns the function that removes everything it made. */
  mount(host: HTMLElement, ctx: ChapterContext<StateOf<Ps>>): () => void;
}

/** Declares a chapter with its state type inferred from its parameter list. */
export function defineChapter<const Ps extends readonly ParamSpec[]>(chapter: Chapter<Ps>): Chapter<Ps> {
  return chapter;
}
