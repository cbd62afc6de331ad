/**
 * The chapter contract's DOM part, checked once for every chapter in the registry (e2e/contract.spec.ts keeps what
 * needs a browser): every typed field keeps each key typed through the next frame and a slider's field takes the
 * value; a hostile URL throws nothing, becomes no HTML and leaves nothing bad in the URL; a link naming a view other
 * than the primary one marks that view's regions on the full page. Run in two files (contract-even, contract-odd), each
 * half the chapters, so that the test workers share it.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { CHAPTER_IDS } from '../../src/app/registry';
import { parseParams, serializeParams } from '../../src/app/params';
import { buildHash } from '../../src/app/route';
import { chapterParams } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';
import { mountForTest, type TestMount } from './mount';

/** A value in [min, max] with two decimals, negative where the range allows: the kind a student types. */
function typedValue(min: number, max: number): number {
  const value = min < 0 ? -Math.min(-min, max - min) * 0.37 : min + (max - min) * 0.37;
  return Math.round(value * 100) / 100;
}

/** The elements matching `selector` that are shown: not inside a `[hidden]` element. */
const shown = <E extends Element>(root: Element, selector: string): E[] =>
  [...root.querySelectorAll<E>(selector)].filter((element) => !element.closest('[hidden]'));

/** Every parameter at once set to one of these, in turn. */
const HOSTILE_VALUES = [
  '<img src=x onerror="window.__pwned=1">',
  'NaN',
  '1e308',
  '-Infinity',
  '1,2',
  '',
  '"><svg onload="window.__pwned=1">',
];

/**
 * A test that types into every field (a frame after each key, the chapter redrawn in it) or mounts the chapter once
 * per view: a few seconds on an idle machine, several times that on a busy 2-core one.
 */
const LONG = 90_000;

let mounted: TestMount | null = null;

/** The contract for the chapters of the registry whose index has the parity given (0: even, 1: odd). */
export function describeContract(parity: 0 | 1): void {
  afterEach(() => {
    mounted?.dispose();
    mounted = null;
  });
  for (const id of CHAPTER_IDS.filter((_, index) => index % 2 === parity)) describeChapter(id);
}

