/**
 * `npm run test:engines`: the cross-engine smoke. Every chapter in the registry (CHAPTER_IDS) that the build has
 * is opened in Gecko (Debian's firefox-esr, over WebDriver BiDi with puppeteer-core) and in WebKit (WebKitGTK's
 * MiniBrowser through WebKitWebDriver, over classic WebDriver), each under Xvfb, where both get WebGL2 from Mesa's
 * llvmpipe. A chapter passes in an engine when it mounts (`data-state`), draws (a non-blank WebGL frame read back
 * from each of its canvases for a 3D chapter, its SVG figure for a 2D one: meta.ts says which), shows its numbers (text with 4 decimals)
 * and raises no page error, neither while open nor when it is left.
 *
 *   npm run test:engines                   build the working tree into dist-tools/, then test it
 *   npm run test:engines -- --dist dist    test a build that is there already
 *   npm run test:engines -- --engine gecko (or webkit) one engine only
 *
 * Not part of `npm test` (a Mac has neither Xvfb nor WebKitGTK); `.ci/run` runs it after `npm test`. Without a
 * DISPLAY it runs itself again under `xvfb-run`. Screenshots go to dist-engines/.
 * FIREFOX_PATH and MINIBROWSER_PATH override where the browsers are looked for.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import puppeteer, { type Browser, type Page } from 'puppeteer-core';
import { CHAPTER_IDS } from '../src/app/registry';
import { is3d } from './lib/metas';
import { builtChapterIds, preparedSite, serveSite, sleep, stopOnSignal } from './lib/site';
import { startDriver, WebDriverSession } from './lib/webdriver';

const SITE_PORT = 4271;
const FIREFOX_BIDI_PORT = 4274;
const WEBKIT_DRIVER_PORT = 4275;
const VIEWPORT = { width: 1280, height: 800 };
/** Software WebGL compiles the first shaders slowly (WebKitGTK: several seconds a chapter). */
const CHAPTER_TIMEOUT_MS = 90_000;
// Not test-results/: a Playwright run beside this one empties that folder when it starts.
const SHOTS = 'dist-engines';

// ---- Xvfb ---------------------------------------------------------------------------------------------------

if (!process.env.DISPLAY) {
  const xvfb = spawnSync('sh', ['-c', 'command -v xvfb-run'], { encoding: 'utf8' }).stdout.trim();
  if (!xvfb) {
    console.error('No DISPLAY and no xvfb-run: the engine smoke needs a display (Debian: apt-get install xvfb xauth).');
    process.exit(1);
  }
  const self = fileURLToPath(import.meta.url);
  const child = spawnSync(
    'xvfb-run',
    ['-a', '-s', '-screen 0 1600x1200x24', 'npx', 'tsx', self, ...process.argv.slice(2)],
    { stdio: 'inherit' },
  );
  process.exit(child.status ?? 1);
}

// ---- what is checked in the page ------------------------------------------------------------------------------

// One expression (WebDriver's scripts wrap it in parentheses): without its closing semicolon.
const PROBE = readFileSync(new URL('./lib/smoke-probe.js', import.meta.url), 'utf8')
  .trim()
  .replace(/;$/, '');

interface Frame {
  width: number;
  height: number;
  samples: number;
  opaque: number;
  colours: number;
  frames: number;
}
interface Report {
  mounted: boolean;
  state?: boolean;
  views?: string;
  canvases?: { webgl: boolean; drawn: boolean; frame: Frame | null }[];
  figures?: { width: number; height: number; shapes: number }[];
  numbers?: number;
  sample?: string[];
  errors: string[];
}

/** Whether the chapter draws as its meta.ts says: a 3D chapter every WebGL canvas drawn (one at least), a 2D one an SVG figure. */
function draws(id: string, report: Report): boolean {
  const webgl = (report.canvases ?? []).filter((c) => c.webgl);
  return is3d(id) ? webgl.length > 0 && webgl.every((c) => c.drawn) : (report.figures ?? []).length > 0;
}

