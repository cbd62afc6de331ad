// @vitest-environment happy-dom
/**
 * Presenter mode switched in place (MountedChapter.setPresent, src/app/chapterScenes.ts): for every chapter, a page
 * mounted in the light theme and switched shows what a page opened in presenter mode shows — every sentence,
 * region and number, its 3D scenes made in the presenter's palette — and keeps its state, the edits to undo, what
 * plays and where the student turned the cameras.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { CHAPTERS } from '../../src/app/catalog';
import { camerasIn } from '../../src/scene/cameraHub';
import { mountForTest, type MountOptionsForTest, type TestMount } from './mount';
import { words } from './words';
import { loadChapter } from '../code/chapter';

const mounts: TestMount[] = [];
afterEach(() => {
  for (const m of mounts.splice(0)) m.dispose();
});
const mount = async (id: string, query: string, options: MountOptionsForTest = {}) => {
  const m = await mountForTest(id, query, options);
  mounts.push(m);
  await m.frame();
  return m;
};

/** What the page is made of, beside its words: each view's palette and each region with whether it shows. */
const parts = (root: HTMLElement) => ({
  palettes: [...root.querySelectorAll<HTMLElement>('.viewport')].map((viewport) => viewport.dataset.palette),
  regions: [...root.querySelectorAll<HTMLElement>('[data-region]')].map(
    (region) => `${region.dataset.region}${region.hidden ? ' hidden' : ''}`,
  ),
});

const read = (root: HTMLElement) => ({ words: words(root), state: root.dataset.state, ...parts(root) });

/** Mounted with `present` off, read, switched on and read, switched off again and read. */
async function switched(id: string, query: string, options: MountOptionsForTest = {}) {
  const m = await mount(id, query, options);
  const root = m.root;
  const viewports = [...root.querySelectorAll('.viewport')];
  const light = read(root);
  m.setPresent(true);
  // The new views take (or here, find no) WebGL as they are seen: a page opened in the mode is read after a frame too.
  await m.frame();
  const on = read(root);
  const remade = viewports.every((viewport) => !viewport.isConnected);
  m.setPresent(false);
  await m.frame();
  const off = read(root);
  m.dispose();
  return { light, on, off, remade, viewports: viewports.length };
}

describe('presenter mode switched in place', () => {
  for (const { id, meta } of CHAPTERS) {
    it(`${id}: on, the page reads as one opened in presenter mode; off, as it was`, async () => {
      const full = await switched(id, '');
      const opened = await mount(id, '', { present: true });
      expect(full.on).toEqual(read(opened.root));
      opened.dispose();
      expect(full.off).toEqual(full.light);
      // Every 3D view is made again (in the other palette); a 2D chapter has none.
      expect(full.viewports > 0).toBe(meta.kind === '3d');
      expect(full.remade).toBe(true);
      if (meta.kind !== '3d') return;
      expect(new Set(full.on.palettes)).toEqual(new Set(['present']));
      // Embedded, on its last view: the regions the view switch hides stay hidden.
      const views = (await loadChapter(id)).views.map((view) => view.id);
      const embedded = await switched(id, views.length > 1 ? `view=${views.at(-1)}` : '', { embed: true });
      expect(embedded.on.regions).toEqual(embedded.light.regions);
      expect(embedded.on.words).toEqual(embedded.light.words);
      expect(embedded.off).toEqual(embedded.light);
    }, 60_000);
  }
});

describe('what presenter mode keeps', () => {
  it('the state and the edits to undo', async () => {
    const m = await mount('euler', 'x=45&y=60&z=-45');
    await m.type('input.number-field[data-key="x"]', '30');
    const chapter = m.root;
    const before = m.root.dataset.state;
    m.setPresent(true);
    expect(m.root).toBe(chapter);
    expect(m.root.dataset.state).toBe(before);
    expect(m.chapter.canUndo).toBe(true);
    m.chapter.undo();
    expect(await m.state<{ x: number }>()).toMatchObject({ x: 45 });
    // R: the state the page opened with, and presenter mode stays on.
    await m.type('input.number-field[data-key="y"]', '10');
    m.chapter.reset();
    expect(await m.state<{ x: number; y: number }>()).toMatchObject({ x: 45, y: 60 });
    expect(m.find('.viewport').dataset.palette).toBe('present');
  });

  it('what plays goes on playing, in the new scenes', async () => {
    const m = await mount('slerp', '');
    m.chapter.playPause();
    await m.frame();
    m.setPresent(true);
    await m.frame();
    const playing = await m.state<{ playing: boolean; t: number }>();
    expect(playing.playing).toBe(true);
    await new Promise((resolve) => setTimeout(resolve, 100));
    const later = await m.state<{ t: number; teapot: unknown }>();
    expect(later.t).toBeGreaterThan(playing.t);
    // The new scene's teapot follows t (the view's own record of the pose it shows).
    expect(m.find('.viewport-view[data-view="teapot"]').dataset.teapotQuat).toBeDefined();
  });

  it('a camera the student turned stays where it was, and cam= says so', async () => {
    const m = await mount('euler', '');
    const [handle] = camerasIn(m.root);
    // The two views orbit together (link=1): the other one follows.
    handle!.setPosition('compare', [1, 2, 6]);
    const positions = (h: typeof handle) => h!.views.map((view) => h!.position(view).map((v) => v.toFixed(6)));
    const before = positions(handle);
    const cam = m.chapter.cameras();
    expect(cam).toMatch(/compare/);
    m.setPresent(true);
    const [made] = camerasIn(m.root);
    expect(made).not.toBe(handle);
    expect(positions(made)).toEqual(before);
    expect(m.chapter.cameras()).toBe(cam);
    // R still puts every camera back where the link had it (here: at its start).
    m.chapter.reset();
    expect(m.chapter.cameras()).toBeNull();
  });
});
