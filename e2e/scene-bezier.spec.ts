/**
 * The bezier scene, end to end: the Hermite geometry G_h = M_hb · G_b, the exact
 * M_b = M_h · M_hb, the tangents R1 = 3(P2 − P1), R4 = 3(P4 − P3) and de Casteljau's
 * construction, checked against numbers worked out by hand after loading a URL,
 * dragging, using the keyboard and moving t.
 */
import type { Locator, Page } from '@playwright/test';
import {
  expect,
  openApp,
  readMatrix,
  readNumbers,
  settled,
  sharedPageTest as test,
} from './fixtures';

type Mat = number[][];

/** The arch most tests start from, and its state in the URL. */
const ARCH = 'scene=bezier&g=0,0;1,3;4,3;5,0&t=0.5';
const ARCH_G: Mat = [
  [0, 0],
  [1, 3],
  [4, 3],
  [5, 0],
];

const HERMITE_FROM_BEZIER = [
  ['1', '0', '0', '0'],
  ['0', '0', '0', '1'],
  ['-3', '3', '0', '0'],
  ['0', '0', '-3', '3'],
];
const M_H = [
  ['2', '-2', '1', '1'],
  ['-3', '3', '-2', '-1'],
  ['0', '0', '1', '0'],
  ['1', '0', '0', '0'],
];
const M_B = [
  ['-1', '3', '-3', '1'],
  ['3', '-6', '3', '0'],
  ['-3', '3', '0', '0'],
  ['1', '0', '0', '0'],
];

const CONVERSION = '[data-product="hermite-from-bezier"]';
const DERIVATION = '[data-product="bezier-basis"]';
const PANEL = '.matrix-panel';

/** Half a unit in the third decimal, plus float noise: the most a shown number may differ. */
const DISPLAY_TOL = 0.0005 + 1e-9;

const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);
const slider = (page: Page): Locator => page.getByRole('slider', { name: 't', exact: true });
const finalPoint = (page: Page): Locator => page.locator('[data-casteljau="Q"]');

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** A `[data-x][data-y]` readout as numbers. */
async function readPoint(locator: Locator): Promise<[number, number]> {
  const x = await locator.getAttribute('data-x');
  const y = await locator.getAttribute('data-y');
  return [Number(x), Number(y)];
}

/** The de Casteljau level points, as shown, level by level. */
async function levels(page: Page): Promise<string[][]> {
  const rows: string[][] = [];
  for (const level of [1, 2, 3]) {
    rows.push(
      await page
        .locator(`.casteljau-levels [data-level="${level}"] .level-point`)
        .allTextContents(),
    );
  }
  return rows;
}

/** Page position of a world point, from the handles of P1 and P4 (world x differs by dx, same y). */
async function worldToPage(
  page: Page,
  p1: [number, number],
  dx: number,
): Promise<(x: number, y: number) => { x: number; y: number }> {
  const a = await centre(handle(page, 'P1'));
  const b = await centre(handle(page, 'P4'));
  const scale = (b.x - a.x) / dx;
  return (x, y) => ({ x: a.x + (x - p1[0]) * scale, y: a.y - (y - p1[1]) * scale });
}

/** Whether any pixel of the curve canvas within 4 px of a page point is close to `hex`. */
async function canvasShows(
  page: Page,
  at: { x: number; y: number },
  hex: string,
): Promise<boolean> {
  return page.evaluate(
    ({ at, hex }) => {
      const canvas = document.querySelector<HTMLCanvasElement>('.curve-view .plane-canvas');
      const ctx = canvas?.getContext('2d');
      if (!canvas || !ctx) return false;
      const r = canvas.getBoundingClientRect();
      const k = canvas.width / r.width;
      const x0 = Math.round((at.x - r.left - 4) * k);
      const y0 = Math.round((at.y - r.top - 4) * k);
      const size = Math.round(9 * k);
      const data = ctx.getImageData(x0, y0, size, size).data;
      const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      for (let i = 0; i < data.length; i += 4) {
        const d = Math.hypot(data[i]! - want[0]!, data[i + 1]! - want[1]!, data[i + 2]! - want[2]!);
        if (d < 40) return true;
      }
      return false;
    },
    { at, hex },
  );
}

/** The sky blue of de Casteljau's first level (src/ui/scenes/bezier/bezierMarks.ts). */
const LEVEL_1 = '#56B4E9';

