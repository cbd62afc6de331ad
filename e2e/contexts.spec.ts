/**
 * A slide deck of 20 embedded 3D chapters on one page. Chromium keeps at most
 * 16 live WebGL contexts for the frames of one site (the 17th loses the
 * oldest), so a viewport holds its context only while it is on screen: every
 * frame scrolled into view draws, no more than 16 contexts are ever live, a
 * frame scrolled away gives its context back without a "lost" message and
 * asks for no animation frames, and it draws again when it comes back.
 */
import type { Frame, Page } from '@playwright/test';
import { CHAPTERS_3D } from '../scripts/lib/metas';
import { test, expect, open } from './fixtures';

test.use({ viewport: { width: 800, height: 600 } });

const FRAMES = 20;
const CHROMIUM_LIMIT = 16;

interface DeckRecord {
  /** When a WebGL context came (+1) and went (−1), on the clock all frames share. */
  contexts: [number, number][];
  /** requestAnimationFrame calls so far. */
  frames: number;
}

/**
 * In every frame: record each WebGL context made and lost, and count requestAnimationFrame calls. Contexts keep
 * their drawing buffer, so that the test can read back what was drawn (the app draws the same either way).
 */
function recordFrame() {
  if (window === window.top) return;
  const record: DeckRecord = { contexts: [], frames: 0 };
  (window as unknown as { __deck: DeckRecord }).__deck = record;
  const now = () => performance.timeOrigin + performance.now();
  // eslint-disable-next-line @typescript-eslint/unbound-method -- called with the patched canvas as `this`
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (
    this: HTMLCanvasElement & { __counted?: boolean },
    type: string,
    attributes?: Record<string, unknown>,
  ) {
    const webgl = /webgl/.test(type);
    const options = webgl ? { ...attributes, preserveDrawingBuffer: true } : attributes;
    const context = (getContext as (...args: unknown[]) => unknown).call(this, type, options);
    if (context && webgl && !this.__counted) {
      this.__counted = true;
      record.contexts.push([now(), 1]);
      this.addEventListener('webglcontextlost', () => record.contexts.push([now(), -1]), { once: true });
    }
    return context;
  } as typeof getContext;
  const requestFrame = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => {
    record.frames += 1;
    return requestFrame(callback);
  };
}

async function frameAt(page: Page, index: number): Promise<Frame> {
  const frame = await (await page.locator(`#f${index}`).elementHandle()).contentFrame();
  if (!frame) throw new Error(`frame ${index} has no content`);
  return frame;
}

/** How many of the canvas' pixels are drawn (not transparent). */
function paintedPixels(frame: Frame): Promise<number> {
  return frame.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('canvas.viewport-canvas');
    if (!canvas || canvas.width === 0 || canvas.height === 0) return 0;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d')!;
    context.drawImage(canvas, 0, 0);
    const data = context.getImageData(0, 0, copy.width, copy.height).data;
    let painted = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i]! > 0) painted += 1;
    return painted;
  });
}

/** The most contexts live at once over the whole test, from every frame's record on the shared clock. */
async function mostLiveAtOnce(page: Page): Promise<{ most: number; now: number }> {
  const events: [number, number][] = [];
  for (let i = 0; i < FRAMES; i++)
    events.push(
      ...(await (await frameAt(page, i)).evaluate(() => (window as unknown as { __deck: DeckRecord }).__deck.contexts)),
    );
  // At one instant, a context lost counts before one made: the order that gives the fewest live.
  events.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  let live = 0;
  let most = 0;
  for (const [, change] of events) {
    live += change;
    most = Math.max(most, live);
  }
  return { most, now: live };
}

