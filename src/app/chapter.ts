/**
 * The chapter contract (DESIGN.md, "Chapter contract", as the kit builds it;
 * docs/ARCHITECTURE.md says where it departs). A chapter is data — its URL
 * parameters, its texts, its views — plus a `model` that derives every number
 * from the state and a `mount` that builds its sections. The runtime
 * (runtime.ts) owns the rest: the state loop, the URL, `data-state`, the
 * layout, the view switch, the player and the cleanup on dispose.
 */
import type { Lang, Translate } from '../i18n';
import type { ParamPlay } from './play';
import type { Player } from './player';
import type { ParamSpec, StateOf } from './params';
import type { Choice } from '../ui/segmented';
import type { SliderSpec } from '../ui/slider';
import type { ToggleSpec } from '../ui/toggles';
import type { Quat } from '../math/quaternion';
import type { CodeSample } from '../ui/codeLens';

/** A chapter's text in one language: every key of its English file. */
export type Texts<K extends string> = { readonly [P in K]: string };
/**
 * A chapter's texts in one language, as a loader (`() => import('./text.ko')`): the shell fetches only the
 * language it shows, so that a page never carries the other language's sentences.
 */
export type TextsLoader<K extends string> = () => Promise<{ readonly default: Texts<K> }>;

/** What a chapter lists in the table of contents (src/chapters/<id>/meta.ts). */
export interface ChapterMeta {
  readonly title: { readonly en: string; readonly ko: string };
  readonly summary: { readonly en: string; readonly ko: string };
  /** URL parameters of a view worth a first look (screenshots, thumbnails), e.g. "order=xyz&x=45". */
  readonly showcase: string;
  /**
   * '3d': its views draw with WebGL (a canvas the browser tests, the benchmark and the engine smoke look for);
   * '2d': SVG figures only.
   */
  readonly kind: '2d' | '3d';
  /** The text keys of its buttons (a verb's action, checked in Korean by tests/app/korean.test.ts). */
  readonly buttons: readonly string[];
}

/**
 * A view: one figure region (a comparison side by side in one scene is one
 * view). Embed mode shows one view with a switch; the full page shows them all.
 */
export interface ViewDef<S, K extends string> {
  readonly id: string;
  /** Its name on the embed view switch, from the state, so that it follows it (e.g. the order shown). */
  readonly label: (t: Translate<K>, state: S) => string;
  /** The regions it shows (`kit.region`), when it is more than the one named like it. */
  readonly regions?: readonly string[];
}

/** Where a section goes: beside the view (play, step, t, presets), in the control panel, or with the formulas. */
export type Area = 'primary' | 'panel' | 'figures';

/** Redraws something from the derived model and the state. */
export type Draw<S, M> = (model: M, state: S) => void;

/**
 * The state keys a draw reads, directly or through the model (whose every part is derived from the state): the
 * draw runs only in a frame where one of them was set. `playing` (what the player plays, or null) is one of them. A
 * draw that declares none runs whenever anything was set.
 */
export type Reads<S> = readonly ((keyof S & string) | 'playing')[];

/** Whether one of the keys `reads` names is among the keys set (no array made: it runs every frame). */
export function readsAny(reads: ReadonlySet<string>, set: ReadonlySet<string>): boolean {
  for (const key of reads) if (set.has(key)) return true;
  return false;
}

/** Keys of the state whose value is a number (what a bound slider can set). */
export type NumberKey<S> = { [P in keyof S]: S[P] extends number ? P : never }[keyof S] & string;
/** Keys of the state whose value is a string union (what a bound choice can set). */
export type ChoiceKey<S> = { [P in keyof S]: S[P] extends string ? P : never }[keyof S] & string;

/** A slider bound to a numeric state key; min, max and decimals default to its URL parameter's. */
export type BoundSlider<S> = Omit<SliderSpec<NumberKey<S>>, 'min' | 'max'> & {
  readonly min?: number;
  readonly max?: number;
  /** Other state the student's change sets with the value (e.g. which control now drives the view). */
  readonly also?: Partial<S>;
};

export interface SectionOptions<S = Record<string, unknown>> {
  /** This section is the region of a declared view (a figure the embed can show alone). */
  readonly view?: string;
  readonly className?: string;
  /** What the section's draw reads (see `Reads`). */
  readonly reads?: Reads<S>;
}

