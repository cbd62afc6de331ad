/**
 * Which Chromium the tests drive: CHROMIUM_PATH when set, else Debian's
 * /usr/bin/chromium when present, else Playwright's own (after
 * `npx playwright install chromium` on a laptop).
 */
import { existsSync } from 'node:fs';
import type { LaunchOptions } from '@playwright/test';

/** E2E_PORT and E2E_DIST let several checkouts or engineers test their own build side by side. */
export const PREVIEW_PORT = Number(process.env.E2E_PORT) || 4173;
const DIST = process.env.E2E_DIST || 'dist';
export const BASE_URL = `http://127.0.0.1:${PREVIEW_PORT}/`;

/**
 * The features Playwright turns off itself (playwright-core 1.66, `chromiumSwitches.ts`). Chromium reads only the
 * last `--disable-features` switch, so ours must repeat them; e2e/browser-flags.spec.ts fails if one is missing.
 */
export const PLAYWRIGHT_DISABLED_FEATURES = [
  'AvoidUnnecessaryBeforeUnloadCheckSync',
  'DestroyProfileOnBrowserClose',
  'HttpsUpgrades',
  'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay',
  'MediaRouter',
  'PaintHolding',
  'SuppressFullscreenFromUnfocusedView',
  'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect',
  'TcpPortRandomizationWin',
  'OptimizationHints',
  'NetworkTimeServiceQuerying',
  'AimEnabled',
  'PreconnectToSearch',
  'msForceBrowserSignIn',
  'msEdgeUpdateLaunchServicesPreferredVersion',
];
/**
 * Headless Chromium (the full browser, as Debian ships it) loads the address bar's WebUI popup, some 400 modules,
 * into a renderer of its own for every new window, which is every test's page: on 2 cores that took 0.6 s from
 * each page's first load (1.7 s → 1.1 s for a 3D chapter). The tests never use the address bar.
 */
const OMNIBOX_POPUP_FEATURES = ['WebUIOmniboxPopup', 'WebUIOmniboxAimPopup'];

export function chromiumLaunchOptions(): LaunchOptions {
  const executablePath =
    process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
  return {
    ...(executablePath ? { executablePath } : {}),
    args: [
      '--no-sandbox',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      `--disable-features=${[...PLAYWRIGHT_DISABLED_FEATURES, ...OMNIBOX_POPUP_FEATURES].join(',')}`,
      ...(process.env.E2E_EXTRA_ARGS ?? '').split(' ').filter(Boolean),
    ],
  };
}

export const webServer = {
  command: `npx vite preview --outDir ${DIST} --port ${PREVIEW_PORT} --strictPort --host 127.0.0.1 --bypass-lock`,
  url: BASE_URL,
  // A server already on the port is reused on a laptop, but never for a build folder of one's own (E2E_DIST): it may be another build.
  reuseExistingServer: !process.env.CI && !process.env.E2E_DIST,
  timeout: 60_000,
};
