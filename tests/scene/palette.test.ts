import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  LIGHT_PALETTE,
  PRESENT_PALETTE,
  contrastRatio,
  cssHex,
  over,
  scenePalette,
  type Rgb,
  type ScenePalette,
  type Tint,
} from '../../src/scene/palette';

/** WCAG 2.1's minimum for the parts of a picture one needs to read it (1.4.11 non-text contrast). */
const NON_TEXT_CONTRAST = 3;

/** Entries that are no colour drawn on the stage: the stage itself, the solid bodies (see ScenePalette.body), numbers. */
const NOT_ON_STAGE = new Set(['stage', 'body', 'glow', 'width']);

/** Every colour of a palette drawn on its stage, by its path (e.g. "axis.z"), as it shows there (a Tint over the stage). */
function drawnColours(palette: ScenePalette): [string, Rgb][] {
  const found: [string, Rgb][] = [];
  const visit = (value: unknown, path: string) => {
    if (typeof value === 'number') found.push([path, value]);
    else if (isTint(value)) found.push([`${path} (${value.opacity} over the stage)`, over(value, palette.stage)]);
    else if (value !== null && typeof value === 'object')
      for (const [key, inner] of Object.entries(value)) visit(inner, path ? `${path}.${key}` : key);
    else throw new Error(`${path}: not a colour (${String(value)})`);
  };
  for (const [key, value] of Object.entries(palette)) if (!NOT_ON_STAGE.has(key)) visit(value, key);
  return found;
}

const isTint = (value: unknown): value is Tint =>
  typeof value === 'object' && value !== null && 'color' in value && 'opacity' in value;

/** The custom properties of one rule of the shared stylesheet, e.g. `:root.present`. */
function customProperties(selector: string): Map<string, string> {
  const css = readFileSync(new URL('../../src/app/styles.css', import.meta.url), 'utf8');
  const escaped = selector.replace(/[.]/g, '\\.');
  const block = new RegExp(`^${escaped}\\s*\\{([^}]*)\\}`, 'm').exec(css)?.[1];
  if (!block) throw new Error(`no ${selector} rule in styles.css`);
  return new Map([...block.matchAll(/(--[\w-]+):\s*([^;]+);/g)].map((m) => [m[1]!, m[2]!.trim().toLowerCase()]));
}

/** Hue in degrees (0–360) and chroma (0–1) of an Rgb. */
function hueAndChroma(color: Rgb): { hue: number; chroma: number } {
  const [r, g, b] = [(color >> 16) & 255, (color >> 8) & 255, color & 255].map((c) => c / 255) as [
    number,
    number,
    number,
  ];
  const max = Math.max(r, g, b);
  const chroma = max - Math.min(r, g, b);
  if (chroma === 0) return { hue: 0, chroma };
  const h = max === r ? ((g - b) / chroma + 6) % 6 : max === g ? (b - r) / chroma + 2 : (r - g) / chroma + 4;
  return { hue: h * 60, chroma };
}

describe('contrast arithmetic (WCAG 2)', () => {
  it('gives 21:1 for black on white, 1:1 for a colour on itself, either way round', () => {
    expect(contrastRatio(0x000000, 0xffffff)).toBeCloseTo(21, 10);
    expect(contrastRatio(0xffffff, 0x000000)).toBeCloseTo(21, 10);
    expect(contrastRatio(0x2166ac, 0x2166ac)).toBe(1);
  });

  it('matches published ratios', () => {
    // #777 on white is the well-known just-below-4.5 grey; #767676 is the darkest grey that passes.
    expect(contrastRatio(0x777777, 0xffffff)).toBeCloseTo(4.48, 2);
    expect(contrastRatio(0x767676, 0xffffff)).toBeCloseTo(4.54, 2);
    expect(contrastRatio([255, 0, 0], [255, 255, 255])).toBeCloseTo(4.0, 2);
  });

  it('mixes a see-through colour over what is under it, channel by channel', () => {
    expect(over({ color: 0xff0000, opacity: 1 }, 0x0000ff)).toBe(0xff0000);
    expect(over({ color: 0xff0000, opacity: 0 }, 0x0000ff)).toBe(0x0000ff);
    expect(over({ color: 0xffffff, opacity: 0.5 }, 0x000000)).toBe(0x808080);
  });

  it('writes colours as CSS does', () => {
    expect(cssHex(0x1b212c)).toBe('#1b212c');
    expect(cssHex(0x008b8b)).toBe('#008b8b');
  });
});

