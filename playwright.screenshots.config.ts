import { defineConfig } from '@playwright/test';
import { BASE_URL, chromiumLaunchOptions, webServer } from './e2e/browser';

// `npm run screenshots`: PNGs of every chapter (desktop, phone, Korean, embed) into screenshots/,
// plus the table-of-contents thumbnails in public/thumbs/ and the README picture in docs/.
export default defineConfig({
  testDir: 'scripts',
  testMatch: 'screenshots.spec.ts',
  workers: 1,
  timeout: 300_000,
  reporter: [['list']],
  // bypassCSP: the thumbnails hide the embed controls with an injected style, which the site's own policy refuses.
  use: {
    baseURL: BASE_URL,
    launchOptions: chromiumLaunchOptions(),
    deviceScaleFactor: 1,
    bypassCSP: true,
    serviceWorkers: 'block',
  },
  webServer,
});
