/**
 * Words drawn on the figures keep clear of each other and of the canvas edge: a handle's
 * name never covers an axis name, captions inside plots sit where the curves are not.
 * Checked by sampling the canvas's pixels in the boxes the words take.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';

interface PageBox {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

/**
 * How many pixels of `canvas` inside the page box are within 60 of the colour `hex` — or,
 * for `hex` 'any colour', are none of the light theme's words (label grey or ink, blended
 * into the white card under them): a line's colour, even faded under the card.
 */
async function pixelsLike(page: Page, canvas: string, box: PageBox, hex: string): Promise<number> {
  return page.evaluate(
    ({ canvas, box, hex }) => {
      const c = document.querySelector<HTMLCanvasElement>(canvas)!;
      const r = c.getBoundingClientRect();
      const k = c.width / r.width;
      const x0 = Math.max(0, Math.round((box.x - r.left) * k));
      const y0 = Math.max(0, Math.round((box.y - r.top) * k));
      const w = Math.min(c.width - x0, Math.round(box.w * k));
      const h = Math.min(c.height - y0, Math.round(box.h * k));
      const data = c.getContext('2d')!.getImageData(x0, y0, w, h).data;
      const rgb = (h: string): number[] => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
      const want = rgb(hex);
      // From the white card to each text colour (render/palette.ts LIGHT_THEME label, curve).
      const inks = ['#5b6472', '#1c2330'].map(rgb);
      const offInk = (p: number[]): number =>
        Math.min(
          ...inks.map((ink) => {
            const dir = ink.map((v) => v - 255);
            const along = Math.max(
              0,
              Math.min(
                1,
                dir.reduce((a, v, j) => a + v * (p[j]! - 255), 0) /
                  dir.reduce((a, v) => a + v * v, 0),
              ),
            );
            return Math.hypot(...p.map((v, j) => v - 255 - along * dir[j]!));
          }),
        );
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        const p = [data[i]!, data[i + 1]!, data[i + 2]!];
        const d =
          hex === 'any colour'
            ? 72 - offInk(p) * 4
            : Math.hypot(p[0]! - want[0]!, p[1]! - want[1]!, p[2]! - want[2]!);
        if (d < 60) n++;
      }
      return n;
    },
    { canvas, box, hex },
  );
}

async function centre(page: Page, selector: string): Promise<{ x: number; y: number }> {
  const b = (await page.locator(selector).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

test('on a phone, P4 at the right edge is named clear of the x axis name', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openApp(page, 'scene=hermite');
  const canvas = '.curve-view .plane-canvas';
  const frame = (await page.locator(canvas).boundingBox())!;
  const p1 = await centre(page, '[data-handle="P1"]');
  const p4 = await centre(page, '[data-handle="P4"]');
  expect(frame.x + frame.width - p4.x, 'P4 is near the right edge, px').toBeLessThan(40);
  // The axis name "x" stands at the right end just above the x axis (world y = 0, P1's row).
  const xName = { x: frame.x + frame.width - 20, y: p1.y - 22, w: 18, h: 18 };
  expect(await pixelsLike(page, canvas, xName, '#B84F00'), 'P4’s orange over “x”').toBe(0);
  // …and P4's name is drawn beside it all the same (more orange than its disc alone).
  const around = { x: p4.x - 60, y: p4.y - 34, w: 120, h: 26 };
  expect(await pixelsLike(page, canvas, around, '#B84F00')).toBeGreaterThan(20);
});

/** The continuity plots' verdict boxes, in page px, as the plots report them. */
async function verdictBoxes(page: Page, canvas: string): Promise<PageBox[]> {
  const frame = (await page.locator(canvas).boundingBox())!;
  const placed = (await page.locator(canvas).getAttribute('data-verdict-boxes')) ?? '';
  return placed
    .split(';')
    .filter(Boolean)
    .map((b) => b.split(',').map(Number))
    .map(([x, y, w, h]) => ({ x: frame.x + x! + 1, y: frame.y + y! + 1, w: w! - 2, h: h! - 2 }));
}

test('the continuity plots say “✓ continuous” and “✗ jumps” where no curve runs', async ({
  page,
}) => {
  await openApp(page, 'scene=continuity');
  const canvas = '.derivative-plots canvas';
  for (const level of ['C0', 'C1', 'None']) {
    await page.getByRole('radio', { name: level, exact: true }).check();
    await expect
      .poll(() => new URL(page.url()).searchParams.get('level')?.toLowerCase())
      .toBe(level.toLowerCase());
    await expect.poll(async () => (await verdictBoxes(page, canvas)).length).toBe(3);
    const boxes = await verdictBoxes(page, canvas);
    // The words are grey or black; any colour in their box is a line running through them.
    for (const [i, box] of boxes.entries()) {
      expect(await pixelsLike(page, canvas, box, 'any colour'), `${level}, panel ${i + 1}`).toBe(0);
    }
  }
});
