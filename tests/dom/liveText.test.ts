// @vitest-environment happy-dom
/**
 * The language switched in place (MountedChapter.setLanguage, src/app/liveText.ts): for every chapter, a page
 * mounted in one language and switched to the other shows what a page mounted in that language shows — every
 * sentence, accessible name and number — and keeps its state and the student's edits.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { CHAPTER_IDS } from '../../src/app/registry';
import { translatorWith, type Lang } from '../../src/i18n';
import { chapterTexts } from '../code/chapter';
import { shellEn } from '../../src/i18n/shell.en';
import { shellKo } from '../../src/i18n/shell.ko';
import { mountForTest, type MountOptionsForTest, type TestMount } from './mount';
import { words } from './words';

const mounts: TestMount[] = [];
afterEach(() => {
  for (const m of mounts.splice(0)) m.dispose();
});
const mount = async (id: string, query: string, options: MountOptionsForTest) => {
  const m = await mountForTest(id, query, options);
  mounts.push(m);
  await m.frame();
  return m;
};

/** Mounted in `from`, switched to `to`: its words, state and URL state beside those of a page mounted in `to`. */
async function switched(id: string, from: Lang, to: Lang, options: MountOptionsForTest = {}) {
  const before = await mount(id, '', { ...options, lang: from });
  const texts = await chapterTexts(id);
  before.chapter.setLanguage(to, texts[to], id);
  const after = { words: words(before.root), state: before.root.dataset.state };
  before.dispose();
  const fresh = await mount(id, '', { ...options, lang: to });
  return { after, fresh: { words: words(fresh.root), state: fresh.root.dataset.state } };
}

describe('the language switched in place', () => {
  for (const id of CHAPTER_IDS) {
    it(`${id}: English → Korean and Korean → English read as a page opened in that language`, async () => {
      for (const [from, to] of [
        ['en', 'ko'],
        ['ko', 'en'],
      ] as const) {
        const { after, fresh } = await switched(id, from, to);
        expect(after.words, `${id} ${from} → ${to}`).toEqual(fresh.words);
        expect(after.state).toBe(fresh.state);
      }
      // Embedded: the view switch and the drawer's summary too.
      const { after, fresh } = await switched(id, 'en', 'ko', { embed: true });
      expect(after.words, `${id} embedded`).toEqual(fresh.words);
    }, 60_000);
  }
});

describe('each sentence translates one way', () => {
  // The switch finds a sentence's key by its words: two keys that say the same in one language must say the same
  // in the other too, or it could not tell which translation is meant.
  for (const id of CHAPTER_IDS) {
    it(`${id}: no two keys share a sentence in one language and differ in the other`, async () => {
      const texts = await chapterTexts(id);
      const all: Record<Lang, Record<string, string>> = {
        en: { ...shellEn, ...texts.en },
        ko: { ...shellKo, ...texts.ko },
      };
      const clashes: string[] = [];
      for (const [from, to] of [
        ['en', 'ko'],
        ['ko', 'en'],
      ] as const) {
        const keysOf = new Map<string, string[]>();
        for (const [key, text] of Object.entries(all[from])) keysOf.set(text, [...(keysOf.get(text) ?? []), key]);
        for (const [text, keys] of keysOf)
          if (new Set(keys.map((key) => all[to][key])).size > 1) clashes.push(`${from} “${text}”: ${keys.join(', ')}`);
      }
      expect(clashes).toEqual([]);
    });
  }
});

describe('what the switch keeps', () => {
  it('the state, the edits to undo and what plays; the texts of a draw follow at once', async () => {
    const texts = await chapterTexts('euler');
    const m = await mount('euler', 'x=45&y=60&z=-45', { lang: 'en' });
    await m.type('input.number-field[data-key="x"]', '30');
    m.chapter.step(-1);
    await m.frame();
    const before = m.root.dataset.state;
    expect(m.find('.step-status').textContent).toBe(m.text('euler.step.world', { n: 2, angle: '60.00°', axis: 'y' }));

    m.chapter.setLanguage('ko', texts.ko, 'euler');
    // In the same task: no frame, no remount.
    expect(m.find('.step-status').textContent).toBe(
      translatorWith('ko', texts.ko)('euler.step.world', { n: 2, angle: '60.00°', axis: 'y' }),
    );
    expect(m.root.isConnected).toBe(true);
    expect(m.root.dataset.state).toBe(before);
    expect(m.chapter.canUndo).toBe(true);
    m.chapter.undo();
    m.chapter.undo();
    expect(await m.state<{ x: number; step: number }>()).toMatchObject({ x: 45, step: 3 });
  });

  it('a chapter that plays goes on playing', async () => {
    const texts = await chapterTexts('slerp');
    const m = await mount('slerp', '', { lang: 'en' });
    m.chapter.playPause();
    await m.frame();
    expect((await m.state<{ playing: boolean }>()).playing).toBe(true);
    m.chapter.setLanguage('ko', texts.ko, 'slerp');
    await m.frame();
    const playing = await m.state<{ playing: boolean; t: number }>();
    expect(playing.playing).toBe(true);
    await new Promise((resolve) => setTimeout(resolve, 100));
    expect((await m.state<{ t: number }>()).t).toBeGreaterThan(playing.t);
    expect(m.find('[data-action="play"]').textContent).toBe(texts.ko['slerp.pause']);
  });
});