describe.each([
  ['light', LIGHT_PALETTE, ':root'],
  ['presenter', PRESENT_PALETTE, ':root.present'],
] as const)('the %s palette', (_name, palette, selector) => {
  it('is drawn on the stage colour of its theme (--stage-bg)', () => {
    expect(cssHex(palette.stage)).toBe(customProperties(selector).get('--stage-bg'));
  });

  it('has colours to check', () => {
    expect(drawnColours(palette).length).toBeGreaterThan(20);
  });

  it.each(drawnColours(palette))(`draws %s at ${NON_TEXT_CONTRAST}:1 or more against the stage`, (_path, color) => {
    expect(contrastRatio(color, palette.stage)).toBeGreaterThanOrEqual(NON_TEXT_CONTRAST);
  });

  it('keeps the axis hues red, green and blue, in the axes and in the grid', () => {
    for (const set of [palette.axis, palette.grid]) {
      const { x, y, z } = { x: hueAndChroma(set.x), y: hueAndChroma(set.y), z: hueAndChroma(set.z) };
      expect(x.hue < 15 || x.hue > 345).toBe(true);
      expect(y.hue).toBeGreaterThan(100);
      expect(y.hue).toBeLessThan(160);
      expect(z.hue).toBeGreaterThan(200);
      expect(z.hue).toBeLessThan(235);
      for (const { chroma } of [x, y, z]) expect(chroma).toBeGreaterThan(0.3);
    }
  });

  it('draws the blocked gimbal axis in a grey, apart from the three ring hues', () => {
    expect(hueAndChroma(palette.blocked).chroma).toBeLessThan(0.1);
  });

  it('draws gimbal lock in the colour of the lock text (--lock)', () => {
    expect(cssHex(palette.lock)).toBe(customProperties(selector).get('--lock'));
  });
});

describe('the two themes', () => {
  it('name the same colours', () => {
    const paths = (palette: ScenePalette) => drawnColours(palette).map(([path]) => path.replace(/ \(.*\)$/, ''));
    expect(paths(PRESENT_PALETTE)).toEqual(paths(LIGHT_PALETTE));
  });

  it('leave the light theme as it was: axes in the colours of their letters (--axis-x, --axis-y, --axis-z), unlit', () => {
    const css = customProperties(':root');
    expect(Object.values(LIGHT_PALETTE.axis).map(cssHex)).toEqual(
      ['--axis-x', '--axis-y', '--axis-z'].map((k) => css.get(k)),
    );
    expect(LIGHT_PALETTE.glow).toBe(0);
    expect(LIGHT_PALETTE.width).toEqual({ stroke: 1, line: 1, fine: 1 });
  });

  it('write the axis letters (--axis-x, --axis-y, --axis-z) as text reads: 4.5:1 on the stage, the page, the panels and the presenter chips', () => {
    const css = customProperties(':root');
    const grounds = { stage: '--stage-bg', page: '--bg', panel: '--surface' } as const;
    const hex = (value: string) => Number.parseInt(value.slice(1), 16);
    // In presenter mode the letters sit on light chips (styles.css, `:root.present .axis-label`).
    const chip = 0xf5f7fa;
    for (const axis of ['--axis-x', '--axis-y', '--axis-z']) {
      const letter = hex(css.get(axis)!);
      for (const [name, ground] of Object.entries(grounds))
        expect(contrastRatio(letter, hex(css.get(ground)!)), `${axis} on the ${name}`).toBeGreaterThanOrEqual(4.5);
      expect(contrastRatio(letter, chip), `${axis} on a presenter chip`).toBeGreaterThanOrEqual(4.5);
    }
  });

  it('give presenter mode thicker lines and marks that glow on their shadowed side', () => {
    expect(PRESENT_PALETTE.width.stroke).toBeGreaterThan(LIGHT_PALETTE.width.stroke);
    expect(PRESENT_PALETTE.width.line).toBeGreaterThan(LIGHT_PALETTE.width.line);
    expect(PRESENT_PALETTE.width.fine).toBeGreaterThan(LIGHT_PALETTE.width.fine);
    expect(PRESENT_PALETTE.glow).toBeGreaterThan(0);
  });

  it('draw p, q and s in presenter mode in the colours of their names there (--role-p, --role-q, --role-s)', () => {
    const css = customProperties(':root.present');
    const { p, q, s } = PRESENT_PALETTE.role;
    expect([p, q, s].map(cssHex)).toEqual(['--role-p', '--role-q', '--role-s'].map((k) => css.get(k)));
  });

  it('are chosen by the flag, and by the page in Node (no document: the light theme)', () => {
    expect(scenePalette(true)).toBe(PRESENT_PALETTE);
    expect(scenePalette(false)).toBe(LIGHT_PALETTE);
    expect(scenePalette()).toBe(LIGHT_PALETTE);
  });
});
