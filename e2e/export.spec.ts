/**
 * Exports of a figure: a PNG at twice the picture's size, an SVG that parses
 * and holds the curve, its handles and labels, and the live matrices as a LaTeX
 * snippet (e2e/export-scenes.spec.ts compiles the app's with pdflatex).
 */
import katex from 'katex';
import type { Page } from '@playwright/test';
import { GEOMETRY_COLORS, LIGHT_THEME } from '../src/render/palette';
import { expect, parseBmatrix, sharedPageTest as test, texNumber } from './fixtures';

const URL_STATE = 'scene=hermite&g=0,0;4,0;3,6;3,-6&t=0.5&parts=curve%20plot%20matrices';

async function openFigure(page: Page): Promise<void> {
  await page.goto(`./embed.html?${URL_STATE}`);
  await page.waitForSelector('html[data-ready="true"]');
}

test('PNG: a valid image at 2× the picture, with the curve drawn', async ({ page }) => {
  await openFigure(page);
  const png = await page.evaluate(async () => {
    const el = document.querySelector('curves-figure')!;
    const blob = await el.toPNG();
    const bytes = new Uint8Array(await blob.arrayBuffer());
    const plane = el.shadowRoot!.querySelector<HTMLElement>('.plane')!;
    // Decode it, as an image viewer would, and count the curve's dark ink.
    const bitmap = await createImageBitmap(blob);
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = canvas.getContext('2d')!;
    ctx.drawImage(bitmap, 0, 0);
    const data = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
    let ink = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i]! < 60 && data[i + 1]! < 60) ink++;
    return {
      type: blob.type,
      head: [...bytes.slice(0, 24)],
      css: { width: plane.clientWidth, height: plane.clientHeight },
      decoded: { width: bitmap.width, height: bitmap.height },
      ink,
    };
  });
  expect(png.type).toBe('image/png');
  expect(png.head.slice(0, 8)).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  // IHDR: width and height, big-endian, at bytes 16..23.
  const u32 = (at: number): number =>
    ((png.head[at]! << 24) |
      (png.head[at + 1]! << 16) |
      (png.head[at + 2]! << 8) |
      png.head[at + 3]!) >>>
    0;
  expect(String.fromCharCode(...png.head.slice(12, 16))).toBe('IHDR');
  expect(u32(16)).toBe(png.css.width * 2);
  expect(u32(20)).toBe(png.css.height * 2);
  expect(png.decoded).toEqual({ width: png.css.width * 2, height: png.css.height * 2 });
  expect(png.ink).toBeGreaterThan(2000);
});

test('SVG: parses, and holds the curve path, the handles and their labels', async ({ page }) => {
  await openFigure(page);
  const svg = await page.evaluate(() => document.querySelector('curves-figure')!.toSVG());
  const facts = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const paths = [...doc.querySelectorAll('path')];
    // The curve: the long polyline of 201 samples, stroked in the theme's curve colour.
    const curve = paths.find((p) => (p.getAttribute('d')?.match(/L/g)?.length ?? 0) >= 200);
    const discs = paths
      .filter((p) => /A/.test(p.getAttribute('d') ?? ''))
      .map((p) => p.getAttribute('fill'));
    return {
      errors: doc.getElementsByTagName('parsererror').length,
      root: doc.documentElement.nodeName,
      width: doc.documentElement.getAttribute('width'),
      curveStroke: curve?.getAttribute('stroke') ?? null,
      curveStart: curve?.getAttribute('d')?.slice(0, 1) ?? null,
      discs,
      labels: [...doc.querySelectorAll('text')].map((t) => t.textContent),
    };
  }, svg);
  expect(facts.errors).toBe(0);
  expect(facts.root).toBe('svg');
  expect(Number(facts.width)).toBeGreaterThan(300);
  expect(facts.curveStroke).toBe(LIGHT_THEME.curve);
  expect(facts.curveStart).toBe('M');
  // P1 and P4 as discs in their row colours (R1, R4 are diamonds: straight edges).
  expect(facts.discs).toEqual(expect.arrayContaining([GEOMETRY_COLORS[0], GEOMETRY_COLORS[1]]));
  expect(facts.labels).toEqual(expect.arrayContaining(['P1', 'P4', 'R1', 'R4', 'Q(0.5)']));

  // It follows the figure: after t changes, the label of the moving point does too.
  await page.evaluate(() => document.querySelector('curves-figure')!.setAttribute('t', '0.25'));
  const later = await page.evaluate(() => document.querySelector('curves-figure')!.toSVG());
  expect(later).toContain('>Q(0.25)</text>');
});

test('TeX: a LaTeX snippet of the live matrices, named as the lecture names them', async ({
  page,
}) => {
  await openFigure(page);
  const tex = await page.evaluate(() => document.querySelector('curves-figure')!.toTeX());
  const plain = await page.evaluate(() =>
    document.querySelector('curves-figure')!.toTeX({ colors: 'plain' }),
  );
  const lines = (text: string) =>
    text.split('\n').filter((l) => l.startsWith('  ') && l.includes(' &= '));
  expect(lines(tex).map((l) => l.slice(0, l.indexOf(' &=')).trim())).toEqual([
    '\\mathbf{T}(0.5)',
    '\\mathbf{M}_h',
    '\\mathbf{G}_h',
    '\\mathbf{C}',
    '\\mathbf{Q}(0.5)',
  ]);
  // xcolor's spelling of the colours (KaTeX's `\textcolor{#…}` does not compile in LaTeX).
  expect(tex).toContain('\\textcolor[HTML]{0072B2}{');
  expect(tex).not.toContain('\\textcolor{#');
  expect(plain).not.toContain('\\textcolor');
  // The plain snippet is valid TeX as KaTeX reads it too.
  const body = /\\begin\{align\*\}[\s\S]*\\end\{align\*\}/.exec(plain)![0];
  expect(() => katex.renderToString(body, { throwOnError: true, displayMode: true })).not.toThrow();
  // The numbers the page typeset: G and Q(t) as in the figure, M exact, as the lecture writes M_h.
  const value = (line: string) => parseBmatrix(line).map((r) => r.map(texNumber));
  const [, m, g, , q] = lines(plain);
  const shown = await page
    .locator('[data-matrix="G"] annotation[encoding="application/x-tex"]')
    .textContent();
  expect(value(g!)).toEqual(value(shown!));
  expect(value(g!)).toEqual([
    [0, 0],
    [4, 0],
    [3, 6],
    [3, -6],
  ]);
  expect(value(q!)).toEqual([[2, 1.5]]);
  expect(value(m!)).toEqual([
    [2, -2, 1, 1],
    [-3, 3, -2, -1],
    [0, 0, 1, 0],
    [1, 0, 0, 0],
  ]);
});
