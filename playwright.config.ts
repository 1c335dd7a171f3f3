import { defineConfig } from '@playwright/test';
import { APP_CONTEXT, PORT as port } from './e2e/contextOptions';
import { chromiumArgs } from './scripts/chromium-args.mjs';

// scripts/run-e2e.mjs finds the browser and passes it here; Playwright's own
// environment variables and `channel` cannot point at Debian's Chromium.
const executablePath = process.env.CURVES_LAB_CHROMIUM ?? '/usr/bin/chromium';
// The headless shell and the full browser place text a subpixel apart: one set of reference
// screenshots for each (scripts/find-browser.mjs prefers the shell).
const browserKind = /headless/.test(executablePath) ? 'headless-shell' : 'chromium';
// Parallel work on one machine can use its own build folder and port.
const outDir = process.env.CURVES_LAB_DIST ?? 'dist';

export default defineConfig({
  testDir: 'e2e',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  // One results folder per port, so parallel runs on one machine never clear each other's.
  outputDir: `test-results/${port}`,
  reporter: process.env.CI
    ? [['list']]
    : [['list'], ['html', { open: 'never', outputFolder: `playwright-report/${port}` }]],
  timeout: 60_000,
  expect: { toHaveScreenshot: { maxDiffPixelRatio: 0.01 } },
  snapshotPathTemplate: `{testDir}/__screenshots__/${browserKind}/{testFilePath}/{arg}{ext}`,
  use: {
    launchOptions: {
      executablePath,
      args: chromiumArgs(executablePath),
    },
    // Locally a failing test keeps its action log, console and network; a screenshot is taken
    // only then. DOM snapshots and screencast frames on every action cost 40 % of the suite's
    // time. CI keeps only what it prints (the error and its call log), so it records no trace.
    trace: process.env.CI
      ? 'off'
      : { mode: 'retain-on-failure', screenshots: false, snapshots: false },
    screenshot: 'only-on-failure',
  },
  projects: [
    {
      name: 'chromium',
      use: APP_CONTEXT,
    },
  ],
  webServer: {
    command: `node node_modules/vite/bin/vite.js preview --outDir ${outDir} --port ${port} --strictPort --host 127.0.0.1 --bypass-lock`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
