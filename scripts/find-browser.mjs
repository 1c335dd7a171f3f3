// Finds a Chromium for Playwright: CHROMIUM_PATH, else Debian's browsers, else a browser
// Playwright installed itself. Returns undefined when there is none.
//
// Tests prefer Debian's chromium-headless-shell, the same headless build Playwright itself
// runs: no browser UI to draw, so the suite needs about a fifth less CPU than with the full
// browser. The bench measures the full browser, which is what students run.
import { existsSync } from 'node:fs';

const SHELL = '/usr/bin/chromium-headless-shell';
const FULL = ['/usr/bin/chromium', '/usr/bin/chromium-browser'];

export async function findBrowser({ headlessShell = false } = {}) {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) return existsSync(fromEnv) ? fromEnv : undefined;
  for (const candidate of headlessShell ? [SHELL, ...FULL] : [...FULL, SHELL]) {
    if (existsSync(candidate)) return candidate;
  }
  try {
    const { chromium } = await import('@playwright/test');
    const own = chromium.executablePath();
    if (own && existsSync(own)) return own;
  } catch {
    // Playwright not installed or has no browser of its own.
  }
  return undefined;
}

export const NO_BROWSER_MESSAGE =
  'No Chromium found: install one with `apt-get install chromium-headless-shell chromium` (Debian/Ubuntu) or `npx playwright install chromium` (elsewhere), or point CHROMIUM_PATH at a Chromium binary.';
