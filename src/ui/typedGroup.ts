/**
 * The field rule for a value typed in several fields (a quaternion, a vector, a matrix): it applies on Enter, and
 * when the focus leaves the group (Tab from one of its fields to the next does not apply it, so that a value half
 * typed is never normalized or checked under the student's hands); with `live`, a good value also applies while it
 * is typed. Until it applies the group is marked pending (`data-pending`, and the note says how to apply). A value
 * that is not good yet (a zero axis half way through typing 0, 0, 1) stays in the fields as typed, with its message:
 * the fields are never rewritten, and the last applied value stays in use.
 */
import type { Translate } from '../i18n';

export type GroupReading<V> = { readonly value: V } | { readonly problem: string };

export interface TypedGroupOptions<V> {
  /** The group: focus leaving it applies the value. */
  readonly root: HTMLElement;
  readonly inputs: readonly HTMLInputElement[];
  /** The value the fields make, or what is wrong with it (said in the message). */
  readonly read: () => GroupReading<V>;
  /** Puts the value in the state: `committed` on Enter or leaving the group, not while it is typed (`live`). */
  readonly apply: (value: V, committed: boolean) => void;
  /** Told whether the fields hold a problem now (to mark them `aria-invalid`). */
  readonly invalid?: (problem: boolean) => void;
  /** Where the group's messages go (its own notes too: the group clears it when it applies). */
  readonly message: HTMLElement;
  /** What the message adds after a problem: that the last applied value stays (e.g. “Kept q = …”), unless it says so. */
  readonly kept?: () => string;
  /** Apply good values while they are typed (a vector the view follows). */
  readonly live?: boolean;
  readonly t: Translate;
}

export interface TypedGroup {
  /** Whether a field was typed in since the value last applied or came from elsewhere. */
  readonly edited: boolean;
  /** Applies what the fields hold now (Enter, leaving the group, an Apply button). */
  commit(): void;
  /** A value came from elsewhere and is shown: nothing is pending any more. */
  settle(): void;
}

export function typedGroup<V>(options: TypedGroupOptions<V>): TypedGroup {
  const { root, inputs, read, apply, message, kept, live = false, t, invalid } = options;
  let edited = false;
  const pending = (on: boolean) => {
    if (on) root.dataset.pending = 'true';
    else delete root.dataset.pending;
  };
  const commit = () => {
    if (!edited) return;
    const reading = read();
    if ('value' in reading) {
      edited = false;
      pending(false);
      message.textContent = '';
      invalid?.(false);
      apply(reading.value, true);
      return;
    }
    message.textContent = kept ? `${reading.problem} ${kept()}` : reading.problem;
    invalid?.(true);
  };
  for (const input of inputs) {
    input.addEventListener('input', () => {
      edited = true;
      pending(true);
      if (!live) {
        message.textContent = t('field.pending');
        return;
      }
      const reading = read();
      if ('value' in reading) {
        pending(false);
        message.textContent = '';
        invalid?.(false);
        apply(reading.value, false);
      }
    });
    input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') commit();
    });
  }
  root.addEventListener('focusout', (event) => {
    const next = event.relatedTarget;
    if (!(next instanceof Node && root.contains(next))) commit();
  });
  return {
    get edited() {
      return edited;
    },
    commit,
    settle() {
      edited = false;
      pending(false);
      invalid?.(false);
    },
  };
}