test('the URL state shows G_h = M_hb · G_b, M_b = M_h · M_hb and de Casteljau at t', async ({
  page,
}) => {
  await openApp(page, ARCH);
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'bezier');

  // G_h = [P1; P4; R1; R4] with R1 = 3(P2 − P1) = (3, 9) and R4 = 3(P4 − P3) = (3, −9).
  expect(await readMatrix(page, 'Gh', CONVERSION)).toEqual([
    ['0', '0'],
    ['5', '0'],
    ['3', '9'],
    ['3', '-9'],
  ]);
  expect(await readMatrix(page, 'Mhb', CONVERSION)).toEqual(HERMITE_FROM_BEZIER);
  expect(await readNumbers(page, 'G', CONVERSION)).toEqual(ARCH_G);
  await expect(page.locator('[data-tangent="R1"]')).toHaveAttribute('data-x', '3');
  await expect(page.locator('[data-tangent="R1"]')).toHaveAttribute('data-y', '9');
  await expect(page.locator('[data-tangent="R4"]')).toHaveAttribute('data-x', '3');
  await expect(page.locator('[data-tangent="R4"]')).toHaveAttribute('data-y', '-9');

  // M_b = M_h · M_hb, exactly, and the same M_b drives the matrix panel.
  expect(await readMatrix(page, 'Mh', DERIVATION)).toEqual(M_H);
  expect(await readMatrix(page, 'Mhb', DERIVATION)).toEqual(HERMITE_FROM_BEZIER);
  expect(await readMatrix(page, 'M', DERIVATION)).toEqual(M_B);
  expect(await readMatrix(page, 'M', PANEL)).toEqual(M_B);
  expect(await readNumbers(page, 'G', PANEL)).toEqual(ARCH_G);

  // de Casteljau at ½: midpoints of midpoints. Level 1: (0.5, 1.5), (2.5, 3), (4.5, 1.5);
  // level 2: (1.5, 2.25), (3.5, 2.25); level 3: Q(½) = (P1 + 3P2 + 3P3 + P4)/8 = (2.5, 2.25).
  expect(await levels(page)).toEqual([
    ['(0.5, 1.5)', '(2.5, 3)', '(4.5, 1.5)'],
    ['(1.5, 2.25)', '(3.5, 2.25)'],
    ['(2.5, 2.25)'],
  ]);
  expect(await readPoint(finalPoint(page))).toEqual([2.5, 2.25]);
  expect(await readMatrix(page, 'Q', PANEL)).toEqual([['2.5', '2.25']]);
  expect(await readMatrix(page, 'T', PANEL)).toEqual([['0.125', '0.25', '0.5', '1']]);
  await expect(slider(page)).toHaveValue('0.5');

  // Both notes on the slide: the end tangent is R4, and M_bh is M_hb.
  const notes = page.locator('.slide-note');
  await expect(notes).toHaveCount(2);
  const noteTex = async (i: number): Promise<string[]> =>
    notes.nth(i).locator('annotation[encoding="application/x-tex"]').allTextContents();
  expect(await noteTex(0)).toEqual(
    expect.arrayContaining(['R_2 = 3(P_4 - P_3)', 'R_4 = 3(P_4 - P_3)']),
  );
  expect(await noteTex(1)).toEqual(
    expect.arrayContaining(['G_h = M_{bh}\\,G_b', 'M_b = M_h\\,M_{hb}']),
  );
  await expect(notes.nth(1)).toContainText('this app calls it');

  // The figure draws de Casteljau's first level: a sky-blue square at P23 = (2.5, 3).
  const at = await worldToPage(page, [0, 0], 5);
  expect(await canvasShows(page, at(2.5, 3), LEVEL_1)).toBe(true);
  // Its toggle hides the construction and records it in the URL.
  await page.getByRole('checkbox', { name: 'de Casteljau' }).uncheck();
  await expect.poll(() => canvasShows(page, at(2.5, 3), LEVEL_1)).toBe(false);
  await expect.poll(() => new URL(page.url()).searchParams.get('casteljau')).toBe('0');
  await page.getByRole('checkbox', { name: 'de Casteljau' }).check();
  await expect.poll(() => canvasShows(page, at(2.5, 3), LEVEL_1)).toBe(true);
});

