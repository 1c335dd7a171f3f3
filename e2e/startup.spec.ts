/**
 * No waterfall on a first visit (issue 20, item 2): the scene the URL names, its CSS and
 * KaTeX's everyday fonts are asked for with the entry (scripts/vite-scene-preloads.mjs), before
 * the entry has run — not once it has arrived, parsed the URL and imported the scene, nor once
 * the scene has been typeset. Each is fetched once, and a page without a scene asks for none.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';

// A first visit: nothing from a service worker's cache.
test.use({ serviceWorkers: 'block' });

/**
 * Records when the app's entry began to run: its first statement after its imports is
 * `document.getElementById('app')` (src/main.ts), and nothing before it asks for #app.
 */
function watchEntry(): void {
  const w = window as unknown as { __entryRanAt?: number };
  const byId = Document.prototype.getElementById;
  Document.prototype.getElementById = function (this: Document, id: string) {
    if (id === 'app' && w.__entryRanAt === undefined) w.__entryRanAt = performance.now();
    return byId.call(this, id);
  };
}

/** Each request's file name under assets/, in order. */
function assetRequests(page: Page): string[] {
  const names: string[] = [];
  page.on('request', (r) => {
    const m = /\/assets\/([^/]+)$/.exec(new URL(r.url()).pathname);
    if (m) names.push(m[1]!);
  });
  return names;
}

/** When each asset matching a pattern was requested (Resource Timing), and when the entry ran. */
async function timings(page: Page, patterns: Record<string, string>) {
  return page.evaluate((sources) => {
    const entries = performance.getEntriesByType('resource');
    const at = (source: string): number[] =>
      entries.filter((e) => new RegExp(source).test(e.name)).map((e) => e.startTime);
    return {
      entryRanAt: (window as unknown as { __entryRanAt?: number }).__entryRanAt ?? NaN,
      requested: Object.fromEntries(Object.entries(sources).map(([k, s]) => [k, at(s)])),
    };
  }, patterns);
}

test('the URL’s scene, its CSS and its fonts are requested before the entry runs', async ({
  page,
}) => {
  await page.addInitScript(watchEntry);
  const requests = assetRequests(page);
  await openApp(page, 'scene=bezier');
  const t = await timings(page, {
    chunk: '/assets/bezier-[\\w-]+\\.js$',
    css: '/assets/bezier-[\\w-]+\\.css$',
    katex: '/assets/scene-[\\w-]+\\.js$',
    font: '/assets/KaTeX_Main-Regular-[\\w-]+\\.woff2$',
    sizeFont: '/assets/KaTeX_Size1-Regular-[\\w-]+\\.woff2$',
  });
  expect(t.entryRanAt).toBeGreaterThan(0);
  for (const [what, starts] of Object.entries(t.requested)) {
    expect(starts, `${what}: requested once`).toHaveLength(1);
    expect(starts[0], `${what}: requested before the entry ran`).toBeLessThan(t.entryRanAt);
  }
  // Vite's own preload helper finds the links and asks for nothing a second time.
  const twice = requests.filter((name, i) => requests.indexOf(name) !== i);
  expect(twice).toEqual([]);
  // The scene still mounts styled: its stylesheet is applied, not only fetched.
  const sheets = await page.evaluate(() =>
    [...document.styleSheets].map((s) => s.href ?? '').filter((h) => /bezier-/.test(h)),
  );
  expect(sheets).toHaveLength(1);
});

test('the contents and an unknown scene ask for no scene’s files', async ({ page }) => {
  const requests = assetRequests(page);
  await openApp(page);
  await openApp(page, 'scene=nonsense');
  expect(requests.filter((n) => /^(bezier|lab|hermite|spline)-|\.woff2$/.test(n))).toEqual([]);
  // The preload script itself is loaded, from its own file (the CSP allows no inline script).
  expect(requests.filter((n) => /^scenePreload-[\w-]+\.js$/.test(n))).toHaveLength(2);
});
