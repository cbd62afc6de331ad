/**
 * The colours and line widths of the 3D views, in two variants: the light theme, and presenter mode
 * (present=1), whose dark stage is seen on a projector from the back of a lecture hall. Every scene takes
 * its colours from here, so that each is checked (tests/scene/palette.test.ts) against the stage it is
 * drawn on: at least 3:1 (WCAG's contrast for the lines, rings and marks a picture is read by). The 3D
 * labels are HTML, coloured by the chapters' CSS and checked in the browser (e2e/present-scene.spec.ts).
 *
 * A scene asks for its palette as it makes each object; presenter mode makes the chapter's scenes again in place
 * (app/chapterScenes.ts). The palettes' materials must differ only in uniforms (a colour, an opacity, the glow; a
 * see-through tint stays see-through), so that the switch compiles no shader; the lines' two kinds are kept
 * compiled (scene/renderer.ts, keepLinePrograms).
 * This file imports nothing: the tests read it in Node.
 */

/** A colour as three.js takes it: 0xrrggbb, sRGB. */
export type Rgb = number;

/** A see-through colour: what shows is `color` over the stage at `opacity`. */
export interface Tint {
  readonly color: Rgb;
  readonly opacity: number;
}

export interface ScenePalette {
  /** The stage behind the 3D views: --stage-bg of src/app/styles.css, in the same theme. */
  readonly stage: Rgb;
  /** x red, y green, z blue (the hues stay in both themes): axes, gimbal rings, the gizmo's rings. */
  readonly axis: { readonly x: Rgb; readonly y: Rgb; readonly z: Rgb };
  /** A quieter x, y, z for a reference grid drawn behind the picture (slerp's turns about the axes). */
  readonly grid: { readonly x: Rgb; readonly y: Rgb; readonly z: Rgb };
  /**
   * p, q and the in-between s keep one colour each across the chapters; their names are written in --role-p,
   * --role-q and --role-s, which in presenter mode are these very colours.
   */
  readonly role: { readonly p: Rgb; readonly q: Rgb; readonly s: Rgb };
  /** −p and −q: p's and q's other representatives, quieter than p and q. */
  readonly faint: { readonly p: Tint; readonly q: Tint };
  /** Guides: a line through the axis, the circles swept, the rest of a great circle, a path. */
  readonly guide: Rgb;
  /** What is drawn for comparison only (−u, the swapped product): quieter than a guide. */
  readonly other: Rgb;
  /** Marks in the text colour: dark on the light stage, light on the dark one. */
  readonly ink: Rgb;
  /** Gimbal lock (as --lock), and slerp's other way round. */
  readonly lock: Rgb;
  /** The axis no gimbal ring turns about: a grey apart from the three ring hues. */
  readonly blocked: Rgb;
  /** The gimbal's bearings and pins. */
  readonly pivot: Rgb;
  /** A gizmo ring under the pointer or being dragged. */
  readonly active: Rgb;
  /** The second rotation r of the rotation chapter, and its result p″ (a darker or lighter s). */
  readonly second: Rgb;
  readonly final: Rgb;
  /** The Euler-interpolation chapter's methods (as its --method-euler and --method-matrix); slerp is role.s. */
  readonly method: { readonly euler: Rgb; readonly matrix: Rgb };
  /** Faint copies of a teapot (poses on the way, p and q beside s, the blended matrix). */
  readonly ghost: { readonly neutral: Tint; readonly p: Tint; readonly q: Tint };
  /**
   * Solid teapots: the gold one, the one compared with it, and a key's in q's orange (a brighter one than q's
   * lines, so that the gizmo's rings read on it). They are not checked against the stage: a body is read by its
   * shape and shading, and a lit surface is lighter and darker than its colour anyway.
   */
  readonly body: { readonly teapot: Rgb; readonly compare: Rgb; readonly key: Rgb };
  /**
   * Emissive share of their own colour that lit marks (tubes, rings, dots, arcs) and ghosts give off, so that
   * their side away from the lights still clears the stage: a dark stage shows a shadowed side as a gap.
   */
  readonly glow: number;
  /**
   * Thickness: `stroke` scales the shaft of arrows and the radius of rods, tubes and rings; `line` is a
   * polyline's width in pixels, `fine` that of a reference grid's lines.
   */
  readonly width: { readonly stroke: number; readonly line: number; readonly fine: number };
}

