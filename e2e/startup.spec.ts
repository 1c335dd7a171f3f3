/**
 * No waterfall on a first visit (issue 20, item 2): the scene the URL names, its CSS and
 * KaTeX's everyday fonts are asked for with the entry (scripts/vite-scene-preloads.mjs), before
 * the entry has run — not once it has arrived, parsed the URL and imported the scene, nor once
 * the scene has been typeset. Each is fetched once, and a page without a scene asks for none.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readNumbers, test } from './fixtures';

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
    // The modules five or more chunks share (vite.config.ts): KaTeX itself comes after.
    shared: '/assets/shared-[\\w-]+\\.js$',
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

/** The lab's 3D workbench and its 3D view: chunks of their own, for `dim=3` only. */
const SPACE_CHUNK = /^(spaceView|spaceWorkbench)-[\w-]+\.(js|css)$/;
const SPACE_ROUTE = /\/assets\/(spaceView|spaceWorkbench)-[\w-]+\.js$/;
const SPACE_G = '0,0,0;1,3,2;5,4,4;6,1,1';
const SPACE_ROWS = [
  [0, 0, 0],
  [1, 3, 2],
  [5, 4, 4],
  [6, 1, 1],
];

/**
 * What the page shows at the very moment `html[data-ready]` turns "true" (a MutationObserver
 * runs before any other task): every G typeset, in the page and in figures' shadow roots, and
 * the 3D views with a drawn canvas. Read after ready as `window.__atReady`.
 */
