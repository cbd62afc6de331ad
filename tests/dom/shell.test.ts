// @vitest-environment happy-dom
/**
 * The app's shell (src/app/shell.ts) started in a DOM, without a browser, for what it does with a chapter: the notices
 * and the URL rewritten for malformed and invalid parameters, an unknown chapter, the language and its switch, a hash
 * edited by hand, play=1 under reduced motion, a link right after a change, and "Open the full chapter". One shell for
 * the file, as in the page: each test goes to its URL as a link does (a hashchange). What needs a real browser (the
 * scripts loaded, thumbnails, back and forward, the browser's locale, axe, the presenter theme's colours) stays in
 * e2e/shell.spec.ts.
 */
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { startShell } from '../../src/app/shell';
import { translator } from '../../src/i18n';
import { OnScreen, mountForTest } from './mount';
import { choose } from '../helpers/dom-controls';

const root = document.createElement('div');
const en = translator('en');

/** Waits (real time) until `done` holds. */
async function until(done: () => boolean, what: string): Promise<void> {
  for (let waited = 0; !done(); waited += 10) {
    if (waited > 20_000) throw new Error(`waited 20 s for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 10));
  }
}
/** Goes to `hash` as a link does and waits until the chapter `id` (null: the contents) is there, its state drawn. */
async function go(hash: string, id: string | null): Promise<void> {
  const shown = () => root.querySelector(id === null ? '.toc' : `.chapter-${id}[data-state]`);
  const before = shown();
  location.hash = hash;
  await until(() => shown() !== null && shown() !== before, hash);
}
const hashParams = () => new URLSearchParams(location.hash.slice(location.hash.indexOf('?') + 1));
const notices = () => root.querySelector('.notices')?.textContent ?? '';

beforeAll(async () => {
  // The chapters' styles and KaTeX as mountForTest sets them up (standards mode; views on screen).
  (await mountForTest('euler')).dispose();
  window.IntersectionObserver = OnScreen as unknown as typeof IntersectionObserver;
  // happy-dom fires hashchange for history.replaceState too (a browser does not): the shell's own rewrite of the URL
  // would render the page again, from the URL as rewritten. Those events stop here, before the shell's listener.
  const replaced = new Set<string>();
  const replaceState = history.replaceState.bind(history);
  history.replaceState = (data: unknown, unused: string, url?: string | URL | null) => {
    const before = location.href;
    replaceState(data, unused, url);
    // The same address again fires nothing: a mark left for it would swallow a later link to it.
    if (location.href !== before) replaced.add(location.href);
  };
  window.addEventListener('hashchange', (event) => {
    if (replaced.delete(event.newURL)) event.stopImmediatePropagation();
  });
  document.body.append(root);
  history.replaceState(null, '', '/#/?lang=en');
  startShell(root);
  await until(() => root.querySelector('.toc') !== null, 'the contents');
}, 60_000);
afterAll(() => vi.restoreAllMocks());

describe('the shell in a DOM', () => {
  it('malformed parameters show a notice, use defaults and are rewritten', async () => {
    await go('#/euler?order=abc&x=999&y=NaN&step=7&lang=en', 'euler');
    expect(notices()).toContain(en('notice.invalid', { name: 'order', value: 'abc', used: 'xyz' }));
    expect(notices()).toContain(en('notice.clamped', { name: 'x', value: '999', used: '180' }));
    expect(notices()).toContain('“y” could not use “NaN”');
    const state = JSON.parse(root.querySelector<HTMLElement>('.chapter')!.dataset.state!) as Record<string, unknown>;
    expect(state).toMatchObject({ order: 'xyz', x: 180, y: 40, step: 3 });
    expect(hashParams().get('x')).toBe('180');
    expect(hashParams().has('order')).toBe(false);
    expect(hashParams().has('y')).toBe(false);
  });

  it('junk keys in a link: the notice names the default keys instead of writing out their numbers', async () => {
    await go('#/keyframes-3d?keys=junk&lang=en', 'keyframes-3d');
    expect(notices()).toContain(en('notice.invalidDefault', { name: 'keys', value: 'junk' }));
    expect(notices()).not.toMatch(/-3,0,0/);
    await go('#/?lang=ko', null);
    await go('#/keyframes-3d?keys=junk&lang=ko', 'keyframes-3d');
    expect(notices()).toContain(translator('ko')('notice.invalidDefault', { name: 'keys', value: 'junk' }));
  });

  it('an unknown chapter shows the contents and a notice', async () => {
    await go('#/no-such-chapter?lang=en', null);
    expect(notices()).toContain('no-such-chapter');
  });

  it('Korean: lang=ko, <html lang>, and the switch back to English', async () => {
    await go('#/euler?lang=ko', 'euler');
    expect(document.documentElement.lang).toBe('ko');
    expect(root.querySelector('.chapter-header h1')?.textContent).toBe('오일러 변환');
    expect(root.querySelector('.chapter-panel .panel-section h2')?.textContent).toBe('오일러 각');
    const select = root.querySelector<HTMLSelectElement>('#lang-switch')!;
    const chapter = root.querySelector('.chapter');
    select.focus();
    select.value = 'en';
    select.dispatchEvent(new Event('change', { bubbles: true }));
    await until(() => root.querySelector('.chapter-header h1')?.textContent === 'Euler transforms', 'English');
    expect(document.documentElement.lang).toBe('en');
    expect(location.href).toContain('lang=en');
    // In place: the same chapter, its panel in English, the header's links too, and the switch keeps the focus.
    expect(root.querySelector('.chapter')).toBe(chapter);
    expect(root.querySelector('.chapter-panel .panel-section h2')?.textContent).toBe('Euler angles');
    expect(root.querySelector('.chapter-nav [aria-current="page"]')?.textContent).toBe('Euler transforms');
    expect(document.activeElement?.id).toBe('lang-switch');
    expect(root.querySelector('[data-action="present"]')?.textContent).toBe(en('tools.present'));
  });

  it('presenter mode switches in place: the same chapter, its scene made again; the edits can be undone; R goes to the link’s state', async () => {
    await go('#/euler?x=10&lang=en', 'euler');
    const slider = root.querySelector<HTMLInputElement>('input[type="range"][data-key="x"]')!;
    slider.value = '35';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    const x = () => (JSON.parse(root.querySelector<HTMLElement>('.chapter')!.dataset.state!) as { x: number }).x;
    await until(() => x() === 35, 'x = 35');
    const chapter = root.querySelector('.chapter');
    const viewport = root.querySelector<HTMLElement>('.viewport')!;
    expect(viewport.dataset.palette).toBe('light');
    root.querySelector<HTMLButtonElement>('[data-action="present"]')!.click();
    await until(() => document.documentElement.classList.contains('present'), 'P');
    expect(root.querySelector('.chapter')).toBe(chapter);
    // The 3D views are made again in the presenter's palette, in the same place and regions.
    const made = root.querySelector<HTMLElement>('.viewport')!;
    expect(made).not.toBe(viewport);
    expect(made.dataset.palette).toBe('present');
    expect(made.isConnected && !viewport.isConnected).toBe(true);
    expect([...root.querySelectorAll('.viewport-view')].map((view) => view.getAttribute('data-region'))).toEqual([
      'main',
      'compare',
    ]);
    expect(location.hash).toContain('present=1');
    // The tools say presenter mode is on, and the header's links keep it.
    expect(root.querySelector('[data-action="present"]')!.textContent).toBe(en('tools.presentOff'));
    expect(root.querySelector<HTMLAnchorElement>('.chapter-nav a')!.getAttribute('href')).toContain('present=1');
    expect(x()).toBe(35);
    const undo = root.querySelector<HTMLButtonElement>('[data-action="undo"]')!;
    expect(undo.disabled).toBe(false);
    undo.click();
    await until(() => x() === 10, 'undone: x = 10');
    root.querySelector<HTMLButtonElement>('[data-action="redo"]')!.click();
    await until(() => x() === 35, 'redone: x = 35');
    root.querySelector<HTMLButtonElement>('[data-action="present"]')!.click();
    await until(() => !document.documentElement.classList.contains('present'), 'P off');
    expect(root.querySelector('.chapter')).toBe(chapter);
    expect(root.querySelector<HTMLElement>('.viewport')!.dataset.palette).toBe('light');
    document.dispatchEvent(new KeyboardEvent('keydown', { key: 'r', code: 'KeyR', bubbles: true }));
    await until(() => x() === 10, 'R: the state the link opened');
    console.log('HASH', location.hash);
  });

  it('an invalid common parameter gets a notice and is rewritten', async () => {
    await go('#/euler?embed=2&lang=fr', 'euler');
    expect(notices()).toContain('embed');
    // Not embedded: the page has its header.
    expect(root.querySelector('.app-header')).not.toBeNull();
    expect(document.documentElement.classList.contains('embed')).toBe(false);
    expect(location.hash).not.toContain('embed=2');
    expect(location.hash).not.toContain('lang=fr');
  });

  it('editing the hash by hand remounts the chapter with the new state', async () => {
    console.log('HASH0', location.hash, document.documentElement.className);
    await go('#/euler?x=10&lang=en', 'euler');
    expect(root.querySelector<HTMLInputElement>('input.number-field[data-key="x"]')?.value).toBe('10.00');
    await go('#/euler?x=-20&order=YXZ&lang=en', 'euler');
    expect(root.querySelector<HTMLInputElement>('input.number-field[data-key="x"]')?.value).toBe('-20.00');
    expect(root.querySelector<HTMLInputElement>('[data-control="euler-order"] input[value="YXZ"]')?.checked).toBe(true);
  });

  it('with reduced motion, play=1 does not animate', async () => {
    const real = window.matchMedia.bind(window);
    const media = vi
      .spyOn(window, 'matchMedia')
      .mockImplementation((query: string) =>
        query === '(prefers-reduced-motion: reduce)'
          ? ({ matches: true, media: query } as MediaQueryList)
          : real(query),
      );
    await go('#/euler?play=1&lang=en', 'euler');
    media.mockRestore();
    expect(root.querySelector('.step-status')?.textContent).toMatch(/^Step 3 of 3/);
    await new Promise((resolve) => setTimeout(resolve, 500));
    const asked = vi.spyOn(window, 'requestAnimationFrame');
    await new Promise((resolve) => setTimeout(resolve, 1500));
    expect(asked).not.toHaveBeenCalled();
    asked.mockRestore();
  });

  it('a link followed right after a change goes where it leads: the chapter’s pending URL write does not pull the page back', async () => {
    await go('#/euler?lang=en', 'euler');
    // Two changes and the link within the 200 ms throttle: the second change's write is still waiting when the
    // address moves on.
    const slider = root.querySelector<HTMLInputElement>('input[type="range"][data-key="x"]')!;
    for (const step of [1, 2]) {
      slider.value = String(30 + step);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    }
    await go('#/keyframes-2d?lang=en', 'keyframes-2d');
    await new Promise((resolve) => setTimeout(resolve, 400));
    expect(location.hash).toMatch(/^#\/keyframes-2d/);
  });

  it('embedded, "Open the full chapter" keeps the view the switch shows', async () => {
    await go('#/euler?embed=1&view=compare&lang=en', 'euler');
    await choose(root, 'euler-view', 'Both');
    await choose(root, 'euler-view', 'yxz');
    const link = () => root.querySelector<HTMLAnchorElement>('a.open-full');
    expect(link()?.textContent).toBe(en('embed.openFull'));
    await until(() => (link()?.getAttribute('href') ?? '').includes('view=compare'), 'the link with view=compare');
    expect(link()!.getAttribute('href')).not.toContain('embed');
  });
});
