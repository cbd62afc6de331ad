/**
 * What every chapter gets checked for by being in the registry: it exists as a
 * folder with its meta, texts in both languages and a chapter module, and its
 * URL parameters survive any value a URL can carry.
 */
import { describe, expect, it } from 'vitest';
import { CHAPTERS } from '../../src/app/catalog';
import { parseParams, serializeParams, type ParamSpec } from '../../src/app/params';
import { CHAPTER_IDS } from '../../src/app/registry';
import { chapterParams, loadTexts } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';

const folders = (glob: Record<string, unknown>) =>
  Object.keys(glob)
    .map((path) => path.split('/').at(-2)!)
    .sort();
const metaFiles = import.meta.glob('../../src/chapters/*/meta.ts');
const indexFiles = import.meta.glob('../../src/chapters/*/index.ts');

const chapter = loadChapter;

/** What a URL may hold: text, nothing, non-numbers, huge numbers, the wrong count of components, markup. */
const HOSTILE = [
  'abc',
  '',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e308',
  '-1e308',
  '1e400',
  '0x10',
  '1,2',
  '1,2,3,4,5',
  '1,2,NaN',
  '1,2,3,Infinity',
  '0,0,0,0',
  '0,0,0',
  ',,,',
  ';;',
  '1;2;3',
  '<img src=x onerror="window.__pwned=1">',
  '"><script>alert(1)</script>',
  '\u202e\u0000\uffff',
  'x'.repeat(5000),
];

/** Is `value` one that the spec can produce (the state a chapter may be given)? */
function isUsable(spec: ParamSpec, value: unknown): boolean {
  const finite = (v: unknown) => typeof v === 'number' && Number.isFinite(v);
  switch (spec.kind) {
    case 'number':
      if (value === null) return spec.default === null;
      return (
        finite(value) &&
        (value as number) >= spec.min &&
        (value as number) <= spec.max &&
        (!spec.integer || Number.isInteger(value))
      );
    case 'enum':
      return (spec.values as readonly unknown[]).includes(value);
    case 'bool':
      return typeof value === 'boolean';
    case 'quat': {
      const q = value as Record<string, number>;
      if (!['x', 'y', 'z', 'w'].every((k) => finite(q[k]))) return false;
      if (spec.general) return [q.x!, q.y!, q.z!, q.w!].every((c) => c >= spec.general!.min && c <= spec.general!.max);
      return Math.abs(Math.hypot(q.x!, q.y!, q.z!, q.w!) - 1) < 1e-5;
    }
    case 'vec3': {
      const v = value as Record<string, number>;
      return ['x', 'y', 'z'].every((k) => finite(v[k])) && (!spec.nonZero || Math.hypot(v.x!, v.y!, v.z!) > 0);
    }
    case 'numbers':
      return value === null || (Array.isArray(value) && value.length === spec.length && value.every(finite));
    case 'list':
      return Array.isArray(value) && value.every((v) => (spec.values as readonly unknown[]).includes(v));
    case 'keys':
      return (
        Array.isArray(value) &&
        value.length >= spec.minKeys &&
        value.length <= spec.maxKeys &&
        value.every(
          (key: unknown) =>
            Array.isArray(key) &&
            key.length === spec.components.length &&
            key.every(
              (c: unknown, i) =>
                finite(c) &&
                (spec.unit || ((c as number) >= spec.components[i]!.min && (c as number) <= spec.components[i]!.max)),
            ),
        )
      );
    case 'times':
      return value === null || (Array.isArray(value) && value.every(finite));
  }
}

describe('the registry', () => {
  it('lists every chapter folder once, and each folder has its meta and its chapter', () => {
    expect(new Set(CHAPTER_IDS).size).toBe(CHAPTER_IDS.length);
    expect(folders(metaFiles)).toEqual([...CHAPTER_IDS].sort());
    expect(folders(indexFiles)).toEqual([...CHAPTER_IDS].sort());
    expect(CHAPTERS.map((entry) => entry.id)).toEqual([...CHAPTER_IDS]);
  });

  it('gives each chapter a title and a summary in both languages', () => {
    for (const { id, meta } of CHAPTERS) {
      for (const lang of ['en', 'ko'] as const) {
        expect(meta.title[lang].trim(), `${id} title ${lang}`).not.toBe('');
        expect(meta.summary[lang].trim(), `${id} summary ${lang}`).not.toBe('');
      }
      expect(meta.title.ko, id).not.toBe(meta.title.en);
    }
  });
});

describe.each(CHAPTER_IDS)('chapter %s', (id) => {
  it('declares its views, texts and parameters consistently', async () => {
    const c = await chapter(id);
    expect(c.views.length, 'views').toBeGreaterThan(0);
    expect(new Set(c.views.map((v) => v.id)).size, 'view ids are unique').toBe(c.views.length);
    const keys = chapterParams(c).map((s) => s.key);
    expect(new Set(keys).size, `parameter keys ${keys.join(', ')}`).toBe(keys.length);
    for (const key of keys) expect(['embed', 'lang', 'play', 'present'], `${key} is the shell's`).not.toContain(key);
    const en = await loadTexts(c, 'en');
    for (const key of [...c.intro, ...c.prose, ...(c.proseHeading ? [c.proseHeading] : [])])
      expect(en, key).toHaveProperty(key);
  });

  it('parses every hostile value of every parameter into a usable state, with a notice, and never throws', async () => {
    const specs = chapterParams(await chapter(id));
    for (const spec of specs) {
      for (const raw of HOSTILE) {
        const label = `${spec.key}=${raw.slice(0, 30)}`;
        const { state, notices } = parseParams(specs, new URLSearchParams([[spec.key, raw]]));
        const value = (state as Record<string, unknown>)[spec.key];
        expect(isUsable(spec, value), `${label} gave ${JSON.stringify(value)}`).toBe(true);
        // The values some kinds take as given: an empty list ("show nothing"), and zero for a vector that may be
        // zero (Euler angles 0,0,0: no rotation, unlike a rotation axis, which is declared nonZero), and the zero
        // quaternion where a general quaternion is meant (algebra's p and q: a number, only no rotation), and
        // 1,2 for a list of two numbers (complex's p: the point 1 + 2i).
        const accepted =
          (spec.kind === 'list' && raw === '') ||
          (spec.kind === 'vec3' && !spec.nonZero && raw === '0,0,0') ||
          (spec.kind === 'quat' && spec.general !== undefined && raw === '0,0,0,0') ||
          (spec.kind === 'numbers' && spec.length === 2 && raw === '1,2');
        if (!accepted)
          expect(
            notices.map((n) => n.name),
            label,
          ).toEqual([spec.key]);
        for (const notice of notices)
          expect(notice.value.length, `${label}: the echo is shortened`).toBeLessThanOrEqual(41);
        // What is written back reads back the same, silently.
        const again = parseParams(specs, new URLSearchParams(serializeParams(specs, state)));
        expect(again.notices, `${label} round trip`).toEqual([]);
        expect(again.state, `${label} round trip`).toEqual(state);
      }
    }
  });

  it('gives every default silently when the URL has nothing', async () => {
    const specs = chapterParams(await chapter(id));
    const { state, notices } = parseParams(specs, new URLSearchParams());
    expect(notices).toEqual([]);
    for (const spec of specs) expect(isUsable(spec, (state as Record<string, unknown>)[spec.key]), spec.key).toBe(true);
    expect(serializeParams(specs, state)).toEqual([]);
  });
});
