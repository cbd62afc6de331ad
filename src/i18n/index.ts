/**
 * Language choice and lookup. `lang=` in the URL wins, else the browser's
 * preferred languages, else English.
 */
import type { I18nKey } from './en';
import { chaptersEn } from './chapters.en';
import { chaptersKo } from './chapters.ko';
import { shellEn } from './shell.en';
import { shellKo } from './shell.ko';

export type { I18nKey };
export const LANGS = ['en', 'ko'] as const;
export type Lang = (typeof LANGS)[number];
export type Translate = (key: I18nKey, vars?: Readonly<Record<string, string | number>>) => string;

/**
 * What is loaded so far: the shell's text at start, each chapter's when the chapter loads (see
 * registry.ts), so the first page does not carry every chapter's sentences. en.ts and ko.ts are
 * the whole key set (type-checked, and compared by a unit test).
 */
const dictionaries: Record<Lang, Record<string, string>> = { en: { ...shellEn, ...chaptersEn }, ko: { ...shellKo, ...chaptersKo } };

/** Adds a chapter's text in both languages (its ko file is typed against its en file). */
export function addTexts(englishTexts: Readonly<Record<string, string>>, koreanTexts: Readonly<Record<string, string>>): void {
  Object.assign(dictionaries.en, englishTexts);
  Object.assign(dictionaries.ko, koreanTexts);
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

/** A lookup for one language; `{name}` placeholders are filled from `vars` (as text, never HTML). */
export function translator(lang: Lang): Translate {
  const dictionary = dictionaries[lang];
  return (key, vars) => {
    const text = dictionary[key] ?? dictionaries.en[key] ?? key;
    if (!vars) return text;
    return text.replace(/\{(\w+)\}/g, (whole, name: string) => (name in vars ? String(vars[name]) : whole));
  };
}
