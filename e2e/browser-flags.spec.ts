/**
 * e2e/browser.ts adds features to Playwright's `--disable-features` switch, and Chromium reads only the last such
 * switch: this checks, in the browser itself, that every feature named on the command line is off, Playwright's
 * as well as ours (a Playwright upgrade that adds one to its list fails here until browser.ts repeats it).
 */
import { chromium, test, expect } from '@playwright/test';
import { chromiumLaunchOptions } from './browser';

// In the full browser: the headless shell the other tests drive has no chrome:// pages, and gets the same switches.
test('every feature any --disable-features switch names is off in the full browser', async () => {
  const browser = await chromium.launch(chromiumLaunchOptions('full'));
  try {
    const page = await browser.newPage();
    await page.goto('chrome://version/?show-variations-cmd');
    const commandLine = await page.locator('#command_line').innerText();
    const variations = await page.locator('#variations-cmd').innerText();
    const named = [...commandLine.matchAll(/--disable-features=(\S+)/g)].flatMap((m) => m[1]!.split(','));
    const off = (/--disable-features="([^"]*)"/.exec(variations)?.[1] ?? '').split(',');
    expect(named).toContain('HttpsUpgrades');
    expect(named).toContain('WebUIOmniboxPopup');
    expect(named.filter((feature) => !off.includes(feature))).toEqual([]);
  } finally {
    await browser.close();
  }
});
