/**
 * `npm run soak`: a class session, driven fast inside the page. Every chapter in the registry that the build has is
 * visited ROUNDS times (a hash change each way, as a student's clicks); each visit presses its play buttons until
 * PLAYS / ROUNDS plays have run to their end and moves its controls MOVES / ROUNDS times (input events on its
 * sliders, choices, checkboxes and selects, drawn every MOVES_PER_FRAME moves), so that over the session each chapter
 * with a player is played through PLAYS times and each chapter's controls are moved MOVES times. Every visit does the
 * same seeded sequence from the same link, so every visit ends in the same state.
 *
 * Before the first round each chapter is opened WARM_UP times (its code loaded and its mounting compiled). After the
 * first round and after the last one (ROUNDS is 2: the second half of the session against the first) it compares:
 * - the JS heap after garbage collection (CDP HeapProfiler.collectGarbage, then Runtime.getHeapUsage) on the table
 *   of contents, with no chapter mounted: within 10 % (in each chapter, at the end of its visit, it is reported);
 * - the live WebGL objects behind three.js's geometries (buffers, vertex arrays), materials (programs, shaders) and
 *   textures (textures, framebuffers, renderbuffers), counted by wrapping their create and delete calls in an init
 *   script (the app is not touched): equal, in each chapter at the end of its visit and on the table of contents;
 *   a context the app loses on leaving (forceContextLoss) frees what it held, and what was still undeleted then is
 *   reported and must be the same every visit (three.js keeps 4 placeholder textures and 3 scratch framebuffers per
 *   renderer until its context goes);
 * - and while a play runs, every quaternion a chapter publishes unrounded (a `data-state` key ending in `Exact`,
 *   e.g. gimbal's quatExact) keeps |‖q‖ − 1| ≤ 1e-12.
 *
 * Animations are not waited out: an init script gives the page a clock that moves FRAME_MS on each animation frame
 * (performance.now and requestAnimationFrame's time), so that a 4 s play runs through in 4 frames, as fast as the
 * page can draw them. Not part of `npm test`; the whole run has 3 minutes (playwright.config.ts beside this file).
 * SOAK_ROUNDS, SOAK_PLAYS and SOAK_MOVES make it smaller to try a change out; SOAK_TIMEOUT_S gives a machine that is
 * shared with other work more time. The tables are printed and written to dist-soak-results/…/soak.md.
 */
