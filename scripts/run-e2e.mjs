// Runs the Playwright suite against the built app, with the browser found by find-browser.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

// The CLIs themselves, not `npx` (which spends half a second finding them each time).
const bin = (path) => fileURLToPath(new URL(`../node_modules/${path}`, import.meta.url));
const VITE = bin('vite/bin/vite.js');
const PLAYWRIGHT = bin('@playwright/test/cli.js');

const browser = await findBrowser({ headlessShell: true });
if (!browser) {
  console.error(NO_BROWSER_MESSAGE);
  process.exit(1);
}
const outDir = process.env.CURVES_LAB_DIST ?? 'dist';
if (!existsSync(`${outDir}/index.html`)) {
  const build = spawnSync(process.execPath, [VITE, 'build', '--outDir', outDir], {
    stdio: 'inherit',
  });
  if (build.status !== 0) process.exit(build.status ?? 1);
}
const result = spawnSync(process.execPath, [PLAYWRIGHT, 'test', ...process.argv.slice(2)], {
  stdio: 'inherit',
  env: { ...process.env, CURVES_LAB_CHROMIUM: browser },
});
process.exit(result.status ?? 1);
