import { fileURLToPath } from 'node:url';
import { defineConfig, devices } from '@playwright/test';
import { chromiumLaunchOptions } from '../browser';

/**
 * `npm run soak`: a class session in Chromium (soak.soak.ts), against `vite preview` of the build in dist-tools/
 * (SOAK_DIST to serve another), on a port of its own. Not part of `npm test`: that config runs e2e/**\/*.spec.ts
 * only. The whole run has 3 minutes (the build before it not counted).
 */
const PORT = Number(process.env.SOAK_PORT) || 4272;
const DIST = process.env.SOAK_DIST || 'dist-tools';
/** 3 minutes; SOAK_TIMEOUT_S gives a machine shared with other work more (the figures then say how long it took). */
const LIMIT_MS = (Number(process.env.SOAK_TIMEOUT_S) || 180) * 1000;
/** The repository's root: the webServer runs in the config's folder unless told. */
const ROOT = fileURLToPath(new URL('../../', import.meta.url));

export default defineConfig({
  testDir: '.',
  testMatch: '*.soak.ts',
  workers: 1,
  retries: 0,
  timeout: LIMIT_MS,
  globalTimeout: LIMIT_MS,
  reporter: [['list']],
  // Not test-results/: the e2e run of a colleague beside this one empties that folder when it starts.
  outputDir: '../../dist-soak-results',
  use: {
    ...devices['Desktop Chrome'],
    baseURL: `http://127.0.0.1:${PORT}/`,
    // Small, so that software WebGL spends little on each frame; the stage (and so the player) stays in sight.
    viewport: { width: 480, height: 360 },
    deviceScaleFactor: 1,
    launchOptions: chromiumLaunchOptions(),
    serviceWorkers: 'block',
    trace: 'off',
  },
  webServer: {
    command: `npx vite preview --outDir ${DIST} --port ${PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${PORT}/`,
    cwd: ROOT,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