export const LIGHT_PALETTE: ScenePalette = {
  stage: 0xeef1f5,
  axis: { x: 0xc62a1b, y: 0x117a3d, z: 0x2166ac },
  grid: { x: 0xd95c4e, y: 0x358a52, z: 0x5a80b0 },
  role: { p: 0x7b3294, q: 0xc26a00, s: 0x008b8b },
  faint: { p: { color: 0x7b3294, opacity: 0.75 }, q: { color: 0x8f4e00, opacity: 0.8 } },
  guide: 0x6b7483,
  other: 0x6f7788,
  ink: 0x39404d,
  lock: 0xb3261e,
  blocked: 0x2d3440,
  pivot: 0x6b7280,
  active: 0x9a6700,
  second: 0xb0308a,
  final: 0x03595c,
  method: { euler: 0xc2185b, matrix: 0x8a5a00 },
  ghost: {
    neutral: { color: 0x39404d, opacity: 0.65 },
    p: { color: 0x7b3294, opacity: 0.7 },
    q: { color: 0x7a4200, opacity: 0.7 },
  },
  body: { teapot: 0xc9a227, compare: 0x5b8cc9, key: 0xe08214 },
  glow: 0,
  width: { stroke: 1, line: 1, fine: 1 },
};

export const PRESENT_PALETTE: ScenePalette = {
  stage: 0x1b212c,
  axis: { x: 0xff6b5b, y: 0x4cd97b, z: 0x5aa9ff },
  grid: { x: 0xc4584d, y: 0x3c9a5c, z: 0x4a7fc0 },
  role: { p: 0xc48ddb, q: 0xffb44d, s: 0x4fd6d6 },
  faint: { p: { color: 0xc48ddb, opacity: 0.75 }, q: { color: 0xffb44d, opacity: 0.7 } },
  guide: 0xa3acbb,
  other: 0x7f8899,
  ink: 0xdde3ec,
  lock: 0xff8a80,
  blocked: 0xd0d5de,
  pivot: 0x9aa3b2,
  active: 0xffe14d,
  second: 0xf07cc9,
  final: 0x2aa7a7,
  method: { euler: 0xff80b8, matrix: 0xe6b450 },
  ghost: {
    neutral: { color: 0xc3cad6, opacity: 0.55 },
    p: { color: 0xd9b3ea, opacity: 0.6 },
    q: { color: 0xffc878, opacity: 0.6 },
  },
  body: { teapot: 0xc9a227, compare: 0x5b8cc9, key: 0xe08214 },
  glow: 0.5,
  width: { stroke: 1.4, line: 2.5, fine: 1.5 },
};

/** Whether the page is in presenter mode now (the shell puts class `present` on <html> before mounting). */
export function presenting(): boolean {
  return typeof document !== 'undefined' && document.documentElement.classList.contains('present');
}

/** The palette of the theme in use (or of the one asked for). */
export function scenePalette(present: boolean = presenting()): ScenePalette {
  return present ? PRESENT_PALETTE : LIGHT_PALETTE;
}

/** An Rgb as CSS writes it, e.g. "#1b212c". */
export function cssHex(color: Rgb): string {
  return `#${color.toString(16).padStart(6, '0')}`;
}

const channels = (color: Rgb): [number, number, number] => [(color >> 16) & 255, (color >> 8) & 255, color & 255];
const toLinear = (c: number) => {
  const s = c / 255;
  return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
};

/** WCAG 2 relative luminance of an sRGB colour given as 0–255 channels. */
export function relativeLuminance([r, g, b]: readonly [number, number, number]): number {
  return 0.2126 * toLinear(r) + 0.7152 * toLinear(g) + 0.0722 * toLinear(b);
}

/** WCAG 2 contrast ratio of two colours (1 to 21), either way round. */
export function contrastRatio(a: Rgb | readonly [number, number, number], b: Rgb | readonly [number, number, number]) {
  const la = relativeLuminance(typeof a === 'number' ? channels(a) : a);
  const lb = relativeLuminance(typeof b === 'number' ? channels(b) : b);
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}

/**
 * What a see-through colour shows over `under`: the browser composes the canvas over the stage, and the
 * canvas blends in sRGB, so the mix is of the sRGB channels.
 */
export function over({ color, opacity }: Tint, under: Rgb): Rgb {
  const top = channels(color);
  const bottom = channels(under);
  const mixed = top.map((c, i) => Math.round(opacity * c + (1 - opacity) * bottom[i]!));
  return (mixed[0]! << 16) | (mixed[1]! << 8) | mixed[2]!;
}
