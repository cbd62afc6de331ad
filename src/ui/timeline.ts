/**
 * What the keyframe chapters share on screen about time: an SVG timeline (the
 * keys as dots, the in-between frames as ticks, the sampled times as marks, the
 * current segment and a draggable t), and the track's buttons and key-spacing
 * line. The track's state and the changes an animator makes to it are pure, in
 * app/track.ts.
 *
 * The timeline is drawn in percentages of its width, so it needs no resize
 * observer and keys stay round at any width. Its pointer input (scrub t, pick a
 * key, drag it along the track) has keyboard equivalents in every chapter:
 * the t slider, the step buttons and the key's own fields.
 */
import type { KeysParam } from '../app/params';
import {
  KEY_DRAG_GAP,
  TIME_DECIMALS,
  TIME_TOLERANCE,
  addKeyPatch,
  keyTimePatch,
  keyTimesOf,
  removeKeyPatch,
  subscripted,
  type KeyframeState,
} from '../app/track';
import { stepTime } from '../math/keyframes';
import { el, listen } from './dom';
import { fmt, roundShown } from './format';
import { FINGER_RADIUS_PX, svg } from './svg';
import './timeline.css';

/** The texts of the track's buttons, in the chapter's language. */
export interface TrackControlLabels {
  readonly prevKey: string;
  readonly nextKey: string;
  /** Stepping to the previous/next in-between frame or sample. */
  readonly prevStep: string;
  readonly nextStep: string;
  readonly addKey: string;
  /** "Remove k₁", for the chosen key's name. */
  readonly removeKey: (name: string) => string;
  /** Why no key can go in at t now. */
  readonly full: string;
  readonly atKey: string;
  /** Why the chosen key cannot be taken out. */
  readonly fewest: string;
}

export interface TrackControlsOptions {
  readonly labels: TrackControlLabels;
  /** The chapter's Play button (the kit's: it plays t, or steps it with reduced motion, as Space does). */
  readonly play: HTMLButtonElement;
  /** The student sent t here (a step). */
  readonly onSeek: (t: number) => void;
  readonly onAddKey: () => void;
  readonly onRemoveKey: () => void;
}

/** What the track's buttons show. */
export interface TrackControlsState {
  readonly t: number;
  readonly times: readonly number[];
  /** The frames or samples the step buttons go to. */
  readonly steps: readonly number[];
  readonly addBlock: 'full' | 'atKey' | null;
  readonly canRemove: boolean;
  readonly chosenName: string;
}

/** What a keyframe chapter's kit gives its track controls (see keyTrackControls). */
export interface KeyTrackHost {
  readonly state: KeyframeState;
  input(patch: Partial<KeyframeState>): void;
  playButton(labels: { readonly play: string; readonly pause: string; readonly step?: string }): HTMLButtonElement;
}

/** What a keyframe chapter's model tells its track controls. */
export interface KeyTrackModel {
  readonly times: readonly number[];
  readonly addBlock: 'full' | 'atKey' | null;
  readonly chosen: number;
}

/**
 * A keyframe chapter's track controls: the labels are its own texts `<ns>.play`, `<ns>.pause`, `<ns>.step`
 * (Play with reduced motion), `<ns>.prevKey`,
 * `<ns>.nextKey`, `<ns>.prev<Step>` / `<ns>.next<Step>` (Step: Frame or Sample), `<ns>.addKey`, `<ns>.removeKey`
 * ({key}), `<ns>.full` ({max}), `<ns>.atKey` and `<ns>.fewest` ({min}); a key goes in at t with the values
 * `current()` gives, and the chosen key comes out, within the limits of `spec`.
 */
