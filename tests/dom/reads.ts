/**
 * What a draw declares it reads (`Reads`, src/app/chapter.ts) is checked against what it draws: every chapter is
 * driven through a seeded run of a student's actions (its buttons, sliders, typed fields, choices, the handles' keys,
 * Play, ← / →, undo and R), and after each one the page and its 3D scenes must be exactly what they are once every
 * draw runs again (`MountedChapter.redrawAll`). A draw that leaves out a key it reads, through the model or the
 * state, leaves something stale that the full redraw changes, and the run says which action showed it.
 */
import { describe, expect, it } from 'vitest';
import { CHAPTER_IDS } from '../../src/app/registry';
import type { Object3D } from 'three';
import { viewportsIn } from '../../src/scene/viewports';
import { rng } from '../math/helpers';
import { mountForTest, type TestMount } from './mount';

/**
 * Actions per chapter: enough that each control is met several times in every chapter. READS_ACTIONS and
 * READS_SEED run a longer or another run while a chapter's reads are being written.
 */
const ACTIONS = Number(process.env.READS_ACTIONS ?? 30);
const SEED = process.env.READS_SEED ?? '';
/** Each action waits a frame and its typesetting; on a busy 2-core machine a run takes a few seconds. */
const LONG = 90_000;

/** A chapter's seed: the same run each time, a different one per chapter. */
/** One of `items`, chosen by `random`. */
const pick = <T>(random: () => number, items: readonly T[]): T => items[Math.floor(random() * items.length)]!;

const seedOf = (id: string) => [...id].reduce((hash, char) => Math.imul(hash, 31) + char.charCodeAt(0), 7);

// --- What the page shows: its DOM, and each 3D view's objects with what a frame would draw of them.

const fixed = (value: number) => (Object.is(Math.round(value * 1e6), -0) ? 0 : Math.round(value * 1e6) / 1e6);
const numbers = (values: ArrayLike<number>) => Array.from(values, fixed).join(',');

/** A three.js buffer: its values, and its version, which a write that the GPU is to see raises. */
interface Buffer {
  readonly array: ArrayLike<number>;
  readonly version: number;
}

const prints = new WeakMap<Buffer, { version: number; print: string }>();

/**
 * A buffer's values, summed with weights: any change of a value shows, and a teapot's thousands stay one number
 * (worked out again only when the buffer's version moved: a value written without it would not be drawn either).
 */
function fingerprint(buffer: Buffer): string {
  const known = prints.get(buffer);
  if (known?.version === buffer.version) return known.print;
  const values = buffer.array;
  let sum = 0;
  for (let i = 0; i < values.length; i++) sum += values[i]! * ((i % 101) + 1);
  const print = `${values.length}:${fixed(sum)}`;
  prints.set(buffer, { version: buffer.version, print });
  return print;
}

interface Described {
  readonly [key: string]: unknown;
}

function describeMaterial(material: unknown): Described {
  const m = material as Record<string, unknown> & { color?: { getHexString(): string } };
  const uniforms = (m.uniforms ?? {}) as Record<string, { value: unknown }>;
  return {
    type: m.type,
    color: m.color?.getHexString(),
    opacity: m.opacity,
    visible: m.visible,
    transparent: m.transparent,
    linewidth: m.linewidth,
    uniforms: Object.fromEntries(
      Object.entries(uniforms).map(([name, { value }]) => {
        const v = value as { toArray?: () => number[]; getHexString?: () => string } | number | boolean | null;
        if (typeof v === 'number' || typeof v === 'boolean' || v === null) return [name, v];
        if (v.getHexString) return [name, v.getHexString()];
        if (v.toArray) return [name, numbers(v.toArray())];
        return [name, typeof v];
      }),
    ),
  };
}

function describeObject(object: Object3D): Described {
  const o = object as Object3D & {
    geometry?: {
      attributes: Record<string, Buffer & { data?: Buffer }>;
      drawRange: { start: number; count: number };
      instanceCount?: number;
    };
    material?: unknown;
    count?: number;
    instanceMatrix?: Buffer;
    instanceColor?: Buffer | null;
    element?: HTMLElement;
    isCSS2DObject?: boolean;
  };
  const geometry = o.geometry && {
    drawRange: [o.geometry.drawRange.start, o.geometry.drawRange.count],
    instanceCount: o.geometry.instanceCount,
    attributes: Object.fromEntries(
      Object.entries(o.geometry.attributes).map(([name, attribute]) => [
        name,
        fingerprint(attribute.data ?? attribute),
      ]),
    ),
  };
  return {
    type: o.type,
    name: o.name,
    visible: o.visible,
    renderOrder: o.renderOrder,
    matrix: numbers([...o.position.toArray(), ...o.quaternion.toArray(), ...o.scale.toArray()]),
    material: Array.isArray(o.material) ? o.material.map(describeMaterial) : o.material && describeMaterial(o.material),
    geometry,
    instances: o.instanceMatrix && [o.count, fingerprint(o.instanceMatrix)],
    instanceColors: o.instanceColor && fingerprint(o.instanceColor),
    label: o.isCSS2DObject ? `${o.element?.className}|${o.element?.textContent}|${o.element?.hidden}` : undefined,
  };
}

