// @vitest-environment happy-dom
/**
 * A quaternion editor's way of editing (Euler angles, axis and angle, components) is part of the URL, so undo and R
 * step it back like any other change: the editor then shows the way the state holds, its radio and its pane. Checked
 * for the kit's bound editor (slerp's p, `pmode`) and for the pipeline's own editor of the chosen key (`mode`).
 */
import { afterEach, describe, expect, it } from 'vitest';
import { mountForTest, type TestMount } from './mount';

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
});

/** The editor whose legend names `name`: its checked way, and which of its panes shows. */
function shownMode(root: HTMLElement, name: string) {
  const editor = [...root.querySelectorAll<HTMLElement>('.quat-editor')].find((e) =>
    e.querySelector('legend')?.textContent?.includes(name),
  )!;
  const checked = [...editor.querySelectorAll<HTMLInputElement>('.segmented input')].find((i) => i.checked)?.value;
  const panes = [...editor.querySelectorAll<HTMLElement>('[data-pane]')].filter((pane) => !pane.hidden);
  return { editor, checked, pane: panes.map((pane) => pane.dataset.pane).join(' ') };
}

async function chooseMode(m: TestMount, name: string, mode: string) {
  const { editor } = shownMode(m.root, name);
  const radio = editor.querySelector<HTMLInputElement>(`.segmented input[value="${mode}"]`)!;
  radio.checked = true;
  radio.dispatchEvent(new Event('change', { bubbles: true }));
  await m.frame();
}

describe('a quaternion editor’s way of editing, undone', () => {
  for (const [id, name, key] of [
    ['slerp', 'p', 'pmode'],
    ['pipeline', 'q₀', 'mode'],
  ] as const) {
    it(`${id}: undo and R take ${key} back, and the editor shows it`, async () => {
      const m = (mounted = await mountForTest(id, ''));
      await m.frame();
      const shown = () => {
        const { checked, pane } = shownMode(m.root, name);
        return { checked, pane };
      };
      expect(shown()).toEqual({ checked: 'euler', pane: 'euler' });
      await chooseMode(m, name, 'components');
      expect((await m.state<Record<string, unknown>>())[key]).toBe('components');
      expect(shown()).toEqual({ checked: 'components', pane: 'components' });

      m.chapter.undo();
      expect((await m.state<Record<string, unknown>>())[key]).toBe('euler');
      expect(shown()).toEqual({ checked: 'euler', pane: 'euler' });
      m.chapter.redo();
      await m.frame();
      expect(shown()).toEqual({ checked: 'components', pane: 'components' });
      m.chapter.reset();
      expect((await m.state<Record<string, unknown>>())[key]).toBe('euler');
      expect(shown()).toEqual({ checked: 'euler', pane: 'euler' });
    });
  }
});
