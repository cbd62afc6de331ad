/**
 * A mounted chapter's views and their regions. Embedded, the chosen view's regions are shown, with a switch between
 * the views when there are several; the full page shows every region, and a link naming a view other than the
 * primary one marks that view's regions and is taken to them.
 */
import type { Translate } from '../i18n';
import { el } from '../ui/dom';
import { createSegmented } from '../ui/segmented';
import type { ViewDef } from './chapter';

type State = Record<string, unknown>;

export interface ChapterViews {
  /** Marks `element` as a region of the view `id`. */
  region(id: string, element: HTMLElement): void;
  /** Puts `next` in place of the region `old` (a scene made again in presenter mode): its view, shown as it was. */
  swap(old: HTMLElement, next: HTMLElement): void;
  /** Embedded: shows the regions of the view the state names, and the switch says which (each redraw). */
  show(): void;
  /** The full page: marks the regions of the view a link named (not the primary one) and scrolls to them. */
  markNamed(): void;
}

export function createChapterViews(options: {
  readonly id: string;
  readonly views: readonly ViewDef<State, string>[];
  readonly embed: boolean;
  readonly t: Translate<string>;
  readonly root: HTMLElement;
  /** Where the switch goes, first. */
  readonly tools: HTMLElement;
  readonly state: () => State;
  readonly choose: (view: string) => void;
}): ChapterViews {
  const { views, embed, t, root, state } = options;
  const regions = new Map<string, HTMLElement[]>();
  const primaryView = views[0]!;
  const viewOf = () => views.find((v) => v.id === state().view) ?? primaryView;
  const shownRegions = (view: ViewDef<State, string>) => new Set(view.regions ?? [view.id]);
  const viewSwitch =
    embed && views.length > 1
      ? createSegmented(
          t('embed.view'),
          views.map((v) => ({ value: v.id, label: v.label(t, state()) })),
          viewOf().id,
          options.choose,
          `${options.id}-view`,
        )
      : null;
  // In a tiny frame the choices would wrap over the view: the same switch as one select (CSS shows one of the two).
  const compactSwitch = viewSwitch
    ? el(
        'select',
        {
          className: 'view-switch-compact',
          'aria-label': t('embed.view'),
          'data-control': `${options.id}-view-compact`,
        },
        ...views.map((v) => el('option', { value: v.id, text: v.label(t, state()), selected: v === viewOf() })),
      )
    : null;
  compactSwitch?.addEventListener('change', () => options.choose(compactSwitch.value));
  if (viewSwitch && compactSwitch) {
    viewSwitch.element.classList.add('view-switch');
    options.tools.prepend(viewSwitch.element, compactSwitch);
  }
  return {
    region(id, element) {
      element.dataset.region = id;
      regions.set(id, [...(regions.get(id) ?? []), element]);
    },
    swap(old, next) {
      const id = old.dataset.region;
      const elements = id === undefined ? undefined : regions.get(id);
      const at = elements?.indexOf(old) ?? -1;
      if (id === undefined || at < 0) return;
      elements![at] = next;
      next.dataset.region = id;
      next.hidden = old.hidden;
      next.classList.toggle('view-named', old.classList.contains('view-named'));
    },
    show() {
      if (!embed) return;
      const view = viewOf();
      const shown = shownRegions(view);
      for (const [id, elements] of regions) for (const element of elements) element.hidden = !shown.has(id);
      root.dataset.view = view.id;
      if (!viewSwitch || !compactSwitch) return;
      const labels = views.map((v) => v.label(t, state()));
      viewSwitch.set(view.id);
      viewSwitch.relabel(labels);
      // At each redraw: written only when it says something new, as the switch's own labels are.
      if (compactSwitch.value !== view.id) compactSwitch.value = view.id;
      labels.forEach((label, i) => {
        const option = compactSwitch.options[i]!;
        if (option.text !== label) option.text = label;
      });
    },
    markNamed() {
      if (embed || viewOf() === primaryView) return;
      const named = [...shownRegions(viewOf())].flatMap((id) => regions.get(id) ?? []);
      for (const element of named) element.classList.add('view-named');
      named[0]?.scrollIntoView({ block: 'start' });
    },
  };
}
