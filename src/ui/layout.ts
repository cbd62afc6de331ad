/**
 * The one layout every chapter gets from the runtime. Full page: the title and
 * a short introduction, then the view as the hero with the primary controls
 * (play, step, t, presets) right under it — sticky on a desktop, so the view
 * stays in sight while the panel beside it scrolls — the control panel and the
 * formulas beside it (below it on a phone), and "What to look for" at the end.
 * Embed mode: the view fills the frame, and every control folds into a drawer
 * that makes room for itself instead of covering the view.
 */
import type { Translate } from '../i18n';
import { el } from './dom';

export interface LayoutOptions {
  readonly id: string;
  readonly title: string;
  /** Paragraphs under the title (plain text). */
  readonly intro: readonly string[];
  /** The heading and paragraphs below the chapter (plain text), "What to look for" by default. */
  readonly proseHeading: string;
  readonly prose: readonly string[];
  readonly embed: boolean;
  readonly t: Translate;
}

export interface ChapterLayout {
  readonly root: HTMLElement;
  /** Where the chapter's views go. */
  readonly views: HTMLElement;
  /** Controls that drive the view: beside it on the page, first in the drawer when embedded. */
  readonly primary: HTMLElement;
  /** The control panel. */
  readonly panel: HTMLElement;
  /** Formulas and other figures (in the drawer when embedded). */
  readonly figures: HTMLElement;
  /** The chapter's tools (share, presenter mode, keys): under the title, or over the view's corner when embedded. */
  readonly tools: HTMLElement;
  /** The chapter's title (the language switched in place); an embed shows none. */
  setTitle(title: string): void;
}

export function createLayout(
  host: HTMLElement,
  { id, title, intro, proseHeading, prose, embed, t }: LayoutOptions,
): ChapterLayout {
  const root = el('article', { className: `chapter chapter-${id}`, 'data-chapter': id });
  const views = el('div', { className: 'chapter-views' });
  const primary = el('div', { className: 'chapter-primary' });
  const panel = el('div', { className: 'chapter-panel' });
  const figures = el('div', { className: 'chapter-figures' });
  const tools = el('div', { className: 'chapter-tools' });
  const stage = el('div', { className: 'chapter-stage' }, views);
  const heading = el('h1', { text: title });
  const body = el('div', { className: 'chapter-body' }, stage);

  if (embed) {
    stage.append(tools);
    const content = el('div', { className: 'drawer-content' }, primary, panel, figures);
    body.append(el('details', { className: 'embed-drawer' }, el('summary', { text: t('embed.controls') }), content));
    root.append(body);
  } else {
    stage.append(primary);
    body.append(el('div', { className: 'chapter-side' }, panel, figures));
    const header = el('header', { className: 'chapter-header' }, heading, tools);
    header.append(...intro.map((text) => el('p', { className: 'lead', text })));
    const lookFor = el('section', { className: 'chapter-prose' }, el('h2', { text: proseHeading }));
    lookFor.append(...prose.map((text) => el('p', { text })));
    root.append(header, body, lookFor);
  }
  host.append(root);
  return {
    root,
    views,
    primary,
    panel,
    figures,
    tools,
    setTitle(text) {
      heading.textContent = text;
    },
  };
}

/** A box of controls or formulas, with its title as a heading unless it has none. */
export function panelSection(title: string | null, className = ''): HTMLElement {
  const section = el('section', { className: `panel-section ${className}`.trim() });
  if (title !== null) section.append(el('h2', { text: title }));
  return section;
}
