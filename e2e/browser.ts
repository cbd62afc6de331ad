/**
 * Which Chromium the tests drive: CHROMIUM_PATH when set, else Debian's headless shell
 * (/usr/lib/chromium/chromium-headless-shell, `apt-get install chromium-headless-shell`) when present, else Debian's
 * full browser (/usr/bin/chromium), else Playwright's own (after `npx playwright install chromium`).
 *
 * The headless shell is the same Blink, V8 and SwiftShader as the full browser without a browser window around the
 * page: the full browser's own process (tabs, address bar, window) cost a third of the browser tests' CPU here, on
 * the two cores the pages share. It is also what Playwright itself runs headless. The page benchmark asks for the
 * full browser, whose figures the README has always given.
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

export const DEBIAN_HEADLESS_SHELL = '/usr/lib/chromium/chromium-headless-shell';
export const DEBIAN_CHROMIUM = '/usr/bin/chromium';

/** The Chromium to launch: `full` skips the headless shell (the benchmark, and the check of the switches below). */
export function chromiumPath(kind: 'any' | 'full' = 'any'): string | undefined {
  if (process.env.CHROMIUM_PATH) return process.env.CHROMIUM_PATH;
  if (kind === 'any' && existsSync(DEBIAN_HEADLESS_SHELL)) return DEBIAN_HEADLESS_SHELL;
  return existsSync(DEBIAN_CHROMIUM) ? DEBIAN_CHROMIUM : undefined;
}

/**
 * The launch options of every Playwright run here. The shell gets the same switches as the full browser: the features
 * are the same ones, and e2e/browser-flags.spec.ts checks in the full browser that they are all off.
 */
export function chromiumLaunchOptions(kind: 'any' | 'full' = 'any'): LaunchOptions {
  const executablePath = chromiumPath(kind);
  return {
    // Playwright's own full browser, not its headless shell, where `full` is asked for and no system one is there.
    ...(executablePath ? { executablePath } : kind === 'full' ? { channel: 'chromium' } : {}),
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