/** Every object of every view under `root`, and each view's camera. */
function scenes(root: HTMLElement): Described[] {
  return viewportsIn(root).flatMap((viewport) =>
    viewport.views.flatMap((view) => {
      const out: Described[] = [
        { view: view.id, camera: numbers([...view.camera.position.toArray(), view.camera.fov, view.camera.zoom]) },
      ];
      view.scene.traverse((object) => out.push(describeObject(object)));
      return out;
    }),
  );
}

/**
 * Elements a student acts on: buttons, inputs and choices. (The figures' drag handles set what a typed field or a
 * slider beside them sets too.)
 */
const isControl = (element: Element) =>
  element instanceof HTMLButtonElement || element instanceof HTMLInputElement || element instanceof HTMLSelectElement;

/** Whether `element` is where a formula is typeset: held back by the gate, or showing KaTeX's output. */
const isFormula = (element: Element) =>
  element.hasAttribute('data-tex-pending') ||
  (element.firstElementChild?.classList.contains('katex') ?? false) ||
  (element.firstElementChild?.classList.contains('katex-display') ?? false);

/** What one walk over the page finds: how it reads, and the controls a student can use now. */
interface Walked {
  readonly page: string[];
  readonly controls: HTMLElement[];
}

/**
 * The page as it reads: every element with its attributes and every text, a typeset formula as its TeX (KaTeX puts
 * it in the MathML it writes; its thousands of spans follow from it). While something plays, formulas are left
 * out: they are typeset a few times a second, on a clock of their own. The controls are those outside `[hidden]`
 * and not disabled.
 */
function walk(root: HTMLElement, playing: boolean): Walked {
  const page: string[] = [];
  const controls: HTMLElement[] = [];
  const visit = (element: Element, hidden: boolean) => {
    // While something plays, a formula's target is left out whole: typeset or held, it may be typeset by the next
    // redraw (and get its tabindex then), whatever it reads.
    if (playing && isFormula(element)) {
      page.push(`<${element.tagName} formula>`);
      return;
    }
    let line = `<${element.tagName}`;
    for (const { name, value } of element.attributes) line += ` ${name}=${value}`;
    page.push(line);
    const away = hidden || element.hasAttribute('hidden');
    if (!away && isControl(element) && !(element as HTMLInputElement).disabled) controls.push(element as HTMLElement);
    if (element.classList.contains('katex')) {
      page.push(element.querySelector('annotation')?.textContent ?? '');
      return;
    }
    for (let child = element.firstChild; child; child = child.nextSibling) {
      if (child.nodeType === Node.TEXT_NODE) page.push(child.nodeValue ?? '');
      else if (child.nodeType === Node.ELEMENT_NODE) visit(child as Element, away);
    }
  };
  visit(root, false);
  return { page, controls };
}

// --- What a student does.

type Action = readonly [label: string, run: () => void | Promise<void>];

const nameOf = (element: Element) => {
  const action = element.getAttribute('data-action');
  const label = (element.getAttribute('aria-label') ?? element.textContent ?? '').trim().slice(0, 40);
  return `${element.tagName.toLowerCase()}${action ? `[${action}]` : ''} “${label}”`;
};

/**
 * The kind of a control: an action's kind is chosen first, so that a chapter's many ± buttons, or a choice of twelve
 * orders, do not crowd out its one checkbox. A button is of its action's kind (or its preset's, or its words'), a
 * radio of its group's, a checkbox its own; the typed fields, the sliders and the selects are a kind each.
 */
function kindOf(control: HTMLElement): string {
  if (control instanceof HTMLInputElement) {
    if (control.type === 'radio') return `radio ${control.name}`;
    if (control.type === 'checkbox') return `checkbox ${control.name || control.id}`;
    return control.type;
  }
  if (control instanceof HTMLButtonElement) {
    const named = Object.entries(control.dataset)[0];
    return `button ${named ? named.join('=') : (control.textContent ?? '')}`;
  }
  return control.tagName;
}

