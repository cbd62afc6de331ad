/**
 * The page benchmarks, against `vite preview` of a production build, in Chromium (Playwright + CDP):
 *
 *   npm run bench                                   the math benchmark, then these (bench/run.ts)
 *   npx tsx bench/pages.bench.ts [--dist <dir>] [--write]
 *
 * - Load: the JS and CSS the home page and each chapter (opened by its link, cold) fetch, gzipped here (zlib's
 *   default level), against DESIGN's budgets (home ≤ 80 KiB, a chapter ≤ 300 KiB with three.js and KaTeX).
 * - First frame: from the navigation's start to the end of the first frame drawn at the canvas's full size
 *   (requestAnimationFrame callbacks, then the GPU finishing them), cold, for each chapter and for the bare teapot
 *   page (bench/pages/teapot.ts) at the chapter's canvas size; median of REPS, interleaved. Target ≤ 1.5×.
 * - Frame time: each 3D chapter kept redrawing by orbiting its first view's camera (a mouse drag, one step a frame),
 *   against the bare teapot page at the same canvas size, same renderer settings, same drag, interleaved in the same
 *   run. A frame's time is its requestAnimationFrame callbacks, then the GPU finishing their draw calls (a 1-pixel
 *   readPixels) and the style and layout they left, so that it is the same measure on both pages whatever the
 *   display's refresh rate; median (and 90th percentile) of the frames. Target ≤ 1.25×.
 * - Frame time while playing: each 3D chapter that plays, Space pressed (what plays is the chapter's Play: t, its
 *   steps, its drive), against the bare page turning its teapot every frame (`?spin=1`), measured as above.
 * - Switch: the language switch and presenter mode (P: the 3D scenes made again on the same context), both in place, on each chapter's
 *   full page, from the event to the end of the next frame painted after the page changed (a requestAnimationFrame,
 *   then a task: the style, layout and paint of that frame are in it); median of SWITCHES each way. Target ≤ 100 ms.
 * - Idle: animation frames requested and main-thread task time (CDP Performance.getMetrics, TaskDuration) over 5 s
 *   untouched once settled, for each chapter's full page, for each chapter embedded in an iframe that is then
 *   hidden, and for the bare page as the floor. Target: 0 frames and at most 50 ms.
 *
 * The build is dist-tools/ (made here from the working tree) unless --dist names one; the bare pages are built into
 * its __bench/ folder, so that one server on one origin serves both. Benchmarks, not tests: nothing here fails on a
 * figure; --write puts the tables into bench/RESULTS.md (between <!-- pages --> and <!-- /pages -->, above the notes).
 */
import { chromium, type Browser, type BrowserContext, type Page } from '@playwright/test';
import { execSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import { chromiumLaunchOptions } from '../e2e/browser';
import { CHAPTER_IDS } from '../src/app/registry';
import { builtChapterIds, preparedSite, serveSite, sleep, stopOnSignal } from '../scripts/lib/site';
import { is3d } from '../scripts/lib/metas';

const PORT = 4273;
const VIEWPORT = { width: 1280, height: 800 };
// BENCH_QUICK=1: one of each, to try the script out (the figures then mean little).
const QUICK = Boolean(process.env.BENCH_QUICK);
// BENCH_ONLY=slerp,gimbal: only these chapters (while working on them; the tables then hold only them).
const ONLY = (process.env.BENCH_ONLY ?? '').split(',').filter(Boolean);
// BENCH_PARTS=playing,orbit: only these measurements (load, first, orbit, playing, switch, idle); --write then refuses.
const PARTS = new Set((process.env.BENCH_PARTS ?? 'load,first,orbit,playing,switch,idle').split(',').filter(Boolean));
const ALL_PARTS = ['load', 'first', 'orbit', 'playing', 'switch', 'idle'].every((part) => PARTS.has(part));
const REPS = QUICK ? 1 : 5;
const FRAME_RUNS = QUICK ? 1 : 2;
const WARM_FRAMES = QUICK ? 2 : 5;
const FRAMES = QUICK ? 5 : 30;
const IDLE_MS = 5000;
const SWITCHES = QUICK ? 1 : 3;
const BUDGET = { home: 80, chapter: 300 }; // KiB, gzip
const TARGET = { frame: 1.25, first: 1.5, switchMs: 100, idleFrames: 0, idleMs: 50 };

const PROBE = readFileSync(new URL('./lib/page-probe.js', import.meta.url), 'utf8');
const PAGES_ROOT = new URL('./pages/', import.meta.url).pathname;

interface Probe {
  firstDraw: number | null;
  firstFull: number | null;
  mounted: number | null;
}

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor((s.length - 1) / 2)]! : NaN;
};
const quantile = (xs: readonly number[], q: number) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.round(q * (s.length - 1)))]!;
};
const kib = (bytes: number) => `${(bytes / 1024).toFixed(1)} KiB`;
const ms = (value: number, digits = 1) => `${value.toFixed(digits)} ms`;

