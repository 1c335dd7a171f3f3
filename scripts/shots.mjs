// Screenshots for looking at the app (not tests): desktop, phone and projector.
// Usage: node scripts/shots.mjs [url-query ...]   (needs `npm run build` first; starts vite preview)
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import { chromiumArgs } from './chromium-args.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';
import { startPreview } from './preview.mjs';

const executablePath = await findBrowser();
if (!executablePath) throw new Error(NO_BROWSER_MESSAGE);
const port = Number(process.env.CURVES_LAB_SHOTS_PORT ?? 4199);
const outDir = process.env.CURVES_LAB_DIST ?? 'dist';
const { base, stop } = await startPreview(outDir, port);
const shotsDir = process.env.CURVES_LAB_SHOTS ?? 'shots';
mkdirSync(shotsDir, { recursive: true });
const browser = await chromium.launch({ executablePath, args: chromiumArgs(executablePath) });
const queries = process.argv.slice(2);
if (queries.length === 0) queries.push('scene=lab');
const views = [
  { name: 'desktop', viewport: { width: 1280, height: 800 }, dpr: 1 },
  { name: 'phone', viewport: { width: 390, height: 844 }, dpr: 2, mobile: true },
  { name: 'projector', viewport: { width: 1920, height: 1080 }, dpr: 1, projector: true },
];
// CURVES_LAB_SHOTS_720=1 takes only 1280×720 (the smallest lecture-hall projector).
if (process.env.CURVES_LAB_SHOTS_720) {
  views.splice(0, views.length, { name: '720', viewport: { width: 1280, height: 720 }, dpr: 1 });
}
// CURVES_LAB_SHOTS_FOLD=1 takes the two lecture-hall sizes, normal and projector (the fold check).
if (process.env.CURVES_LAB_SHOTS_FOLD) {
  views.splice(
    0,
    views.length,
    { name: '720', viewport: { width: 1280, height: 720 }, dpr: 1 },
    { name: '720-projector', viewport: { width: 1280, height: 720 }, dpr: 1, projector: true },
    { name: '1080', viewport: { width: 1920, height: 1080 }, dpr: 1 },
    { name: '1080-projector', viewport: { width: 1920, height: 1080 }, dpr: 1, projector: true },
  );
}
// CURVES_LAB_SHOTS_EXTRA=1 adds a dark-scheme desktop view and a tablet.
if (process.env.CURVES_LAB_SHOTS_EXTRA) {
  views.push({ name: 'dark', viewport: { width: 1280, height: 800 }, dpr: 1, dark: true });
  views.push({ name: 'tablet', viewport: { width: 820, height: 1180 }, dpr: 2, mobile: true });
}
for (const q of queries) {
  for (const v of views) {
    const ctx = await browser.newContext({
      colorScheme: v.dark ? 'dark' : 'light',
      viewport: v.viewport,
      deviceScaleFactor: v.dpr,
      isMobile: !!v.mobile,
      hasTouch: !!v.mobile,
    });
    const page = await ctx.newPage();
    page.on(
      'console',
      (m) => m.type() === 'error' && console.log(`[${v.name}] console error:`, m.text()),
    );
    page.on('pageerror', (e) => console.log(`[${v.name}] page error:`, e.message));
    if (v.projector)
      await page.addInitScript(() =>
        localStorage.setItem('curves-lab:settings', '{"projector":true}'),
      );
    await page.goto(`${base}?${q}`);
    await page.waitForSelector('html[data-ready="true"]');
    await page.waitForTimeout(300);
    const file = `${shotsDir}/${q.replace(/[^a-z0-9]+/gi, '_')}-${v.name}.png`;
    await page.screenshot({ path: file, fullPage: !!v.mobile });
    console.log(file);
    await ctx.close();
  }
}
await browser.close();
stop();
