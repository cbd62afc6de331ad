/**
 * The built site for the tools in scripts/ and bench/ (`npm run test:engines`, `npm run bench`): a production
 * build of the working tree into a folder of their own (dist-tools by default; `--dist <dir>` serves a build
 * that is already there instead), served by `vite preview` on a port of their own, and stopped afterwards.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync } from 'node:fs';

export const TOOLS_DIST = 'dist-tools';

/** `--dist <dir>` from the command line, or null (then the tool builds its own). */
export function distArgument(argv: readonly string[] = process.argv): string | null {
  const index = argv.indexOf('--dist');
  return index >= 0 ? (argv[index + 1] ?? null) : null;
}

function run(command: string, args: readonly string[]): Promise<void> {
  return new Promise((resolve, reject) => {
    const child = spawn(command, args, { stdio: ['ignore', 'inherit', 'inherit'] });
    child.on('error', reject);
    child.on('exit', (code) =>
      code === 0 ? resolve() : reject(new Error(`${command} ${args.join(' ')} exited with ${code}`)),
    );
  });
}

/** A production build of the working tree into `outDir` (the same build as `npm run build`, without the type check). */
export async function buildSite(outDir: string, extra: readonly string[] = []): Promise<void> {
  await run('npx', ['vite', 'build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'warn', ...extra]);
}

/** The folder to serve: `--dist <dir>` as it is, else a fresh build into dist-tools. */
export async function preparedSite(argv: readonly string[] = process.argv): Promise<string> {
  const given = distArgument(argv);
  if (given) {
    if (!existsSync(`${given}/index.html`)) throw new Error(`--dist ${given}: no index.html there (build it first)`);
    return given;
  }
  console.log(`building the site into ${TOOLS_DIST}/ …`);
  await buildSite(TOOLS_DIST);
  return TOOLS_DIST;
}

export interface Server {
  /** The site's root URL, with a trailing slash. */
  readonly url: string;
  stop(): Promise<void>;
}

/** `vite preview` of `dist` on 127.0.0.1:`port`, once it answers. */
export async function serveSite(dist: string, port: number): Promise<Server> {
  const url = `http://127.0.0.1:${port}/`;
  // Something already answering there would be taken for this server (vite says so only after the first fetch).
  if (await answers(url)) throw new Error(`port ${port} is taken: something already answers at ${url}`);
  // Its own process group, so that stopping it stops npx and the vite process under it.
  const child: ChildProcess = spawn(
    'npx',
    [
      'vite',
      'preview',
      '--outDir',
      dist,
      '--port',
      String(port),
      '--strictPort',
      '--host',
      '127.0.0.1',
      '--bypass-lock',
    ],
    { stdio: ['ignore', 'ignore', 'inherit'], detached: true },
  );
  let exited: number | null = null;
  child.on('exit', (code) => (exited = code ?? -1));
  const stop = async () => {
    if (exited !== null || child.pid === undefined) return;
    try {
      process.kill(-child.pid, 'SIGTERM');
    } catch {
      return;
    }
    await new Promise((resolve) => child.once('exit', resolve));
  };
  const deadline = Date.now() + 60_000;
  for (;;) {
    if (exited !== null)
      throw new Error(`vite preview on port ${port} exited with ${String(exited)} (is the port taken?)`);
    if (await answers(url)) break;
    if (Date.now() > deadline) {
      await stop();
      throw new Error(`vite preview on port ${port} did not answer within 60 s`);
    }
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
  return { url, stop };
}

async function answers(url: string): Promise<boolean> {
  try {
    return (await fetch(url)).ok;
  } catch {
    return false;
  }
}

/** Stops `server` when the process is interrupted, so that no preview server outlives the tool. */
export function stopOnSignal(server: Server): void {
  for (const signal of ['SIGINT', 'SIGTERM'] as const) {
    process.once(signal, () => {
      void server.stop().finally(() => process.exit(130));
    });
  }
}

/** The ids of the chapters this build has: the table of contents links each one as `#/<id>` (catalog.ts leaves out a half-built one). */
export function builtChapterIds(hrefs: readonly string[]): Set<string> {
  return new Set(hrefs.map((href) => /^#\/([^?]+)/.exec(href)?.[1]).filter((id): id is string => Boolean(id)));
}

export const sleep = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));
