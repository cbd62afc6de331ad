/**
 * The numbers shown in KaTeX matrices (entries tagged by src/ui/formula), row by row, matrix after matrix, with
 * KaTeX's typographic minus (U+2212) read as "-". Self-contained, so that the browser tests run the same function in
 * the page (`locator.evaluate(texEntries, cls)`) as the DOM tests do in happy-dom.
 */
export function texEntries(root: Element, cls: string): string[] {
  const entries = [...root.querySelectorAll<HTMLElement>(`.${cls}`)];
  // Entries of one matrix share a parent table; KaTeX emits them column by column.
  const groups = new Map<Element, HTMLElement[]>();
  for (const e of entries) {
    const table = e.closest('.mtable') ?? root;
    groups.set(table, [...(groups.get(table) ?? []), e]);
  }
  const index = (e: HTMLElement) => Number([...e.classList].find((c) => /^i-\d+$/.test(c))?.slice(2) ?? 0);
  return [...groups.values()].flatMap((g) =>
    g.sort((a, b) => index(a) - index(b)).map((e) => (e.textContent ?? '').replace(/\u2212/g, '-')),
  );
}