function describeChapter(id: string): void {
  describe(`contract: ${id} in a DOM`, () => {
    it(
      'every typed field keeps each key typed, and a slider’s field takes the value',
      async () => {
        mounted = await mountForTest(id, '', { lang: 'en' });
        const m = mounted;
        await m.frame();
        /**
         * Types `text` into `field` key by key, focused as a student's field is (the runtime never rewrites a focused
         * field): after each key the next frame, in which the runtime redraws, still shows all typed.
         */
        const typeKeyByKey = (field: HTMLInputElement, text: string, label: string) =>
          m.type(field, text, async (typed) => {
            expect(document.activeElement, `${label} focused`).toBe(field);
            await m.frame();
            expect(field.value, `${label} after typing "${typed}"`).toBe(typed);
          });

        // Every chapter takes typed numbers somewhere: a slider's field, a vector, a matrix or a quaternion's components.
        expect(shown(m.root, 'input.number-field').length, 'typed fields').toBeGreaterThan(0);
        const sliders = shown(m.root, '.slider-field');
        for (const [i, slider] of sliders.entries()) {
          const field = slider.querySelector<HTMLInputElement>('input.number-field')!;
          const range = slider.querySelector<HTMLInputElement>('input[type="range"]')!;
          const value = typedValue(Number(range.getAttribute('min')), Number(range.getAttribute('max')));
          // The lecture writes −45 with the Unicode minus; every other field gets the ASCII one.
          const text = i === 0 && value < 0 ? `\u2212${-value}` : String(value);
          await typeKeyByKey(field, text, `field ${i}`);
          await m.frame();
          expect(Number(field.value.replace('\u2212', '-')), `field ${i} after Enter`).toBeCloseTo(value, 9);
          expect(slider.querySelector('.field-error')!.textContent, `field ${i} message`).toBe('');
          const key = field.getAttribute('data-key');
          const state = await m.state();
          if (key && typeof state[key] === 'number') expect(state[key], `data-state ${key}`).toBeCloseTo(value, 9);
        }
        // The typed fields that are not a slider's (vectors, a matrix, a quaternion's components): every key typed
        // stays in the field through the next frame, whatever the page redraws meanwhile.
        const others = shown<HTMLInputElement>(m.root, 'input.number-field').filter((e) => !e.closest('.slider-field'));
        for (const [i, field] of others.entries()) {
          const label = field.getAttribute('aria-label') ?? `typed field ${i}`;
          // A whole-number field (type=number: a count) reads a lone “-” as empty; the others take any decimal.
          const text = field.getAttribute('type') === 'number' ? '12' : '-0.5';
          await typeKeyByKey(field, text, label);
        }
      },
      LONG,
    );

    it('a hostile URL throws nothing and becomes no HTML', async () => {
      // The keys the chapter publishes, as a student's link would name them.
      const plain = await mountForTest(id, '', { lang: 'en' });
      // Loaded once mounted: the mount readies the document for KaTeX, which a chapter's modules may run on import.
      const specs = chapterParams(await loadChapter(id));
      const keys = Object.keys(await plain.state()).filter((k) => k !== 'playing');
      plain.dispose();
      const query = keys
        .map((k, i) => `${k}=${encodeURIComponent(HOSTILE_VALUES[i % HOSTILE_VALUES.length]!)}`)
        .join('&');

      const errors: unknown[] = [];
      const onError = (event: ErrorEvent) => errors.push(event.error ?? event.message);
      window.addEventListener('error', onError);
      try {
        // Throws nothing: not while mounting, nor in the frames after.
        mounted = await mountForTest(id, query, { lang: 'en' });
        await mounted.frame();
        await mounted.frame();
      } finally {
        window.removeEventListener('error', onError);
      }
      expect(errors, 'errors').toEqual([]);
      expect(mounted.root.classList.contains(`chapter-${id}`)).toBe(true);
      expect(mounted.root.dataset.state).toBeDefined();
      expect(mounted.notices.length, 'notices').toBeGreaterThan(0);
      expect(document.querySelectorAll('img[src="x"], svg[onload]').length).toBe(0);
      expect((window as unknown as { __pwned?: number }).__pwned).toBeUndefined();
      // The URL holds only values in use: as the shell writes it on mount (from the parsed state) and after each
      // change the chapter reports.
      const parsed = parseParams(specs, new URLSearchParams(query)).state as Record<string, unknown>;
      for (const state of [parsed, ...mounted.changes]) {
        const hash = buildHash(id, [...serializeParams(specs, state as never), ['lang', 'en']]);
        expect(hash).not.toMatch(/%3C|<|NaN|Infinity/);
      }
    });

    it(
      'a link naming a view other than the primary one marks that view’s regions on the full page; the primary marks none',
      async () => {
        mounted = await mountForTest(id, '', { lang: 'en' });
        const chapter = await loadChapter(id);
        const views = (mounted.root.dataset.views ?? '').split(' ').filter(Boolean);
        expect(views.length).toBeGreaterThan(0);
        expect(views).toEqual(chapter.views.map((v) => v.id));
        for (const [index, view] of views.entries()) {
          if (index > 0) {
            mounted.dispose();
            mounted = await mountForTest(id, `view=${view}`, { lang: 'en' });
          }
          const state = await mounted.state();
          if (views.length > 1) expect(state.view).toBe(view);
          else expect(state).toHaveProperty('playing');
          const named = [...mounted.root.querySelectorAll<HTMLElement>('.view-named')];
          if (index === 0) {
            expect(named.length, view).toBe(0);
            continue;
          }
          // The regions the chapter declares for the view, and only those.
          const regions = chapter.views[index]!.regions ?? [view];
          const expected = [...mounted.root.querySelectorAll<HTMLElement>('[data-region]')].filter((e) =>
            regions.includes(e.dataset.region!),
          );
          expect(expected.length, `${view} regions`).toBeGreaterThan(0);
          expect(named, `${view} marked`).toEqual(expected);
        }
      },
      LONG,
    );

    it(
      'embedded, a link naming a view sets the switch to it and shows that view’s regions alone',
      async () => {
        mounted = await mountForTest(id, '', { lang: 'en', embed: true });
        const chapter = await loadChapter(id);
        const views = chapter.views.map((v) => v.id);
        for (const [index, view] of views.entries()) {
          if (index > 0) {
            mounted.dispose();
            mounted = await mountForTest(id, `view=${view}`, { lang: 'en', embed: true });
          }
          await mounted.frame();
          if (views.length > 1) {
            const switched = mounted.root.querySelectorAll<HTMLInputElement>('.view-switch input:checked');
            expect(
              [...switched].map((input) => input.value),
              `${view}: the switch`,
            ).toEqual([view]);
          }
          const regions = chapter.views[index]!.regions ?? [view];
          const shownRegions = shown<HTMLElement>(mounted.root, '[data-region]').map((e) => e.dataset.region);
          expect(shownRegions.length, `${view} regions`).toBeGreaterThan(0);
          expect(new Set(shownRegions), `${view}: regions shown`).toEqual(new Set(regions));
        }
      },
      LONG,
    );
  });
}