async function buildBenchPages(dist: string): Promise<void> {
  await build({
    configFile: false,
    root: PAGES_ROOT,
    base: './',
    logLevel: 'warn',
    build: {
      outDir: `${process.cwd()}/${dist}/__bench`,
      emptyOutDir: true,
      target: 'es2022',
      chunkSizeWarningLimit: 1000,
      rollupOptions: { input: { teapot: `${PAGES_ROOT}teapot.html`, host: `${PAGES_ROOT}host.html` } },
    },
  });
}

async function newContext(browser: Browser): Promise<BrowserContext> {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, serviceWorkers: 'block' });
  await context.addInitScript(PROBE);
  return context;
}

const probeOf = (page: Page) =>
  page.evaluate<Probe>('({ firstDraw: __bench.firstDraw, firstFull: __bench.firstFull, mounted: __bench.mounted })');

/** Polls `read` until it gives a value that is not null, or `timeoutMs` passes. */
async function until<T>(read: () => Promise<T | null>, timeoutMs: number): Promise<T | null> {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = await read();
    if (value !== null || Date.now() > deadline) return value;
    await sleep(100);
  }
}

interface Target {
  readonly name: string;
  readonly url: string;
  /** A chapter's id, or null for the bare page. */
  readonly id: string | null;
}

/** Opens `target` in a fresh context and waits for its first full-size frame (or, without WebGL, its mount). */
async function openCold(
  browser: Browser,
  target: Target,
): Promise<{ context: BrowserContext; page: Page; probe: Probe }> {
  const context = await newContext(browser);
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(target.url);
  // A 2D chapter (its meta says so) has no WebGL frame to wait for: mounted, with its SVG figure, is its first frame.
  const flat = target.id !== null && !is3d(target.id);
  const probe = await until(async () => {
    const p = await probeOf(page);
    if (p.firstFull !== null) return p;
    if (flat && p.mounted !== null && (await page.locator('.chapter[data-state] svg').count()) > 0) return p;
    return null;
  }, 60_000);
  if (errors.length) throw new Error(`${target.name}: page errors: ${errors.join('; ')}`);
  if (!probe) throw new Error(`${target.name}: no frame drawn within 60 s`);
  return { context, page, probe };
}

// ---- load ----------------------------------------------------------------------------------------------------------

interface Load {
  name: string;
  js: number;
  css: number;
  files: Map<string, number>;
}

