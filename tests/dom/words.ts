/** What a person reads or hears on a page: the DOM tests compare a page switched in place with one opened so. */

/** The attributes that carry words (an accessible name, a tooltip, …). */
const WORDED = ['aria-label', 'title', 'placeholder', 'alt', 'aria-roledescription', 'aria-valuetext'];

/** What a person reads or hears on the chapter, in document order: each text, and each worded attribute. */
export function words(root: Element): string[] {
  const out: string[] = [];
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT);
  for (let node: Node | null = walker.currentNode; node; node = walker.nextNode()) {
    if (node.nodeType === Node.TEXT_NODE) {
      if (node.nodeValue?.trim()) out.push(node.nodeValue);
      continue;
    }
    const element = node as Element;
    for (const name of WORDED) {
      const value = element.getAttribute(name);
      if (value !== null) out.push(`${element.tagName.toLowerCase()}[${name}]=${value}`);
    }
  }
  return out;
}
