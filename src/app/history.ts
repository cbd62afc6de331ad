/**
 * A chapter's edits, for undo and redo (Ctrl+Z, Ctrl+Shift+Z and the two tools): every change the student makes
 * is a patch of the state, so a step back is the state before it. A run of changes to the same parameters close
 * together (a slider dragged, a number typed key by key) is one step. Pure, so that it is unit-tested; the runtime
 * records and restores the URL's part of the state with it.
 */

export interface HistoryOptions {
  /** How many steps back are kept. */
  readonly limit: number;
  /** Changes to the same parameters less than this many ms apart are one step. */
  readonly mergeMs: number;
}

interface Step<S> {
  /** The state before the step. */
  readonly before: S;
  /** Which parameters it changed, sorted and joined. */
  readonly keys: string;
  /** When it last changed, in ms. */
  at: number;
}

export class EditHistory<S> {
  private readonly past: Step<S>[] = [];
  private readonly future: S[] = [];

  constructor(private readonly options: HistoryOptions) {}

  /** Before the student changes `keys` at time `at` (ms): remembers `before`, or extends the step it continues. */
  record(before: S, keys: readonly string[], at: number): void {
    const signature = [...keys].sort().join(',');
    const last = this.past.at(-1);
    this.future.length = 0;
    if (last && last.keys === signature && at - last.at < this.options.mergeMs) {
      last.at = at;
      return;
    }
    this.past.push({ before, keys: signature, at });
    if (this.past.length > this.options.limit) this.past.shift();
  }

  /** The state to go back to from `current`, or null when there is none; `current` can be redone. */
  undo(current: S): S | null {
    const step = this.past.pop();
    if (!step) return null;
    this.future.push(current);
    return step.before;
  }

  /** The state to go forward to from `current`, or null; `current` can be undone again. */
  redo(current: S): S | null {
    const next = this.future.pop();
    if (next === undefined) return null;
    // Not merged with what comes next: a redone step is a step of its own.
    this.past.push({ before: current, keys: '', at: Number.NEGATIVE_INFINITY });
    return next;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }
}
