import { describe, expect, it } from 'vitest';
import { chooseLang, dictionaryKeys, translator } from '../../src/i18n';
import { en } from '../../src/i18n/en';
import { ko } from '../../src/i18n/ko';

describe('i18n', () => {
  it('has the same keys in English and Korean', () => {
    const missingInKo = dictionaryKeys.en.filter((k) => !dictionaryKeys.ko.includes(k));
    const missingInEn = dictionaryKeys.ko.filter((k) => !dictionaryKeys.en.includes(k));
    expect(missingInKo).toEqual([]);
    expect(missingInEn).toEqual([]);
  });

  it('has no empty text, and every placeholder of a key in both languages', () => {
    const placeholders = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of Object.keys(en) as (keyof typeof en)[]) {
      expect(en[key].trim(), key).not.toBe('');
      expect(ko[key].trim(), key).not.toBe('');
      expect(placeholders(ko[key]), key).toEqual(placeholders(en[key]));
    }
  });

  it('actually translates: Korean text differs from English for sentences', () => {
    const sentences = (Object.keys(en) as (keyof typeof en)[]).filter((k) => en[k].includes(' '));
    const same = sentences.filter((k) => en[k] === ko[k]);
    expect(same).toEqual([]);
  });

  it('chooses lang= first, then the browser, then English', () => {
    expect(chooseLang('ko', ['en-US'])).toBe('ko');
    expect(chooseLang('fr', ['ko-KR', 'en'])).toBe('ko');
    expect(chooseLang(null, ['de-DE', 'en-GB'])).toBe('en');
    expect(chooseLang(null, ['de-DE'])).toBe('en');
    expect(chooseLang(null, [])).toBe('en');
  });

  it('fills placeholders as text', () => {
    const t = translator('en');
    expect(t('notice.clamped', { name: 'x', value: '<b>500</b>', used: '180' })).toBe('“x” = <b>500</b> is out of range; clamped to 180.');
    expect(translator('ko')('toc.heading')).toBe('단원');
  });
});
