/**
 * Language choice and lookup. `lang=` in the URL wins, else the browser's
 * preferred languages, else English.
 */
import { en, type I18nKey } from './en';
import { ko } from './ko';

export type { I18nKey };
export const LANGS = ['en', 'ko'] as const;
export type Lang = (typeof LANGS)[number];
export type Translate = (key: I18nKey, vars?: Readonly<Record<string, string | number>>) => string;

const dictionaries: Record<Lang, Record<I18nKey, string>> = { en, ko };

/** Picks the language: an explicit `lang` parameter, else the first supported browser language, else English. */
export function chooseLang(param: string | null, browserLanguages: readonly string[]): Lang {
  if (param === 'en' || param === 'ko') return param;
  for (const tag of browserLanguages) {
    const primary = tag.toLowerCase().split('-')[0];
    if (primary === 'ko' || primary === 'en') return primary;
  }
  return 'en';
}

/** A lookup for one language; `{name}` placeholders are filled from `vars` (as text, never HTML). */
export function translator(lang: Lang): Translate {
  const dictionary = dictionaries[lang];
  return (key, vars) => {
    const text = dictionary[key] ?? en[key] ?? key;
    if (!vars) return text;
    return text.replace(/\{(\w+)\}/g, (whole, name: string) => (name in vars ? String(vars[name]) : whole));
  };
}

/** Every key of both dictionaries, for the completeness test. */
export const dictionaryKeys = { en: Object.keys(en), ko: Object.keys(ko) } as const;
