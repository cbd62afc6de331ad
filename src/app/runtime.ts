/**
 * The chapter runtime: everything a chapter would otherwise write for itself.
 * It builds the layout from the chapter's declared texts and views, keeps the
 * one state object (a patch is merged, the URL told, and everything redrawn
 * once in the next animation frame from one model), publishes `data-state`,
 * owns the view switch and the player, and undoes all of it on dispose.
 *
 * Flow: patch → state → (URL, throttled by the shell) → frame → model(state)
 * → the draws that read a key set since the last frame → data-state (when it
 * says something new). What the player plays is in the state too (`playing`).
 */
import type { Lang } from '../i18n';
import { createLiveTranslator } from './liveText';
import { el } from '../ui/dom';
import { createLayout, panelSection } from '../ui/layout';
import { createCodeLens } from '../ui/codeLens';
import { readsAny, type Area, type Chapter, type Draw, type Kit, type SectionOptions, type ViewDef } from './chapter';
import { enumParam, numberSpec, parseParams, type Notice, type ParamSpec } from './params';
import { chapterCameras } from './chapterCameras';
import { createChapterViews } from './chapterViews';
import { createChapterScenes } from './chapterScenes';
import type { CameraPosition } from '../scene/cameraHub';
import { boundControls } from './bindings';
import { EditHistory } from './history';
import { createStatePublisher } from './publish';
import { sameData } from './memo';
import { ChapterPlayer } from './player';
import { createPlayTools } from './playTools';
import { nudged, pressParamPlay, runParamPlay, type ParamPlay, type ParamRange } from './play';
import { createTexGate } from './texGate';

/** What the shell gives a chapter it mounts. */
export interface MountOptions {
  readonly id: string;
  readonly title: string;
  /** The state parsed from the URL (with `view`), validated by `chapterParams`. */
  readonly state: Readonly<Record<string, unknown>>;
  readonly lang: Lang;
  /** The chapter's texts in `lang` (`loadTexts`). */
  readonly texts: Readonly<Record<string, string>>;
  readonly embed: boolean;
  readonly present: boolean;
  readonly play: boolean;
  readonly reducedMotion: boolean;
  /** The URL's `cam=` as given (the 3D views' cameras), or null. */
  readonly camera: string | null;
  /** Told after each change, with the URL's part of the state. */
  readonly onChange: (state: Readonly<Record<string, unknown>>) => void;
  /** Told after the student moved a 3D view's camera (read `cameras()` for the URL). */
  readonly onCamera: () => void;
  /** Notices found after mount (a `cam=` entry that names no view, say). */
  readonly onNotices: (notices: readonly Notice[]) => void;
}

export interface MountedChapter {
  readonly root: HTMLElement;
  /** Where the shell puts the chapter's tools (share, presenter mode, keys). */
  readonly tools: HTMLElement;
  /** Whether Space has something to play, and ← / → something to step. */
  readonly canPlay: boolean;
  readonly canStep: boolean;
  /** Space: stops what plays, or plays the chapter's animation. */
  playPause(): void;
  /** ← / →: the chapter's step, or t by a twentieth. */
  step(direction: 1 | -1): void;
  /** R: back to the state (and cameras) the chapter was opened with. */
  reset(): void;
  /** The chapter's defaults, cameras included. */
  resetDefaults(): void;
  /** Ctrl+Z / Ctrl+Shift+Z: a step back or forward through the student's changes. */
  undo(): void;
  redo(): void;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** Told whenever the student's changes (and so canUndo, canRedo) change; returns how to stop listening. */
  onEdit(listener: () => void): () => void;
  /** `cam=` for the cameras now (views at their own start left out), or null. */
  cameras(): string | null;
  /**
   * The language switch, in place: the chapter's texts in `lang` (`loadTexts`) and its title in it. The state, the
   * edits to undo, what plays and the 3D views stay; every sentence is rewritten and everything redrawn at once.
   */
  setLanguage(lang: Lang, texts: Readonly<Record<string, string>>, title: string): void;
  /**
   * Presenter mode, in place (the shell has set the page's class first): the 3D scenes are made again in its
   * palette, and everything is redrawn at once. The state, the edits to undo, what plays and the cameras stay.
   */
  setPresent(present: boolean): void;
  /** Every draw, now, whatever it reads (the DOM tests compare it with what the declared reads redrew). */
  redrawAll(): void;
  dispose(): void;
}

/** The chapter's texts in `lang`: only that language's file is fetched. */
export async function loadTexts(chapter: Chapter, lang: Lang): Promise<Readonly<Record<string, string>>> {
  return (await chapter.texts[lang]()).default;
}

