/**
 * The one layout every chapter uses: the interactive view is the hero, the
 * controls and live formulas beside it (below it on a phone), and a short
 * explanation under the title. In embed mode only the view and a compact
 * drawer of controls remain, and a switch picks one of several views.
 */
import type { Translate } from '../i18n';
import { el } from './dom';
import { createSegmented, type Choice } from './segmented';

export interface LayoutOptions<V extends string> {
  readonly id: string;
  readonly title: string;
  /** Paragraphs of explanation (plain text). */
  readonly intro: readonly string[];
  readonly embed: boolean;
  readonly t: Translate;
  /** Views the chapter can show one at a time in embed mode. */
  readonly views?: readonly Choice<V>[];
  readonly view?: V;
  readonly onView?: (view: V) => void;
}

export interface ChapterLayout {
  readonly root: HTMLElement;
  /** Where the chapter's 3D or 2D views go. */
  readonly stage: HTMLElement;
  /** Controls. */
  readonly panel: HTMLElement;
  /** Wide formulas under the view (in the controls drawer in embed mode). */
  readonly figures: HTMLElement;
  /** Explanations below the fold; absent from the page in embed mode. */
  readonly prose: HTMLElement;
  /** Publishes the chapter's current state for tests and tools. */
  setDataState(state: unknown): void;
  /** Which view is shown; marks the root so CSS shows that view alone in embed mode. */
  setView(view: string): void;
}

export function createLayout<V extends string>(host: HTMLElement, options: LayoutOptions<V>): ChapterLayout {
  const { id, title, intro, embed, t } = options;
  const root = el('article', { className: `chapter chapter-${id}`, 'data-chapter': id });
  const stage = el('div', { className: 'chapter-stage' });
  const panel = el('div', { className: 'chapter-panel' });
  const prose = el('section', { className: 'chapter-prose' });
  const figures = el('div', { className: 'chapter-figures' });

  if (!embed) {
    root.append(el('header', { className: 'chapter-header' }, el('h1', { text: title }), ...intro.map((p) => el('p', { className: 'lead', text: p }))));
  }
  const body = el('div', { className: 'chapter-body' });
  if (embed) {
    const drawer = el('details', { className: 'embed-drawer' }, el('summary', { text: t('embed.controls') }), el('div', { className: 'drawer-content' }, panel, figures));
    body.append(stage, drawer);
  } else {
    body.append(stage, figures, panel);
  }
  root.append(body);
  if (!embed) root.append(prose);

  let viewSwitch: ReturnType<typeof createSegmented<V>> | null = null;
  if (options.views && options.views.length > 1 && options.view !== undefined) {
    viewSwitch = createSegmented(t('embed.view'), options.views, options.view, (v) => options.onView?.(v), `${id}-view`);
    viewSwitch.element.classList.add('view-switch');
    stage.append(viewSwitch.element);
  }
  host.append(root);

  return {
    root,
    stage,
    panel,
    figures,
    prose,
    setDataState(state) {
      root.dataset.state = JSON.stringify(state);
    },
    setView(view) {
      root.dataset.view = view;
      viewSwitch?.set(view as V);
    },
  };
}

/** A titled box of controls or formulas in a chapter's panel. */
export function panelSection(title: string): HTMLElement {
  return el('section', { className: 'panel-section' }, el('h2', { text: title }));
}
