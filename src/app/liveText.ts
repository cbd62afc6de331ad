/**
 * A chapter's translator that can change language in place. Every sentence a chapter shows comes from `t`; this one
 * remembers which key (and which values) gave each sentence, so that switching the language rewrites the text
 * already on the page — each text node and accessible name that is one whole sentence of `t` — without mounting the
 * chapter again. What a draw writes is written again by the redraw that follows the switch (runtime.ts).
 *
 * The page is then as a fresh mount in the new language would make it: tests/dom/liveText.test.ts compares the two
 * for every chapter.
 */
import { translatorWith, type Lang, type Translate } from '../i18n';

/** The attributes that carry words a person reads or hears (the rest are ids, classes, data). */
const WORDED_ATTRIBUTES = ['aria-label', 'title', 'placeholder', 'alt', 'aria-roledescription', 'aria-valuetext'];
/**
 * Sentences given while something plays (a legend with the current t) are many and short-lived: the most recent ones
 * are remembered, which includes all that can still be on the page.
 */
const RECENT_LIMIT = 2000;

interface Source {
  readonly key: string;
  readonly vars: Readonly<Record<string, string | number>> | undefined;
}

/** Elements filled from one sentence in pieces (a sentence with inline math), and how to fill one again. */
const sentences = new WeakMap<Element, { text: string; render: (text: string) => void }>();

/**
 * `element` shows the sentence `text` in pieces that are not each a sentence (text between formulas): a language
 * switch gives `render` the whole sentence translated instead of rewriting the pieces. Call it whenever it is filled.
 */
export function wholeSentence(element: Element, text: string, render: (text: string) => void): void {
  sentences.set(element, { text, render });
}

export interface LiveTranslator {
  /** The lookup to give the chapter: it stays the same function across switches. */
  readonly t: Translate<string>;
  readonly lang: Lang;
  /**
   * From now on `t` speaks `lang`; every whole sentence of the old language under `root` is rewritten in the new one.
   * Returns how many were rewritten.
   */
  switchTo(lang: Lang, texts: Readonly<Record<string, string>>, root: Element): number;
  /** A sentence `t` gave (in whichever language it spoke then) in the language it speaks now; other text as it is. */
  again(text: string): string;
  /** The sentences given so far are the page's own (its mount): they are kept however long the page plays. */
  settle(): void;
}

export function createLiveTranslator(lang: Lang, texts: Readonly<Record<string, string>>): LiveTranslator {
  let current = { lang, t: translatorWith(lang, texts) };
  let lasting = new Map<string, Source>();
  let recent = new Map<string, Source>();
  let settled = false;
  /** The mount's sentences in the languages spoken before (what a chapter kept from then: `again`). */
  const earlier = new Map<string, Source>();

  const t: Translate<string> = (key, vars) => {
    const text = current.t(key, vars);
    if (!settled) {
      if (!lasting.has(text)) lasting.set(text, { key, vars });
    } else if (!lasting.has(text)) {
      // Kept in the order last given: the oldest goes first.
      recent.delete(text);
      recent.set(text, { key, vars });
      if (recent.size > RECENT_LIMIT) recent.delete(recent.keys().next().value!);
    }
    return text;
  };

  return {
    t,
    get lang() {
      return current.lang;
    },
    settle() {
      settled = true;
    },
    again(text) {
      const source = lasting.get(text) ?? recent.get(text) ?? earlier.get(text);
      return source ? current.t(source.key, source.vars) : text;
    },
    switchTo(next, nextTexts, root) {
      const old = { lasting, recent };
      for (const [text, source] of lasting) earlier.set(text, source);
      current = { lang: next, t: translatorWith(next, nextTexts) };
      lasting = new Map();
      recent = new Map();
      // Each old sentence is looked up once, however often the page shows it.
      const done = new Map<string, string | null>();
      const translate = (text: string): string | null => {
        if (done.has(text)) return done.get(text)!;
        const source = old.lasting.get(text) ?? old.recent.get(text);
        let translated: string | null = null;
        if (source) {
          translated = current.t(source.key, source.vars);
          (old.lasting.has(text) ? lasting : recent).set(translated, source);
        }
        done.set(text, translated);
        return translated;
      };
      // What the mount gave and the page no longer shows may be shown again (a message, a label that toggles).
      for (const text of old.lasting.keys()) translate(text);
      let rewritten = 0;
      const visit = (node: Node) => {
        if (node.nodeType === Node.TEXT_NODE) {
          const translated = translate(node.nodeValue ?? '');
          if (translated !== null && translated !== node.nodeValue) {
            node.nodeValue = translated;
            rewritten++;
          }
          return;
        }
        if (node.nodeType !== Node.ELEMENT_NODE) return;
        const element = node as Element;
        // A typeset formula is TeX, the same in both languages, and most of a chapter's nodes: not walked.
        if (element.classList.contains('katex')) return;
        for (const name of WORDED_ATTRIBUTES) {
          const value = element.getAttribute(name);
          const translated = value === null ? null : translate(value);
          if (translated !== null && translated !== value) {
            element.setAttribute(name, translated);
            rewritten++;
          }
        }
        const whole = sentences.get(element);
        const translated = whole ? translate(whole.text) : null;
        if (whole && translated !== null) {
          if (translated !== whole.text) {
            whole.render(translated);
            sentences.set(element, { text: translated, render: whole.render });
            rewritten++;
          }
          return;
        }
        for (let child = element.firstChild; child; child = child.nextSibling) visit(child);
      };
      visit(root);
      return rewritten;
    },
  };
}