/** The chapter's URL parameters, with `view` when it declares more than one view (first one by default). */
export function chapterParams(chapter: Chapter): readonly ParamSpec[] {
  const ids = chapter.views.map((v) => v.id);
  return ids.length > 1 ? [...chapter.params, enumParam('view', ids, ids[0]!)] : chapter.params;
}

type State = Record<string, unknown>;

/** A registered draw and the keys it reads (null: it runs whenever anything was set). */
interface Redraw {
  readonly draw: Draw<State, unknown>;
  readonly reads: ReadonlySet<string> | null;
}

export function mountChapter(chapter: Chapter, host: HTMLElement, options: MountOptions): MountedChapter {
  const { embed, reducedMotion } = options;
  // A lookup that stays the same across a language switch (setLanguage): what captured it speaks the new language.
  const live = createLiveTranslator(options.lang, options.texts);
  const { t } = live;
  const specs = chapterParams(chapter);
  const urlKeys = new Set(specs.map((s) => s.key));
  const views = chapter.views as readonly ViewDef<State, string>[];

  const withLocal = (base: State): State => (chapter.local ? { ...base, ...chapter.local(base as never) } : base);
  let state: State = withLocal({ ...options.state, playing: null, present: options.present });
  const opened = state;
  let modelOf: { state: State; model: unknown } | null = null;
  const currentModel = () => {
    if (modelOf?.state !== state) modelOf = { state, model: chapter.model(state as never) };
    return modelOf.model;
  };

  const layout = createLayout(host, {
    id: options.id,
    title: options.title,
    intro: chapter.intro.map((key) => t(key)),
    proseHeading: t(chapter.proseHeading ?? 'chapter.lookFor'),
    prose: chapter.prose.map((key) => t(key)),
    embed,
    t,
  });
  const { root } = layout;
  const publishState = createStatePublisher(root, specs, chapter.publish as never, chapter.publishReads);
  // For tools and tests, as data-state is: the views a link may name, primary first.
  root.dataset.views = views.map((v) => v.id).join(' ');
  const stage = root.querySelector<HTMLElement>('.chapter-stage')!;
  // While something plays, the formulas are typeset a few times a second, and only those in sight (see texGate.ts).
  const texGate = createTexGate(root, () => player.playing !== null);

  const draws: Redraw[] = [];
  const addDraw = (draw: Draw<State, unknown>, reads?: readonly string[]) =>
    draws.push({ draw, reads: reads ? new Set(reads) : null });
  /** The keys set since the last redraw (null: draw everything, as at mount). */
  let touched: Set<string> | null = null;
  const cleanups: (() => void)[] = [];
  let disposed = false;

  // --- The frame loop: one redraw per frame for any number of patches; the player's frames only while the view is seen.
  let frame: number | null = null;
  let dirty = false;
  let visible = false;
  const requestFrame = () => {
    if (frame === null && !disposed) frame = requestAnimationFrame(onFrame);
  };
  const player = new ChapterPlayer({
    now: () => performance.now(),
    wake: () => {
      // An animation the student asked for is worth seeing: bring the view into sight (a phone scrolled below it).
      if (visible) requestFrame();
      else stage.scrollIntoView({ block: 'nearest', behavior: reducedMotion ? 'auto' : 'smooth' });
    },
    reducedMotion,
    changed: (playing) => {
      if (state.playing !== playing) update({ playing });
    },
  });
  function onFrame(time: number) {
    frame = null;
    const more = visible && !document.hidden && player.tick(time);
    if (dirty) redraw();
    if (more) requestFrame();
  }

  // Undo: the URL's part of the state before each of the student's changes (the embed's view switch is not one).
  const history = new EditHistory<State>({ limit: 100, mergeMs: 1000 });
  const editKeys = [...urlKeys].filter((key) => key !== 'view');
  const editListeners = new Set<() => void>();
  const edited = () => editListeners.forEach((listener) => listener());
  const snapshot = (): State => Object.fromEntries(editKeys.map((key) => [key, state[key]]));
  const travel = (next: State | null) => {
    if (!next) return;
    player.stop();
    update(next);
    edited();
  };

  function update(patch: State) {
    if (disposed) return;
    const keys = Object.keys(patch);
    if (keys.length === 0) return;
    state = { ...state, ...patch };
    if (touched) for (const key of keys) touched.add(key);
    if (keys.some((key) => urlKeys.has(key))) options.onChange(urlState());
    dirty = true;
    requestFrame();
  }
  const urlState = () => Object.fromEntries([...urlKeys].map((key) => [key, state[key]]));

  /** A number parameter's range, as its URL spec gives it. */
  const rangeOf = (key: string): ParamRange => {
    const spec = numberSpec(specs, key);
    if (!spec) throw new Error(`${options.id}: “${key}” is not a number parameter`);
    return spec;
  };
  // Play: a declared parameter run from where it is to its end (or stepped, with reduced motion), or the chapter's own.
  const paramPlay = typeof chapter.play === 'object' ? (chapter.play as ParamPlay<never, never>) : null;
  const playFunction = typeof chapter.play === 'function' ? chapter.play : chapter.autoplay;
  function nudge(key: string, delta: number) {
    kit.input({ [key]: nudged(state[key] as number, delta, rangeOf(key)) });
  }
  /** Starts what Play plays (the parameter's run, or the chapter's own animation). */
  const startPlay = () => {
    if (paramPlay) runParamPlay(kit, paramPlay, rangeOf(paramPlay.key));
    else playFunction?.(kit as never);
  };
  function togglePlay() {
    // Held on a frame (the frame step): Play goes on from there.
    if (player.resume()) return;
    if (paramPlay) pressParamPlay(kit, paramPlay, rangeOf(paramPlay.key));
    else if (player.playing) kit.player.stop();
    else playFunction?.(kit as never);
  }

  // --- Views: embed mode shows the chosen one with a switch; the full page shows them all and marks the one named.
  const chapterViews = createChapterViews({
    id: options.id,
    views,
    embed,
    t,
    root,
    tools: layout.tools,
    state: () => state,
    choose: (view) => update({ view }),
  });
  const scenes = createChapterScenes(chapterViews);

  /** Every draw, now, in this frame (a switch of language or presenter mode leaves nothing half in the old one). */
  function redrawAll() {
    modelOf = null;
    touched = null;
    redraw();
  }

  function redraw() {
    dirty = false;
    texGate.frame(performance.now());
    const set = touched;
    touched = new Set();
    if (set?.size === 0) return;
    const model = currentModel();
    chapterViews.show();
    for (const { draw, reads } of draws) if (!set || !reads || readsAny(reads, set)) draw(model, state);
    publishState(model, state, set);
  }

  const kit: Kit<State, unknown, string> = {
    t,
    get lang() {
      return live.lang;
    },
    embed,
    get present() {
      return state.present as boolean;
    },
    reducedMotion,
    get state() {
      return state;
    },
    get model() {
      return currentModel();
    },
    update,
    input(patch) {
      player.stop();
      const changed = editKeys.filter((key) => key in patch && !sameData(patch[key], state[key]));
      if (changed.length > 0) history.record(snapshot(), changed, performance.now());
      update(patch);
      if (changed.length > 0) edited();
    },
    player: {
      play: (...args) => player.play(...args),
      // Stopping sets `playing` in the state: what shows it (a Stop button's label) redraws.
      stop: () => player.stop(),
      get playing() {
        return player.playing;
      },
    },
    togglePlay,
    playButton(labels) {
      const button = el('button', { type: 'button', className: 'button primary', 'data-action': 'play' });
      button.addEventListener('click', togglePlay);
      const draw = () => {
        const playing = player.playing !== null;
        const label = playing ? labels.pause : reducedMotion && labels.step ? labels.step : labels.play;
        // The labels were given at mount, maybe in the language before a switch.
        button.textContent = live.again(label);
        button.setAttribute('aria-pressed', String(playing));
      };
      draw();
      addDraw(draw, ['playing']);
      return button;
    },
    nudge,
    presets(presets, { label, pressed, attribute = 'preset', reads }) {
      const buttons = presets.map((preset) => {
        const button = el('button', { type: 'button', className: 'button', text: label(preset) });
        button.dataset[attribute] = preset.id;
        button.addEventListener('click', () =>
          kit.input(typeof preset.patch === 'function' ? preset.patch(state, currentModel()) : preset.patch),
        );
        return button;
      });
      if (pressed)
        addDraw(
          (_model, s) =>
            presets.forEach((preset, i) => buttons[i]!.setAttribute('aria-pressed', String(pressed(preset, s)))),
          reads,
        );
      return buttons;
    },
    stage: layout.views,
    view({ element, regions: parts, dispose }, draw, reads) {
      layout.views.append(element);
      for (const [id, region] of Object.entries(parts)) kit.region(id, region);
      if (dispose) cleanups.push(dispose);
      if (draw) addDraw(draw, reads);
    },
    scene(make, draw, { reads, place = (element: HTMLElement) => layout.views.append(element) } = {}) {
      const scene = scenes.add(make, place);
      if (draw) addDraw((model, s) => draw(scene.current, model, s), reads);
    },
    region: (id, element) => chapterViews.region(id, element),
    section(
      area: Area,
      title: string | null,
      build: (root: HTMLElement) => Draw<State, unknown> | void,
      sectionOptions: SectionOptions<State> = {},
    ) {
      const section = panelSection(title, sectionOptions.className);
      const target = sectionOptions.view ? (embed ? layout.views : layout[area]) : layout[area];
      target.append(section);
      if (sectionOptions.view) kit.region(sectionOptions.view, section);
      const draw = build(section);
      if (draw) addDraw(draw, sectionOptions.reads);
      return section;
    },
    draw: addDraw,
    cleanup(dispose) {
      cleanups.push(dispose);
    },
    ...boundControls({
      id: options.id,
      specs,
      t,
      state: () => state,
      input: (patch) => kit.input(patch),
      draw: addDraw,
    }),
  };

  chapter.mount(kit as never);
  // Every Play gets a speed and a frame step: after the kit's Play button, or beside the view where the chapter plays
  // from buttons of its own.
  if (paramPlay !== null || playFunction !== undefined) {
    const tools = createPlayTools(t, options.id, player, startPlay);
    const playButton = root.querySelector('[data-action="play"]');
    if (playButton) playButton.after(tools);
    else kit.section('primary', null, (section) => void section.append(tools));
  }
  const code = chapter.code as ((model: unknown, state: State) => ReturnType<NonNullable<Chapter['code']>>) | undefined;
  if (code) {
    const lensSection = (section: HTMLElement) => {
      const lens = createCodeLens(t);
      section.append(lens.element);
      return (model: unknown, s: State) => lens.update(code(model, s));
    };
    kit.section('figures', t('code.title'), lensSection, { reads: chapter.codeReads });
  }
  redraw();
  live.settle();

  // The full page shows every view; a link naming one (e.g. "open the full chapter" from an embed) is taken to it.
  chapterViews.markNamed();

  // The view is seen (or not): the player's frames, and play=1 the first time.
  let autoplayed = false;
  const observer = new IntersectionObserver((entries) => {
    visible = entries.some((entry) => entry.isIntersecting);
    if (!visible) return;
    if (!autoplayed && options.play && !reducedMotion) {
      autoplayed = true;
      if (chapter.autoplay) chapter.autoplay(kit as never);
      else if (paramPlay) runParamPlay(kit, paramPlay, rangeOf(paramPlay.key));
    }
    if (player.playing) requestFrame();
  });
  observer.observe(stage);
  const onVisibility = () => {
    if (!document.hidden && visible && player.playing) requestFrame();
  };
  document.addEventListener('visibilitychange', onVisibility);

  // --- The 3D views' cameras: as the link gave them, and told back to the shell when the student moves one.
  const cameras = chapterCameras(root, options.camera, t, options);
  cleanups.push(() => cameras.dispose());
  cleanups.push(() => scenes.dispose());

  const tParam = numberSpec(specs, 't');
  const restore = (next: State, positions: ReadonlyMap<string, CameraPosition>) => {
    player.stop();
    // A reset is a change the student can take back. Presenter mode stays as it is.
    history.record(snapshot(), editKeys, performance.now());
    update({ ...next, present: state.present });
    edited();
    cameras.set(positions);
    options.onCamera();
  };

  return {
    root,
    tools: layout.tools,
    canPlay: paramPlay !== null || playFunction !== undefined,
    canStep: chapter.step !== undefined || tParam !== undefined,
    playPause: togglePlay,
    step(direction) {
      if (chapter.step) chapter.step(kit as never, direction);
      else if (tParam) nudge('t', direction / 20);
    },
    reset: () => restore(opened, cameras.opened),
    resetDefaults() {
      const defaults = parseParams(specs, new URLSearchParams()).state as State;
      restore(withLocal({ ...defaults, view: state.view }), new Map());
    },
    cameras: () => cameras.param(),
    setPresent(present) {
      if (disposed || present === state.present) return;
      const moved = cameras.moved();
      state = { ...state, present };
      scenes.remake();
      redrawAll();
      // After the draw: a chapter that frames its picture places its cameras as it draws.
      cameras.rescan();
      cameras.place(moved);
    },
    setLanguage(lang, texts, title) {
      if (disposed || lang === live.lang) return;
      live.switchTo(lang, texts, root);
      layout.setTitle(title);
      redrawAll();
    },
    redrawAll,
    undo: () => travel(history.undo(snapshot())),
    redo: () => travel(history.redo(snapshot())),
    get canUndo() {
      return history.canUndo;
    },
    get canRedo() {
      return history.canRedo;
    },
    onEdit(listener) {
      editListeners.add(listener);
      return () => editListeners.delete(listener);
    },
    dispose() {
      player.stop();
      disposed = true;
      if (frame !== null) cancelAnimationFrame(frame);
      observer.disconnect();
      texGate.dispose();
      document.removeEventListener('visibilitychange', onVisibility);
      for (const dispose of cleanups.reverse()) dispose();
      editListeners.clear();
      root.remove();
    },
  };
}
