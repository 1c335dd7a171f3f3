/**
 * Each scene is its own chunk (src/ui/scenes/catalog.ts): a page loads only the scene it shows,
 * `html[data-ready]` waits for that scene (src/ui/kit/readiness.ts), and a chunk that arrives late
 * never mounts over the scene the user moved on to.
 */
import type { Page, Route } from '@playwright/test';
import { expect, openApp, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const SCENE_IDS: readonly string[] = SCENE_ORDER;

/** The chunk names (`assets/<name>-<hash>.js`) of the scripts the page requested. */
function scriptsOf(page: Page): string[] {
  const names: string[] = [];
  page.on('request', (r) => {
    const m = /\/assets\/([A-Za-z]+)-[\w-]+\.js$/.exec(new URL(r.url()).pathname);
    if (m) names.push(m[1]!);
  });
  return names;
}

// The service worker would serve the held-back chunk from its precache, past page.route.
test.use({ serviceWorkers: 'block' });

const ready = (page: Page) => page.evaluate(() => document.documentElement.dataset.ready);

test('a page loads only its own scene; a late chunk never mounts over a newer scene', async ({
  page,
}) => {
  const scripts = scriptsOf(page);
  await openApp(page);
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'contents');
  // The contents page: no scene's code, and no KaTeX (its previews are canvas drawings).
  expect(scripts.filter((s) => SCENE_IDS.includes(s) || s === 'katexView')).toEqual([]);

  // Hold back the continuity scene's chunk until we let it go.
  let release: () => void = () => undefined;
  const held = new Promise<void>((r) => (release = r));
  await page.route(/\/assets\/continuity-[\w-]+\.js$/, async (route: Route) => {
    await held;
    await route.continue();
  });
  const select = page.getByRole('combobox', { name: 'Scene' });
  await select.selectOption('continuity');
  expect(await ready(page)).toBe('false');
  await expect(page.locator('.scene-host')).toHaveAttribute('aria-busy', 'true');
  await expect(page).toHaveTitle(/^Continuity across segments/);
  // The user moves on before continuity has arrived.
  await select.selectOption('bezier');
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'bezier');
  expect(new URL(page.url()).searchParams.get('scene')).toBe('bezier');
  const bezierMatrices = await page.locator('.scene-host [data-matrix]').count();
  expect(bezierMatrices).toBeGreaterThan(0);

  // Now the continuity chunk arrives, and must change nothing.
  const arrived = page.waitForResponse(/\/assets\/continuity-[\w-]+\.js$/);
  release();
  await arrived;
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'bezier');
  await expect(page).toHaveTitle(/^Bezier curves/);
  expect(await select.inputValue()).toBe('bezier');
  expect(await page.locator('.scene-host [data-matrix]').count()).toBe(bezierMatrices);
  expect(await page.locator('.scene-host > *').count()).toBe(1);
  expect(await ready(page)).toBe('true');
  expect(new URL(page.url()).searchParams.get('scene')).toBe('bezier');
  // Back to continuity, cached now: it opens and is ready.
  await page.goBack();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'continuity');

  // The lab straight from its URL: its own chunk, none of the other scenes'.
  scripts.length = 0;
  await openApp(page, 'scene=lab');
  await expect(page.locator('.scene-host [data-matrix]')).toHaveCount(5);
  expect(scripts).toContain('lab');
  expect(scripts.filter((s) => SCENE_IDS.includes(s) && s !== 'lab')).toEqual([]);
});