async function measureLoad(browser: Browser, target: Target): Promise<Load> {
  const context = await newContext(browser);
  const page = await context.newPage();
  const bodies: Promise<[string, number] | null>[] = [];
  page.on('response', (response) => {
    const path = new URL(response.url()).pathname;
    if (!/\.(js|css)$/.test(path) || response.status() !== 200) return;
    bodies.push(
      response.body().then(
        (body) => [path, gzipSync(body).length] as [string, number],
        () => null,
      ),
    );
  });
  await page.goto(target.url);
  await page.locator(target.id ? `.chapter-${target.id}[data-state]` : '.toc').waitFor({ timeout: 60_000 });
  await page.waitForLoadState('networkidle');
  const files = new Map((await Promise.all(bodies)).filter((f): f is [string, number] => f !== null));
  await context.close();
  const sum = (ext: string) => [...files].filter(([path]) => path.endsWith(ext)).reduce((n, [, size]) => n + size, 0);
  return { name: target.name, js: sum('.js'), css: sum('.css'), files };
}

// ---- frame time ------------------------------------------------------------------------------------------------------

/** Whether a small drag at (x, y) draws a frame (a view whose camera orbits). */
async function orbits(page: Page, x: number, y: number): Promise<boolean> {
  await page.mouse.move(x, y);
  await page.mouse.down();
  const drawn = page.evaluate<number | null>('__bench.nextDrawn(3000)');
  await page.mouse.move(x + 6, y);
  const cost = await drawn;
  await page.mouse.up();
  return cost !== null;
}

/** Orbits the camera of the view under (x, y) by a mouse drag, one step a drawn frame; the frames' costs in ms. */
async function orbit(page: Page, x: number, y: number): Promise<number[]> {
  await page.mouse.move(x, y);
  await page.mouse.down();
  const costs: number[] = [];
  for (let i = 0; i < WARM_FRAMES + FRAMES; i++) {
    // Back and forth, 4 px a step, within 30 px of the start.
    const dx = 4 * ((i % 30 < 15 ? i % 15 : 15 - (i % 15)) - 7);
    const drawn = page.evaluate<number | null>('__bench.nextDrawn(3000)');
    await page.mouse.move(x + dx + 1, y + (i % 2));
    const cost = await drawn;
    if (cost !== null && i >= WARM_FRAMES) costs.push(cost);
  }
  await page.mouse.up();
  return costs;
}

/** Presses Space (Play) and collects the costs of the frames drawn while the chapter plays; [] when nothing plays. */
async function play(page: Page): Promise<number[]> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('Space');
  const costs: number[] = [];
  for (let i = 0; i < WARM_FRAMES + FRAMES; i++) {
    const cost = await page.evaluate<number | null>('__bench.nextDrawn(3000)');
    if (cost === null) break;
    if (i >= WARM_FRAMES) costs.push(cost);
  }
  return costs;
}

/** The costs of the bare page's frames while its teapot turns. */
async function spin(page: Page): Promise<number[]> {
  const costs: number[] = [];
  for (let i = 0; i < WARM_FRAMES + FRAMES; i++) {
    const cost = await page.evaluate<number | null>('__bench.nextDrawn(3000)');
    if (cost !== null && i >= WARM_FRAMES) costs.push(cost);
  }
  return costs;
}

interface Canvas {
  width: number;
  height: number;
  /** The centres of the 3D views, in order: the drag starts in the first whose camera orbits. */
  views: { x: number; y: number }[];
}

async function chapterCanvas(page: Page): Promise<Canvas | null> {
  return page.evaluate(() => {
    const canvas = document.querySelector('canvas');
    if (!canvas) return null;
    const c = canvas.getBoundingClientRect();
    const views = [...document.querySelectorAll('.viewport-view')].map((view) => {
      const v = view.getBoundingClientRect();
      return { x: v.left + v.width / 2, y: v.top + v.height / 2 };
    });
    return { width: Math.round(c.width), height: Math.round(c.height), views };
  });
}

// ---- switch ------------------------------------------------------------------------------------------------------------

/**
 * The time (ms) from `act` (run in the page, at its start) until the next frame is painted after `changed()` holds:
 * the language switched (`<html lang>`), or presenter mode's class set and its scenes drawn.
 */