import type { CDPSession, Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { CHAPTER_IDS } from '../../src/app/registry';
import { test, expect } from '../fixtures';

const ROUNDS = Number(process.env.SOAK_ROUNDS) || 2;
// The class session the issue asks for is 100 plays and 1,000 moves a chapter; with eleven chapters on a 2-core
// machine drawing in software that takes about 8 minutes, so the 3-minute run does 30 and 300 (about 2 minutes here), and
// `SOAK_PLAYS=100 SOAK_MOVES=1000 SOAK_TIMEOUT_S=900 npm run soak` runs the whole session.
const PLAYS = Number(process.env.SOAK_PLAYS) || 30;
const MOVES = Number(process.env.SOAK_MOVES) || 300;
/** Control moves between two frames (the runtime redraws once a frame for any number of inputs). */
const MOVES_PER_FRAME = 25;
/** Milliseconds the page's clock moves on each animation frame: a 4 s play runs through in 4 frames (the session must fit in 3 minutes on a 2-core machine with software WebGL). */
const FRAME_MS = 1200;
const HEAP_TOLERANCE = 0.1;
const WARM_UP = 3;
const NORM_TOLERANCE = 1e-12;

type Live = Record<string, number>;
interface Visit {
  playActions: string[];
  plays: number;
  refused: number;
  moves: number;
  frames: number;
  norm: { samples: number; worst: number; keys: string[] };
  state: string;
}
interface Checkpoint {
  heap: number;
  /** WebGL objects of the contexts alive, and how many contexts. */
  live: Live;
  contexts: number;
  /** Objects still undeleted when their context was lost, over the whole session so far. */
  atLoss: Live;
  nodes: number;
  listeners: number;
}

/** The page's clock, and the live WebGL objects; installed before any of the app's code runs. */
function instrument(frameMs: number) {
  // A clock that moves frameMs per animation frame, the same for every callback of one frame.
  let virtual = performance.now();
  let lastFrame = -1;
  performance.now = () => virtual;
  const requestFrame = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) =>
    requestFrame((time) => {
      if (time !== lastFrame) {
        lastFrame = time;
        virtual += frameMs;
      }
      callback(virtual);
    });

  // Live objects per context: a lost context (the app calls forceContextLoss when it leaves a chapter) takes its
  // objects with it; what was still undeleted then is tallied apart, as `atLoss`.
  const kinds = ['Buffer', 'VertexArray', 'Program', 'Shader', 'Texture', 'Framebuffer', 'Renderbuffer'];
  const zero = () => Object.fromEntries(kinds.map((kind) => [kind, 0])) as Record<string, number>;
  const contexts = new Map<WebGLRenderingContext | WebGL2RenderingContext, Record<string, number>>();
  const owner = new WeakMap<object, Record<string, number>>();
  const atLoss = zero();
  for (const proto of [WebGLRenderingContext.prototype, WebGL2RenderingContext.prototype] as unknown as Record<
    string,
    (...args: unknown[]) => unknown
  >[]) {
    for (const kind of kinds) {
      const create = proto[`create${kind}`];
      const remove = proto[`delete${kind}`];
      if (!create || !remove) continue;
      proto[`create${kind}`] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        const object = create.apply(this, args);
        if (object) {
          if (!contexts.has(this)) contexts.set(this, zero());
          const counts = contexts.get(this)!;
          counts[kind]! += 1;
          owner.set(object, counts);
        }
        return object;
      };
      proto[`delete${kind}`] = function (this: unknown, object: unknown) {
        const counts = object ? owner.get(object) : undefined;
        if (counts) {
          owner.delete(object as object);
          counts[kind]! -= 1;
        }
        return remove.call(this, object);
      };
    }
  }
  /** The objects of the contexts still alive; lost ones are tallied into atLoss and forgotten. */
  const live = () => {
    const sum = zero();
    for (const [context, counts] of contexts) {
      const target = context.isContextLost() ? atLoss : sum;
      for (const kind of kinds) target[kind]! += counts[kind]!;
      if (context.isContextLost()) contexts.delete(context);
    }
    return { live: sum, contexts: contexts.size, atLoss: { ...atLoss } };
  };
  (window as unknown as { __soak: { live: typeof live } }).__soak = { live };
}

