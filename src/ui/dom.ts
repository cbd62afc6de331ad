/**
 * A tiny element builder. Text is always set as textContent, never as HTML,
 * so nothing a user types or puts in a URL is parsed as markup.
 */
type Props = Record<string, string | number | boolean | undefined>;

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (value === undefined) continue;
    if (key === 'text') element.textContent = String(value);
    else if (key === 'className') element.className = String(value);
    else if (key.startsWith('aria-') || key.startsWith('data-') || key === 'role' || key === 'for')
      element.setAttribute(key, String(value));
    else if (key in element) (element as unknown as Record<string, unknown>)[key] = value;
    else element.setAttribute(key, String(value));
  }
  element.append(...children);
  return element;
}

/**
 * A field for a typed number, the one kind the app has (decimal keyboard, no autocomplete or spell check), with
 * `props` for what names it (its `data-*`, `aria-*`, value).
 */
export function numberField(id: string, props: Props = {}): HTMLInputElement {
  return el('input', {
    type: 'text',
    id,
    inputMode: 'decimal',
    className: 'number-field',
    autocomplete: 'off',
    spellcheck: false,
    ...props,
  });
}

export function clear(element: Element): void {
  element.replaceChildren();
}

let uniqueId = 0;
/** A document-unique id for label/for and aria-describedby pairs. */
export function nextId(prefix: string): string {
  uniqueId += 1;
  return `${prefix}-${uniqueId}`;
}

/** Listeners by event type, as `listen` takes them. */
export type Listeners = {
  readonly [K in keyof GlobalEventHandlersEventMap]?: (event: GlobalEventHandlersEventMap[K]) => void;
};

/**
 * Adds each of `listeners` to `target`, in order, and returns what removes them all again (for a view's dispose):
 * the listeners a figure's drag takes are so listed once, not once to add and again to remove. `capture`: in the
 * capture phase (before a child's own listener, e.g. OrbitControls' on a view's canvas).
 */
export function listen(
  target: EventTarget,
  listeners: Listeners,
  options?: { readonly capture?: boolean },
): () => void {
  const entries = Object.entries(listeners) as [string, EventListener][];
  const capture = options?.capture ?? false;
  for (const [type, listener] of entries) target.addEventListener(type, listener, { capture });
  return () => {
    for (const [type, listener] of entries) target.removeEventListener(type, listener, { capture });
  };
}