async function timeSwitch(page: Page, act: string, changed: string): Promise<number> {
  return page.evaluate<number>(`new Promise((resolve, reject) => {
    const start = performance.now();
    const painted = () => requestAnimationFrame(() => setTimeout(() => resolve(performance.now() - start), 0));
    const poll = () => { if (performance.now() - start > 20000) reject(new Error('no switch in 20 s')); else if (${changed}) painted(); else setTimeout(poll, 0); };
    ${act};
    poll();
  })`);
}

/** The language switch (to Korean and back) and P (on and off), SWITCHES times each way: their times in ms. */
async function measureSwitch(page: Page, id: string): Promise<{ language: number[]; present: number[] }> {
  const language: number[] = [];
  const present: number[] = [];
  const select = (lang: string) =>
    `{ const s = document.querySelector('#lang-switch'); s.value = '${lang}'; s.dispatchEvent(new Event('change', { bubbles: true })); }`;
  // P in place: the page's class switched and (a 3D chapter) its scenes made again in the new palette and drawn.
  const pressP = `window.__was = document.documentElement.classList.contains('present'); window.__drawn = __bench.drawnFrames; document.dispatchEvent(new KeyboardEvent('keydown', { key: 'p', code: 'KeyP', bubbles: true }))`;
  const switched = `(() => { const now = document.documentElement.classList.contains('present'); const palette = document.querySelector('.viewport')?.dataset.palette; return now !== window.__was && (${!is3d(id)} || (palette === (now ? 'present' : 'light') && __bench.drawnFrames > window.__drawn)); })()`;
  for (let i = 0; i < SWITCHES; i++) {
    for (const lang of ['ko', 'en']) {
      language.push(await timeSwitch(page, select(lang), `document.documentElement.lang === '${lang}'`));
      await settle([page]);
    }
    for (let k = 0; k < 2; k++) {
      present.push(await timeSwitch(page, pressP, switched));
      await settle([page]);
    }
  }
  return { language, present };
}

// ---- idle --------------------------------------------------------------------------------------------------------------

interface Idle {
  requests: number;
  callbacks: number;
  /** Main-thread task time (TaskDuration: wall time of the tasks) and main-thread CPU time (ThreadTime), ms. */
  taskMs: number;
  threadMs: number;
}

/** Waits until a whole second passes with no animation frame requested in `frames` (at most 30 s). */
async function settle(frames: { evaluate: Page['evaluate'] }[]): Promise<void> {
  const deadline = Date.now() + 30_000;
  while (Date.now() < deadline) {
    const counts = await Promise.all(frames.map((f) => f.evaluate<{ requests: number }>('__bench.idle(1000)')));
    if (counts.every((c) => c.requests === 0)) return;
  }
}

async function measureIdle(page: Page, frames: { evaluate: Page['evaluate'] }[]): Promise<Idle> {
  // A few seconds more after settling, so that the garbage collection that follows a page load is not counted.
  await sleep(3000);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const metrics = async () => {
    const all = (await cdp.send('Performance.getMetrics')).metrics;
    const value = (name: string) => all.find((m) => m.name === name)?.value ?? NaN;
    return { task: value('TaskDuration'), thread: value('ThreadTime') };
  };
  const before = await metrics();
  const counts = await Promise.all(
    frames.map((f) => f.evaluate<{ requests: number; callbacks: number }>(`__bench.idle(${IDLE_MS})`)),
  );
  const after = await metrics();
  await cdp.detach();
  return {
    requests: counts.reduce((n, c) => n + c.requests, 0),
    callbacks: counts.reduce((n, c) => n + c.callbacks, 0),
    taskMs: (after.task - before.task) * 1000,
    threadMs: (after.thread - before.thread) * 1000,
  };
}

// ---- the run --------------------------------------------------------------------------------------------------------

const sh = (cmd: string) => {
  try {
    return execSync(cmd, { encoding: 'utf8' }).trim();
  } catch {
    return '?';
  }
};
const loadAverage = () => {
  try {
    return readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
  } catch {
    return '?';
  }
};

