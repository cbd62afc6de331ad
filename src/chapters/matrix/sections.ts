/**
 * The matrix chapter's controls: the examples beside the view, the rotation
 * q (Euler angles, axis and angle, or components), a typed 3×3 matrix with
 * its check, and the notice about a link whose matrix was not used. Each
 * builds its elements once and redraws from the model and the state; the
 * four figures are figures.ts.
 */
import { formatUrlNumber } from '../../app/params';
import type { Translate } from '../../i18n';
import { el, nextId, numberField } from '../../ui/dom';
import { fmt, fmtPow10 } from '../../ui/format';
import { createSignFlip } from '../../ui/slider';
import {
  ENTRIES,
  halfTurnExamplePatch,
  LECTURE_Q,
  MATRIX_DECIMALS,
  NEAR_HALF_TURN_DEGREES,
  parseTypedMatrix,
  quatPatch,
  TYPED_TOLERANCE,
  typedPatch,
  type MatrixKit,
  type TypedNote,
  type TypedProblem,
} from './model';
import type { MatrixKey } from './text.en';

/** m₁₁ … m₃₃, as the lecture writes the entries. */
export const entryName = (rc: string): string => `m${subscript(rc[0]!)}${subscript(rc[1]!)}`;
const subscript = (digit: string) => '₀₁₂₃₄₅₆₇₈₉'[Number(digit)]!;

/** Beside the view: the lecture's rotation, and the two half turns where the lecture's way back breaks (the sweep goes there too). */
export function examplesSection(kit: MatrixKit): void {
  const { t } = kit;
  kit.section('primary', t('matrix.examples'), (root) => {
    const examples = [
      { id: 'lecture', label: 'lecture', patch: quatPatch(LECTURE_Q) },
      { id: 'near-half-turn', label: 'near', patch: halfTurnExamplePatch(NEAR_HALF_TURN_DEGREES, '6') },
      { id: 'half-turn', label: 'half', patch: halfTurnExamplePatch(180) },
    ] as const;
    const buttons = kit.presets(examples, {
      label: (example) => t(`matrix.example.${example.label}`),
      attribute: 'action',
    });
    const list = el('ul', { className: 'matrix-examples' });
    examples.forEach((example, i) =>
      list.append(
        el('li', {}, buttons[i]!, el('span', { className: 'hint', text: t(`matrix.example.${example.label}Hint`) })),
      ),
    );
    root.append(list);
  });
}

/** q by Euler angles, axis and angle, or components (the editor's own fields; it shows a q set elsewhere). */
export function rotationSection(kit: MatrixKit): void {
  const { t } = kit;
  kit.section('panel', t('matrix.input.heading'), (root) => {
    kit.quatEditor(root, 'q', { name: 'q', modeKey: 'mode', patch: quatPatch });
  });
}

