/**
 * How snippets are written: numbers with the page's decimals (more only where
 * those would change the value), comments in the page's language, nothing in
 * a Korean snippet that reads as an English sentence, and the interpreter
 * that runs the Unity snippets agreeing with what Unity documents.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { CHAPTER_IDS } from '../../src/app/registry';
import { codeNumber, csFloat } from '../../src/code/number';
import { comment, renderCode } from '../../src/code/text';
import { shellEn } from '../../src/i18n/shell.en';
import { shellKo } from '../../src/i18n/shell.ko';
import { translator } from '../../src/i18n';
import { parseParams } from '../../src/app/params';
import { chapterParams } from '../../src/app/runtime';
import { chapterCode, chapterTexts, loadChapter } from './chapter';
import { englishText, runUnity, vecOf } from './engines';
import { expectVec } from './helpers';

// Loading the eleven chapter modules (three.js, scenes) takes seconds on a busy machine: once, before the tests.
beforeAll(async () => {
  for (const id of CHAPTER_IDS) await loadChapter(id);
}, 120_000);

describe('numbers in code', () => {
  it('keeps the decimals the page shows when they hold the value', () => {
    expect(codeNumber(0.5, 4)).toBe('0.5000');
    expect(codeNumber(30, 2)).toBe('30.00');
    expect(codeNumber(-0.00001, 4)).toBe('-0.00001');
    expect(codeNumber(-0, 4)).toBe('0.0000');
    expect(codeNumber(-1e-14, 4)).toBe('0.0000');
    expect(csFloat(-45, 2)).toBe('-45.00f');
  });

  it('writes more decimals where those would change the value, up to 10', () => {
    expect(codeNumber(0.7071068, 4)).toBe('0.7071068');
    expect(codeNumber(Math.SQRT1_2, 4)).toBe('0.7071067812');
    expect(Math.abs(Number(codeNumber(Math.sin(Math.PI / 8), 4)) - Math.sin(Math.PI / 8))).toBeLessThan(1e-10);
    expect(codeNumber(1 / 3, 4)).toBe('0.3333333333');
  });

  it('never writes code that does not parse', () => {
    expect(codeNumber(Number.NaN, 4)).toBe('0.0000');
    expect(codeNumber(Number.POSITIVE_INFINITY, 2)).toBe('0.00');
  });
});

describe('comments', () => {
  it('are written in the page’s language, from the chapter’s own texts or the shell’s', async () => {
    const texts = await chapterTexts('rotation');
    const text = [comment('rotation.code.rq'), comment('code.unity.mirror'), 'const x = 1;'];
    expect(renderCode(text, translator('en', texts))).toBe(
      `// rq: turned by q first, then by r.\n// ${shellEn['code.unity.mirror']}\nconst x = 1;`,
    );
    expect(renderCode(text, translator('ko', texts))).toBe(
      `// ${texts.ko['rotation.code.rq']}\n// ${shellKo['code.unity.mirror']}\nconst x = 1;`,
    );
  });

  it('the shell keeps only what several chapters say (code.*), and each chapter’s own stay in its folder', () => {
    const keys = Object.keys(shellEn).filter((key) => key.startsWith('code.')) as (keyof typeof shellEn)[];
    const placeholders = (text: string) => [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const key of keys) {
      expect(placeholders(shellKo[key]), key).toEqual(placeholders(shellEn[key]));
      if (!['code.engine.three', 'code.engine.unity'].includes(key)) expect(shellKo[key], key).not.toBe(shellEn[key]);
    }
    // No shell code key names one chapter (code.kf3d.…, code.slerp.…): those are the chapter's `<id>.code.*`.
    const named = /^code\.(?:euler|kf2d|kf3d|ei|algebra|complex|rotation|slerp|matrix|gimbal|pipeline)\./;
    expect(keys.filter((key) => named.test(key))).toEqual([]);
  });

  it('leave no English sentence in a Korean snippet (code is names and numbers)', async () => {
    // The contract spec's test for a Korean page: three English words in a row, outside terms it allows.
    const terms = /\b(?:slerp|nlerp|lerp|squad|Catmull|Rom|three|js|Unity|WebGL|KaTeX|Quaternion|Lab|fps)\b/g;
    const sentence = /[A-Za-z][a-z']+(?:[ ,]+[A-Za-z][a-z']+){2,}/;
    const queries: Record<string, string[]> = {
      euler: ['', 'order=YXZ'],
      'keyframes-3d': ['interp=cubic&t=0.4', 't=0.4'],
      slerp: ['q=0,0,0.5,-0.8660254&t=0.25&long=1', 'q=0,0,0,-1&long=1', 'q=0,0,0.866025,-0.5'],
      matrix: ['', 'm=1,0,0,0,1,0,0,0,1'],
      gimbal: ['', 'drive=quat'],
      rotation: ['rangle=30'],
      complex: ['r=2'],
      pipeline: ['interp=squad&t=0.3'],
    };
    for (const id of CHAPTER_IDS) {
      const ko = translator('ko', await chapterTexts(id));
      for (const query of queries[id] ?? ['']) {
        const { sample } = await chapterCode(id, query);
        for (const text of [sample.three, sample.unity]) {
          for (const line of renderCode(text, ko).split('\n')) {
            expect(sentence.test(line.replace(terms, '·')), `${id}?${query}: ${line}`).toBe(false);
            // A key with no text would be written as the key itself.
            expect(line, `${id}?${query}`).not.toMatch(/^\/\/ (?:[a-z0-9-]+\.)?code\.[\w.]+$/);
          }
        }
      }
    }
  });
});

describe('the Unity interpreter', () => {
  it('turns as Unity documents: Euler(0, 90, 0) takes forward to right, and Euler turns about z, then x, then y', () => {
    const run = runUnity([
      'Vector3 a = Quaternion.Euler(0f, 90f, 0f) * Vector3.forward;',
      'Vector3 b = Quaternion.Euler(90f, 90f, 0f) * Vector3.forward;',
      'Vector3 c = Quaternion.AngleAxis(90f, Vector3.up) * (Quaternion.AngleAxis(90f, Vector3.right) * Vector3.forward);',
    ]);
    expectVec(vecOf(run.a), { x: 1, y: 0, z: 0 }, 1e-7);
    expectVec(vecOf(run.b), vecOf(run.c), 1e-7);
    expectVec(vecOf(run.b), { x: 0, y: -1, z: 0 }, 1e-7);
  });

  it('refuses C# that would not compile: a double where a float belongs, an undeclared name', () => {
    expect(() => runUnity(['float t = 0.5;'])).toThrow(/double/);
    expect(() => runUnity(['float t = s;'])).toThrow(/unknown name/);
    expect(() => runUnity(['Vector3 v = Quaternion.identity;'])).toThrow(/declared Vector3/);
  });
});

describe('hostile links', () => {
  it('never make a chapter’s code throw, nor write NaN or Infinity', async () => {
    const values = ['abc', '', '1e400', '-1e308', '0,0,0,0', '1,2,NaN', '-720', '1'];
    for (const id of CHAPTER_IDS) {
      const chapter = await loadChapter(id);
      for (const spec of chapterParams(chapter)) {
        for (const value of values) {
          let state = parseParams(chapterParams(chapter), new URLSearchParams({ [spec.key]: value })).state as Record<
            string,
            unknown
          >;
          if (chapter.local) state = { ...state, ...chapter.local(state as never) };
          const sample = chapter.code!(chapter.model(state as never), state as never);
          for (const text of [sample.three, sample.unity])
            expect(englishText(text), `${id}?${spec.key}=${value}`).not.toMatch(/NaN|Infinity|undefined/);
        }
      }
    }
  });
});
