/**
 * What a lecturer uses around a chapter: the tools (copy link, copy embed
 * code, presenter mode, the keys, reset; full screen in an embed), the
 * keyboard shortcuts and their overlay, and the messages a slide deck needs
 * from a frame it cannot take the focus back from.
 *
 * The keys are the key table's (keys.ts), matched on `event.code`. They never
 * take a key from a text field (which keeps its own undo too), and arrows and
 * Space stay with a focused control that uses them.
 */
import type { Translate } from '../i18n';
import { copyText } from '../ui/clipboard';
import { el } from '../ui/dom';
import { KEY_TABLE, keyAction } from './keys';
import type { MountedChapter } from './runtime';
import { EMBED_SIZES, embedSnippet, type EmbedOptions } from './share';

export interface ClassroomOptions {
  readonly chapter: MountedChapter;
  readonly t: Translate;
  readonly embed: boolean;
  readonly present: boolean;
  /** The chapter's title, for the embed snippet's `title`. */
  readonly title: string;
  /** The page's URL with the state now (the shell flushes its pending write first). */
  readonly url: () => string;
  readonly togglePresent: () => void;
}

/** Messages a frame posts to its parent (a slide deck): `{ source, type: 'escape' }` or `{ source, type: 'key', key, code }`. */
export const MESSAGE_SOURCE = 'quaternion-lab';

export function mountClassroom(options: ClassroomOptions): () => void {
  const { chapter, t, embed } = options;
  const status = el('span', { className: 'tools-status', role: 'status' });
  const help = keysDialog(options);
  const button = (text: string, action: string, run: () => void) => {
    const b = el('button', { type: 'button', className: 'button tool', 'data-action': action, text });
    b.addEventListener('click', run);
    return b;
  };
  const say = (text: string) => {
    status.textContent = text;
  };
  const fallback = el('textarea', { className: 'tools-fallback', readOnly: true, rows: 3, hidden: true });
  fallback.setAttribute('aria-label', t('tools.copyFallback'));
  const copy = async (text: string, done: string) => {
    fallback.hidden = true;
    if (await copyText(text)) return say(done);
    say(t('tools.copyFailed'));
    fallback.value = text;
    fallback.hidden = false;
    fallback.select();
  };

  const undo = button(t('tools.undo'), 'undo', () => chapter.undo());
  const redo = button(t('tools.redo'), 'redo', () => chapter.redo());
  undo.setAttribute('aria-keyshortcuts', 'Control+Z');
  redo.setAttribute('aria-keyshortcuts', 'Control+Shift+Z');
  const showHistory = () => {
    undo.disabled = !chapter.canUndo;
    redo.disabled = !chapter.canRedo;
  };
  showHistory();
  const stopHistory = chapter.onEdit(showHistory);

  const embedChoice = embedOptions(t, options.present);
  const tools: HTMLElement[] = [];
  if (embed) {
    if (document.fullscreenEnabled) tools.push(fullscreenButton(t));
  } else {
    tools.push(
      button(t('tools.copyLink'), 'copy-link', () => void copy(options.url(), t('tools.linkCopied'))),
      button(
        t('tools.copyEmbed'),
        'copy-embed',
        () =>
          void copy(
            embedSnippet(options.url(), `${options.title} · ${t('app.title')}`, embedChoice.options()),
            t('tools.embedCopied'),
          ),
      ),
      embedChoice.element,
      button(t(options.present ? 'tools.presentOff' : 'tools.present'), 'present', options.togglePresent),
      button(t('tools.reset'), 'reset-defaults', () => chapter.resetDefaults()),
      undo,
      redo,
    );
  }
  // In a small frame the keys button is its "?" alone, named for screen readers.
  const keysButton = button(embed ? '?' : t('tools.keys'), 'keys', () => help.toggle());
  keysButton.setAttribute('aria-keyshortcuts', 'Shift+Slash');
  if (embed) keysButton.setAttribute('aria-label', t('keys.title'));
  tools.push(keysButton);
  chapter.tools.append(...tools, status, fallback, help.element);

  const inFrame = window.parent !== window;
  const post = (message: Record<string, string>) => {
    if (inFrame) window.parent.postMessage({ source: MESSAGE_SOURCE, ...message }, '*');
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.defaultPrevented || event.isComposing) return;
    const action = keyAction(event);
    if (!action) return;
    const target = event.target instanceof Element ? event.target : null;
    if (action === 'escape') {
      // The dialog closes itself on Escape; otherwise leave the control, and tell a deck it may take the keys back.
      if (help.open) return;
      if (document.activeElement instanceof HTMLElement && document.activeElement !== document.body)
        document.activeElement.blur();
      post({ type: 'escape' });
      return;
    }
    if (help.open || isTextEntry(target)) return;
    if (action === 'deck') {
      // Never the chapter's: in a frame they go to the deck (a remote clicker sends these).
      if (!inFrame) return;
      event.preventDefault();
      post({ type: 'key', key: event.key, code: event.code });
      return;
    }
    const run = shortcut(action, event, target);
    if (!run) return;
    event.preventDefault();
    run();
  };
  const shortcut = (
    action: Exclude<ReturnType<typeof keyAction>, 'escape' | 'deck' | null>,
    event: KeyboardEvent,
    target: Element | null,
  ): (() => void) | null => {
    switch (action) {
      case 'play':
        return chapter.canPlay && !activatesOnSpace(target) ? () => chapter.playPause() : null;
      case 'step':
        return chapter.canStep && !usesArrows(target) ? () => chapter.step(event.code === 'ArrowLeft' ? -1 : 1) : null;
      case 'undo':
        return () => chapter.undo();
      case 'redo':
        return () => chapter.redo();
      case 'reset':
        return () => chapter.reset();
      case 'present':
        return options.togglePresent;
      case 'help':
        return () => help.toggle();
      case 'orbit':
        // The focused 3D view's own keys (scene/orbitKeys.ts); keyAction never names them.
        return null;
    }
  };
  document.addEventListener('keydown', onKey);
  return () => {
    document.removeEventListener('keydown', onKey);
    stopHistory();
    help.close();
    // The chapter may stay (the language switched in place): the tools go, for the new ones.
    for (const element of [...tools, status, fallback, help.element]) element.remove();
  };
}

