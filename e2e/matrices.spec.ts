/**
 * The matrix panel updates decimals in place instead of typesetting again
 * (src/ui/kit/katexView.ts, LiveMatrix). These tests hold it to the standard of a
 * fresh KaTeX typeset: same text, same MathML, same pixels.
 */
import {
  expect,
  openApp,
  readMatrix,
  readNumbers,
  settled,
  sharedPageTest as test,
} from './fixtures';

const NAMES = ['T', 'G', 'C', 'Q'] as const;

async function snapshot(page: import('@playwright/test').Page) {
  const out: Record<string, { html: string; math: string; png: Buffer; cells: string[][] }> = {};
  for (const name of NAMES) {
    const el = page.locator(`[data-matrix="${name}"]`);
    out[name] = {
      html: (await el.locator('.katex-html').textContent()) ?? '',
      math: (await el.locator('.katex-mathml math').evaluate((m) => m.textContent ?? '')) ?? '',
      png: await el.screenshot(),
      cells: await readMatrix(page, name),
    };
  }
  return out;
}

test('numbers updated in place read and look exactly like a fresh typeset', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;5,4;6,1&t=0.3');
  // Drag P3 far enough that signs and digit counts change, then move t by keyboard.
  const box = (await page.locator('[data-handle="P3"]').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++)
    await page.mouse.move(box.x + box.width / 2 - i * 9, box.y + box.height / 2 + i * 13);
  await page.mouse.up();
  await page.getByRole('slider', { name: 't', exact: true }).focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(400); // the URL is written at most every 250 ms
  const updated = await snapshot(page);
  const url = page.url();

  await page.goto(url);
  await page.waitForSelector('html[data-ready="true"]');
  const fresh = await snapshot(page);
  for (const name of NAMES) {
    expect(updated[name]!.cells, `${name} cells`).toEqual(fresh[name]!.cells);
    expect(updated[name]!.html, `${name} HTML text`).toBe(fresh[name]!.html);
    expect(updated[name]!.math, `${name} MathML text`).toBe(fresh[name]!.math);
    expect(updated[name]!.png.equals(fresh[name]!.png), `${name} pixels`).toBe(true);
  }
  // And the drag really changed the numbers (so the comparison means something).
  expect(updated.G!.cells[2]).not.toEqual(['5', '4']);
});

/**
 * Every box of the matrix panel that a number's width could move: the panel, each factor, each
 * matrix, in page coordinates (typing into a field may scroll the page).
 */
async function panelBoxes(page: import('@playwright/test').Page) {
  return page.evaluate(() =>
    [
      ...document.querySelectorAll<HTMLElement>(
        '.matrix-panel, .matrix-panel .factor, .matrix-panel [data-matrix]',
      ),
    ].map((el) => {
      const r = el.getBoundingClientRect();
      return `${el.dataset.matrix ?? el.className}: ${r.x + scrollX} ${r.y + scrollY} ${r.width} ${r.height}`;
    }),
  );
}

test('while a drag writes wider and narrower numbers, no box of the matrix panel moves but when a column first widens; settled, it fits its numbers again', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1.5,3;5,4;6,1&t=0.3');
  const start = await panelBoxes(page);
  // P2 from (1.5, 3) to left of the y axis and down: its x gains a sign and a digit.
  const box = (await page.locator('[data-handle="P2"]').boundingBox())!;
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  const to = (i: number) => page.mouse.move(from.x - i * 17, from.y + i * 9);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await to(i);
  await settled(page);
  const [x, y] = (await readNumbers(page, 'G'))[1]!;
  expect(x, 'P2 x in the drag').toBeLessThan(-1);
  expect(String(x).length, 'P2 x is written wider than 1.5').toBeGreaterThan(3);
  expect(y).toBeLessThan(3);
  const reached = await panelBoxes(page);
  // Back towards where it came from (narrower numbers), and out again, in the same drag.
  for (let i = 9; i >= 1; i--) await to(i);
  await settled(page);
  expect((await readNumbers(page, 'G'))[1]![0]).toBeGreaterThan(0);
  expect(await panelBoxes(page)).toEqual(reached);
  // A hand that rests, the handle still held, keeps the rooms too (a slow machine's moves
  // can come further apart than the 200 ms the columns wait before they fit).
  await page.waitForTimeout(500);
  expect(await panelBoxes(page)).toEqual(reached);
  for (let i = 2; i <= 10; i++) await to(i);
  await settled(page);
  expect(await panelBoxes(page)).toEqual(reached);
  // Let go back at the start: settled, the panel is as it opened.
  for (let i = 9; i >= 0; i--) await to(i);
  await page.mouse.up();
  await page.waitForTimeout(400);
  await settled(page);
  expect((await readNumbers(page, 'G'))[1]).toEqual([1.5, 3]);
  expect(await panelBoxes(page)).toEqual(start);
});
