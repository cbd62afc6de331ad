import { describe, expect, it } from 'vitest';
import { chooseLang, translator } from '../../src/i18n';
import { shellEn } from '../../src/i18n/shell.en';
import { shellKo } from '../../src/i18n/shell.ko';

type Texts = Record<string, string>;
const english = import.meta.glob<Texts>('../../src/chapters/*/text.en.ts', { eager: true, import: 'default' });
const korean = import.meta.glob<Texts>('../../src/chapters/*/text.ko.ts', { eager: true, import: 'default' });
const folder = (path: string) => path.split('/').at(-2)!;

/** Every room's text: the shell's and each chapter's, English beside Korean. */
const rooms: [string, Texts, Texts | undefined][] = [
  ['shell', shellEn, shellKo],
  ...Object.entries(english).map(([path, en]): [string, Texts, Texts | undefined] => [
    folder(path),
    en,
    korean[path.replace('text.en', 'text.ko')],
  ]),
];
const placeholders = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();

describe.each(rooms)('text of %s', (room, en, ko) => {
  it('exists in Korean with the same keys', () => {
    expect(ko, `${room} has no text.ko.ts`).toBeDefined();
    expect(Object.keys(ko!).sort()).toEqual(Object.keys(en).sort());
  });

  it('has no empty text, and the same placeholders in both languages', () => {
    for (const key of Object.keys(en)) {
      expect(en[key]!.trim(), key).not.toBe('');
      expect(ko![key]?.trim(), key).not.toBe('');
      expect(placeholders(ko![key] ?? ''), key).toEqual(placeholders(en[key]!));
    }
  });

  it('actually translates: Korean differs from English for sentences', () => {
    const same = Object.keys(en).filter((k) => en[k]!.includes(' ') && en[k] === ko![k]);
    expect(same).toEqual([]);
  });

  it("keeps a chapter's keys in its own namespace", () => {
    if (room === 'shell') return;
    expect(Object.keys(en).filter((k) => !k.startsWith(`${room}.`))).toEqual([]);
  });
});

describe('translator', () => {
  it('chooses lang= first, then the browser, then English', () => {
    expect(chooseLang('ko', ['en-US'])).toBe('ko');
    expect(chooseLang('fr', ['ko-KR', 'en'])).toBe('ko');
    expect(chooseLang(null, ['de-DE', 'en-GB'])).toBe('en');
    expect(chooseLang(null, ['de-DE'])).toBe('en');
    expect(chooseLang(null, [])).toBe('en');
  });

  it("looks up a chapter's own text first, then the shell's, in the chosen language", () => {
    const texts = { en: { 'demo.hello': 'Hello {name}' }, ko: { 'demo.hello': '{name} 님, 안녕하세요' } };
    expect(translator('en', texts)('demo.hello', { name: 'Ada' })).toBe('Hello Ada');
    expect(translator('ko', texts)('demo.hello', { name: 'Ada' })).toBe('Ada 님, 안녕하세요');
    expect(translator('ko', texts)('toc.heading')).toBe('단원');
    // A chapter's key is not known to the shell's translator.
    expect(translator('ko')('demo.hello' as never)).toBe('demo.hello');
  });

  it('fills placeholders as text', () => {
    const t = translator('en');
    expect(t('notice.clamped', { name: 'x', value: '<b>500</b>', used: '180' })).toBe(
      '“x” = <b>500</b> is out of range; clamped to 180.',
    );
  });
});
