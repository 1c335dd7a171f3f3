/**
 * The lecture hall without network: `curves-lab.html` opened from disk with
 * every network request refused, and the hosted app reloaded after its server
 * is gone (the service worker's cache).
 */
import { readFile } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import type { AddressInfo, Socket } from 'node:net';
import { extname, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BrowserContext, Page } from '@playwright/test';
import { UNUSED_KATEX_FAMILIES } from '../scripts/vite-katex-faces.mjs';
import { expect, readNumbers, settled, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

// The service worker is under test here (playwright.config.ts blocks it elsewhere).
test.use({ serviceWorkers: 'allow' });

const DIST = resolve(process.env.CURVES_LAB_DIST ?? 'dist');

type Mat = number[][];
const mul = (a: Mat, b: Mat): Mat =>
  a.map((row) => b[0]!.map((_, j) => row.reduce((sum, v, k) => sum + v * b[k]![j]!, 0)));
const M_B: Mat = [
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
];

/** True once a KaTeX_Main face has loaded (FontFaceSet.check is true for unknown families too). */
function katexMainLoaded(page: Page): Promise<boolean> {
  return page.evaluate(() =>
    [...document.fonts].some(
      (f) => f.family.replace(/"/g, '') === 'KaTeX_Main' && f.status === 'loaded',
    ),
  );
}

async function dragBy(page: Page, label: string, dx: number, dy: number): Promise<void> {
  const box = await page.locator(`[data-handle="${label}"]`).boundingBox();
  if (!box) throw new Error(`no handle ${label}`);
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 6 });
  await page.mouse.up();
}

/** Refuses every request but for files; returns the list of what was refused. */
async function refuseNetwork(context: BrowserContext): Promise<string[]> {
  const refused: string[] = [];
  await context.route('**', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:')) return route.continue();
    refused.push(url);
    return route.abort();
  });
  return refused;
}

test('curves-lab.html from disk, with the network refused, renders the lab and follows a drag', async ({
  page,
  context,
}) => {
  const refused = await refuseNetwork(context);
  const file = pathToFileURL(join(DIST, 'curves-lab.html')).href;
  await page.goto(`${file}?scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25`);
  await page.waitForSelector('html[data-ready="true"]');

  const g0 = await readNumbers(page, 'G');
  expect(g0).toEqual([
    [0, 0],
    [1, 3],
    [4, 3],
    [5, 0],
  ]);
  // KaTeX's fonts came inlined: the matrices are typeset in KaTeX_Main, not a fallback.
  expect(await katexMainLoaded(page)).toBe(true);

  await dragBy(page, 'P2', 30, -20);
  // Where the drag ended, G and C from the same frame.
  await settled(page);
  const g1 = await readNumbers(page, 'G');
  expect(g1[1]![0]).toBeGreaterThan(1);
  expect(g1[1]![1]).toBeGreaterThan(3);
  expect([g1[0], g1[2], g1[3]]).toEqual([g0[0], g0[2], g0[3]]);
  const c = await readNumbers(page, 'C');
  mul(M_B, g1).forEach((row, i) =>
    row.forEach((v, j) => expect(Math.abs(c[i]![j]! - v)).toBeLessThanOrEqual(0.0005 + 1e-9)),
  );
  // Self-contained: not one request left the file.
  expect(refused).toEqual([]);
});

/**
 * The KaTeX faces the page's glyphs are set in that the page has no loaded face for: each
 * element with text whose first font family is KaTeX's, by family, weight and style, in the
 * document and in the figures' shadow roots. A face the single file or the embed left out
 * (scripts/vite-katex-faces.mjs) but a glyph needs shows here as "no face".
 */
