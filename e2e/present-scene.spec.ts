/**
 * The 3D views in presenter mode (present=1), seen as a lecture hall sees them
 * on a projector: every 3D label at least 20 px and its text at least 4.5:1
 * against what it is drawn on (its chip, or the stage), and the lit rings and
 * ghosts at least 3:1 against the stage even on their shadowed side, read
 * back from screenshot pixels of the canvas. The palette itself is checked in
 * tests/scene/palette.test.ts; this is what the browser draws of it.
 */
import { inflateSync } from 'node:zlib';
import type { Page } from '@playwright/test';
import { contrastRatio } from '../src/scene/palette';
import { test, expect, open } from './fixtures';

/** WCAG 2.1: text at 4.5:1 (1.4.3), the parts of a picture one reads it by at 3:1 (1.4.11). */
const TEXT_CONTRAST = 4.5;
const NON_TEXT_CONTRAST = 3;
const MIN_LABEL_PX = 20;

type Rgb = readonly [number, number, number];

test.use({ viewport: { width: 1280, height: 720 } });

interface LabelReading {
  readonly text: string;
  readonly fontSize: number;
  readonly ink: Rgb;
  readonly under: Rgb;
}

/**
 * Every visible 3D label's text in a view (each element under its CSS2D layer with text of its own): its font
 * size, and its text colour and what it shows on, as composited — the text's colour at its opacity over its
 * nearest background (a chip), and that over the stage.
 */
async function readLabels(page: Page, view: string): Promise<LabelReading[]> {
  return page.locator(`.viewport-view[data-view="${view}"] .viewport-labels`).evaluate((layer) => {
    /** A computed colour: rgb()/rgba(), or color(srgb …) as Chromium writes a color-mix(). */
    const parse = (css: string): [number, number, number, number] => {
      const rgb = /^rgba?\(([^)]+)\)$/.exec(css);
      if (rgb) {
        const [r, g, b, a = 1] = rgb[1]!.split(/[\s,/]+/).map(Number);
        return [r!, g!, b!, a];
      }
      const srgb = /^color\(srgb ([^)]+)\)$/.exec(css);
      if (srgb) {
        const [r, g, b, a = 1] = srgb[1]!
          .split(/[\s/]+/)
          .filter(Boolean)
          .map(Number);
        return [r! * 255, g! * 255, b! * 255, a];
      }
      throw new Error(`unread colour ${css}`);
    };
    /** `top` at `alpha` over `bottom`, channel by channel (0–255, rounded). */
    const mix = (top: readonly number[], alpha: number, bottom: readonly number[]): Rgb => {
      const channel = (i: number) => Math.round(alpha * top[i]! + (1 - alpha) * bottom[i]!);
      return [channel(0), channel(1), channel(2)];
    };
    const stage = parse(getComputedStyle(layer.closest('.viewport')!).backgroundColor);
    const readings: LabelReading[] = [];
    for (const element of layer.querySelectorAll<HTMLElement>('*')) {
      const own = [...element.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim() !== '');
      if (!own || !element.checkVisibility({ checkVisibilityCSS: true })) continue;
      // What it is drawn on: the backgrounds within the label, inner over outer, over the stage.
      const chain: HTMLElement[] = [];
      for (let e: HTMLElement | null = element; e && e !== layer; e = e.parentElement) chain.push(e);
      let under: Rgb = mix(stage, 1, stage);
      for (const e of [...chain].reverse()) {
        const bg = parse(getComputedStyle(e).backgroundColor);
        if (bg[3] > 0) under = mix(bg, bg[3], under);
      }
      const opacity = chain.reduce((product, e) => product * Number(getComputedStyle(e).opacity), 1);
      const style = getComputedStyle(element);
      const color = parse(style.color);
      readings.push({
        text: element.textContent.trim(),
        fontSize: parseFloat(style.fontSize),
        ink: mix(color, color[3] * opacity, under),
        under,
      });
    }
    return readings;
  });
}

/** Checks every label of a view: at least MIN_LABEL_PX, text at TEXT_CONTRAST or more on what it sits on. */
async function expectReadableLabels(page: Page, view: string, atLeast: number): Promise<void> {
  await expect.poll(async () => (await readLabels(page, view)).length).toBeGreaterThanOrEqual(atLeast);
  for (const label of await readLabels(page, view)) {
    expect(label.fontSize, `font size of "${label.text}" in ${view}`).toBeGreaterThanOrEqual(MIN_LABEL_PX);
    expect(contrastRatio(label.ink, label.under), `contrast of "${label.text}" in ${view}`).toBeGreaterThanOrEqual(
      TEXT_CONTRAST,
    );
  }
}

/** Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Playwright's screenshots are) into RGBA bytes. */
function decodePng(png: Buffer): { width: number; height: number; data: Uint8Array } {
  let width = 0;
  let height = 0;
  let channels = 0;
  const chunks: Buffer[] = [];
  for (let at = 8; at < png.length;) {
    const length = png.readUInt32BE(at);
    const type = png.toString('ascii', at + 4, at + 8);
    const body = png.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      channels = body[9] === 6 ? 4 : body[9] === 2 ? 3 : 0;
      if (body[8] !== 8 || body[12] !== 0 || channels === 0) throw new Error('not an 8-bit RGB(A) PNG');
    }
    if (type === 'IDAT') chunks.push(body);
    at += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(chunks));
  const stride = width * channels;
  const data = new Uint8Array(width * height * 4);
  let previous = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)]!;
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const current = new Uint8Array(stride);
    for (let i = 0; i < stride; i++) {
      const left = i >= channels ? current[i - channels]! : 0;
      const up = previous[i]!;
      const upLeft = i >= channels ? previous[i - channels]! : 0;
      const p = left + up - upLeft;
      const paeth =
        Math.abs(p - left) <= Math.abs(p - up) && Math.abs(p - left) <= Math.abs(p - upLeft)
          ? left
          : Math.abs(p - up) <= Math.abs(p - upLeft)
            ? up
            : upLeft;
      const predictor = [0, left, up, (left + up) >> 1, paeth][filter]!;
      current[i] = (line[i]! + predictor) & 255;
    }
    for (let x = 0; x < width; x++)
      for (let k = 0; k < 4; k++)
        data[(y * width + x) * 4 + k] = k < 3 || channels === 4 ? current[x * channels + k]! : 255;
    previous = current;
  }
  return { width, height, data };
}

/** Hue in degrees and chroma (0–1) of a pixel. */
function hueAndChroma(r: number, g: number, b: number): { hue: number; chroma: number } {
  const max = Math.max(r, g, b);
  const chroma = (max - Math.min(r, g, b)) / 255;
  if (chroma === 0) return { hue: 0, chroma };
  const [R, G, B, C] = [r / 255, g / 255, b / 255, chroma];
  const h = max === r ? ((G - B) / C + 6) % 6 : max === g ? (B - R) / C + 2 : (R - G) / C + 4;
  return { hue: h * 60, chroma };
}

/** A hue range (degrees, may wrap past 360) and the least chroma that counts: the stage's own tint has 0.07. */
const hues = { red: [345, 15], gold: [35, 60], green: [100, 160], blue: [195, 240], purple: [260, 320] } as const;

/**
 * The canvas alone in `box` (the HTML over it hidden): the contrast against the stage of every pixel of `hue`
 * whose eight neighbours are of that hue too — inside a ring or a ghost, not on its blended edge.
 */
async function interiorContrasts(
  page: Page,
  box: { x: number; y: number; width: number; height: number },
  [from, to]: readonly [number, number],
  minChroma: number,
  stage: Rgb,
): Promise<number[]> {
  const { width, height, data } = decodePng(await page.screenshot({ clip: box }));
  const ofHue = (x: number, y: number) => {
    const i = (y * width + x) * 4;
    const { hue, chroma } = hueAndChroma(data[i]!, data[i + 1]!, data[i + 2]!);
    return chroma >= minChroma && (from < to ? hue >= from && hue <= to : hue >= from || hue <= to);
  };
  const contrasts: number[] = [];
  for (let y = 1; y < height - 1; y++)
    for (let x = 1; x < width - 1; x++) {
      let inside = true;
      for (let dy = -1; dy <= 1 && inside; dy++)
        for (let dx = -1; dx <= 1 && inside; dx++) inside = ofHue(x + dx, y + dy);
      if (!inside) continue;
      const i = (y * width + x) * 4;
      contrasts.push(contrastRatio([data[i]!, data[i + 1]!, data[i + 2]!], stage));
    }
  return contrasts;
}