export function keyTrackControls(
  kit: KeyTrackHost,
  text: (key: string, vars?: Readonly<Record<string, string | number>>) => string,
  {
    ns,
    step,
    spec,
    current,
  }: { ns: string; step: 'Frame' | 'Sample'; spec: KeysParam; current: () => readonly number[] },
): { element: HTMLElement; update(model: KeyTrackModel, state: KeyframeState, steps: readonly number[]): void } {
  const label = (name: string, vars?: Readonly<Record<string, string | number>>) => text(`${ns}.${name}`, vars);
  const controls = createTrackControls({
    // Read when shown, so that they speak the language of the page then (it may switch in place).
    labels: {
      get prevKey() {
        return label('prevKey');
      },
      get nextKey() {
        return label('nextKey');
      },
      get prevStep() {
        return label(`prev${step}`);
      },
      get nextStep() {
        return label(`next${step}`);
      },
      get addKey() {
        return label('addKey');
      },
      removeKey: (key) => label('removeKey', { key }),
      get full() {
        return label('full', { max: spec.maxKeys });
      },
      get atKey() {
        return label('atKey');
      },
      get fewest() {
        return label('fewest', { min: spec.minKeys });
      },
    },
    play: kit.playButton({ play: label('play'), pause: label('pause'), step: label('step') }),
    onSeek: (time) => kit.input({ t: time }),
    onAddKey: () => {
      const patch = addKeyPatch(kit.state, current(), spec);
      if (patch) kit.input(patch);
    },
    onRemoveKey: () => {
      const patch = removeKeyPatch(kit.state, spec);
      if (patch) kit.input(patch);
    },
  });
  return {
    element: controls.element,
    update: (model, state, steps) =>
      controls.update({
        t: state.t,
        times: model.times,
        steps,
        addBlock: model.addBlock,
        canRemove: state.keys.length > spec.minKeys,
        chosenName: subscripted('k', model.chosen),
      }),
  };
}

/**
 * A keyframe chapter's line on the keys' spacing — `<ns>.spacing.even` or `<ns>.spacing.own` ({times}) — with
 * `<ns>.even`, the button that spaces them evenly again (shown only when they have their own times).
 */
export function keySpacing(
  kit: Pick<KeyTrackHost, 'input'>,
  text: (key: string, vars?: Readonly<Record<string, string | number>>) => string,
  ns: string,
): { element: HTMLElement; update(times: readonly number[], own: boolean): void } {
  const spacing = el('p', { className: 'hint', 'data-readout': 'spacing' });
  const even = el('button', {
    type: 'button',
    className: 'button',
    'data-action': 'even-times',
    text: text(`${ns}.even`),
  });
  even.addEventListener('click', () => kit.input({ times: null }));
  return {
    element: el('div', { className: 'panel-row' }, spacing, even),
    update(times, own) {
      spacing.textContent = text(`${ns}.spacing.${own ? 'own' : 'even'}`, {
        times: times.map((v) => fmt(v)).join(', '),
      });
      even.hidden = !own;
    },
  };
}

/**
 * The buttons that drive a track, built from data: play, to the previous or
 * next key, to the previous or next frame (or sample), a key in at t, the
 * chosen key out; with a line saying why a key cannot go in or out.
 */
export function createTrackControls({ labels, play, onSeek, onAddKey, onRemoveKey }: TrackControlsOptions) {
  let shown: TrackControlsState | null = null;
  const target = (list: (s: TrackControlsState) => readonly number[], direction: 1 | -1) => () => {
    const next = shown && stepTime(list(shown), shown.t, direction, TIME_TOLERANCE);
    if (next !== null && next !== undefined) onSeek(roundShown(next, TIME_DECIMALS));
  };
  const specs = [
    { action: 'prev-key', text: labels.prevKey, run: target((s) => s.times, -1) },
    { action: 'prev-step', text: labels.prevStep, run: target((s) => s.steps, -1) },
    { action: 'next-step', text: labels.nextStep, run: target((s) => s.steps, 1) },
    { action: 'next-key', text: labels.nextKey, run: target((s) => s.times, 1) },
  ] as const;
  const button = (action: string, text = '', primary = false) =>
    el('button', { type: 'button', className: primary ? 'button primary' : 'button', 'data-action': action, text });
  const buttons = new Map<string, HTMLButtonElement>();
  const steps = el('div', { className: 'panel-row track-steps' }, play);
  for (const spec of specs) {
    const b = button(spec.action, spec.text);
    b.addEventListener('click', spec.run);
    buttons.set(spec.action, b);
    steps.append(b);
  }
  const add = button('add-key', labels.addKey);
  const remove = button('remove-key');
  add.addEventListener('click', onAddKey);
  remove.addEventListener('click', onRemoveKey);
  const why = el('p', { className: 'hint track-why', 'aria-live': 'polite' });
  const element = el(
    'div',
    { className: 'track-controls' },
    steps,
    el('div', { className: 'panel-row track-keys' }, add, remove),
    why,
  );

  return {
    element,
    update(state: TrackControlsState) {
      shown = state;
      const can = (list: readonly number[], direction: 1 | -1) =>
        stepTime(list, state.t, direction, TIME_TOLERANCE) !== null;
      buttons.get('prev-key')!.disabled = !can(state.times, -1);
      buttons.get('next-key')!.disabled = !can(state.times, 1);
      buttons.get('prev-step')!.disabled = !can(state.steps, -1);
      buttons.get('next-step')!.disabled = !can(state.steps, 1);
      add.disabled = state.addBlock !== null;
      remove.disabled = !state.canRemove;
      remove.textContent = labels.removeKey(state.chosenName);
      const reasons = [
        state.addBlock === 'full' ? labels.full : state.addBlock === 'atKey' ? labels.atKey : '',
        state.canRemove ? '' : labels.fewest,
      ];
      why.textContent = reasons.filter(Boolean).join(' ');
    },
  };
}

