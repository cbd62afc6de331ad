// @vitest-environment happy-dom
/**
 * When formulas are typeset (app/texGate.ts): one in sight at once, or a few times a second while something plays;
 * one out of sight when it comes near, or once the page is idle with nothing playing; and every one held back ends
 * on its last TeX.
 */
import { afterEach, beforeAll, beforeEach, describe, expect, it, vi } from 'vitest';
import { createTexGate, PLAYING_TYPESET_MS, type ChapterTexGate } from '../../src/app/texGate';

// KaTeX checks the document's mode once, when it loads: happy-dom's says quirks, the app's page standards (mount.ts).
let renderTex: typeof import('../../src/ui/formula').renderTex;
beforeAll(async () => {
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat' });
  ({ renderTex } = await import('../../src/ui/formula'));
});

/** An IntersectionObserver the test speaks for: `report(target, inSight)` tells the gate what a browser would. */
class Sight {
  static current: Sight | null = null;
  readonly observed = new Set<Element>();
  constructor(private readonly callback: IntersectionObserverCallback) {
    Sight.current = this;
  }
  observe(target: Element) {
    this.observed.add(target);
  }
  unobserve() {}
  disconnect() {
    this.observed.clear();
  }
  takeRecords() {
    return [];
  }
  report(target: Element, isIntersecting: boolean) {
    this.callback([{ target, isIntersecting } as IntersectionObserverEntry], this as never);
  }
}

/** The number a formula shows (KaTeX's HTML half), or null while it shows nothing. */
const shown = (formula: HTMLElement) => formula.querySelector('.katex-html')?.textContent ?? null;

let root: HTMLElement;
let gate: ChapterTexGate;
let playing = false;
beforeEach(() => {
  window.IntersectionObserver = Sight as unknown as typeof IntersectionObserver;
  vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
  root = document.createElement('div');
  document.body.append(root);
  playing = false;
  gate = createTexGate(root, () => playing);
});
afterEach(() => {
  gate.dispose();
  vi.useRealTimers();
});

function formula(): HTMLElement {
  const element = document.createElement('div');
  root.append(element);
  return element;
}

describe('the formulas’ gate', () => {
  it('typesets nothing before the formula was seen, then at once when it is in sight', () => {
    const a = formula();
    renderTex(a, '1.5');
    expect(Sight.current!.observed.has(a)).toBe(true);
    expect(shown(a)).toBeNull();
    Sight.current!.report(a, true);
    expect(shown(a)).toBe('1.5');
    renderTex(a, '2.5');
    expect(shown(a)).toBe('2.5');
  });

  it('typesets a formula out of sight when it comes near, with the last TeX it was given', () => {
    const a = formula();
    renderTex(a, '1');
    Sight.current!.report(a, false);
    renderTex(a, '2');
    renderTex(a, '3');
    expect(shown(a)).toBeNull();
    Sight.current!.report(a, true);
    expect(shown(a)).toBe('3');
  });

  it('typesets every formula out of sight once the page is idle, with nothing playing', () => {
    const a = formula();
    const b = formula();
    renderTex(a, '4');
    renderTex(b, '5');
    Sight.current!.report(a, false);
    Sight.current!.report(b, false);
    expect([shown(a), shown(b)]).toEqual([null, null]);
    vi.advanceTimersByTime(100);
    expect([shown(a), shown(b)]).toEqual(['4', '5']);
  });

  it('while playing, typesets those in sight every PLAYING_TYPESET_MS, all in the same frame; a stop ends on the last TeX', () => {
    const a = formula();
    const b = formula();
    const away = formula();
    for (const [element, tex] of [
      [a, '0'],
      [b, '0'],
      [away, '0'],
    ] as const)
      renderTex(element, tex);
    Sight.current!.report(a, true);
    Sight.current!.report(b, true);
    Sight.current!.report(away, false);
    vi.advanceTimersByTime(100);
    playing = true;
    const frame = (now: number, tex: string) => {
      gate.frame(now);
      for (const element of [a, b, away]) renderTex(element, tex);
    };
    frame(1000, '1');
    expect([shown(a), shown(b), shown(away)]).toEqual(['1', '1', '0']);
    frame(1016, '2');
    frame(1000 + PLAYING_TYPESET_MS - 1, '3');
    expect([shown(a), shown(b)]).toEqual(['1', '1']);
    frame(1000 + PLAYING_TYPESET_MS, '4');
    expect([shown(a), shown(b), shown(away)]).toEqual(['4', '4', '0']);
    frame(1000 + PLAYING_TYPESET_MS + 16, '5');
    // Nothing out of sight is typeset while something plays, not even when the page is idle.
    vi.advanceTimersByTime(1000);
    expect(shown(away)).toBe('0');
    // The stop: the frame that follows shows the last TeX in sight at once, and the rest once idle.
    playing = false;
    gate.frame(3000);
    expect([shown(a), shown(b), shown(away)]).toEqual(['5', '5', '0']);
    vi.advanceTimersByTime(100);
    expect(shown(away)).toBe('5');
  });

  it('marks a formula held back with data-tex-pending, and printing typesets every one first', () => {
    const a = formula();
    const b = formula();
    renderTex(a, '1');
    renderTex(b, '2');
    Sight.current!.report(a, false);
    Sight.current!.report(b, false);
    expect([a.hasAttribute('data-tex-pending'), b.hasAttribute('data-tex-pending')]).toEqual([true, true]);
    window.dispatchEvent(new Event('beforeprint'));
    expect([shown(a), shown(b)]).toEqual(['1', '2']);
    expect(root.querySelectorAll('[data-tex-pending]')).toHaveLength(0);
  });

  it('drops what it held when the formula is given the TeX it already shows', () => {
    const a = formula();
    renderTex(a, '1');
    Sight.current!.report(a, true);
    Sight.current!.report(a, false);
    renderTex(a, '2');
    renderTex(a, '1');
    Sight.current!.report(a, true);
    expect(shown(a)).toBe('1');
  });

  it('lets everything through once disposed, and a formula outside its root is never held', () => {
    const outside = document.createElement('div');
    document.body.append(outside);
    renderTex(outside, '7');
    expect(shown(outside)).toBe('7');
    const a = formula();
    gate.dispose();
    renderTex(a, '8');
    expect(shown(a)).toBe('8');
  });
});
