import { describe, expect, it } from 'vitest';
import { chooseLang, translator } from '../../src/i18n';
import { CHAPTERS } from '../../src/app/registry';
import { en } from '../../src/i18n/en';
import { ko } from '../../src/i18n/ko';

describe('i18n', () => {
  it('has the same keys in English and Korean', () => {
    const enKeys = Object.keys(en), koKeys = Object.keys(ko);
    const missingInKo = enKeys.filter((k) => !koKeys.includes(k));
    const missingInEn = koKeys.filter((k) => !enKeys.includes(k));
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

  it('has a chapter\'s text once the chapter is loaded, in both languages', async () => {
    const euler = CHAPTERS.find((c) => c.id === 'euler')!;
    expect(translator('ko')('euler.angles')).toBe('euler.angles');
    await euler.load();
    expect(translator('en')('euler.angles')).toBe(en['euler.angles']);
    expect(translator('ko')('euler.angles')).toBe(ko['euler.angles']);
  });

  it('fills placeholders as text', () => {
    const t = translator('en');
    expect(t('notice.clamped', { name: 'x', value: '<b>500</b>', used: '180' })).toBe('“x” = <b>500</b> is out of range; clamped to 180.');
    expect(translator('ko')('toc.heading')).toBe('단원');
  });
});