/** One visit's plays and moves, inside the page. */
function drive({
  id,
  plays,
  moves,
  movesPerFrame,
  seed,
}: {
  id: string;
  plays: number;
  moves: number;
  movesPerFrame: number;
  seed: number;
}): Promise<Visit> {
  const root = document.querySelector<HTMLElement>(`.chapter-${id}[data-state]`)!;
  const read = () => JSON.parse(root.dataset.state ?? '{}') as Record<string, unknown>;
  let frames = 0;
  const frame = () => new Promise<void>((resolve) => requestAnimationFrame(() => ((frames += 1), resolve())));
  let s = seed >>> 0;
  const random = () => (s = (Math.imul(s, 1103515245) + 12345) >>> 0) / 4294967296;

  // Every published exact quaternion, on every change of data-state while a play runs.
  const norm = { samples: 0, worst: 0, keys: [] as string[] };
  const observer = new MutationObserver(() => {
    const state = read();
    if (state.playing !== true) return;
    for (const [key, value] of Object.entries(state)) {
      if (!key.endsWith('Exact')) continue;
      const v = value as number[] | Record<string, number> | null;
      const q = Array.isArray(v) ? v : v && typeof v === 'object' ? [v.x, v.y, v.z, v.w] : null;
      if (!q || q.length !== 4 || q.some((c) => typeof c !== 'number')) continue;
      norm.samples += 1;
      norm.worst = Math.max(norm.worst, Math.abs(Math.hypot(...(q as number[])) - 1));
      if (!norm.keys.includes(key)) norm.keys.push(key);
    }
  });
  observer.observe(root, { attributes: true, attributeFilter: ['data-state'] });

  const playing = () => read().playing === true;
  const untilEnded = async () => {
    for (let i = 0; playing(); i++) {
      if (i > 2000) throw new Error(`${id}: a play did not end in 2000 frames`);
      await frame();
    }
  };
  /** Presses a button; true when it started a play (seen in the next frame), which is then run to its end. */
  const press = async (button: HTMLButtonElement) => {
    button.click();
    await frame();
    if (!playing()) return false;
    await untilEnded();
    return true;
  };
  // The code lens's engine choice is kept from one visit to the next on purpose (the next chapter opens on the same
  // engine): its radios would make two visits of the same link start apart, so the moves leave them alone.
  const visible = (e: Element) => !e.closest('[hidden], .code-lens') && !(e as HTMLInputElement).disabled;
  const controls = () =>
    [
      ...root.querySelectorAll<HTMLInputElement | HTMLSelectElement>(
        'input[type="range"], input[type="radio"], input[type="checkbox"], select',
      ),
    ].filter(visible);
  const move = () => {
    const all = controls();
    const control = all[Math.floor(random() * all.length)];
    if (!control) return false;
    if (control instanceof HTMLSelectElement) {
      control.selectedIndex = Math.floor(random() * control.options.length);
      control.dispatchEvent(new Event('change', { bubbles: true }));
    } else if (control.type === 'range') {
      const min = Number(control.min);
      const max = Number(control.max);
      const step = Number(control.step) || 1;
      control.value = String(min + Math.round((random() * (max - min)) / step) * step);
      control.dispatchEvent(new Event('input', { bubbles: true }));
      control.dispatchEvent(new Event('change', { bubbles: true }));
    } else if (control.type === 'radio' && control.checked) {
      // A radio already chosen: choose another of its group.
      const group = all.filter(
        (c) => c instanceof HTMLInputElement && c.type === 'radio' && c.name === control.name && !c.checked,
      );
      group[Math.floor(random() * group.length)]?.click();
    } else control.click();
    return true;
  };

  return (async () => {
    // Which buttons play: each button of the chapter once, as the visit begins (a play is run to its end).
    const playActions: string[] = [];
    let done = 0;
    let refused = 0;
    // The chapter's own buttons: not the classroom tools beside it (presenter mode would mount the chapter again).
    const chapterButtons = [...root.querySelectorAll<HTMLButtonElement>('button[data-action]')].filter(
      (button) => visible(button) && !button.closest('.chapter-tools'),
    );
    for (const button of chapterButtons) {
      if (await press(button)) {
        playActions.push(button.dataset.action!);
        done += 1;
      }
    }
    let moved = 0;
    let turn = 0;
    const movesPerPlay = playActions.length ? Math.ceil(moves / Math.max(1, plays - done)) : moves;
    while (moved < moves || (playActions.length && done < plays)) {
      if (playActions.length && done < plays) {
        const button = root.querySelector<HTMLButtonElement>(
          `button[data-action="${playActions[turn++ % playActions.length]}"]`,
        );
        if (button && visible(button) && (await press(button))) done += 1;
        else refused += 1;
        if (refused > plays * 3) throw new Error(`${id}: its play buttons refused ${refused} times`);
      }
      for (let k = 0; k < movesPerPlay && moved < moves; k++) {
        if (!move()) throw new Error(`${id}: no control to move`);
        moved += 1;
        if (moved % movesPerFrame === 0) await frame();
      }
    }
    await frame();
    observer.disconnect();
    const { playing: _playing, ...state } = read();
    return { playActions, plays: done, refused, moves: moved, frames, norm, state: JSON.stringify(state) };
  })();
}

async function checkpoint(page: Page, cdp: CDPSession): Promise<Checkpoint> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const dom = await cdp.send('Memory.getDOMCounters');
  const gl = await page.evaluate(() =>
    (window as unknown as { __soak: { live: () => { live: Live; contexts: number; atLoss: Live } } }).__soak.live(),
  );
  return { heap: usedSize, ...gl, nodes: dom.nodes, listeners: dom.jsEventListeners };
}