test('dragging P2 sets R1 = 3(P2 − P1) in G_h; R4, P1, P4 stay; de Casteljau still ends at Q(t)', async ({
  page,
}) => {
  await openApp(page, ARCH);
  const a = await centre(handle(page, 'P1'));
  const b = await centre(handle(page, 'P4'));
  const scale = (b.x - a.x) / 5;
  const p2 = handle(page, 'P2');
  const start = await centre(p2);
  // Left and up on screen: −x, +y in the world. (P2 is 36 px under the canvas's top: 50 px up
  // would take it past the edge, where a dragged handle now stops.)
  const [dx, dy] = [-40, -20];
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + dx, start.y + dy, { steps: 8 });
  await page.mouse.up();
  // The store draws on the next frame: two frames later the page shows where the drag ended.
  await settled(page);

  const g = await readNumbers(page, 'G', PANEL);
  const [p2x, p2y] = g[1]!;
  expect(Math.abs(p2x! - (1 + dx / scale))).toBeLessThan(0.05);
  expect(Math.abs(p2y! - (3 - dy / scale))).toBeLessThan(0.05);
  expect([g[0], g[2], g[3]]).toEqual([ARCH_G[0], ARCH_G[2], ARCH_G[3]]);

  // R1 = 3(P2 − P1) with P1 = (0, 0): three times the shown P2 (a multiple of 0.001,
  // so 3·P2 is shown exactly up to float noise).
  const gh = await readNumbers(page, 'Gh', CONVERSION);
  expect(Math.abs(gh[2]![0]! - 3 * p2x!)).toBeLessThan(DISPLAY_TOL);
  expect(Math.abs(gh[2]![1]! - 3 * p2y!)).toBeLessThan(DISPLAY_TOL);
  expect([gh[0], gh[1], gh[3]]).toEqual([
    [0, 0],
    [5, 0],
    [3, -9],
  ]);
  const r1 = await readPoint(page.locator('[data-tangent="R1"]'));
  expect(r1).toEqual(gh[2]);
  expect(await readPoint(page.locator('[data-tangent="R4"]'))).toEqual([3, -9]);
  // The G_b in the product is the panel's G.
  expect(await readNumbers(page, 'G', CONVERSION)).toEqual(g);

  // de Casteljau at ½ with the new P2: level 1 starts at (P1 + P2)/2; it ends at Q(½).
  const first = (await levels(page))[0]![0]!;
  const [lx, ly] = first.slice(1, -1).split(', ').map(Number);
  expect(Math.abs(lx! - p2x! / 2)).toBeLessThan(DISPLAY_TOL);
  expect(Math.abs(ly! - p2y! / 2)).toBeLessThan(DISPLAY_TOL);
  const q = (await readNumbers(page, 'Q', PANEL))[0]!;
  const end = await readPoint(finalPoint(page));
  expect(Math.abs(end[0] - q[0]!)).toBeLessThan(0.0011);
  expect(Math.abs(end[1] - q[1]!)).toBeLessThan(0.0011);
  // By hand: Q(½) = (P1 + 3P2 + 3P3 + P4)/8.
  expect(Math.abs(end[0] - (3 * p2x! + 12 + 5) / 8)).toBeLessThan(DISPLAY_TOL);
  expect(Math.abs(end[1] - (3 * p2y! + 9) / 8)).toBeLessThan(DISPLAY_TOL);

  // The URL keeps the dragged P2.
  await expect
    .poll(() => new URL(page.url()).searchParams.get('g')?.split(';')[1])
    .toBe(`${p2x},${p2y}`);
});

test('P3 moved with the keyboard changes R4 = 3(P4 − P3) and only R4', async ({ page }) => {
  await openApp(page, ARCH);
  const p3 = handle(page, 'P3');
  await p3.focus();
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => (await readNumbers(page, 'G', PANEL))[2]).not.toEqual([4, 3]);
  const [p3x, p3y] = (await readNumbers(page, 'G', PANEL))[2]!;
  expect(p3x).toBe(4);
  expect(p3y).toBeGreaterThan(3);
  const gh = await readNumbers(page, 'Gh', CONVERSION);
  expect(gh[2]).toEqual([3, 9]);
  expect(gh[3]![0]).toBe(3);
  expect(Math.abs(gh[3]![1]! - 3 * (0 - p3y!))).toBeLessThan(DISPLAY_TOL);
  expect(await readPoint(page.locator('[data-tangent="R4"]'))).toEqual(gh[3]);
  await expect(page.locator('.curve-view [aria-live="polite"]')).toHaveText(
    `P3 moved to (4, ${p3y})`,
  );
});

