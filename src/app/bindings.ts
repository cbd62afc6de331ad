/**
 * The kit's bound controls: sliders, a choice, checkboxes, a checkbox and the quaternion editor, each bound to a
 * state key — a student's change goes in as input, and every redraw shows the state's value again. The runtime
 * spreads them into the kit it gives a chapter.
 */
import type { Translate } from '../i18n';
import type { Quat } from '../math/quaternion';
import { createQuatEditor, type QuatEditMode } from '../ui/quatEditor';
import { createSegmented } from '../ui/segmented';
import { createSlider } from '../ui/slider';
import { createToggles } from '../ui/toggles';
import type { Draw, Kit } from './chapter';
import { numberSpec, type ParamSpec } from './params';

type State = Record<string, unknown>;

export interface BindingHost {
  /** The chapter's id, for the controls' ids. */
  readonly id: string;
  readonly specs: readonly ParamSpec[];
  readonly t: Translate<string>;
  /** The state now. */
  readonly state: () => State;
  readonly input: (patch: State) => void;
  /** Registers how a control redraws, and the state keys it reads (it runs only when one of them changed). */
  readonly draw: (draw: Draw<State, unknown>, reads: readonly string[]) => void;
}

export function boundControls(
  host: BindingHost,
): Pick<Kit<State, unknown, string>, 'sliders' | 'choice' | 'checkbox' | 'quatEditor' | 'toggles'> {
  return {
    sliders(container, sliderSpecs) {
      for (const spec of sliderSpecs) {
        const range = numberSpec(host.specs, spec.key);
        const field = createSlider(
          { decimals: range?.decimals, ...spec, min: spec.min ?? range?.min ?? 0, max: spec.max ?? range?.max ?? 1 },
          host.state()[spec.key] as number,
          (value) => host.input({ ...spec.also, [spec.key]: value }),
          host.t,
        );
        container.append(field.element);
        host.draw((_model, s) => field.set(s[spec.key] as number), [spec.key]);
      }
    },
    choice(container, key, legend, choices, choiceOptions = {}) {
      const control = createSegmented(
        legend,
        choices,
        host.state()[key] as string,
        (value) => host.input({ [key]: value }),
        `${host.id}-${String(key)}`,
      );
      if (choiceOptions.legendHidden) control.element.querySelector('legend')?.classList.add('visually-hidden');
      container.append(control.element);
      host.draw((_model, s) => control.set(s[key] as string), [key]);
      return control.element;
    },
    checkbox(container, key, label, checkboxOptions = {}) {
      const control = createToggles(
        label,
        [{ value: 'on', label, hint: checkboxOptions.hint }],
        host.state()[key] ? ['on'] : [],
        (values) => host.input({ [key]: values.includes('on') }),
        `${host.id}-${String(key)}`,
      );
      // The label says it; a legend with the same words would be read twice.
      control.element.querySelector('legend')?.classList.add('visually-hidden');
      container.append(control.element);
      host.draw((_model, s) => control.set(s[key] ? ['on'] : []), [key]);
      return control.element;
    },
    quatEditor(container, key, { name, modeKey, patch }) {
      let shown = host.state()[key] as Quat;
      const editor = createQuatEditor({
        name,
        value: shown,
        t: host.t,
        mode: modeKey ? (host.state()[modeKey] as QuatEditMode) : undefined,
        onMode: modeKey ? (mode) => host.input({ [modeKey]: mode }) : undefined,
        onChange: (value) => {
          shown = value;
          host.input(patch ? patch(value) : { [key]: value });
        },
      });
      container.append(editor.element);
      host.draw(
        (_model, s) => {
          if (modeKey) editor.setMode(s[modeKey] as QuatEditMode);
          if (s[key] === shown) return;
          shown = s[key] as Quat;
          editor.set(shown);
        },
        modeKey ? [key, modeKey] : [key],
      );
    },
    toggles(container, key, legend, toggleSpecs) {
      const control = createToggles(
        legend,
        toggleSpecs,
        host.state()[key] as readonly string[],
        (values) => host.input({ [key]: values }),
        `${host.id}-${key}`,
      );
      container.append(control.element);
      host.draw((_model, s) => control.set(s[key] as readonly string[]), [key]);
      return control.element;
    },
  };
}