/** Nine typed numbers, checked as a rotation on Apply; what is wrong is said, and the last rotation stays. */
export function typedMatrixSection(kit: MatrixKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('matrix.typed.heading'),
    (root) => {
      const form = el('form', { className: 'matrix-typed', noValidate: true });
      const grid = el('div', {
        className: 'matrix-typed-grid',
        role: 'group',
        'aria-label': t('matrix.typed.heading'),
      });
      const fields = ENTRIES.map((rc) => {
        const id = nextId(`matrix-m${rc}`);
        const input = numberField(id, {
          'data-entry': rc,
          'aria-label': t('matrix.typed.entry', { row: rc[0]!, col: rc[1]! }),
        });
        grid.append(
          el(
            'span',
            { className: 'matrix-typed-cell' },
            el('label', { for: id, text: entryName(rc), 'aria-hidden': 'true' }),
            input,
            // A phone's decimal keypad has no minus key; the matrix is applied with its button, as typed.
            createSignFlip(input, t, () => undefined),
          ),
        );
        return input;
      });
      const apply = el('button', {
        type: 'submit',
        className: 'button primary',
        text: t('matrix.typed.apply'),
        'data-action': 'apply-matrix',
      });
      const reset = el('button', {
        type: 'button',
        className: 'button',
        text: t('matrix.typed.reset'),
        'data-action': 'reset-matrix',
      });
      const message = el('p', { className: 'typed-message', 'aria-live': 'polite' });
      form.append(grid, el('div', { className: 'panel-row' }, apply, reset));
      root.append(el('p', { className: 'hint', text: t('matrix.typed.hint') }), form, message);
      form.addEventListener('submit', (event) => {
        event.preventDefault();
        kit.input(typedPatch(parseTypedMatrix(fields.map((f) => f.value))));
      });
      reset.addEventListener('click', () => kit.input({ typedNote: null, typedFields: [...kit.model.source3] }));

      // A field being typed in is not rewritten; it shows the new number when it is left.
      const pending = new Map<HTMLInputElement, string>();
      for (const field of fields) {
        field.addEventListener('input', () => pending.delete(field));
        field.addEventListener('blur', () => {
          const text = pending.get(field);
          pending.delete(field);
          if (text !== undefined) field.value = text;
        });
      }
      let filled: readonly number[] | null = null;
      return (_model, state) => {
        if (state.typedFields !== filled) {
          filled = state.typedFields;
          fields.forEach((field, k) => {
            const text = formatUrlNumber(state.typedFields[k]!, MATRIX_DECIMALS);
            if (document.activeElement === field) pending.set(field, text);
            else field.value = text;
          });
        }
        const note = state.typedNote && noteMessage(t, state.typedNote);
        message.textContent = note?.text ?? '';
        if (note) message.dataset.kind = note.kind;
        else delete message.dataset.kind;
      };
    },
    // Focus is read only when typedFields is new: a field in focus then gets its number on blur (its listener).
    { reads: ['typedFields', 'typedNote'] },
  );
}

/** Over the view: the link's matrix m was not a rotation, so q is shown instead (it stays until the chapter is left). */
export function linkNotice(kit: MatrixKit): void {
  const { link } = kit.state;
  if (!link || link.kind === 'rotation') return;
  kit.stage.append(
    el('p', {
      className: 'matrix-link-notice',
      role: 'status',
      text: `${problemText(kit.t, link)} ${kit.t('matrix.typed.fromLink')}`,
    }),
  );
}

/** The sentence under the typed matrix, and its kind (`ok`, or what is wrong) for the styles. */
function noteMessage(t: Translate<MatrixKey>, note: TypedNote): { kind: string; text: string } {
  switch (note.kind) {
    case 'applied':
      return {
        kind: 'ok',
        text: t('matrix.typed.applied', {
          error: fmtPow10(note.check.orthonormalError),
          det: fmt(note.check.determinant, 6),
          change: fmtPow10(note.check.largestChange),
        }),
      };
    case 'active':
      return { kind: 'ok', text: t('matrix.typed.active') };
    case 'kept':
      return { kind: note.check.kind, text: `${problemText(t, note.check)} ${t('matrix.typed.kept')}` };
    case 'fromLink':
      return { kind: note.check.kind, text: `${problemText(t, note.check)} ${t('matrix.typed.fromLink')}` };
  }
}

/** What is wrong with a typed matrix, with its numbers. */
function problemText(t: Translate<MatrixKey>, problem: TypedProblem): string {
  switch (problem.kind) {
    case 'notNumber':
      return t('matrix.typed.notNumber', { row: problem.row, col: problem.col });
    case 'notOrthonormal':
      // The tolerance in the same notation as the error, so that the two compare at a glance.
      return t('matrix.typed.notOrthonormal', {
        error: fmtPow10(problem.orthonormalError),
        tolerance: fmtPow10(TYPED_TOLERANCE),
        det: fmt(problem.determinant),
      });
    case 'determinant':
      return t('matrix.typed.determinant', { tolerance: fmtPow10(TYPED_TOLERANCE), det: fmt(problem.determinant, 6) });
    case 'reflection':
      return t('matrix.typed.reflection', { det: fmt(problem.determinant) });
  }
}
