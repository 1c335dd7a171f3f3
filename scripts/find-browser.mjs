// Finds a Chromium for Playwright: CHROMIUM_PATH, else Debian's /usr/bin/chromium,
// else a browser Playwright installed itself. Returns undefined when there is none.
import { existsSync } from 'node:fs';

export async function findBrowser() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) return existsSync(fromEnv) ? fromEnv : undefined;
  for (const candidate of ['/usr/bin/chromium', '/usr/bin/chromium-browser']) {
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
  'No Chromium found: install one with `apt-get install chromium` (Debian/Ubuntu) or `npx playwright install chromium` (elsewhere), or point CHROMIUM_PATH at a Chromium binary.';