/** What the timeline shows. */
export interface TimelineMarks {
  /** Key times, 0 to 1. */
  readonly times: readonly number[];
  readonly t: number;
  /** The current segment (between key `segment` and the next), highlighted. */
  readonly segment: number;
  /** The chosen key, ringed. */
  readonly chosen: number;
  /** The in-between frames, as ticks (null: none drawn). */
  readonly frames: readonly number[] | null;
  /** Sampled times, as marks above the track (null: none). */
  readonly samples: readonly number[] | null;
}

/** The marks a keyframe chapter's timeline shows: its keys, segment and chosen key from the model, t, and its ticks. */
export function trackMarks(
  model: KeyTrackModel & { readonly segment: { readonly index: number } },
  t: number,
  ticks: { readonly frames?: readonly number[]; readonly samples?: readonly number[] },
): TimelineMarks {
  return {
    times: model.times,
    t,
    segment: model.segment.index,
    chosen: model.chosen,
    frames: ticks.frames ?? null,
    samples: ticks.samples ?? null,
  };
}

export interface TimelineOptions {
  /** The timeline's accessible name. */
  readonly label: string;
  /** A key's name under its dot, e.g. "k₀". */
  readonly keyName: (index: number) => string;
  /** The student scrubbed t (rounded as the URL writes it; snapped to a key nearby). */
  readonly onScrub: (t: number) => void;
  /** The student pressed on key `index`: it is chosen, and t goes to it. */
  readonly onKey: (index: number) => void;
  /** The student dragged key `index` along the track to `time` (inner keys only). */
  readonly onKeyTime: (index: number, time: number) => void;
}

export interface Timeline {
  readonly element: HTMLElement;
  update(marks: TimelineMarks): void;
  dispose(): void;
}

/** Scrubbing within this many pixels of a key lands on the key. */
const SNAP_PIXELS = 7;
const TRACK_Y = 24;
const pct = (t: number) => `${(100 * Math.min(1, Math.max(0, t))).toFixed(3)}%`;

/**
 * A keyframe chapter's timeline, wired to its kit: scrubbing sets t, a key's mark chooses it and goes to its
 * time, and dragging a key's mark moves its time, carrying t with it so that its pose stays the one shown.
 */
export function createKeyTimeline(
  kit: KeyTrackHost & { readonly model: { readonly times: readonly number[] } },
  label: string,
): Timeline {
  return createTimeline({
    label,
    keyName: (index) => subscripted('k', index),
    onScrub: (time) => kit.input({ t: time }),
    onKey: (index) => kit.input({ key: index, t: kit.model.times[index]! }),
    onKeyTime: (index, time) => {
      const patch = keyTimePatch(kit.state, index, time, KEY_DRAG_GAP);
      kit.input({ ...patch, t: keyTimesOf({ keys: kit.state.keys, ...patch })[index]! });
    },
  });
}