const mb = (bytes: number) => `${(bytes / 1024 / 1024).toFixed(2)} MB`;
/** "Buffer 88, Program 3, …", leaving out kinds at 0 ("none" when all are). */
const liveText = (live: Live) =>
  Object.entries(live)
    .filter(([, n]) => n !== 0)
    .map(([kind, n]) => `${kind} ${n}`)
    .join(', ') || 'none';
const minus = (a: Live, b: Live): Live => Object.fromEntries(Object.keys(a).map((k) => [k, a[k]! - (b[k] ?? 0)]));
const change = (before: number, after: number) =>
  `${after >= before ? '+' : ''}${((100 * (after - before)) / before).toFixed(1)} %`;
const glNow = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { __soak: { live: () => { live: Live; contexts: number; atLoss: Live } } }).__soak.live(),
  );

test('a class session: plays and control moves leave the heap, the live WebGL objects and the quaternion norm as after the first round', async ({
  page,
}) => {
  const started = Date.now();
  const elapsed = () => `${((Date.now() - started) / 1000).toFixed(0)} s`;
  await page.addInitScript(instrument, FRAME_MS);
  const cdp = await page.context().newCDPSession(page);
  await page.goto('./#/?lang=en');
  await page.locator('.toc').waitFor();
  const hrefs = await page.locator('a.toc-card').evaluateAll((links) => links.map((a) => a.getAttribute('href') ?? ''));
  const built = CHAPTER_IDS.filter((id) => hrefs.some((href) => href === `#/${id}` || href.startsWith(`#/${id}?`)));
  expect(built.length, 'chapters in this build').toBeGreaterThan(0);
  const skipped = CHAPTER_IDS.filter((id) => !built.includes(id));
  const open = async (id: string) => {
    await page.evaluate((hash) => (location.hash = hash), `#/${id}?lang=en`);
    await page.locator(`.chapter-${id}[data-state]`).waitFor();
  };
  const leave = async () => {
    await page.evaluate(() => (location.hash = '#/?lang=en'));
    await page.locator('.toc').waitFor();
  };

  // Warm-up: each chapter opened WARM_UP times, so that all their code is loaded (and its mounting compiled) before
  // the first measurement; no plays or moves (they all count in the rounds).
  for (let i = 0; i < WARM_UP; i++) {
    for (const id of built) {
      await open(id);
      await leave();
    }
  }

  const toc: Checkpoint[] = [];
  const inChapter = new Map<string, Checkpoint[]>(built.map((id) => [id, []]));
  const visits = new Map<string, (Visit & { leftAtLoss: Live })[]>(built.map((id) => [id, []]));
  for (let round = 0; round < ROUNDS; round++) {
    for (const [index, id] of built.entries()) {
      const before = (await glNow(page)).atLoss;
      await open(id);
      const visit = await page.evaluate(drive, {
        id,
        plays: PLAYS / ROUNDS,
        moves: MOVES / ROUNDS,
        movesPerFrame: MOVES_PER_FRAME,
        seed: 1000 + index,
      });
      inChapter.get(id)!.push(await checkpoint(page, cdp));
      await leave();
      const leftAtLoss = minus((await glNow(page)).atLoss, before);
      visits.get(id)!.push({ ...visit, leftAtLoss });
      console.log(`  ${id}: ${visit.plays} plays, ${visit.moves} moves, ${visit.frames} frames (${elapsed()})`);
    }
    const point = await checkpoint(page, cdp);
    toc.push(point);
    console.log(
      `round ${round + 1}/${ROUNDS}: heap ${mb(point.heap)}, live WebGL objects ${liveText(point.live)} in ${point.contexts} contexts (${elapsed()})`,
    );
  }

  // The report.
  const first = toc[0]!;
  const last = toc.at(-1)!;
  const row = (where: string, a: Checkpoint, b: Checkpoint) =>
    `| ${where} | ${mb(a.heap)} | ${mb(b.heap)} | ${change(a.heap, b.heap)} | ${liveText(a.live)} | ${liveText(b.live)} | ${a.nodes} → ${b.nodes}, ${a.listeners} → ${b.listeners} |`;
  const lines = [
    `| where (after GC) | heap after round 1 | after round ${ROUNDS} | change | live WebGL objects after round 1 | after round ${ROUNDS} | DOM nodes, JS listeners (round 1 → ${ROUNDS}) |`,
    '|---|---:|---:|---:|---|---|---|',
    row('table of contents, no chapter mounted', first, last),
    ...built.map((id) => row(`${id}, at the end of its visit`, inChapter.get(id)![0]!, inChapter.get(id)!.at(-1)!)),
  ];
  const work = built.map((id) => {
    const all = visits.get(id)!;
    const sum = (f: (v: Visit) => number) => all.reduce((n, v) => n + f(v), 0);
    return {
      id,
      playActions: all[0]!.playActions,
      plays: sum((v) => v.plays),
      moves: sum((v) => v.moves),
      frames: sum((v) => v.frames),
      samples: sum((v) => v.norm.samples),
      keys: [...new Set(all.flatMap((v) => v.norm.keys))],
      norm: all.reduce((w, v) => Math.max(w, v.norm.worst), 0),
      sameState: all.every((v) => v.state === all[0]!.state),
      leftFirst: all[0]!.leftAtLoss,
      leftLast: all.at(-1)!.leftAtLoss,
    };
  });
  lines.push(
    '',
    '| chapter | play buttons | plays run to the end | control moves | frames drawn | exact quaternions checked while playing | worst abs(norm − 1) | left to the context loss on leaving (round 1; last) |',
    '|---|---|---:|---:|---:|---|---:|---|',
  );
  for (const w of work) {
    const norm = w.samples ? `${w.samples} samples of ${w.keys.join(', ')}` : '—';
    lines.push(
      `| ${w.id} | ${w.playActions.join(', ') || 'none (no player)'} | ${w.plays} | ${w.moves} | ${w.frames} | ${norm} | ${w.samples ? w.norm.toExponential(2) : '—'} | ${liveText(w.leftFirst)}; ${liveText(w.leftLast)} |`,
    );
  }
  lines.push(
    '',
    `Chapters not in this build (not built yet): ${skipped.join(', ') || 'none'}. ${ROUNDS} rounds, ${FRAME_MS} ms of page clock a frame, ` +
      `${MOVES_PER_FRAME} moves a frame; wall time ${elapsed()}.`,
  );
  console.log(`\n${lines.join('\n')}\n`);
  writeFileSync(test.info().outputPath('soak.md'), `${lines.join('\n')}\n`);

  // What the session must leave as it was.
  expect(
    Math.abs(last.heap - first.heap) / first.heap,
    'heap on the table of contents, last round against the first',
  ).toBeLessThanOrEqual(HEAP_TOLERANCE);
  expect(last.live, 'live WebGL objects on the table of contents').toEqual(first.live);
  expect(last.contexts, 'live WebGL contexts on the table of contents').toBe(first.contexts);
  // In a chapter the heap is reported, not held to 10 %: it also holds what that chapter's code compiled to, which
  // V8 optimizes further round after round (a heap snapshot shows it as code, not as the app's objects).
  for (const id of built) {
    const [a, b] = [inChapter.get(id)![0]!, inChapter.get(id)!.at(-1)!];
    expect(b.live, `${id}: live WebGL objects at the end of its visit`).toEqual(a.live);
  }
  for (const w of work) {
    expect(w.moves, `${w.id}: control moves`).toBe(MOVES);
    if (w.playActions.length) expect(w.plays, `${w.id}: plays run to the end`).toBeGreaterThanOrEqual(PLAYS);
    expect(w.sameState, `${w.id}: every visit ends in the same state`).toBe(true);
    expect(w.leftLast, `${w.id}: objects left to the context loss, last visit against the first`).toEqual(w.leftFirst);
    expect(w.norm, `${w.id}: unit norm of its exact quaternions while playing`).toBeLessThanOrEqual(NORM_TOLERANCE);
  }
  expect(
    work.reduce((n, w) => n + w.samples, 0),
    'exact quaternions checked while playing (a chapter publishes one)',
  ).toBeGreaterThan(0);
});