/** The stage colour behind the views, as the page computes it. */
async function stageColour(page: Page): Promise<Rgb> {
  const css = await page
    .locator('.viewport')
    .first()
    .evaluate((e) => getComputedStyle(e).backgroundColor);
  const [r, g, b] = css.match(/\d+/g)!.map(Number) as [number, number, number];
  return [r, g, b];
}

/** Hides the HTML over the canvas (labels, captions, badges), so that a screenshot shows what WebGL drew. */
const hideOverlays = (page: Page) =>
  page.evaluate(() =>
    document.querySelectorAll<HTMLElement>('.viewport-views').forEach((e) => (e.style.visibility = 'hidden')),
  );

// Opened in presenter mode, and switched to it in place with P (its scenes made again in the presenter's palette).
for (const how of ['opened', 'switched with P'] as const)
  test(`gimbal in presenter mode, ${how}: 20 px labels that read, and rings that clear the dark stage on their shadowed side`, async ({
    page,
  }) => {
    const query = 'order=XYZ&x=30&y=90&z=20&lang=en';
    if (how === 'opened') await open(page, `./#/gimbal?${query}&present=1`);
    else {
      await open(page, `./#/gimbal?${query}`);
      await expect(page.locator('.viewport')).toHaveAttribute('data-gl', 'live');
      await page.keyboard.press('p');
    }
    await expect(page.locator('html')).toHaveClass(/present/);
    await expect(page.locator('.viewport')).toHaveAttribute('data-palette', 'present');
    // In lock the rig shows the middle ring's letter, the shared line's three lines (the outer and inner rings named
    // there) and the blocked axis's note.
    await expectReadableLabels(page, 'rig', 5);
    await expectReadableLabels(page, 'quat', 3);

    const stage = await stageColour(page);
    expect(stage).toEqual([0x1b, 0x21, 0x2c]);
    const rig = (await page.locator('.viewport-view[data-view="rig"]').boundingBox())!;
    await hideOverlays(page);
    // The outer ring is x's (red), then y (green), then z (blue): each ring's every inner pixel, lit or shadowed.
    for (const name of ['red', 'green', 'blue'] as const) {
      await expect
        .poll(async () => (await interiorContrasts(page, rig, hues[name], 0.25, stage)).length)
        .toBeGreaterThan(300);
      const contrasts = await interiorContrasts(page, rig, hues[name], 0.25, stage);
      expect(Math.min(...contrasts), `darkest inner pixel of the ${name} ring`).toBeGreaterThanOrEqual(
        NON_TEXT_CONTRAST,
      );
    }
  });

test("slerp in presenter mode: 20 px labels that read, and p's ghost teapot clearing the dark stage", async ({
  page,
}) => {
  await open(page, './#/slerp?present=1&lang=en');
  await expectReadableLabels(page, 'sphere', 6);
  await expectReadableLabels(page, 'teapot', 6);

  const stage = await stageColour(page);
  const view = (await page.locator('.viewport-view[data-view="teapot"]').boundingBox())!;
  // p's copy stands left of the teapot at s, in p's purple: the left third of the view.
  const left = { ...view, width: Math.round(view.width / 3) };
  await hideOverlays(page);
  await expect
    .poll(async () => (await interiorContrasts(page, left, hues.purple, 0.12, stage)).length)
    .toBeGreaterThan(300);
  const contrasts = await interiorContrasts(page, left, hues.purple, 0.12, stage);
  expect(Math.min(...contrasts), "darkest inner pixel of p's ghost").toBeGreaterThanOrEqual(NON_TEXT_CONTRAST);
});

test('euler in presenter mode: the gold teapot clears the dark stage on its shadowed side too', async ({ page }) => {
  await open(page, './#/euler?present=1&lang=en');
  await expect(page.locator('.viewport')).toHaveAttribute('data-palette', 'present');
  const stage = await stageColour(page);
  const view = (await page.locator('.viewport-view[data-view="main"]').boundingBox())!;
  await hideOverlays(page);
  await expect
    .poll(async () => (await interiorContrasts(page, view, hues.gold, 0.25, stage)).length)
    .toBeGreaterThan(300);
  const contrasts = await interiorContrasts(page, view, hues.gold, 0.25, stage);
  expect(Math.min(...contrasts), 'darkest inner pixel of the gold teapot').toBeGreaterThanOrEqual(NON_TEXT_CONTRAST);
});