/** What `mount` is given: the state loop, the layout, bound controls and the player. */
export interface Kit<S, M, K extends string> {
  readonly t: Translate<K>;
  readonly lang: Lang;
  /** embed=1: the chapter's view and a drawer of controls only. */
  readonly embed: boolean;
  /** present=1: presenter (projector) mode, now (P switches it in place; `state.present` is the same). */
  readonly present: boolean;
  /** The user asked the system for reduced motion: no autoplay, no transitions. */
  readonly reducedMotion: boolean;
  /** The state now: the URL's parameters and the chapter's local values. */
  readonly state: S;
  /** The model derived from the state now (computed once per state). */
  readonly model: M;
  /** A change made by the chapter itself (a player step, an example): merged, written to the URL, redrawn next frame. */
  update(patch: Partial<S>): void;
  /** A change the student made: stops the player, then updates. */
  input(patch: Partial<S>): void;
  readonly player: Player;
  /**
   * Play pressed (its button or Space): stops what plays, else runs the chapter's `play` — with reduced motion, a
   * played parameter moves one step instead.
   */
  togglePlay(): void;
  /** The chapter's Play button: it toggles as Space does, and says Pause while playing (`step` with reduced motion). */
  playButton(labels: PlayLabels): HTMLButtonElement;
  /** A number parameter moved by `delta` by the student, inside its URL range and rounded as the URL writes it. */
  nudge(key: NumberKey<S>, delta: number): void;
  /**
   * A button for each preset: a press applies its patch as the student's change; with `pressed`, each says whether
   * the state is that preset now (`aria-pressed`). The buttons are returned for the section to place.
   */
  presets<P extends Preset<S, M>>(presets: readonly P[], options: PresetOptions<S, P>): HTMLButtonElement[];
  /** Where the chapter's views go. */
  readonly stage: HTMLElement;
  /**
   * Puts a view on the stage, as its scene or figure made it: the element, its regions (each shown with its view
   * when embedded), how it redraws from the model, and its dispose on leaving.
   */
  view(parts: ViewParts, draw?: Draw<S, M>, reads?: Reads<S>): void;
  /**
   * A 3D view on the stage (or where `place` puts it), made by `make` in the palette of the mode in use. Presenter
   * mode (P) makes it again in place: the new scene takes the old one's place, its regions and the page's WebGL
   * context, each camera stays where the student left it, and `draw` draws it at once. Whatever reaches the scene
   * later than `make` (a label it holds, a badge in one of its regions) is made or attached in `make`.
   */
  scene<V extends ViewParts>(
    make: () => V,
    draw?: (scene: V, model: M, state: S) => void,
    options?: SceneOptions<S>,
  ): void;
  /** Marks an element as a view's region: the full page shows it always, embed mode when its view is chosen. */
  region(id: string, element: HTMLElement): void;
  /** A box in an area, titled unless `title` is null; `build` fills it and may return how it redraws. */
  section(
    area: Area,
    title: string | null,
    build: (root: HTMLElement) => Draw<S, M> | void,
    options?: SectionOptions<S>,
  ): HTMLElement;
  /** Redraws something (a view, a readout) once at mount, then in each frame where what it reads (`reads`) was set. */
  draw(draw: Draw<S, M>, reads?: Reads<S>): void;
  /** Runs when the chapter is disposed, last registered first (listeners, observers, renderers). */
  cleanup(dispose: () => void): void;
  /** Sliders paired with number fields, bound to numeric state keys. */
  sliders(container: HTMLElement, specs: readonly BoundSlider<S>[]): void;
  /** A segmented choice bound to a state key (the bound controls return their element, e.g. to style it). */
  choice<P extends ChoiceKey<S>>(
    container: HTMLElement,
    key: P,
    legend: string,
    choices: readonly Choice<S[P] & string>[],
    options?: { readonly legendHidden?: boolean },
  ): HTMLElement;
  /** Checkboxes bound to a list-valued state key. */
  toggles<P extends keyof S & string>(
    container: HTMLElement,
    key: P,
    legend: string,
    specs: readonly ToggleSpec<ListItem<S[P]>>[],
  ): HTMLElement;
  /** One checkbox bound to a boolean state key. */
  checkbox<P extends BoolKey<S>>(
    container: HTMLElement,
    key: P,
    label: string,
    options?: { readonly hint?: string },
  ): HTMLElement;
  /**
   * A unit-quaternion editor (Euler angles, axis and angle, or components) bound to a Quat state key, and its
   * mode to `modeKey`. It is told of a new value only when one comes from elsewhere, so that its own note
   * ("Normalized: …") and a field being typed in stay. `patch` turns the value into the change to make (default:
   * just the key).
   */
  quatEditor<P extends QuatKey<S>>(
    container: HTMLElement,
    key: P,
    options: { readonly name: string; readonly modeKey?: ChoiceKey<S>; readonly patch?: (q: Quat) => Partial<S> },
  ): void;
}

export interface SceneOptions<S> {
  /** What the draw reads (see `Reads`); `present` is set when presenter mode changes, and every draw runs then. */
  readonly reads?: Reads<S>;
  /** Puts the scene's element in the page the first time (default: on the stage, after what is there). */
  readonly place?: (element: HTMLElement) => void;
}

/** A state worth starting from, as data: an id (its button's `data-<attribute>`), and what it changes. */
export interface Preset<S, M = unknown> {
  readonly id: string;
  /** The change, or how to make it from the state and model at the press (e.g. a sign flipped). */
  readonly patch: Partial<S> | ((state: S, model: M) => Partial<S>);
}