test('moving t moves de Casteljau’s construction, T and Q together', async ({ page }) => {
  await openApp(page, ARCH);
  await slider(page).fill('0.25');
  // Level 1 at ¼: P1 + ¼(P2 − P1) = (0.25, 0.75), (1.75, 3), (4.25, 2.25);
  // level 2: (0.625, 1.3125), (2.375, 2.8125); Q(¼) = (1.0625, 1.6875).
  await expect
    .poll(() => levels(page))
    .toEqual([
      ['(0.25, 0.75)', '(1.75, 3)', '(4.25, 2.25)'],
      ['(0.625, 1.313)', '(2.375, 2.813)'],
      ['(1.063, 1.688)'],
    ]);
  expect(await readMatrix(page, 'Q', PANEL)).toEqual([['1.063', '1.688']]);
  expect(await readMatrix(page, 'T', PANEL)).toEqual([['0.016', '0.063', '0.25', '1']]);
  await expect(page.locator('.casteljau-fold .fold-title')).toContainText('t = 0.25');
  // t = 1: every level collapses onto P4.
  await slider(page).fill('1');
  await expect(finalPoint(page)).toHaveText('(5, 0)');
  expect(await readMatrix(page, 'Q', PANEL)).toEqual([['5', '0']]);
  await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('1');
});

/** Whether the world point lies inside the curve canvas, mapped through P1 (0, 0) and P4 (5, 0). */
async function inView(page: Page, x: number, y: number): Promise<boolean> {
  const at = (await worldToPage(page, [0, 0], 5))(x, y);
  const box = (await page.locator('.curve-view .plane-canvas').boundingBox())!;
  return at.x > box.x && at.x < box.x + box.width && at.y > box.y && at.y < box.y + box.height;
}

test('choosing full-length tangents refits the view and is recorded in the URL', async ({
  page,
}) => {
  await openApp(page, ARCH);
  const tangents = page.getByLabel('Tangents');
  await expect(tangents).toHaveValue('third');
  // At a third, R1 is the leg P1 → P2; its full tip P1 + R1 = (3, 9) is far above the view.
  expect(await inView(page, 3, 9)).toBe(false);
  await tangents.selectOption('full');
  await expect.poll(() => new URL(page.url()).searchParams.get('tangents')).toBe('full');
  // The view fits the full arrows: R1's tip (3, 9) and R4's tail P4 − R4 = (2, 9).
  await expect.poll(() => inView(page, 3, 9)).toBe(true);
  expect(await inView(page, 2, 9)).toBe(true);
  await page.getByRole('checkbox', { name: 'Convex hull' }).uncheck();
  await expect.poll(() => new URL(page.url()).searchParams.get('hull')).toBe('0');
});

test('the options are restored from the URL', async ({ page }) => {
  await openApp(page, `${ARCH}&tangents=full&hull=0&casteljau=0&velocity=1`);
  await expect(page.getByLabel('Tangents')).toHaveValue('full');
  await expect(page.getByRole('checkbox', { name: 'Convex hull' })).not.toBeChecked();
  await expect(page.getByRole('checkbox', { name: 'de Casteljau' })).not.toBeChecked();
  await expect(page.getByRole('checkbox', { name: 'Velocity' })).toBeChecked();
  expect(await inView(page, 3, 9)).toBe(true);
  expect(await readMatrix(page, 'Gh', CONVERSION)).toEqual([
    ['0', '0'],
    ['5', '0'],
    ['3', '9'],
    ['3', '-9'],
  ]);
});

test('Reset brings back the default curve, t and options', async ({ page }) => {
  await openApp(page, `${ARCH}&tangents=full&casteljau=0`);
  await page.getByRole('button', { name: 'Reset' }).click();
  // The lab's S-bend (curveState.ts): P1 (0, 0), P2 (1, 3), P3 (5, 4), P4 (6, 1) at t = 0.3.
  await expect
    .poll(() => readNumbers(page, 'G', PANEL))
    .toEqual([
      [0, 0],
      [1, 3],
      [5, 4],
      [6, 1],
    ]);
  expect(await readMatrix(page, 'Gh', CONVERSION)).toEqual([
    ['0', '0'],
    ['6', '1'],
    ['3', '9'],
    ['3', '-9'],
  ]);
  await expect(slider(page)).toHaveValue('0.3');
  await expect(page.getByLabel('Tangents')).toHaveValue('third');
  await expect(page.getByRole('checkbox', { name: 'de Casteljau' })).toBeChecked();
  await expect(page.getByRole('checkbox', { name: 'Convex hull' })).toBeChecked();
  expect(await readMatrix(page, 'Q', PANEL)).toEqual([['1.548', '2.106']]);
  expect(await readPoint(finalPoint(page))).toEqual([1.548, 2.106]);
});

