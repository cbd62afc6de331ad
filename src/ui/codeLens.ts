/**
 * The code lens: the chapter's current state as engine code (three.js and
 * Unity), with the live numbers and a copy button. The runtime mounts it for
 * chapters that declare `code` and calls `update` on every redraw, so the
 * elements are built once and the text is rewritten only when it changed.
 * Code is plain text (textContent) in a box that scrolls sideways on its own.
 */
import type { Translate } from '../i18n';
import { renderCode, type CodeText } from '../code/text';
import { copyText } from './clipboard';
import { el, nextId } from './dom';
import { createSegmented } from './segmented';
import './codeLens.css';

/** The engines a snippet is written for. */
export const ENGINES = ['three', 'unity'] as const;
export type Engine = (typeof ENGINES)[number];

/** The chapter's state as code, one snippet per engine: lines of code and translated comments (never HTML). */
export interface CodeSample {
  readonly three: CodeText;
  readonly unity: CodeText;
}

export interface CodeLens {
  readonly element: HTMLElement;
  update(sample: CodeSample): void;
}

/** How long the copy confirmation stays (ms). */
export const COPY_MESSAGE_MS = 4000;

/** The engine picked last, kept while the page is open, so that the next chapter opens with it too. */
let preferredEngine: Engine = 'three';

export function createCodeLens(t: Translate<string>): CodeLens {
  const engineName: Record<Engine, string> = { three: t('code.engine.three'), unity: t('code.engine.unity') };
  let engine: Engine = preferredEngine;
  let sample: CodeSample | null = null;
  let shown = '';

  const code = el('code');
  const box = el('pre', { className: 'code-lens-code', tabIndex: 0, 'data-code': '' }, code);
  const status = el('p', { className: 'code-lens-status', role: 'status', 'data-code-status': '' });
  const copyButton = el('button', {
    type: 'button',
    className: 'button code-lens-copy',
    'data-action': 'copy-code',
    text: t('code.copy'),
  });
  const choice = createSegmented(
    t('code.engine'),
    ENGINES.map((value) => ({ value, label: engineName[value] })),
    engine,
    (value) => {
      engine = value;
      preferredEngine = value;
      say('');
      render();
    },
    nextId('code-engine'),
  );
  const root = el(
    'div',
    { className: 'code-lens' },
    el('div', { className: 'code-lens-bar' }, choice.element, copyButton),
    box,
    status,
  );

  // The arrows scroll the box sideways while it has focus; they must not also step the chapter (a document shortcut).
  box.addEventListener('keydown', (event) => {
    if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') event.stopPropagation();
  });

  let clearTimer: ReturnType<typeof setTimeout> | null = null;
  function say(text: string) {
    if (clearTimer !== null) clearTimeout(clearTimer);
    clearTimer = null;
    status.textContent = text;
    if (text) clearTimer = setTimeout(() => say(''), COPY_MESSAGE_MS);
  }

  function render() {
    root.dataset.engine = engine;
    box.dataset.engine = engine;
    const label = t('code.box', { engine: engineName[engine] });
    if (box.getAttribute('aria-label') !== label) box.setAttribute('aria-label', label);
    const text = sample ? renderCode(sample[engine], t) : '';
    if (text === shown) return;
    shown = text;
    code.textContent = text;
  }

  /** Selects the code, so that a student can copy it by hand where the clipboard is refused. */
  function selectCode() {
    const selection = window.getSelection();
    if (!selection) return;
    const range = document.createRange();
    range.selectNodeContents(code);
    selection.removeAllRanges();
    selection.addRange(range);
  }

  async function copy() {
    if (await copyText(shown)) return say(t('code.copied', { engine: engineName[engine] }));
    say(t('code.copyFailed'));
    selectCode();
  }
  copyButton.addEventListener('click', () => void copy());

  render();
  return {
    element: root,
    update(next) {
      sample = next;
      render();
    },
  };
}