/**
 * How the copied embed code frames the chapter: light or dark (the presenter palette in the frame, for dark slides;
 * dark when the page is in presenter mode), and the frame's size.
 */
function embedOptions(t: Translate, present: boolean) {
  // One compact choice, palette and size together: the tools stay on one line in presenter mode at 1280 px.
  const choices = (['light', 'dark'] as const).flatMap((palette) =>
    EMBED_SIZES.map((size) => ({ palette, size, value: `${palette} ${size.width}x${size.height}` })),
  );
  const select = el('select', {
    className: 'tool-select',
    'data-action': 'embed-options',
    'aria-label': t('tools.embedOptions'),
  });
  for (const choice of choices)
    select.append(
      el('option', {
        value: choice.value,
        text: t(choice.palette === 'dark' ? 'tools.embedDark' : 'tools.embedLight', {
          size: `${choice.size.width} × ${choice.size.height}`,
        }),
        selected: choice.palette === (present ? 'dark' : 'light') && choice.size === EMBED_SIZES[0],
      }),
    );
  return {
    element: select,
    options: (): EmbedOptions => choices.find((c) => c.value === select.value) ?? choices[0]!,
  };
}

/** The overlay that lists the keys (a modal dialog: Escape and its button close it, focus comes back). */
function keysDialog({ chapter, t }: ClassroomOptions) {
  const has = {
    play: chapter.canPlay,
    step: chapter.canStep,
    orbit: chapter.root.querySelector('[data-orbit-keys]') !== null,
  };
  const list = el('dl', { className: 'keys-list' });
  for (const { keys, what, needs } of KEY_TABLE)
    if (!needs || has[needs]) list.append(el('dt', {}, el('kbd', { text: keys })), el('dd', { text: t(what) }));
  const close = el('button', {
    type: 'button',
    className: 'button',
    'data-action': 'keys-close',
    text: t('keys.close'),
  });
  const heading = el('h2', { id: 'keys-title', text: t('keys.title') });
  const dialog = el('dialog', { className: 'keys-dialog', 'aria-labelledby': 'keys-title' }, heading, list, close);
  close.addEventListener('click', () => dialog.close());
  return {
    element: dialog,
    get open() {
      return dialog.open;
    },
    toggle() {
      // A button of a chapter already left (a click queued before the page moved on) opens nothing.
      if (!dialog.isConnected) return;
      if (dialog.open) dialog.close();
      else dialog.showModal();
    },
    close() {
      if (dialog.open) dialog.close();
    },
  };
}

/** Full screen for an embedded chapter (shown only where the frame allows it), as an icon named for screen readers. */
function fullscreenButton(t: Translate): HTMLButtonElement {
  const button = el('button', { type: 'button', className: 'button tool', 'data-action': 'fullscreen' });
  button.append(cornersIcon());
  const label = () => {
    const text = t(document.fullscreenElement ? 'tools.exitFullscreen' : 'tools.fullscreen');
    button.setAttribute('aria-label', text);
    button.title = text;
  };
  label();
  button.addEventListener('click', () => {
    const change = document.fullscreenElement
      ? document.exitFullscreen()
      : document.documentElement.requestFullscreen();
    change.catch(() => undefined).finally(label);
  });
  return button;
}

const SVG = 'http://www.w3.org/2000/svg';
function cornersIcon(): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('aria-hidden', 'true');
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', 'M1 6V1h5M10 1h5v5M15 10v5h-5M6 15H1v-5');
  path.setAttribute('fill', 'none');
  path.setAttribute('stroke', 'currentColor');
  path.setAttribute('stroke-width', '2');
  svg.append(path);
  return svg;
}

const NOT_TEXT = new Set(['range', 'checkbox', 'radio', 'button', 'submit', 'reset', 'color', 'file', 'image']);
/** A field that takes typed characters (where R, P, Space and arrows are the student's). */
function isTextEntry(target: Element | null): boolean {
  if (!target) return false;
  if (target instanceof HTMLInputElement) return !NOT_TEXT.has(target.type);
  return (
    target instanceof HTMLTextAreaElement ||
    target instanceof HTMLSelectElement ||
    (target as HTMLElement).isContentEditable
  );
}
/** Space presses a focused button, checkbox or summary: it stays theirs. */
function activatesOnSpace(target: Element | null): boolean {
  if (!target) return false;
  if (target instanceof HTMLInputElement) return target.type !== 'range';
  return target.matches('button, summary, a[href], [role="button"], [role="checkbox"], [role="switch"]');
}
/** A focused slider or choice moves with the arrows (only while it has focus). */
function usesArrows(target: Element | null): boolean {
  if (!target) return false;
  if (target instanceof HTMLInputElement) return target.type === 'range' || target.type === 'radio';
  // A focused 3D view orbits with the arrows (scene/orbitKeys.ts).
  return target.matches(
    '[role="slider"], [role="radiogroup"], [role="tab"], [role="listbox"], [role="menu"], [data-orbit-keys]',
  );
}