function problems(id: string, report: Report | null, extra: readonly string[]): string[] {
  if (!report?.mounted) return ['did not mount (no .chapter-<id>[data-state])', ...(report?.errors ?? []), ...extra];
  const found: string[] = [];
  if (!report.state) found.push('data-state is not a JSON object');
  if (!draws(id, report))
    found.push(is3d(id) ? 'a 3D chapter with no drawn WebGL frame' : 'a 2D chapter with no SVG figure');
  if (!report.numbers) found.push('shows no number with 4 decimals');
  return [...found, ...report.errors, ...extra];
}

function describeDrawing(report: Report): string {
  const webgl = (report.canvases ?? []).filter((c) => c.webgl && c.frame);
  const parts = webgl.map((c) => `WebGL ${c.frame!.width}×${c.frame!.height}, ${c.frame!.colours} colours`);
  const figures = report.figures ?? [];
  if (figures.length) parts.push(`${figures.length} SVG figure${figures.length > 1 ? 's' : ''}`);
  return parts.join(' + ') || 'nothing drawn';
}

// ---- engines -----------------------------------------------------------------------------------------------------

interface EnginePage {
  /** Opens `url` in a fresh document (not a same-document hash change). */
  load(url: string): Promise<void>;
  evaluate<T>(expression: string): Promise<T>;
  screenshot(path: string): Promise<void>;
  /** Page errors the engine itself reported since the last load (console errors, uncaught exceptions). */
  engineErrors(): string[];
  close(): Promise<void>;
}

interface Engine {
  readonly key: 'gecko' | 'webkit';
  readonly name: string;
  open(): Promise<EnginePage>;
}

const firefoxPath = () => process.env.FIREFOX_PATH || '/usr/bin/firefox-esr';

function miniBrowserPath(): string | null {
  if (process.env.MINIBROWSER_PATH) return process.env.MINIBROWSER_PATH;
  // Debian: /usr/lib/<triplet>/webkit2gtk-4.1/MiniBrowser (libwebkit2gtk-4.1-0, pulled in by webkit2gtk-driver).
  for (const lib of ['/usr/lib', '/usr/libexec']) {
    if (!existsSync(lib)) continue;
    for (const dir of [lib, ...readdirSync(lib).map((d) => `${lib}/${d}`)]) {
      if (!existsSync(dir)) continue;
      let entries: string[];
      try {
        entries = readdirSync(dir);
      } catch {
        continue;
      }
      for (const entry of entries
        .filter((e) => /^webkit2?gtk-[\d.]+$/.test(e))
        .sort()
        .reverse()) {
        if (existsSync(`${dir}/${entry}/MiniBrowser`)) return `${dir}/${entry}/MiniBrowser`;
      }
    }
  }
  return null;
}

const gecko: Engine = {
  key: 'gecko',
  name: 'Gecko',
  async open() {
    if (!existsSync(firefoxPath()))
      throw new Error(`no Firefox at ${firefoxPath()} (Debian: apt-get install firefox-esr)`);
    const browser: Browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath: firefoxPath(),
      // Headless Firefox gets no WebGL here; under Xvfb it has WebGL2 from Mesa's llvmpipe.
      headless: false,
      debuggingPort: FIREFOX_BIDI_PORT,
      timeout: 120_000,
      protocolTimeout: CHAPTER_TIMEOUT_MS,
      // The service worker would serve one run from the cache of another; the e2e tests block it too.
      extraPrefsFirefox: { 'dom.serviceWorkers.enabled': false },
    });
    const page: Page = await browser.newPage();
    await page.setViewport(VIEWPORT);
    let errors: string[] = [];
    page.on('pageerror', (error) =>
      errors.push(`pageerror: ${error instanceof Error ? error.message : String(error)}`),
    );
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(`console error: ${message.text()}`);
    });
    const version = await browser.version();
    console.log(`  Gecko: ${version} (${firefoxPath()}), WebDriver BiDi`);
    return {
      async load(url) {
        errors = [];
        await page.goto('about:blank');
        await page.goto(url, { waitUntil: 'load', timeout: CHAPTER_TIMEOUT_MS });
      },
      evaluate: <T>(expression: string) => page.evaluate(expression) as Promise<T>,
      async screenshot(path) {
        await page.screenshot({ path: path });
      },
      engineErrors: () => [...errors],
      async close() {
        await browser.close();
      },
    };
  },
};

