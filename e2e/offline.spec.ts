/**
 * Offline after the first visit: the site is served from a server this test owns, visited once,
 * the server is stopped (context.setOffline would not stop the service worker's own requests), and
 * then every chapter still opens, draws its numbers and loads its thumbnail and fonts — from a
 * sub-path, as a static host may serve it.
 */
import { createServer, type Server } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import type { AddressInfo } from 'node:net';
import { CHAPTER_IDS } from '../src/app/registry';
import { test, expect } from '@playwright/test';

const DIST = process.env.E2E_DIST || 'dist';
const SUB_PATH = '/courses/graphics/quaternion-lab/';
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.webmanifest': 'application/manifest+json',
};

/** A static server for dist/ under a sub-path, like a university web folder. */
function serveDist(): Promise<Server> {
  const server = createServer((request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname);
    if (!path.startsWith(SUB_PATH)) return void response.writeHead(404).end();
    const file = normalize(join(DIST, path.slice(SUB_PATH.length) || 'index.html'));
    readFile(file.endsWith('/') ? join(file, 'index.html') : file).then(
      (body) =>
        response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(body),
      () => response.writeHead(404).end(),
    );
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

test('after one visit, every chapter works with the server gone', async ({ browser }) => {
  test.setTimeout(120_000);
  // A context of its own: it lets the service worker in (the other tests block it) and talks to this test's server.
  const context = await browser.newContext({ serviceWorkers: 'allow', viewport: { width: 640, height: 480 } });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => void (m.type() === 'error' && errors.push(m.text())));
  page.on('pageerror', (e) => errors.push(e.message));
  const server = await serveDist();
  const base = `http://127.0.0.1:${(server.address() as AddressInfo).port}${SUB_PATH}`;
  // Online once: the service worker installs and precaches the site, then takes the page.
  await page.goto(`${base}#/?lang=en`);
  await page.evaluate(() => navigator.serviceWorker.ready);
  await page.reload();
  await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
  await new Promise<void>((resolve) => server.close(() => resolve()));
  server.closeAllConnections();

  await page.reload();
  await expect(page.locator('.toc')).toBeVisible();
  // Lazily loaded: each thumbnail is scrolled into sight, so that it is asked for (from the cache).
  for (const img of await page.locator('.toc-card img').all()) {
    await img.scrollIntoViewIfNeeded();
    await expect.poll(() => img.evaluate((i: HTMLImageElement) => i.complete && i.naturalWidth > 0)).toBe(true);
  }
  for (const id of CHAPTER_IDS) {
    await page.evaluate((hash) => (location.hash = hash), `#/${id}?lang=ko`);
    await expect(page.locator(`.chapter-${id}[data-state]`)).toBeVisible();
    await expect(page.locator('.error')).toHaveCount(0);
  }
  // KaTeX's fonts came from the cache too.
  expect(
    await page.evaluate(async () => {
      await document.fonts.ready;
      return [...document.fonts].some((f) => f.family.includes('KaTeX') && f.status === 'loaded');
    }),
  ).toBe(true);
  expect(errors).toEqual([]);
  await context.close();
});
