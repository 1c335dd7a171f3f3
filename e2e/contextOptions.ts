/**
 * The browser context every e2e test runs in, in one place: playwright.config.ts gives it to
 * each test's own context, and the shared page of e2e/fixtures.ts opens its context with it.
 */
import { devices } from '@playwright/test';

/** Parallel work on one machine can use its own port (and build folder). */
export const PORT = Number(process.env.CURVES_LAB_PORT ?? 4173);

export const APP_CONTEXT = {
  ...devices['Desktop Chrome'],
  viewport: { width: 1280, height: 800 },
  baseURL: `http://127.0.0.1:${PORT}/`,
  // What Playwright's own page fixture sets, so the shared page starts from the same.
  colorScheme: 'light',
  locale: 'en-US',
  // The service worker precaches the whole app on every fresh context: seconds of CPU per
  // test on a 2-core CI machine. The specs about offline use and the CSP allow it again.
  serviceWorkers: 'block',
} as const;