test('a deck of 20 embedded chapters: every frame in view draws, at most 16 WebGL contexts are live, a frame scrolled away gives its context back and asks for no frames', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(300_000);
  const evictions: string[] = [];
  page.on('console', (message) => {
    if (/too many active webgl contexts/i.test(message.text())) evictions.push(message.text());
  });
  await page.addInitScript(recordFrame);
  const chapters = Array.from({ length: FRAMES }, (_, i) => CHAPTERS_3D[i % CHAPTERS_3D.length]!);
  await page.setContent(`<!doctype html><title>Deck</title>
    <style>body { margin: 0; } iframe { display: block; margin: 0 auto 160px; border: 0; }</style>
    ${chapters
      .map(
        (id, i) =>
          `<iframe id="f${i}" src="${baseURL}#/${id}?embed=1&lang=en" width="320" height="240" title="${id}"></iframe>`,
      )
      .join('\n')}`);
  const viewport = (i: number) => page.frameLocator(`#f${i}`).locator('.viewport');
  for (let i = 0; i < FRAMES; i++)
    await page.frameLocator(`#f${i}`).locator('.chapter[data-state]').waitFor({ state: 'attached', timeout: 90_000 });

  // Frames below the fold never took a context.
  await expect(viewport(FRAMES - 1)).toHaveAttribute('data-gl', 'released');

  for (let i = 0; i < FRAMES; i++) {
    await page.locator(`#f${i}`).evaluate((frame) => frame.scrollIntoView({ block: 'center' }));
    await expect(viewport(i), `frame ${i} (${chapters[i]})`).toHaveAttribute('data-gl', 'live', { timeout: 30_000 });
    const frame = await frameAt(page, i);
    await expect
      .poll(() => paintedPixels(frame), { message: `frame ${i} drawn`, timeout: 30_000 })
      .toBeGreaterThan(500);
  }

  // The first frame is far away now: its context goes back, with no "lost" message, and it asks for no frames.
  await expect(viewport(0)).toHaveAttribute('data-gl', 'released');
  await expect(page.frameLocator('#f0').locator('.viewport-message')).toBeHidden();
  const first = await frameAt(page, 0);
  const requested = await first.evaluate(async () => {
    const record = (window as unknown as { __deck: DeckRecord }).__deck;
    const before = record.frames;
    await new Promise((resolve) => setTimeout(resolve, 1000));
    return record.frames - before;
  });
  expect(requested, 'animation frames requested in 1 s by a frame scrolled away').toBe(0);

  // Only the frames on screen keep a context once the others have been away a while.
  const onScreen = await page.evaluate(
    (count) =>
      Array.from({ length: count }, (_, i) => document.getElementById(`f${i}`)!.getBoundingClientRect()).filter(
        (box) => box.bottom > 0 && box.top < innerHeight,
      ).length,
    FRAMES,
  );
  await expect
    .poll(async () => (await mostLiveAtOnce(page)).now, { message: 'contexts live once the deck settles' })
    .toBe(onScreen);

  // Back to the first slide: a new context, the same scenes drawn again.
  await page.locator('#f0').evaluate((frame) => frame.scrollIntoView({ block: 'center' }));
  await expect(viewport(0)).toHaveAttribute('data-gl', 'live');
  await expect.poll(() => paintedPixels(first), { message: 'frame 0 drawn again' }).toBeGreaterThan(500);

  const { most } = await mostLiveAtOnce(page);
  expect(most, 'WebGL contexts live at once').toBeLessThanOrEqual(CHROMIUM_LIMIT);
  expect(evictions).toEqual([]);
});

test('in a 320×240 frame the view switch is one select on one line above the view, and it switches', async ({
  page,
}) => {
  await page.setViewportSize({ width: 320, height: 240 });
  for (const [id, second] of [
    ['slerp', 'Circle'],
    ['rotation', 'q p q*'],
    ['algebra', 'pq and qp'],
  ] as const) {
    await open(page, `./#/${id}?embed=1&lang=en`);
    await page.locator(`.chapter-${id}[data-state]`).waitFor();
    await expect(page.locator('.view-switch')).toBeHidden();
    const compact = page.getByRole('combobox', { name: 'View' });
    await expect(compact).toBeVisible();
    // The tools are one row: no taller than its tallest control.
    const tools = (await page.locator('.chapter-tools').boundingBox())!;
    expect(tools.height, id).toBeLessThanOrEqual(34);
    const before = await page.locator('.chapter').getAttribute('data-view');
    await compact.selectOption({ label: second });
    await expect(page.locator('.chapter')).not.toHaveAttribute('data-view', before!);
    const view = await page.locator('.chapter').getAttribute('data-view');
    expect(await compact.inputValue(), id).toBe(view);
    expect(await page.locator('.view-switch input:checked').getAttribute('value'), id).toBe(view);
  }
});