/** What the student can do with one control. */
function actionOn(m: TestMount, control: HTMLElement, random: () => number): Action {
  if (control instanceof HTMLSelectElement) {
    return [
      `choose in ${nameOf(control)}`,
      () => {
        control.selectedIndex = Math.floor(random() * control.options.length);
        control.dispatchEvent(new Event('change', { bubbles: true }));
      },
    ];
  }
  if (control instanceof HTMLInputElement && control.type === 'range') {
    return [
      `slide ${nameOf(control)}`,
      () => {
        const min = Number(control.min);
        const max = Number(control.max);
        const step = Number(control.step) || (max - min) / 100;
        control.value = String(min + Math.round((random() * (max - min)) / step) * step);
        control.dispatchEvent(new Event('input', { bubbles: true }));
        control.dispatchEvent(new Event('change', { bubbles: true }));
      },
    ];
  }
  if (control instanceof HTMLInputElement && (control.type === 'text' || control.type === 'number')) {
    const range = control.closest('.slider-field')?.querySelector<HTMLInputElement>('input[type="range"]');
    const [min, max] = range ? [Number(range.min), Number(range.max)] : [-1, 1];
    const value = pick(random, [String(Math.round((min + random() * (max - min)) * 100) / 100), String(min), '0']);
    return [`type ${value} into ${nameOf(control)}`, () => m.type(control, value)];
  }
  return [`click ${nameOf(control)}`, () => control.click()];
}

/** One of the actions the page offers now (a control, or a key of the chapter's), chosen at random. */
function anAction(m: TestMount, controls: readonly HTMLElement[], random: () => number): Action {
  const { chapter } = m;
  const keys: Action[] = [
    ['Ctrl+Z', () => chapter.undo()],
    ['Ctrl+Shift+Z', () => chapter.redo()],
    ['R', () => chapter.reset()],
  ];
  if (chapter.canStep) keys.push(['← / →', () => chapter.step(pick(random, [1, -1] as const))]);
  if (chapter.canPlay) keys.push(['Space', () => chapter.playPause()]);
  const kinds = new Map<string, HTMLElement[]>();
  for (const control of controls) kinds.set(kindOf(control), [...(kinds.get(kindOf(control)) ?? []), control]);
  const groups = [...kinds.values()];
  const group = Math.floor(random() * (groups.length + 1));
  return group < groups.length ? actionOn(m, pick(random, groups[group]!), random) : pick(random, keys);
}

const isPlaying = (root: HTMLElement) =>
  (JSON.parse(root.dataset.state ?? '{}') as { playing?: boolean }).playing === true;

/** A frame (the runtime redraws in it), and the formulas held back typeset (with nothing playing they soon are). */
async function settle(m: TestMount): Promise<void> {
  await m.frame();
  for (let i = 0; i < 20 && !isPlaying(m.root) && m.root.querySelector('[data-tex-pending]'); i++) {
    await new Promise((resolve) => setTimeout(resolve, 20));
    await m.frame();
  }
}

/** The page and its scenes, and the controls in it. */
function look(root: HTMLElement) {
  const playing = isPlaying(root);
  const { page, controls } = walk(root, playing);
  return { seen: { page, scenes: scenes(root) }, controls };
}

/** `id`, mounted from `query`, through a seeded run of actions: after each, the page equals the one fully redrawn. */
export function itDrawsWhatItReads(id: string, query = ''): void {
  it(
    `${id}${query ? `?${query}` : ''}: after each of ${ACTIONS} actions, the page is what a full redraw shows`,
    async () => {
      const random = rng(seedOf(id + query + SEED));
      const m = await mountForTest(id, query, { lang: 'en' });
      try {
        await settle(m);
        let { controls } = look(m.root);
        const done: string[] = [];
        for (let i = 0; i < ACTIONS; i++) {
          const [label, run] = anAction(m, controls, random);
          done.push(label);
          await run();
          await settle(m);
          const drawn = look(m.root).seen;
          m.chapter.redrawAll();
          const redrawn = look(m.root);
          expect(drawn, `${id}: stale after ${done.join(' → ')}`).toEqual(redrawn.seen);
          controls = redrawn.controls;
        }
      } finally {
        m.dispose();
      }
    },
    LONG,
  );
}

/** The check for every third chapter of the registry from `first` (three files of about equal length: the workers share them). */
export function describeReads(first: 0 | 1 | 2): void {
  describe('a draw runs whenever what it reads was set', () => {
    for (const id of CHAPTER_IDS.filter((_, index) => index % 3 === first)) itDrawsWhatItReads(id);
  });
}