export interface PresetOptions<S, P> {
  readonly label: (preset: P) => string;
  /** Whether the state is this preset now, shown as `aria-pressed` (omitted: the buttons only act). */
  readonly pressed?: (preset: P, state: S) => boolean;
  /** The button's data attribute naming the preset (default 'preset': `data-preset="<id>"`). */
  readonly attribute?: string;
  /** What `pressed` reads (see `Reads`): the buttons' state is redrawn only when one of these was set. */
  readonly reads?: Reads<S>;
}

/** A view's parts as its scene (src/scene) or 2D figure makes them. */
export interface ViewParts {
  /** What goes on the stage. */
  readonly element: HTMLElement;
  /** The regions it holds, by view id (a region is shown alone when an embed chooses its view). */
  readonly regions: Readonly<Record<string, HTMLElement>>;
  /** Frees what it made: its renderer, geometries, listeners (run when the chapter is disposed). */
  readonly dispose?: () => void;
}

/** What a Play button says: to play, while playing, and with reduced motion (when a press steps instead). */
export interface PlayLabels {
  readonly play: string;
  readonly pause: string;
  readonly step?: string;
}

type BoolKey<S> = { [P in keyof S]: S[P] extends boolean ? P : never }[keyof S] & string;
type QuatKey<S> = { [P in keyof S]: S[P] extends Quat ? P : never }[keyof S] & string;

type ListItem<T> = T extends readonly (infer V extends string)[] ? V : never;

/** A chapter, as its folder declares it. `L` is local state that is not in the URL (e.g. an animation's progress). */
export interface Chapter<
  Ps extends readonly ParamSpec[] = readonly ParamSpec[],
  K extends string = string,
  M = unknown,
  L extends object = object,
> {
  readonly params: Ps;
  readonly texts: { readonly en: TextsLoader<K>; readonly ko: TextsLoader<K> };
  /** Paragraphs under the title. */
  readonly intro: readonly NoInfer<K>[];
  /** Paragraphs below the chapter (not in embed mode), under "What to look for" or `proseHeading`. */
  readonly prose: readonly NoInfer<K>[];
  readonly proseHeading?: NoInfer<K>;
  /** At least one; the first is the primary view, the one an embed shows by default. */
  readonly views: readonly ViewDef<NoInfer<StateOf<Ps> & L>, NoInfer<K>>[];
  /** Local values, from the URL's state. */
  readonly local?: (state: StateOf<Ps>) => L;
  /** Every derived number, computed in one place. */
  readonly model: (state: NoInfer<StateOf<Ps> & L>) => M;
  /** What `data-state` carries beside the state (numbers are rounded to the 4 decimals shown unless wrapped in `exact`). */
  readonly publish?: (model: NoInfer<M>, state: NoInfer<StateOf<Ps> & L>) => Readonly<Record<string, unknown>>;
  /**
   * The keys beside the URL's that `publish` reads (see `Reads`; the chapter's `local` ones): `data-state` is built
   * again only when one of these, a URL key or `playing` was set. Undefined: whenever anything was set.
   */
  readonly publishReads?: Reads<NoInfer<StateOf<Ps> & L>>;
  /** Builds the chapter's views and sections. */
  readonly mount: (kit: NoInfer<Kit<StateOf<Ps> & L, M, K>>) => void;
  /** The state as engine code (three.js, Unity) for the code lens, from the same model the views draw. */
  readonly code?: (model: NoInfer<M>, state: NoInfer<StateOf<Ps> & L>) => CodeSample;
  /** What `code` reads (see `Reads`): the code lens is written again only when one of these was set. */
  readonly codeReads?: Reads<NoInfer<StateOf<Ps> & L>>;
  /**
   * What Play plays (Space and `kit.playButton`; the player stops it when it is playing): a number parameter
   * (`playParam`), or a function; `autoplay` when absent.
   */
  readonly play?:
    ParamPlay<NoInfer<StateOf<Ps> & L>, NoInfer<M>> | ((kit: NoInfer<Kit<StateOf<Ps> & L, M, K>>) => void);
  /** What ← and → do (one step back or forward); t by a twentieth when absent and the chapter has a t. */
  readonly step?: (kit: NoInfer<Kit<StateOf<Ps> & L, M, K>>, direction: 1 | -1) => void;
  /** What play=1 does, the first time the view is on screen (never with reduced motion); a played parameter's run when absent. */
  readonly autoplay?: (kit: NoInfer<Kit<StateOf<Ps> & L, M, K>>) => void;
}

/** Declares a chapter, with its state, text keys and model types inferred. */
export function defineChapter<const Ps extends readonly ParamSpec[], K extends string, M, L extends object = object>(
  chapter: Chapter<Ps, K, M, L>,
): Chapter<Ps, K, M, L> {
  return chapter;
}

/** The kit type of a chapter, for its section files: `type EulerKit = KitOf<typeof params, EulerModel, EulerKey, Local>`. */
export type KitOf<Ps extends readonly ParamSpec[], M, K extends string, L extends object = object> = Kit<
  StateOf<Ps> & L,
  M,
  K
>;