function missingKatexFaces(page: Page): Promise<string[]> {
  return page.evaluate(async () => {
    await document.fonts.ready;
    const key = (family: string, weight: string, style: string): string =>
      `${family.replace(/["']/g, '')} ${Number(weight) >= 600 ? 700 : 400} ${style === 'italic' ? 'italic' : 'normal'}`;
    const faces = [...document.fonts];
    const loaded = new Set(
      faces.filter((f) => f.status === 'loaded').map((f) => key(f.family, f.weight, f.style)),
    );
    const declared = new Set(faces.map((f) => key(f.family, f.weight, f.style)));
    const missing = new Set<string>();
    const within = (root: ParentNode): Element[] =>
      [...root.querySelectorAll('*')].flatMap((el) =>
        el.shadowRoot ? [el, ...within(el.shadowRoot)] : [el],
      );
    for (const el of within(document.body)) {
      const text = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent!.trim());
      if (!text) continue;
      const style = getComputedStyle(el);
      const family = style.fontFamily.split(',')[0]!.trim();
      if (!/^["']?KaTeX_/.test(family)) continue;
      const face = key(family, style.fontWeight, style.fontStyle);
      if (!loaded.has(face))
        missing.add(`${face} (${declared.has(face) ? 'not loaded' : 'no face'})`);
    }
    return [...missing].sort();
  });
}

/** Opens `file` in each of `states`: typeset (in the page or a figure's shadow root), in KaTeX's own faces. */
async function expectOwnFaces(page: Page, file: string, states: readonly string[]): Promise<void> {
  for (const state of states) {
    await page.goto(`${file}?${state}`);
    await page.waitForSelector('html[data-ready="true"]');
    // (Playwright's CSS reaches into open shadow roots.)
    const typeset = await page.locator('.katex').count();
    expect(typeset, `${state}: typeset`).toBeGreaterThan(0);
    expect(await missingKatexFaces(page), `${state}: faces`).toEqual([]);
  }
}

test('curves-lab.html from disk, offline: every scene, the lab in 3D and paper, typeset in its own faces', async ({
  page,
  context,
}) => {
  test.setTimeout(120_000);
  const refused = await refuseNetwork(context);
  const file = pathToFileURL(join(DIST, 'curves-lab.html')).href;
  const states = [
    ...SCENE_ORDER.map((id) => `scene=${id}`),
    'scene=lab&dim=3&basis=bezier&g=0,0,0;1,3,2;5,4,4;6,1,1&t=0.3',
    'scene=practice&kind=basis-matrix&seed=3',
    'scene=bezier&view=print',
  ];
  await expectOwnFaces(page, file, states);
  // The lab in 3D from its URL: the 3D view (a dynamic import, inlined) and G 4×3.
  await page.goto(`${file}?${states[SCENE_ORDER.length]}`);
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.locator('.space-view')).toHaveCount(1);
  expect((await readNumbers(page, 'G'))[2]).toEqual([5, 4, 4]);
  expect(refused).toEqual([]);
});

