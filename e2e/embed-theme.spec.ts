/**
 * An embedded figure follows its host, not only the reader's system: `theme`
 * (light, dark, auto) and `projector` change what the canvas draws — its
 * background, its stroke widths — and the matrices' colours, live, per figure.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

let server: Server | undefined;
let hostOrigin = '';
let pageHtml = '';

test.beforeAll(async () => {
  // The course page comes from another origin, as it would in a course.
  server = createServer((req, res) => {
    if ((req.url ?? '').startsWith('/course.html'))
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(pageHtml);
    else res.writeHead(204).end();
  });
  await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
  hostOrigin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});
test.afterAll(async () => {
  await new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve()));
});

const FIGURE = 'scene="lab" basis="bezier" g="0,0;1,3;5,4;6,1" t="0.3" parts="curve plot matrices"';

async function openCourse(page: Page): Promise<void> {
  const script = new URL('embed/curves-figure.js', test.info().project.use.baseURL).href;
  pageHtml = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course</title></head>
<body><curves-figure id="light" theme="light" ${FIGURE}></curves-figure>
<curves-figure id="dark" theme="dark" ${FIGURE}></curves-figure>
<curves-figure id="hall" theme="light" projector ${FIGURE}></curves-figure>
<curves-figure id="auto" ${FIGURE}></curves-figure>
<script type="module" src="${script}"></script></body></html>`;
  await page.goto(`${hostOrigin}/course.html`);
  await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
  await page.evaluate(() =>
    Promise.all(
      [...document.querySelectorAll('curves-figure')].map(
        (f) => (f as HTMLElement & { ready: Promise<void> }).ready,
      ),
    ),
  );
}

interface Look {
  /** The most common colour of the curve canvas: its background. */
  readonly background: string;
  /** The stroke scale the plane drew with. */
  readonly strokeScale: string | undefined;
  /** The figure's root font size in px. */
  readonly fontSize: number;
  /** The inline colour KaTeX gave the first row of G. */
  readonly firstRowColor: string;
}

async function look(page: Page, id: string): Promise<Look> {
  return page.evaluate((figureId) => {
    const root = document.getElementById(figureId)!.shadowRoot!;
    const canvas = root.querySelector<HTMLCanvasElement>('.plane-canvas')!;
    const ctx = canvas.getContext('2d')!;
    const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
    const counts = new Map<string, number>();
    for (let i = 0; i < data.length; i += 4 * 7) {
      const key = `${data[i]},${data[i + 1]},${data[i + 2]}`;
      counts.set(key, (counts.get(key) ?? 0) + 1);
    }
    const background = [...counts.entries()].sort((a, b) => b[1] - a[1])[0]![0];
    const g = root.querySelector('[data-matrix="G"] .mord[style*="color"]') as HTMLElement | null;
    return {
      background,
      strokeScale: canvas.dataset.strokeScale,
      fontSize: parseFloat(getComputedStyle(root.querySelector('.cf-root')!).fontSize),
      firstRowColor: (g?.style.color ?? '').replace(/\s/g, ''),
    };
  }, id);
}

const WHITE = '255,255,255';
const DARK_BACKGROUND = '21,25,31'; // #15191f, render/palette.ts DARK_THEME
const LIGHT_ROW_1 = 'rgb(0,114,178)'; // #0072B2
const DARK_ROW_1 = 'rgb(86,180,233)'; // #56B4E9

test('theme and projector attributes change the pixels, strokes and colours of each figure, live', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await openCourse(page);

  const light = await look(page, 'light');
  const dark = await look(page, 'dark');
  const hall = await look(page, 'hall');
  expect(light).toMatchObject({ background: WHITE, strokeScale: '1', firstRowColor: LIGHT_ROW_1 });
  // On a light system, theme="dark" still draws dark: the host decides.
  expect(dark).toMatchObject({
    background: DARK_BACKGROUND,
    strokeScale: '1',
    firstRowColor: DARK_ROW_1,
  });
  // The projector thickens the canvas's strokes and enlarges the type, not only the CSS.
  expect(hall.background).toBe(WHITE);
  expect(hall.strokeScale).toBe('1.8');
  expect(hall.fontSize).toBeGreaterThan(light.fontSize * 1.2);

  // Attribute changes update the figure live, each figure alone.
  await page.evaluate(() => {
    document.getElementById('light')!.setAttribute('theme', 'dark');
    document.getElementById('hall')!.removeAttribute('projector');
  });
  await expect.poll(async () => (await look(page, 'light')).background).toBe(DARK_BACKGROUND);
  expect((await look(page, 'light')).firstRowColor).toBe(DARK_ROW_1);
  await expect.poll(async () => (await look(page, 'hall')).strokeScale).toBe('1');
  expect((await look(page, 'hall')).fontSize).toBe(light.fontSize);
  expect((await look(page, 'dark')).background).toBe(DARK_BACKGROUND);

  // theme="auto" (or none) follows the reader's system scheme, live.
  expect((await look(page, 'auto')).background).toBe(WHITE);
  await page.emulateMedia({ colorScheme: 'dark' });
  await expect.poll(async () => (await look(page, 'auto')).background).toBe(DARK_BACKGROUND);
  // …while a figure the host set to light stays light.
  await page.evaluate(() => document.getElementById('hall')!.setAttribute('theme', 'light'));
  expect((await look(page, 'hall')).background).toBe(WHITE);
});