const webkit: Engine = {
  key: 'webkit',
  name: 'WebKit',
  async open() {
    const binary = miniBrowserPath();
    if (!binary) throw new Error('no WebKitGTK MiniBrowser found (Debian: apt-get install webkit2gtk-driver)');
    const driver = await startDriver('WebKitWebDriver', WEBKIT_DRIVER_PORT);
    let session: WebDriverSession;
    try {
      session = await WebDriverSession.create(driver.url, {
        browserName: 'MiniBrowser',
        'webkitgtk:browserOptions': { binary, args: ['--automation'] },
        timeouts: { script: CHAPTER_TIMEOUT_MS, pageLoad: CHAPTER_TIMEOUT_MS },
      });
    } catch (error) {
      await driver.stop();
      throw error;
    }
    await session.setWindowSize(VIEWPORT.width, VIEWPORT.height);
    console.log(
      `  WebKit: WebKitGTK ${String(session.capabilities.browserVersion)} MiniBrowser (${binary}), WebDriver`,
    );
    return {
      async load(url) {
        await session.navigate('about:blank');
        await session.navigate(url);
      },
      evaluate: <T>(expression: string) => session.evaluate<T>(expression),
      async screenshot(path) {
        writeFileSync(path, await session.screenshot());
      },
      // Classic WebDriver has no log of page errors: the probe in the page collects them.
      engineErrors: () => [],
      async close() {
        try {
          await session.delete();
        } finally {
          await driver.stop();
        }
      },
    };
  },
};

// ---- the run -----------------------------------------------------------------------------------------------------

async function until<T>(read: () => Promise<T>, done: (value: T) => boolean, timeoutMs: number): Promise<T> {
  const deadline = Date.now() + timeoutMs;
  let value = await read();
  while (!done(value) && Date.now() < deadline) {
    await sleep(250);
    value = await read();
  }
  return value;
}

interface Outcome {
  readonly pass: boolean;
  readonly text: string;
  readonly seconds: number;
}

