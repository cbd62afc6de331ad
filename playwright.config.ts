import { defineConfig, devices } from '@playwright/test';
import { BASE_URL, chromiumLaunchOptions, webServer } from './e2e/browser';

// Runs against `vite preview` of the production build (`npm run build` first; `npm test` does both).
export default defineConfig({
  testDir: 'e2e',
  testMatch: '**/*.spec.ts',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: [['list']],
  use: {
    ...devices['Desktop Chrome'],
    baseURL: BASE_URL,
    viewport: { width: 800, height: 600 },
    deviceScaleFactor: 1,
    launchOptions: chromiumLaunchOptions(),
    trace: 'off',
    // The service worker would serve later tests from its cache; offline.spec.ts allows it for itself.
    serviceWorkers: 'block',
    // The preview server gzips every file for every fresh context, and the browser unzips it: both cost CPU that the
    // tests share on two cores, and nothing here tests compression.
    extraHTTPHeaders: { 'Accept-Encoding': 'identity' },
  },
  webServer,
});
