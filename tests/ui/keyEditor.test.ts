// @vitest-environment happy-dom
/**
 * The key editor's time slider (src/ui/keyEditor.ts): its range is the room between the chosen key's neighbours, and
 * the field being typed in is not made again under the student's cursor; once the focus leaves it, the editor shows
 * what it was last given, though nothing redraws it (a chapter's draw runs only when what it reads was set).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { translatorWith } from '../../src/i18n';
import { createKeyEditor, type KeyEditorState } from '../../src/ui/keyEditor';

const keys = [[0], [1], [2], [3]];

function editor() {
  const moved: [number, number][] = [];
  const made = createKeyEditor({
    t: translatorWith('en', {}),
    name: 'test-key',
    labels: { choose: 'Key', time: (name) => `Time of ${name}`, firstTime: 'first', lastTime: 'last' },
    onChoose: () => undefined,
    onTime: (index, time) => moved.push([index, time]),
  });
  document.body.append(made.element);
  return { ...made, moved };
}

const timeRange = (element: HTMLElement) => element.querySelector<HTMLInputElement>('.key-time input[type="range"]')!;
const timeText = (element: HTMLElement) => element.querySelector<HTMLInputElement>('.key-time input.number-field')!;

afterEach(() => document.body.replaceChildren());

describe('the key editor’s time field', () => {
  it('spans the room between the chosen key’s neighbours', () => {
    const { element, update } = editor();
    update({ keys, times: [0, 0.3, 0.6, 1], chosen: 1 });
    expect([timeRange(element).min, timeRange(element).max]).toEqual(['0.0001', '0.5999']);
    update({ keys, times: [0, 0.3, 0.6, 1], chosen: 2 });
    expect([timeRange(element).min, timeRange(element).max]).toEqual(['0.3001', '0.9999']);
  });

  it('is kept while it has the focus, and made afresh from the last state once the focus leaves', () => {
    const { element, update } = editor();
    update({ keys, times: [0, 0.3, 0.6, 1], chosen: 1 });
    const field = timeText(element);
    field.focus();
    // Another key chosen elsewhere (the view, a key) while the student is in k₁'s time field.
    const next: KeyEditorState = { keys, times: [0, 0.3, 0.6, 1], chosen: 2 };
    update(next);
    expect(timeText(element)).toBe(field);
    expect(timeRange(element).max).toBe('0.5999');
    field.blur();
    // No update after the focus left: the editor itself shows k₂'s room.
    expect(timeText(element)).not.toBe(field);
    expect([timeRange(element).min, timeRange(element).max]).toEqual(['0.3001', '0.9999']);
    expect(timeText(element).value).toBe('0.6000');
  });

  it('at the first or the last key, names the time where the slider would be and says why it stays', () => {
    const { element, update } = editor();
    update({ keys, times: [0, 0.3, 0.6, 1], chosen: 0 });
    expect(timeRange(element)).toBeNull();
    expect(element.querySelector('.key-time')!.textContent).toBe('Time of k₀first');
    update({ keys, times: [0, 0.3, 0.6, 1], chosen: 3 });
    expect(element.querySelector('.key-time')!.textContent).toBe('Time of k₃last');
  });
});
