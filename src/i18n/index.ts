/**
 * Language choice and lookup. `lang=` in the URL wins, else the browser's
 * preferred languages, else English. The shell's text is here; each chapter's
 * text is in its folder (text.en.ts, text.ko.ts) and is given to the
 * translator that chapter uses, so the first page carries no chapter's sentences. The shell's Korean is
 * fetched when a page shows Korean (`loadShellTexts`), so that an English page carries no Korean sentence.
 */
import { shellEn } from './shell.en';

export const LANGS = ['en', 'ko'] as const;
export type Lang = (typeof LANGS)[number];
/** Keys of the shell's own text (header, notices, shared controls). */
export type ShellKey = keyof typeof shellEn;
/** A lookup for the shell's keys and, in a chapter, its own keys `K`; `{name}` placeholders are filled from `vars`. */
export type Translate<K extends string = never> = (
  key: ShellKey | K,
  vars?: Readonly<Record<string, string | number>>,
) => string;

const SHELL: Partial<Record<Lang, Readonly<Record<string, string>>>> = { en: shellEn };

/** The shell's text in `lang`, fetched the first time (English is always there): before a page shows `lang`. */
export async function loadShellTexts(lang: Lang): Promise<void> {
  if (lang === 'ko' && !SHELL.ko) SHELL.ko = (await import('./shell.ko')).shellKo;
}

/** Picks the language: an explicit `lang` parameter, else the first supported browser language, else English. */
export function chooseLang(param: string | null, browserLanguages: readonly string[]): Lang {
  if (param === 'en' || param === 'ko') return param;
  for (const tag of browserLanguages) {
    const primary = tag.toLowerCase().split('-')[0];
    if (primary === 'ko' || primary === 'en') return primary;
  }
  return 'en';
}

/**
 * A lookup for one language over the shell's text and, for a chapter, its own
 * (`texts`, in both languages). Placeholders are filled as text, never HTML.
 */
export function translator<K extends string = never>(
  lang: Lang,
  texts?: { readonly en: Readonly<Record<K, string>>; readonly ko: Readonly<Record<K, string>> },
): Translate<K> {
  return translatorWith<K>(lang, texts?.[lang]);
}

/** As `translator`, with the texts of `lang` alone (a chapter's, loaded for the language shown). */
export function translatorWith<K extends string = never>(lang: Lang, own?: Readonly<Record<K, string>>): Translate<K> {
  const mine: Readonly<Record<string, string>> | undefined = own;
  // English until the language's own is loaded (the shell loads it before it shows the page).
  const shell: Readonly<Record<string, string>> = SHELL[lang] ?? shellEn;
  return (key, vars) => {
    const text = mine?.[key] ?? shell[key] ?? key;
    if (!vars) return text;
    return text.replace(/\{(\w+)\}/g, (whole, name: string) => (name in vars ? String(vars[name]) : whole));
  };
}