export async function runPageBenchmarks(argv: readonly string[] = process.argv): Promise<string> {
  const started = Date.now();
  const loadBefore = loadAverage();
  const dist = await preparedSite(argv);
  console.log('building the bare pages (bench/pages) …');
  await buildBenchPages(dist);
  const server = await serveSite(dist, PORT);
  stopOnSignal(server);
  // The full browser, as the README's figures have always been measured; the tests drive the headless shell.
  const launch = chromiumLaunchOptions('full');
  const browser = await chromium.launch(launch);
  const out: string[] = [];
  try {
    const base = server.url;
    // The chapters this build has, in the registry's order.
    const tocContext = await newContext(browser);
    const tocPage = await tocContext.newPage();
    await tocPage.goto(`${base}#/?lang=en`);
    await tocPage.locator('.toc').waitFor();
    const built = builtChapterIds(
      await tocPage.locator('a.toc-card').evaluateAll((links) => links.map((a) => a.getAttribute('href') ?? '')),
    );
    await tocContext.close();
    const ids = CHAPTER_IDS.filter((id) => built.has(id) && (ONLY.length === 0 || ONLY.includes(id)));
    const skipped = CHAPTER_IDS.filter((id) => !built.has(id));
    const chapter = (id: string): Target => ({ name: id, url: `${base}#/${id}?lang=en`, id });
    const bare = (canvas: { width: number; height: number }): Target => ({
      name: `bare teapot ${canvas.width}×${canvas.height}`,
      url: `${base}__bench/teapot.html?w=${canvas.width}&h=${canvas.height}`,
      id: null,
    });

    // Load.
    console.log('load …');
    const home = await measureLoad(browser, { name: 'home (table of contents)', url: `${base}#/?lang=en`, id: null });
    const loads = [home];
    if (PARTS.has('load')) for (const id of ids) loads.push(await measureLoad(browser, chapter(id)));
    const loadRows = loads.map((l, i) => {
      const own = [...l.files].filter(([path]) => !home.files.has(path)).reduce((n, [, size]) => n + size, 0);
      const budget = i === 0 ? BUDGET.home : BUDGET.chapter;
      const total = (l.js + l.css) / 1024;
      return `| ${l.name} | ${kib(l.js)} | ${kib(l.css)} | ${kib(l.js + l.css)} | ${i === 0 ? '—' : kib(own)} | ${budget} KiB | ${total <= budget ? 'within' : '**over**'} |`;
    });
    const largest = [...new Map(loads.flatMap((l) => [...l.files])).entries()].sort((a, b) => b[1] - a[1]).slice(0, 3);

    // Each chapter's canvas, once (the bare page is measured at the same size).
    const canvases = new Map<string, Canvas | null>();
    for (const id of ids) {
      const { context, page } = await openCold(browser, chapter(id));
      await sleep(500);
      const canvas = await chapterCanvas(page);
      // A 3D chapter without its canvas would drop out of the frame figures unseen.
      if (is3d(id) && canvas === null) throw new Error(`${id}: a 3D chapter (meta.ts) with no canvas`);
      canvases.set(id, canvas);
      await context.close();
    }
    const sizes = [
      ...new Map(
        [...canvases.values()].filter((c): c is Canvas => c !== null).map((c) => [`${c.width}×${c.height}`, c]),
      ).values(),
    ];

    // First frame, cold, interleaved.
    console.log('first frame …');
    const firsts = new Map<string, { full: number[]; draw: number[]; mounted: number[] }>();
    const record = (name: string, probe: Probe) => {
      const entry = firsts.get(name) ?? { full: [], draw: [], mounted: [] };
      if (probe.firstFull !== null) entry.full.push(probe.firstFull);
      if (probe.firstDraw !== null) entry.draw.push(probe.firstDraw);
      if (probe.mounted !== null) entry.mounted.push(probe.mounted);
      firsts.set(name, entry);
    };
    for (let rep = 0; rep < (PARTS.has('first') ? REPS : 0); rep++) {
      for (const target of [...sizes.map(bare), ...ids.map(chapter)]) {
        const { context, probe } = await openCold(browser, target);
        record(target.name, probe);
        await context.close();
      }
    }

    // Frame time, interleaved chapter / bare page at its size.
    console.log('frame time …');
    const frameCosts = new Map<string, number[]>();
    for (let run = 0; run < (PARTS.has('orbit') ? FRAME_RUNS : 0); run++) {
      for (const id of ids) {
        const canvas = canvases.get(id);
        if (!canvas) continue;
        for (const target of [chapter(id), bare(canvas)]) {
          const { context, page } = await openCold(browser, target);
          await settle([page]);
          let at: { x: number; y: number } | undefined = { x: canvas.width / 2, y: canvas.height / 2 };
          if (target.id) {
            at = undefined;
            for (const view of canvas.views) {
              if (await orbits(page, view.x, view.y)) {
                at = view;
                break;
              }
            }
          }
          const costs = at ? await orbit(page, at.x, at.y) : [];
          const key = target.id ? id : `${id}:bare`;
          frameCosts.set(key, [...(frameCosts.get(key) ?? []), ...costs]);
          await context.close();
        }
      }
    }

    // Frame time while playing, interleaved chapter / spinning bare page at its size.
    console.log('frame time, playing …');
    const playCosts = new Map<string, number[]>();
    for (let run = 0; run < (PARTS.has('playing') ? FRAME_RUNS : 0); run++) {
      for (const id of ids) {
        const canvas = canvases.get(id);
        if (!canvas) continue;
        for (const target of [chapter(id), { ...bare(canvas), url: `${bare(canvas).url}&spin=1` }]) {
          const { context, page } = await openCold(browser, target);
          if (target.id) await settle([page]);
          const costs = target.id ? await play(page) : await spin(page);
          const key = target.id ? id : `${id}:bare`;
          playCosts.set(key, [...(playCosts.get(key) ?? []), ...costs]);
          await context.close();
        }
      }
    }

    // The language switch and presenter mode, on each chapter's full page.
    console.log('switch …');
    const switches = new Map<string, { language: number[]; present: number[] }>();
    for (const id of PARTS.has('switch') ? ids : []) {
      const { context, page } = await openCold(browser, chapter(id));
      await settle([page]);
      switches.set(id, await measureSwitch(page, id));
      await context.close();
    }

    // Idle: full page, hidden iframe, and the bare page as the floor.
    console.log('idle …');
    const idles: [string, Idle][] = [];
    for (const target of PARTS.has('idle')
      ? [...ids.map(chapter), bare(sizes[0] ?? { width: 640, height: 480 })]
      : []) {
      const { context, page } = await openCold(browser, target);
      await settle([page]);
      idles.push([target.id ? `${target.id}, full page` : `${target.name} (floor)`, await measureIdle(page, [page])]);
      await context.close();
    }
    for (const id of PARTS.has('idle') ? ids : []) {
      const context = await newContext(browser);
      const page = await context.newPage();
      await page.goto(`${base}__bench/host.html?src=${encodeURIComponent(`../?embed=1#/${id}?lang=en`)}`);
      const frame = page.frameLocator('#embed');
      await frame.locator(`.chapter-${id}[data-state]`).waitFor({ timeout: 60_000 });
      const inner = page.frames().find((f) => f !== page.mainFrame())!;
      const drawn = async () =>
        (await inner.locator('canvas').count()) === 0 || (await probeOf(inner as unknown as Page)).firstFull !== null;
      await until(async () => ((await drawn()) ? true : null), 60_000);
      await settle([page, inner]);
      await page.evaluate(() => (document.querySelector<HTMLIFrameElement>('#embed')!.hidden = true));
      await sleep(200);
      idles.push([`${id}, embedded, iframe hidden`, await measureIdle(page, [page, inner])]);
      await context.close();
    }

    // Tables.
    const chromiumVersion = browser.version();
    out.push(
      '### Load (JS + CSS the page fetches, gzip)',
      '',
      '| page | JS | CSS | JS + CSS | beyond the home page | budget | |',
      '|---|---:|---:|---:|---:|---:|---|',
      ...loadRows,
      '',
      `Largest files: ${largest.map(([path, size]) => `${path.replace(/^.*\//, '')} ${kib(size)}`).join(', ')}.`,
      '',
      '### First frame (navigation start → first frame drawn at full size, cold; median of ' + REPS + ')',
      '',
      '| page | canvas | chapter mounted | first frame (any size) | first frame at full size | ÷ bare page | target ≤ 1.5 |',
      '|---|---|---:|---:|---:|---:|---|',
    );
    for (const size of PARTS.has('first') ? sizes : []) {
      const f = firsts.get(bare(size).name)!;
      out.push(
        `| ${bare(size).name} | ${size.width}×${size.height} | — | ${ms(median(f.draw), 0)} | ${ms(median(f.full), 0)} | 1.00 | |`,
      );
    }
    for (const id of PARTS.has('first') ? ids : []) {
      const f = firsts.get(id)!;
      const canvas = canvases.get(id);
      if (!canvas) {
        out.push(`| ${id} | none (2D) | ${ms(median(f.mounted), 0)} | — | — | — | |`);
        continue;
      }
      const ratio = median(f.full) / median(firsts.get(bare(canvas).name)!.full);
      out.push(
        `| ${id} | ${canvas.width}×${canvas.height} | ${ms(median(f.mounted), 0)} | ${ms(median(f.draw), 0)} | ${ms(median(f.full), 0)} | ${ratio.toFixed(2)} | ${ratio <= TARGET.first ? 'met' : '**missed**'} |`,
      );
    }
    out.push(
      '',
      `### Frame time, camera orbiting (median of ${FRAME_RUNS} × ${FRAMES} frames, interleaved with the bare page at the same canvas size)`,
      '',
      '| chapter | canvas | chapter: median (p90) | bare teapot: median (p90) | ÷ bare page | target ≤ 1.25 |',
      '|---|---|---:|---:|---:|---|',
    );
    for (const id of ids) {
      const canvas = canvases.get(id);
      const a = frameCosts.get(id);
      const b = frameCosts.get(`${id}:bare`);
      if (!canvas || !a?.length || !b?.length) {
        out.push(`| ${id} | ${canvas ? `${canvas.width}×${canvas.height}` : 'none (2D)'} | — | — | — | |`);
        continue;
      }
      const ratio = median(a) / median(b);
      out.push(
        `| ${id} | ${canvas.width}×${canvas.height} | ${ms(median(a))} (${ms(quantile(a, 0.9))}) | ${ms(median(b))} (${ms(quantile(b, 0.9))}) | ${ratio.toFixed(2)} | ${ratio <= TARGET.frame ? 'met' : '**missed**'} |`,
      );
    }
    out.push(
      '',
      `### Frame time, playing (Space; median of ${FRAME_RUNS} × up to ${FRAMES} frames, against the bare page turning its teapot every frame)`,
      '',
      '| chapter | chapter: median (p90) | bare teapot: median (p90) | ÷ bare page | target ≤ 1.25 |',
      '|---|---:|---:|---:|---|',
    );
    for (const id of ids) {
      const a = playCosts.get(id);
      const b = playCosts.get(`${id}:bare`);
      if (!canvases.get(id) || !a?.length || !b?.length) {
        out.push(`| ${id} | ${canvases.get(id) ? 'nothing plays' : 'none (2D)'} | — | — | |`);
        continue;
      }
      const ratio = median(a) / median(b);
      out.push(
        `| ${id} | ${ms(median(a))} (${ms(quantile(a, 0.9))}) | ${ms(median(b))} (${ms(quantile(b, 0.9))}) | ${ratio.toFixed(2)} | ${ratio <= TARGET.frame ? 'met' : '**missed**'} |`,
      );
    }
    out.push(
      '',
      `### Language switch and presenter mode (event → next frame painted; median of ${2 * SWITCHES} each)`,
      '',
      '| chapter | language switch (in place) | P, presenter mode on and off (in place) | target ≤ 100 ms |',
      '|---|---:|---:|---|',
      ...ids.map((id) => {
        const sw = switches.get(id);
        if (!sw) return `| ${id} | — | — | |`;
        const [lang, pres] = [median(sw.language), median(sw.present)];
        const met = (v: number) => (v <= TARGET.switchMs ? 'met' : '**missed**');
        return `| ${id} | ${ms(lang, 0)} | ${ms(pres, 0)} | language ${met(lang)}, P ${met(pres)} |`;
      }),
    );
    out.push(
      '',
      `### Idle (${IDLE_MS / 1000} s untouched, once settled)`,
      '',
      '| page | animation frames requested | main-thread task time (TaskDuration) | main-thread CPU time (ThreadTime) | target: 0 frames, ≤ 50 ms |',
      '|---|---:|---:|---:|---|',
      ...idles.map(([name, idle]) => {
        const met = idle.requests <= TARGET.idleFrames && idle.taskMs <= TARGET.idleMs;
        return `| ${name} | ${idle.requests} | ${ms(idle.taskMs)} | ${ms(idle.threadMs)} | ${met ? 'met' : '**missed**'} |`;
      }),
      '',
      `- date: ${sh('date -u')}`,
      `- machine: ${cpus()[0]?.model ?? '?'}, ${sh('nproc')} CPUs (nproc), Node ${process.version}, Chromium ${chromiumVersion} (${launch.executablePath ?? "Playwright's"}), software WebGL (SwiftShader), viewport ${VIEWPORT.width}×${VIEWPORT.height} at device pixel ratio 1`,
      `- load average (1, 5, 15 min): ${loadBefore} when the run started, ${loadAverage()} at its end, on ${sh('nproc')} CPUs (other work was sharing the machine when this is above 0)`,
      `- chapters not in this build (not built yet): ${skipped.join(', ') || 'none'}`,
      `- total ${((Date.now() - started) / 1000).toFixed(0)} s`,
    );
  } finally {
    await browser.close();
    await server.stop();
  }
  const text = out.join('\n');
  console.log(`\n${text}\n`);
  if (argv.includes('--write') && !ALL_PARTS) console.log('not written: BENCH_PARTS left measurements out');
  else if (argv.includes('--write')) writeResults(text);
  return text;
}

/** Puts `text` between <!-- pages --> and <!-- /pages --> in bench/RESULTS.md, above the notes (math.bench.ts keeps the rest). */
function writeResults(text: string): void {
  const path = new URL('./RESULTS.md', import.meta.url);
  let previous: string;
  try {
    previous = readFileSync(path, 'utf8');
  } catch {
    previous = '';
  }
  const section = `<!-- pages -->\n## Page benchmarks (npm run bench: load, first frame, frame time, idle)\n\n${text}\n<!-- /pages -->\n`;
  const start = previous.indexOf('<!-- pages -->');
  const end = previous.indexOf('<!-- /pages -->');
  let next: string;
  if (start >= 0 && end > start)
    next = previous.slice(0, start) + section + previous.slice(end + '<!-- /pages -->\n'.length);
  else if (previous.includes('<!-- notes -->')) next = previous.replace('<!-- notes -->', `${section}\n<!-- notes -->`);
  else next = `${previous}\n${section}\n<!-- notes -->\n`;
  writeFileSync(path, next);
  console.log(`wrote ${path.pathname}`);
}

// Run as a script (not imported by bench/run.ts).
if (process.argv[1] && fileURLToPath(import.meta.url) === resolve(process.argv[1])) await runPageBenchmarks();