test.describe('URL robustness', () => {
  test('malformed options are named politely; the rest of the URL applies', async ({ page }) => {
    await openApp(page, `${ARCH}&hull=maybe&tangents=long`);
    const notices = page.locator('.notice');
    await expect(notices).toHaveCount(2);
    await expect(notices.filter({ hasText: 'hull=' })).toContainText('“maybe”');
    await expect(notices.filter({ hasText: 'tangents=' })).toContainText('“long”');
    await expect(page.getByRole('checkbox', { name: 'Convex hull' })).toBeChecked();
    await expect(page.getByLabel('Tangents')).toHaveValue('third');
    expect(await readNumbers(page, 'G', PANEL)).toEqual(ARCH_G);
  });

  test('a Hermite geometry in the URL is shown as the same curve’s Bezier points', async ({
    page,
  }) => {
    await openApp(page, 'scene=bezier&basis=hermite&g=0,0;5,0;3,9;3,-9&t=0.5');
    await expect(page.locator('.notice')).toHaveCount(1);
    await expect(page.locator('.notice')).toContainText('Hermite');
    // P2 = P1 + R1/3 = (1, 3), P3 = P4 − R4/3 = (4, 3).
    expect(await readNumbers(page, 'G', PANEL)).toEqual(ARCH_G);
    await expect(finalPoint(page)).toHaveText('(2.5, 2.25)');
  });

  test('a broken g is refused with a message and the default curve is used', async ({ page }) => {
    await openApp(page, 'scene=bezier&g=1,2;oops&t=0.5');
    await expect(page.locator('.notice')).toHaveCount(1);
    await expect(page.locator('.notice')).toContainText('“1,2;oops”');
    expect(await readNumbers(page, 'G', PANEL)).toEqual([
      [0, 0],
      [1, 3],
      [5, 4],
      [6, 1],
    ]);
    expect(await readMatrix(page, 'T', PANEL)).toEqual([['0.125', '0.25', '0.5', '1']]);
  });
});

test('at 1280×800 the scene opens on its point: M_b derived and the live product shown, G compact', async ({
  page,
}) => {
  await openApp(page, ARCH);
  // Both panels start open, their matrices laid out and the figure beside G_h = M_hb G_b.
  for (const panel of ['.bezier-derivation details', '.bezier-matrices details']) {
    expect(await page.locator(panel).evaluate((d) => (d as HTMLDetailsElement).open)).toBe(true);
  }
  expect(await readMatrix(page, 'M', DERIVATION)).toEqual(M_B);
  expect(await readMatrix(page, 'Q', PANEL)).toEqual([['2.5', '2.25']]);
  for (const shown of [`${DERIVATION} [data-matrix="M"]`, `${PANEL} [data-matrix="Q"]`]) {
    const box = (await page.locator(shown).boundingBox())!;
    expect(box.width * box.height, `${shown} has an area`).toBeGreaterThan(100);
  }
  // M_b = M_h M_hb = M_b on one line: the three factors' tops level.
  const tops = await page
    .locator(`${DERIVATION} .factor`)
    .evaluateAll((els) => els.map((e) => Math.round(e.getBoundingClientRect().top)));
  expect(new Set(tops).size, `factor tops ${tops.join(', ')}`).toBe(1);

  // The geometry table: each row's x field right after its name, its y field right after x.
  const rows = await page.locator('.bezier-table tbody tr:has(input)').evaluateAll((trs) =>
    trs.map((tr) => {
      const [th, x, y] = [tr.querySelector('th')!, ...tr.querySelectorAll('input')].map((e) =>
        e.getBoundingClientRect(),
      );
      return { toX: x!.left - th!.right, toY: y!.left - x!.right, x: x!.left, y: y!.left };
    }),
  );
  expect(rows).toHaveLength(4);
  for (const r of rows) {
    expect(r.toX, `row name → x field, px (x at ${r.x})`).toBeLessThan(24);
    expect(r.toY, `x field → y field, px (y at ${r.y})`).toBeLessThan(24);
  }
});