test('embed.html passes theme= to its figure', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await page.goto('./embed.html?scene=lab&theme=dark&parts=curve');
  await page.waitForSelector('html[data-ready="true"]');
  const background = await page.evaluate(() => {
    const figure = document.querySelector('curves-figure')!;
    const canvas = figure.shadowRoot!.querySelector<HTMLCanvasElement>('.plane-canvas')!;
    const [r, g, b] = canvas.getContext('2d')!.getImageData(2, canvas.height - 2, 1, 1).data;
    return { theme: figure.getAttribute('theme'), pixel: `${r},${g},${b}` };
  });
  expect(background.theme).toBe('dark');
  // A corner pixel of the canvas is background or a faint grid line: dark either way.
  const [r, g, b] = background.pixel.split(',').map(Number) as [number, number, number];
  expect(r + g + b).toBeLessThan(3 * 60);
});

/** The whole scenes that draw on canvases (the single-curve figures are tested above). */
const WHOLE_SCENES = SCENE_ORDER.filter(
  (s) => !['lab', 'hermite', 'bezier', 'summary'].includes(s),
);

/** The mean brightness (0 to 255) of every canvas shown in figure `id`. */
async function canvasBrightness(page: Page, id: string): Promise<number[]> {
  return page.evaluate((figureId) => {
    const root = document.getElementById(figureId)!.shadowRoot!;
    return [...root.querySelectorAll('canvas')]
      .filter((c) => c.width > 0 && c.height > 0 && c.getClientRects().length > 0)
      .map((canvas) => {
        const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
        let sum = 0;
        let n = 0;
        for (let i = 0; i < data.length; i += 4 * 7, n++)
          sum += (data[i]! + data[i + 1]! + data[i + 2]!) / 3;
        return Math.round(sum / n);
      });
  }, id);
}

/** Every canvas of the figure dark (the dark background is 21, 25, 31: brightness 26). */
const allDark = (values: number[]): boolean => values.length > 0 && values.every((v) => v < 70);
/** Every canvas light (a white background, lines and tints on it). */
const allLight = (values: number[]): boolean => values.length > 0 && values.every((v) => v > 190);

test('a whole scene embedded with theme="dark" on a light page draws every canvas dark', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.emulateMedia({ colorScheme: 'light' });
  const script = new URL('embed/curves-figure.js', test.info().project.use.baseURL).href;
  for (const scene of WHOLE_SCENES) {
    pageHtml = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course</title></head>
<body><curves-figure id="dark" scene="${scene}" theme="dark"></curves-figure>
<curves-figure id="light" scene="${scene}" theme="light"></curves-figure>
<script type="module" src="${script}"></script></body></html>`;
    await page.goto(`${hostOrigin}/course.html?${scene}`);
    await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
    await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll('curves-figure')].map(
          (f) => (f as HTMLElement & { ready: Promise<void> }).ready,
        ),
      ),
    );
    // Each figure in its own scheme: the host decides, not the page's (or the system's).
    await expect
      .poll(async () => allDark(await canvasBrightness(page, 'dark')), { message: scene })
      .toBe(true);
    await expect
      .poll(async () => allLight(await canvasBrightness(page, 'light')), { message: scene })
      .toBe(true);
  }
  // Live: the attribute switches the scene's canvases too.
  await page.evaluate(() => document.getElementById('light')!.setAttribute('theme', 'dark'));
  await expect.poll(async () => allDark(await canvasBrightness(page, 'light'))).toBe(true);
});