export function createTimeline(options: TimelineOptions): Timeline {
  const root = svg('svg', { class: 'timeline-svg', role: 'img', 'aria-label': options.label });
  const track = svg('line', { x1: '0%', x2: '100%', y1: TRACK_Y, y2: TRACK_Y, class: 'timeline-track' });
  const segment = svg('line', { y1: TRACK_Y, y2: TRACK_Y, class: 'timeline-segment' });
  const frames = svg('g', { class: 'timeline-frames' });
  const samples = svg('g', { class: 'timeline-samples' });
  const keys = svg('g', { class: 'timeline-keys' });
  const head = svg('line', { y1: TRACK_Y - 19, y2: TRACK_Y + 10, class: 'timeline-head' });
  const knob = svg('circle', { cy: TRACK_Y - 19, r: 5, class: 'timeline-knob' });
  root.append(track, frames, segment, samples, head, keys, knob);
  const element = document.createElement('div');
  element.className = 'timeline';
  element.append(root);

  let current: TimelineMarks | null = null;
  let drawnFrames: readonly number[] | null | undefined;
  let drawnSamples: readonly number[] | null | undefined;
  let drawnKeys = '';
  let drag: { kind: 'scrub' } | { kind: 'key'; index: number } | null = null;

  const timeAt = (event: PointerEvent): number => {
    const rect = root.getBoundingClientRect();
    return rect.width > 0 ? Math.min(1, Math.max(0, (event.clientX - rect.left) / rect.width)) : 0;
  };
  const snapped = (t: number): number => {
    const width = root.getBoundingClientRect().width;
    const near = current?.times.find((time) => Math.abs(time - t) * width <= SNAP_PIXELS);
    return roundShown(near ?? t, TIME_DECIMALS);
  };

  const onDown = (event: PointerEvent) => {
    if (!current || event.button > 0) return;
    const hit = (event.target as Element).closest('[data-key]');
    root.setPointerCapture?.(event.pointerId);
    event.preventDefault();
    if (hit) {
      const index = Number(hit.getAttribute('data-key'));
      options.onKey(index);
      drag = index > 0 && index < current.times.length - 1 ? { kind: 'key', index } : null;
      return;
    }
    drag = { kind: 'scrub' };
    options.onScrub(snapped(timeAt(event)));
  };
  const onMove = (event: PointerEvent) => {
    if (!drag) return;
    if (drag.kind === 'scrub') options.onScrub(snapped(timeAt(event)));
    else options.onKeyTime(drag.index, timeAt(event));
  };
  const onUp = () => {
    drag = null;
  };
  const stopListening = listen(root, {
    pointerdown: onDown,
    pointermove: onMove,
    pointerup: onUp,
    pointercancel: onUp,
  });

  const ticks = (list: readonly number[], y1: number, y2: number, cls: string) =>
    list.map((time) => svg('line', { x1: pct(time), x2: pct(time), y1, y2, class: cls }));

  return {
    element,
    update(marks) {
      current = marks;
      if (marks.frames !== drawnFrames) {
        drawnFrames = marks.frames;
        frames.replaceChildren(...ticks(marks.frames ?? [], TRACK_Y - 6, TRACK_Y + 6, 'timeline-frame'));
      }
      if (marks.samples !== drawnSamples) {
        drawnSamples = marks.samples;
        samples.replaceChildren(
          ...(marks.samples ?? []).map((time) =>
            svg('circle', { cx: pct(time), cy: TRACK_Y - 12, r: 3.5, class: 'timeline-sample' }),
          ),
        );
      }
      const { times } = marks;
      segment.setAttribute('x1', pct(times[marks.segment] ?? 0));
      segment.setAttribute('x2', pct(times[marks.segment + 1] ?? 1));
      head.setAttribute('x1', pct(marks.t));
      head.setAttribute('x2', pct(marks.t));
      knob.setAttribute('cx', pct(marks.t));
      // The keys are drawn again only when they, the segment or the chosen key change (not as t plays).
      const keysShown = `${times.join(' ')}|${marks.segment}|${marks.chosen}`;
      if (keysShown === drawnKeys) return;
      drawnKeys = keysShown;
      keys.replaceChildren(
        ...times.flatMap((time, i) => {
          const inSegment = i === marks.segment || i === marks.segment + 1;
          const cls = `timeline-key${inSegment ? ' in-segment' : ''}${i === marks.chosen ? ' chosen' : ''}`;
          return [
            svg('circle', { cx: pct(time), cy: TRACK_Y, r: 7, class: cls, 'data-key': i, 'data-time': fmt(time) }),
            // A bigger, invisible target around each dot: 44 px across, a finger's width.
            svg('circle', {
              cx: pct(time),
              cy: TRACK_Y,
              r: FINGER_RADIUS_PX,
              class: 'timeline-key-target',
              'data-key': i,
            }),
            svg('text', {
              x: pct(time),
              y: TRACK_Y + 23,
              class: 'timeline-key-name',
              'text-anchor': 'middle',
              text: options.keyName(i),
            }),
          ];
        }),
      );
    },
    dispose() {
      stopListening();
      element.remove();
    },
  };
}