test('embed.html from disk, offline: every scene, the lab in 3D and practice, typeset in its own faces', async ({
  page,
  context,
}) => {
  test.setTimeout(120_000);
  const refused = await refuseNetwork(context);
  const file = pathToFileURL(join(DIST, 'embed.html')).href;
  const states = [
    ...SCENE_ORDER.map((id) => `scene=${id}`),
    'scene=lab&basis=bezier&parts=curve plot matrices table controls',
    'scene=lab&dim=3&basis=bezier&g=0,0,0;1,3,2;5,4,4;6,1,1&t=0.3',
    'scene=practice&kind=basis-matrix&seed=3',
    'scene=bezier&theme=dark&projector=1',
  ];
  await expectOwnFaces(page, file, states);
  // The faces came inlined in the script: a KaTeX_Main face loaded with no request at all. And
  // only the faces the app's TeX can select came: not one of the families left out.
  expect(await katexMainLoaded(page)).toBe(true);
  const families = await page.evaluate(() => [
    ...new Set([...document.fonts].map((f) => f.family.replace(/["']/g, ''))),
  ]);
  expect(families.filter((f) => UNUSED_KATEX_FAMILIES.includes(f))).toEqual([]);
  expect(families).toEqual(expect.arrayContaining(['KaTeX_Main', 'KaTeX_Math', 'KaTeX_Size1']));
  expect(refused).toEqual([]);
});

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.txt': 'text/plain',
};

/** The built site on a server of the test's own, so the test can take it away. */
async function serveDist(): Promise<{ origin: string; close(): Promise<void> }> {
  const sockets = new Set<Socket>();
  const server: Server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const file = join(DIST, path.endsWith('/') ? `${path}index.html` : path);
    readFile(file).then(
      (body) =>
        res
          .writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' })
          .end(body),
      () => res.writeHead(path === '/favicon.ico' ? 204 : 404).end(),
    );
  });
  server.on('connection', (s) => {
    sockets.add(s);
    s.on('close', () => sockets.delete(s));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  return {
    origin: `http://127.0.0.1:${(server.address() as AddressInfo).port}`,
    close: () =>
      new Promise<void>((r) => {
        server.close(() => r());
        sockets.forEach((s) => s.destroy());
      }),
  };
}

test('the hosted app works offline after a first visit (service worker)', async ({ page }) => {
  const site = await serveDist();
  try {
    await page.goto(`${site.origin}/?scene=hermite`);
    await page.waitForSelector('html[data-ready="true"]');
    // The app registers its worker itself; registering again is harmless where it already did.
    await page.evaluate(async () => {
      await navigator.serviceWorker.register('./sw.js');
      await navigator.serviceWorker.ready;
    });
    await page.waitForFunction(() => navigator.serviceWorker.controller !== null);
  } finally {
    await site.close();
  }
  // The server is gone: the page, a scene not visited yet, its scripts and fonts come from the cache.
  await page.goto(`${site.origin}/?scene=bezier&g=0,0;1,3;4,3;5,0&t=0.5`);
  await page.waitForSelector('html[data-ready="true"]');
  expect(await readNumbers(page, 'G')).toEqual([
    [0, 0],
    [1, 3],
    [4, 3],
    [5, 0],
  ]);
  expect(await katexMainLoaded(page)).toBe(true);
  // Practice too, never visited: the exercise, checked.
  await page.goto(`${site.origin}/?scene=practice&kind=hermite-point&seed=7`);
  await page.waitForSelector('html[data-ready="true"]');
  await page.getByRole('textbox', { name: 'Q(t) x', exact: true }).fill('33/32');
  await page.getByRole('textbox', { name: 'Q(t) y', exact: true }).fill('133/32');
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  await expect(page.locator('.exercise-status')).toHaveText(/^Right, all of it/);
});

test('the single file’s Embed dialog keeps its Close button in view on a 700 px screen', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 700 });
  const file = pathToFileURL(join(DIST, 'curves-lab.html')).href;
  await page.goto(`${file}?scene=hermite`);
  await page.waitForSelector('html[data-ready="true"]');
  await page.getByRole('button', { name: 'Embed' }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed this figure' });
  await expect(dialog).toBeVisible();
  // Run from a file, the dialog also says where its addresses point: taller than the screen.
  await expect(dialog).toContainText('runs from a file');
  const close = dialog.getByRole('button', { name: 'Close' });
  const where = await close.evaluate((button) => {
    const r = button.getBoundingClientRect();
    const d = button.closest('dialog')!;
    const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    return {
      bottom: r.bottom,
      inDialog: r.bottom <= d.getBoundingClientRect().bottom,
      onTop: hit === button || button.contains(hit),
      scrolls: d.scrollHeight > d.clientHeight,
    };
  });
  expect(where.scrolls, 'the dialog is taller than the screen').toBe(true);
  expect(where.bottom, 'Close’s foot, px').toBeLessThanOrEqual(700);
  expect(where.inDialog && where.onTop, 'Close is shown, not covered').toBe(true);
  await close.click();
  await expect(dialog).toHaveCount(0);
});
