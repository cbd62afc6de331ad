/**
 * The keyboard's way into a keyframe track: choose a key (k₀, k₁, …), then
 * set its numbers with sliders paired with fields (generated from a spec
 * list: x, y, θ in 2D; position and Euler angles in 3D) and its time on the
 * track between its neighbours. The first and last keys stay at t = 0 and 1.
 * A chapter may add its own editor for the chosen key (the pipeline's
 * quaternion editor) in `extra`.
 */
import type { Translate } from '../i18n';
import { el } from './dom';
import { roundShown } from './format';
import { createSegmented } from './segmented';
import { createSlider, type SliderField, type SliderSpec } from './slider';
import { KEY_GAP, TIME_DECIMALS, subscripted } from '../app/track';

export interface KeyEditorLabels {
  /** The chooser's legend. */
  readonly choose: string;
  /** The time slider's label, for the chosen key's name. */
  readonly time: (name: string) => string;
  /** Said instead of a time slider for the first and the last key. */
  readonly firstTime: string;
  readonly lastTime: string;
}

export interface KeyEditorOptions {
  readonly t: Translate;
  /** Unique within the page: names the chooser's radio group. */
  readonly name: string;
  readonly labels: KeyEditorLabels;
  /** One slider per component of a key (its `key` names the field for tests); none for a chapter with its own editor in `extra`. */
  readonly fields?: readonly SliderSpec[];
  readonly onChoose: (index: number) => void;
  readonly onValue?: (index: number, component: number, value: number) => void;
  readonly onTime: (index: number, time: number) => void;
}

export interface KeyEditorState {
  readonly keys: readonly (readonly number[])[];
  readonly times: readonly number[];
  readonly chosen: number;
}

export function createKeyEditor({ t, name, labels, fields = [], onChoose, onValue, onTime }: KeyEditorOptions) {
  const chooser = el('div', { className: 'key-chooser' });
  const extra = el('div', { className: 'key-extra' });
  const sliders = el('div', { className: 'key-fields' });
  const timeBox = el('div', { className: 'key-time' });
  const element = el('div', { className: 'key-editor' }, chooser, sliders, extra, timeBox);

  let chosen = 0;
  const values: SliderField[] = fields.map((spec, c) => {
    const field = createSlider(spec, 0, (v) => onValue?.(chosen, c, v), t);
    sliders.append(field.element);
    return field;
  });

  let choice: ReturnType<typeof createSegmented<string>> | null = null;
  let count = -1;
  // The time slider's range is the room between the chosen key's neighbours: made again when that changes.
  let timeRange = '';
  let timeField: SliderField | null = null;

  /** The last state given: a time slider kept while it had the focus is made afresh from it once the focus leaves. */
  let latest: KeyEditorState | null = null;
  let kept = false;

  function update(state: KeyEditorState, focused: boolean) {
    latest = state;
    chosen = state.chosen;
    if (state.keys.length !== count) {
      count = state.keys.length;
      const choices = state.keys.map((_, i) => ({ value: String(i), label: subscripted('k', i) }));
      choice = createSegmented(labels.choose, choices, String(chosen), (v) => onChoose(Number(v)), name);
      chooser.replaceChildren(choice.element);
    }
    choice?.set(String(chosen));
    values.forEach((field, c) => field.set(state.keys[chosen]![c]!));

    const { times } = state;
    const last = times.length - 1;
    const range =
      chosen === 0 || chosen === last ? `end ${chosen === 0}` : `${chosen} ${times[chosen - 1]} ${times[chosen + 1]}`;
    // The field being typed in stays, for the key it belongs to, until the focus leaves it.
    kept = range !== timeRange && focused;
    if (kept) return;
    if (range !== timeRange) {
      timeRange = range;
      timeField = null;
      if (chosen === 0 || chosen === last) {
        // Where the other keys have their time slider: the time's name and why it does not move.
        timeBox.replaceChildren(
          el(
            'div',
            { className: 'key-time-fixed' },
            el('span', { className: 'key-time-name', text: labels.time(subscripted('k', chosen)) }),
            el('p', { className: 'hint', text: chosen === 0 ? labels.firstTime : labels.lastTime }),
          ),
        );
      } else {
        const index = chosen;
        const spec: SliderSpec = {
          key: 'key-time',
          label: labels.time(subscripted('k', index)),
          min: roundShown(times[index - 1]! + KEY_GAP, TIME_DECIMALS),
          max: roundShown(times[index + 1]! - KEY_GAP, TIME_DECIMALS),
          step: KEY_GAP,
          decimals: TIME_DECIMALS,
        };
        timeField = createSlider(spec, times[index]!, (v) => onTime(index, v), t);
        timeBox.replaceChildren(timeField.element);
      }
    }
    timeField?.set(times[chosen]!);
  }
  timeBox.addEventListener('focusout', (event) => {
    if (kept && latest && !timeBox.contains(event.relatedTarget as Node | null)) update(latest, false);
  });

  return {
    element,
    /** Where a chapter puts its own editor of the chosen key. */
    extra,
    update: (state: KeyEditorState) => update(state, timeBox.contains(document.activeElement)),
  };
}
