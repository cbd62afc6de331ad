// Runs before `npm test`: the browser tests need a Chromium. They use CHROMIUM_PATH when set, else Debian's headless
// shell, else the system's /usr/bin/chromium, else Playwright's own (e2e/browser.ts); when none is there, this
// installs Playwright's and says so. One test opens the full browser (e2e/browser-flags.spec.ts): Debian's, or
// Playwright's, which `npx playwright install chromium` brings along with its headless shell.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

const FIX = [
  'The browser tests need Chromium, and none could be found or downloaded. Any one of these fixes it:',
  '  npx playwright install chromium                         (where the network allows the download)',
  '  sudo apt-get install chromium chromium-headless-shell   (Debian: the tests then use these)',
  '  CHROMIUM_PATH=/path/to/chromium npm test               (any Chromium you already have)',
].join('\n');

const given = process.env.CHROMIUM_PATH;
if (given) {
  if (!existsSync(given)) {
    console.error(`CHROMIUM_PATH is ${given}, but there is no file there.\n\n${FIX}`);
    process.exit(1);
  }
} else if (!existsSync('/usr/bin/chromium') && !existsSync(chromium.executablePath())) {
  // The headless shell alone is not enough: browser-flags.spec.ts needs a full browser.
  console.log('No Chromium found (CHROMIUM_PATH unset, no /usr/bin/chromium): installing Playwright’s own, once…');
  try {
    execSync('npx playwright install chromium', { stdio: 'inherit' });
  } catch {
    console.error(`\n${FIX}`);
    process.exit(1);
  }
}