async function smokeChapter(page: EnginePage, base: string, id: string, shot: string): Promise<Outcome> {
  const started = Date.now();
  const seconds = () => (Date.now() - started) / 1000;
  // The table of contents first, so that the probe is in place before the chapter mounts and draws.
  await page.load(`${base}#/?lang=en`);
  await until(() => page.evaluate<boolean>(`Boolean(document.querySelector('.toc'))`), Boolean, CHAPTER_TIMEOUT_MS);
  await page.evaluate(PROBE);
  await page.evaluate(`void (location.hash = ${JSON.stringify(`#/${id}?lang=en`)})`);
  const read = () => page.evaluate<Report>(`window.__smoke.report(${JSON.stringify(id)})`);
  let report = await until(
    read,
    (r) => r.errors.length > 0 || (r.mounted && draws(id, r) && (r.numbers ?? 0) > 0),
    CHAPTER_TIMEOUT_MS,
  );
  await sleep(500); // errors a moment after the first frame
  report = await read();
  await page.screenshot(shot);
  // Leaving the chapter disposes it: that must raise nothing either.
  await page.evaluate(`void (location.hash = '#/?lang=en')`);
  await until(() => page.evaluate<boolean>(`Boolean(document.querySelector('.toc'))`), Boolean, 10_000);
  await sleep(300);
  const afterLeaving = (await page.evaluate<string[]>('window.__smoke.errors.slice()')).filter(
    (e) => !report.errors.includes(e),
  );
  const found = problems(id, report, [...afterLeaving.map((e) => `on leaving: ${e}`), ...page.engineErrors()]);
  if (found.length) return { pass: false, text: `FAIL: ${found.join('; ')}`, seconds: seconds() };
  return {
    pass: true,
    text: `pass: ${describeDrawing(report)}; ${report.numbers} numbers (${report.sample!.slice(0, 2).join(', ')}…)`,
    seconds: seconds(),
  };
}

async function main(): Promise<number> {
  const wall = Date.now();
  const only = process.argv.includes('--engine') ? process.argv[process.argv.indexOf('--engine') + 1] : null;
  const engines = [gecko, webkit].filter((e) => !only || e.key === only);
  if (engines.length === 0) throw new Error(`--engine ${only}: gecko or webkit`);
  const dist = await preparedSite();
  const server = await serveSite(dist, SITE_PORT);
  stopOnSignal(server);
  mkdirSync(SHOTS, { recursive: true });
  const results = new Map<string, Map<string, Outcome>>(); // engine → chapter → outcome
  try {
    for (const engine of engines) {
      const outcomes = new Map<string, Outcome>();
      results.set(engine.key, outcomes);
      const startedEngine = Date.now();
      let page: EnginePage;
      try {
        page = await engine.open();
      } catch (error) {
        for (const id of CHAPTER_IDS) {
          outcomes.set(id, { pass: false, text: `FAIL: ${engine.name} did not start: ${String(error)}`, seconds: 0 });
        }
        continue;
      }
      try {
        await page.load(`${server.url}#/?lang=en`);
        await until(
          () => page.evaluate<boolean>(`Boolean(document.querySelector('.toc'))`),
          Boolean,
          CHAPTER_TIMEOUT_MS,
        );
        const built = builtChapterIds(
          await page.evaluate<string[]>(
            `[...document.querySelectorAll('a.toc-card')].map((a) => a.getAttribute('href') ?? '')`,
          ),
        );
        for (const id of CHAPTER_IDS) {
          if (!built.has(id)) continue;
          let outcome: Outcome;
          try {
            outcome = await smokeChapter(page, server.url, id, `${SHOTS}/${engine.key}-${id}.png`);
          } catch (error) {
            outcome = {
              pass: false,
              text: `FAIL: ${error instanceof Error ? error.message : String(error)}`,
              seconds: 0,
            };
          }
          outcomes.set(id, outcome);
          console.log(`  ${engine.name.padEnd(6)} ${id.padEnd(20)} ${outcome.text} (${outcome.seconds.toFixed(1)} s)`);
        }
      } finally {
        await page.close();
      }
      console.log(`  ${engine.name}: ${((Date.now() - startedEngine) / 1000).toFixed(0)} s`);
    }
  } finally {
    await server.stop();
  }

  // The table, chapter by chapter in lecture order; a chapter this build does not have is listed as not built.
  console.log();
  console.log(`| chapter | ${engines.map((e) => e.name).join(' | ')} |`);
  console.log(`|---|${engines.map(() => '---').join('|')}|`);
  let passed = 0;
  let failed = 0;
  let skipped = 0;
  for (const id of CHAPTER_IDS) {
    const cells = engines.map((engine) => {
      const outcome = results.get(engine.key)?.get(id);
      if (!outcome) {
        skipped += 1;
        return 'not built yet (skipped)';
      }
      if (outcome.pass) passed += 1;
      else failed += 1;
      return outcome.text;
    });
    console.log(`| ${id} | ${cells.join(' | ')} |`);
  }
  console.log();
  console.log(
    `engines: ${engines.map((e) => e.name).join(', ')}; site ${dist}/; wall time ${((Date.now() - wall) / 1000).toFixed(0)} s`,
  );
  // One line in the form CI reads.
  console.log(`${passed} passed, ${failed} failed, ${skipped} skipped`);
  return failed > 0 || passed === 0 ? 1 : 0;
}

process.exitCode = await main();