function snapshotAtReady(): void {
  new MutationObserver((_, observer) => {
    if (document.documentElement?.dataset.ready !== 'true') return;
    observer.disconnect();
    const roots: ParentNode[] = [document];
    for (const el of document.querySelectorAll('curves-figure'))
      if (el.shadowRoot) roots.push(el.shadowRoot);
    const all = (selector: string): Element[] =>
      roots.flatMap((r) => [...r.querySelectorAll(selector)]);
    (window as unknown as { __atReady: unknown }).__atReady = {
      g: all('[data-matrix="G"] annotation').map((a) => a.textContent ?? ''),
      spaceCanvases: all('.space-view canvas').filter(
        (c) => (c as HTMLCanvasElement).width > 0 && (c as HTMLCanvasElement).height > 0,
      ).length,
      pressed: all('.lab-dim [aria-pressed="true"]').map((b) => b.getAttribute('data-dim')),
      // The app's export menu: what it offers for the scene, blocked or not.
      blocked: [...document.querySelectorAll('.export-menu button[aria-disabled="true"]')].map(
        (b) => b.getAttribute('aria-label') ?? b.textContent ?? '',
      ),
      paperFigures: all('.paper-figure svg').length,
      paperG: all('.paper-equation annotation')
        .map((a) => a.textContent ?? '')
        .filter((t) => t.includes('\\mathbf{G}')),
    };
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
}

interface AtReady {
  g: string[];
  spaceCanvases: number;
  pressed: (string | null)[];
  blocked: string[];
  paperFigures: number;
  paperG: string[];
}

const atReady = (page: Page): Promise<AtReady> =>
  page.evaluate(() => (window as unknown as { __atReady: AtReady }).__atReady);

/** The rows of the first bmatrix in a TeX string, as numbers. */
function bmatrixRows(tex: string): number[][] {
  const body = /\\begin\{bmatrix\}([\s\S]*?)\\end\{bmatrix\}/.exec(tex)?.[1] ?? '';
  return body.split('\\\\').map((row) =>
    row.split('&').map((cell) =>
      Number(
        cell
          .replace(/\\textcolor\{[^}]*\}\{([\s\S]*)\}/, '$1')
          .replace(/\s+/g, '')
          .replace(/^\{(.*)\}$/, '$1'),
      ),
    ),
  );
}

test('the lab in 2D fetches no 3D view; 3D arrives whole on the switch, and undo still works', async ({
  page,
}) => {
  const requests = assetRequests(page);
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  await expect(page.locator('.scene-host [data-matrix="G"]')).toHaveCount(1);
  expect(requests.length).toBeGreaterThan(5);
  expect(requests.filter((n) => SPACE_CHUNK.test(n))).toEqual([]);

  // A basis switch in the plane: a step of undo, to take back after the switch to 3D.
  await page.locator('#lab-basis').selectOption('hermite');
  await expect(page.locator('[data-matrix="M"]')).toContainText('−2');
  expect(requests.filter((n) => SPACE_CHUNK.test(n))).toEqual([]);

  // Hold the 3D chunks back: meanwhile the plane stays, whole and live.
  let release: () => void = () => undefined;
  const held = new Promise<void>((r) => (release = r));
  await page.route(SPACE_ROUTE, async (route) => {
    await held;
    await route.continue();
  });
  const space = page.locator('.lab-dim [data-dim="3"]');
  await space.click();
  await expect(space).toHaveAttribute('aria-busy', 'true');
  await expect(page.locator('.lab-dim [data-dim="2"]')).toHaveAttribute('aria-pressed', 'true');
  expect(await page.locator('.space-view').count()).toBe(0);
  expect(await page.locator('.scene-host canvas').count()).toBeGreaterThan(0);
  expect((await readNumbers(page, 'G'))[0]).toHaveLength(2);

  release();
  await expect(page.locator('.space-view')).toHaveCount(1);
  await expect(space).toHaveAttribute('aria-pressed', 'true');
  await expect(space).not.toHaveAttribute('aria-busy');
  expect(requests.filter((n) => /^spaceView-[\w-]+\.js$/.test(n))).toHaveLength(1);
  const hermite = await readNumbers(page, 'G');
  expect(hermite.map((r) => r.length)).toEqual([3, 3, 3, 3]);
  // Hermite's P1; P4; R1; R4 of the Bezier curve, on the ground.
  expect(hermite).toEqual([
    [0, 0, 0],
    [5, 0, 0],
    [3, 9, 0],
    [3, -9, 0],
  ]);

  // Undo takes back the basis switch made in the plane, now in space.
  await page.keyboard.press('Control+z');
  await expect(page.locator('#lab-basis')).toHaveValue('bezier');
  expect(await readNumbers(page, 'G')).toEqual([
    [0, 0, 0],
    [1, 3, 0],
    [4, 3, 0],
    [5, 0, 0],
  ]);
  expect(await page.locator('.space-view').count()).toBe(1);
});

test('a dim=3 lab URL is complete at ready: the 3D view drawn, G 4×3 with the URL’s numbers', async ({
  page,
}) => {
  await page.addInitScript(snapshotAtReady);
  await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
  const seen = await atReady(page);
  expect(seen.g).toHaveLength(1);
  expect(bmatrixRows(seen.g[0]!)).toEqual(SPACE_ROWS);
  expect(seen.spaceCanvases).toBeGreaterThan(0);
  expect(seen.pressed).toEqual(['3']);
  // The export menu found the 3D figure and the matrices: nothing offered is blocked.
  expect(seen.blocked).toEqual([]);
});

test('a dim=3 lab URL asks for its 3D view with the entry, not once the lab has run', async ({
  page,
}) => {
  await page.addInitScript(watchEntry);
  const requests = assetRequests(page);
  await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
  const t = await timings(page, {
    workbench: '/assets/spaceWorkbench-[\\w-]+\\.js$',
    view: '/assets/spaceView-[\\w-]+\\.js$',
    css: '/assets/spaceView-[\\w-]+\\.css$',
  });
  for (const [what, starts] of Object.entries(t.requested)) {
    expect(starts, `${what}: requested once`).toHaveLength(1);
    expect(starts[0], `${what}: requested before the entry ran`).toBeLessThan(t.entryRanAt);
  }
  expect(requests.filter((name, i) => requests.indexOf(name) !== i)).toEqual([]);
});

test('the embedded lab in 3D is complete at ready: <curves-figure scene="lab" dim="3">', async ({
  page,
}) => {
  await page.addInitScript(snapshotAtReady);
  await page.goto(`./embed.html?scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
  await page.waitForSelector('html[data-ready="true"]');
  const seen = await atReady(page);
  expect(seen.g).toHaveLength(1);
  expect(bmatrixRows(seen.g[0]!)).toEqual(SPACE_ROWS);
  expect(seen.spaceCanvases).toBeGreaterThan(0);
  expect(seen.pressed).toEqual(['3']);
});

test('the print view of the lab in 3D is complete at ready: its 3D figure and G 4×3', async ({
  page,
}) => {
  await page.addInitScript(snapshotAtReady);
  await page.goto(`./?scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3&view=print&paper=a4`);
  await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
  const seen = await atReady(page);
  expect(seen.paperFigures).toBeGreaterThan(0);
  expect(seen.paperG.length).toBeGreaterThan(0);
  expect(bmatrixRows(seen.paperG[0]!)).toEqual(SPACE_ROWS);
});

test('the 3D view not arriving (offline, no cache): a polite message, the lab stays in 2D', async ({
  page,
  consoleErrors,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  await page.route(SPACE_ROUTE, (route) => route.fulfill({ status: 503, body: '' }));
  const space = page.locator('.lab-dim [data-dim="3"]');
  await space.click();
  await expect(page.getByText('The 3D view could not be loaded')).toBeVisible();
  await expect(page.locator('.lab-dim [data-dim="2"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(space).not.toHaveAttribute('aria-busy');
  expect(await page.locator('.space-view').count()).toBe(0);
  expect(await readNumbers(page, 'G')).toEqual([
    [0, 0],
    [1, 3],
    [4, 3],
    [5, 0],
  ]);
  await expect.poll(() => new URL(page.url()).searchParams.get('dim')).toBeNull();
  // The browser's own report of the refused file is expected; the app itself logs nothing.
  const refused = /^Failed to load resource: .* 503 /;
  expect(consoleErrors.filter((e) => refused.test(e)).length).toBeGreaterThan(0);
  consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !refused.test(e)));
  // Back online: the next switch fetches it again and shows the curve in space.
  await page.unroute(SPACE_ROUTE);
  await space.click();
  await expect(page.locator('.space-view')).toHaveCount(1);
  expect((await readNumbers(page, 'G'))[3]).toEqual([5, 0, 0]);
});
