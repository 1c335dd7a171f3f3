/**
 * The lab scene, end to end: numbers in the live matrices checked against values
 * computed by hand, after loading a URL, dragging (mouse and touch), typing,
 * switching basis, moving points with the keyboard and moving t.
 */
import type { Locator, Page } from '@playwright/test';
import {
  expect,
  openApp,
  readMatrix,
  readNumbers,
  settled,
  sharedPageTest,
  test,
} from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

type Mat = number[][];

/** The lecture's Bezier basis matrix M_b. */
const M_B: Mat = [
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
];

/** The state most tests start from: a symmetric arch with integer points. */
const ARCH = 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25';
/** Its geometry (Bezier P1..P4). */
const ARCH_G: Mat = [
  [0, 0],
  [1, 3],
  [4, 3],
  [5, 0],
];

/** The lab's default curve (src/ui/parts/curveState.ts: DEFAULT_BEZIER, DEFAULT_T). */
const DEFAULT_G: Mat = [
  [0, 0],
  [1, 3],
  [5, 4],
  [6, 1],
];

function mul(a: Mat, b: Mat): Mat {
  return a.map((row) => b[0]!.map((_, j) => row.reduce((sum, v, k) => sum + v * b[k]![j]!, 0)));
}

const powers = (t: number): Mat => [[t * t * t, t * t, t, 1]];

/** Every cell of `actual` within `tol` of `expected` (same shape). */
function expectClose(actual: Mat, expected: Mat, tol: number, what: string): void {
  expect(actual.length, `${what}: rows`).toBe(expected.length);
  actual.forEach((row, i) => {
    expect(row.length, `${what}: columns of row ${i + 1}`).toBe(expected[i]!.length);
    row.forEach((v, j) => {
      const want = expected[i]![j]!;
      expect(
        Math.abs(v - want),
        `${what}[${i + 1}][${j + 1}] = ${v}, expected ≈ ${want} (±${tol})`,
      ).toBeLessThanOrEqual(tol);
    });
  });
}

/** Half a unit in the third decimal, plus float noise: the most a shown number may differ. */
const DISPLAY_TOL = 0.0005 + 1e-9;

/** The displayed G, C and Q agree with C = M·G and Q = T·C computed from the displayed G. */
async function expectConsistent(page: Page, m: Mat, t: number): Promise<void> {
  // Every G these tests produce is a multiple of 0.001 (drags round to a hundredth
  // of the grid step), so the G shown is the state's G and C, Q may differ from
  // the products computed here only by their own display rounding.
  const g = await readNumbers(page, 'G');
  expectClose(await readNumbers(page, 'C'), mul(m, g), DISPLAY_TOL, 'C = M·G');
  expectClose(await readNumbers(page, 'Q'), mul(powers(t), mul(m, g)), DISPLAY_TOL, 'Q = T·M·G');
}

/** The cells of the geometry table, as the inputs show them, row by row. */
async function inputCells(page: Page): Promise<string[][]> {
  const values = await page
    .locator('.geometry-table input')
    .evaluateAll((els) => els.map((el) => (el as HTMLInputElement).value));
  const rows: string[][] = [];
  for (let i = 0; i < values.length; i += 2) rows.push([values[i]!, values[i + 1]!]);
  return rows;
}

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);

/** CSS px per world unit, measured from two point handles whose world x differs by `dx`. */
async function viewScale(page: Page, a: string, b: string, dx: number): Promise<number> {
  const [pa, pb] = [await centre(handle(page, a)), await centre(handle(page, b))];
  return (pb.x - pa.x) / dx;
}

/** A 1, 2 or 5 × 10^k world step about 80 px apart: the drawn grid's step (src/render/drawGrid.ts). */
function gridStep(scale: number): number {
  const raw = 80 / scale;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const mantissa = raw / power;
  return (mantissa < 1.5 ? 1 : mantissa < 3.5 ? 2 : mantissa < 7.5 ? 5 : 10) * power;
}

/** The `g` parameter of the current URL, as numbers. */
function urlGeometry(page: Page): Mat | undefined {
  const g = new URL(page.url()).searchParams.get('g');
  return g?.split(';').map((row) => row.split(',').map(Number));
}

const slider = (page: Page): Locator => page.getByRole('slider', { name: 't', exact: true });
const plotCursor = (page: Page): Locator =>
  page.locator('[role=slider][aria-label="t on the blending plot"]').first();
const liveRegion = (page: Page): Locator => page.locator('.curve-view [aria-live="polite"]');

sharedPageTest('a URL state shows G, C = M·G, T and Q(t) as computed by hand', async ({ page }) => {
  await openApp(page, ARCH);
  await expect(page.getByLabel('Basis')).toHaveValue('bezier');
  expect(await readMatrix(page, 'G')).toEqual([
    ['0', '0'],
    ['1', '3'],
    ['4', '3'],
    ['5', '0'],
  ]);
  expect(await readMatrix(page, 'M')).toEqual([
    ['-1', '3', '-3', '1'],
    ['3', '-6', '3', '0'],
    ['-3', '3', '0', '0'],
    ['1', '0', '0', '0'],
  ]);
  // By hand: a = -P1 + 3P2 - 3P3 + P4 = (0+3-12+5, 0+9-9+0) = (-4, 0),
  // b = 3P1 - 6P2 + 3P3 = (0-6+12, 0-18+9) = (6, -9), c = -3P1 + 3P2 = (3, 9), d = P1.
  expect(await readMatrix(page, 'C')).toEqual([
    ['-4', '0'],
    ['6', '-9'],
    ['3', '9'],
    ['0', '0'],
  ]);
  expect(mul(M_B, ARCH_G)).toEqual([
    [-4, 0],
    [6, -9],
    [3, 9],
    [0, 0],
  ]);
  // T(0.25) = [0.015625, 0.0625, 0.25, 1].
  expect(await readMatrix(page, 'T')).toEqual([['0.016', '0.063', '0.25', '1']]);
  // x = -4·0.015625 + 6·0.0625 + 3·0.25 = 1.0625; y = -9·0.0625 + 9·0.25 = 1.6875.
  // (Bernstein check: x = 3·¼·(¾)²·1 + 3·(¼)²·¾·4 + (¼)³·5 = 1.0625.)
  expect(await readMatrix(page, 'Q')).toEqual([['1.063', '1.688']]);
  expect(await inputCells(page)).toEqual([
    ['0', '0'],
    ['1', '3'],
    ['4', '3'],
    ['5', '0'],
  ]);
  await expect(page.getByLabel('P3 x', { exact: true })).toHaveValue('4');
  await expect(slider(page)).toHaveValue('0.25');
  await expect(page.locator('.t-control output')).toHaveText('0.25');
  await expect(plotCursor(page)).toHaveAttribute('aria-valuenow', '0.25');
});

sharedPageTest(
  'dragging P2 with the mouse moves G by offset/scale and C, Q and the URL follow',
  async ({ page }) => {
    await openApp(page, ARCH);
    const scale = await viewScale(page, 'P1', 'P4', 5);
    expect(scale).toBeGreaterThan(10);
    const p2 = handle(page, 'P2');
    const start = await centre(p2);
    const [dx, dy] = [70, 45]; // right and down on screen: +x, -y in the world
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + dx, start.y + dy, { steps: 8 });
    await page.mouse.up();
    // The store draws on the next frame: two frames later the page shows where the drag ended.
    await settled(page);

    const want: Mat = ARCH_G.map((r) => r.slice());
    want[1] = [1 + dx / scale, 3 - dy / scale];
    const g = await readNumbers(page, 'G');
    expectClose(g, want, 0.05, 'G after the drag');
    // Only P2 moved, and the handle followed the pointer on screen.
    expect([g[0], g[2], g[3]]).toEqual([ARCH_G[0], ARCH_G[2], ARCH_G[3]]);
    const end = await centre(p2);
    expect(Math.abs(end.x - (start.x + dx))).toBeLessThan(2);
    expect(Math.abs(end.y - (start.y + dy))).toBeLessThan(2);
    // The table shows exactly the numbers of G.
    expect(await inputCells(page)).toEqual(await readMatrix(page, 'G'));
    await expectConsistent(page, M_B, 0.25);
    // Q moved: it is no longer Q of the arch.
    expect(await readMatrix(page, 'Q')).not.toEqual([['1.063', '1.688']]);
    // The live region reports the release with the new numbers.
    const [gx, gy] = (await readMatrix(page, 'G'))[1]!;
    await expect(liveRegion(page)).toHaveText(`P2 moved to (${gx}, ${gy})`);

    // The URL follows once the handle is let go (when the page is next idle).
    const within = (a: Mat | undefined): boolean =>
      !!a && a.every((row, i) => row.every((v, j) => Math.abs(v - g[i]![j]!) <= DISPLAY_TOL));
    await expect
      .poll(() => within(urlGeometry(page)), { timeout: 2000, intervals: [100] })
      .toBe(true);
    const url = new URL(page.url());
    expect(url.searchParams.get('scene')).toBe('lab');
    expect(url.searchParams.get('basis')).toBe('bezier');
    expect(url.searchParams.get('t')).toBe('0.25');
    expectClose(urlGeometry(page)!, g, DISPLAY_TOL, 'URL g');
  },
);

sharedPageTest(
  'a drag writes the URL when the handle is let go, not during the drag; a reload shows it',
  async ({ page }) => {
    await openApp(page, ARCH);
    // Every write of the address, timed: a write costs the main thread a few ms.
    await page.evaluate(() => {
      const replace = history.replaceState.bind(history);
      const w = window as unknown as { __urlWrites: string[] };
      w.__urlWrites = [];
      history.replaceState = (data, unused, url) => {
        w.__urlWrites.push(String(url));
        replace(data, unused, url);
      };
    });
    const writes = (): Promise<string[]> =>
      page.evaluate(() => (window as unknown as { __urlWrites: string[] }).__urlWrites);
    const start = await centre(handle(page, 'P2'));
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    // (The opening's own write, the URL in the app's spelling, may land before the press.)
    const before = (await writes()).length;
    const url = page.url();
    // A slow drag, 1.2 s: long past the URL's throttle and many idle moments.
    for (let i = 1; i <= 12; i++) {
      await page.mouse.move(start.x + 6 * i, start.y + 4 * i);
      await page.waitForTimeout(100);
    }
    await settled(page);
    const held = await readNumbers(page, 'G');
    expect(held[1]![0], 'P2 moved while held').toBeGreaterThan(ARCH_G[1]![0]! + 0.5);
    expect((await writes()).slice(before), 'no URL write while the handle is held').toEqual([]);
    expect(page.url()).toBe(url);

    await page.mouse.up();
    await expect.poll(() => urlGeometry(page), { timeout: 1000, intervals: [50] }).toEqual(held);
    expect((await writes()).length - before, 'one write for the whole drag').toBe(1);
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    expect(await readNumbers(page, 'G')).toEqual(held);
  },
);

test('a drag copies the points’ names onto the plane, not nine texts a name a frame', async ({
  page,
}) => {
  // Every text and every copy drawn on the plane's canvas, counted in the page.
  await page.addInitScript(() => {
    const w = window as unknown as { __planeDraws: { text: number; copies: number } };
    w.__planeDraws = { text: 0, copies: 0 };
    const proto = CanvasRenderingContext2D.prototype;
    const { fillText, drawImage } = proto;
    const onPlane = (ctx: CanvasRenderingContext2D): boolean =>
      ctx.canvas.classList.contains('plane-canvas');
    proto.fillText = function (this: CanvasRenderingContext2D, ...a: Parameters<typeof fillText>) {
      if (onPlane(this)) w.__planeDraws.text++;
      return fillText.apply(this, a);
    };
    proto.drawImage = function (this: CanvasRenderingContext2D, ...a: unknown[]) {
      if (onPlane(this)) w.__planeDraws.copies++;
      return (drawImage as (...b: unknown[]) => void).apply(this, a);
    };
  });
  await openApp(page, ARCH);
  const draws = (): Promise<{ text: number; copies: number }> =>
    page.evaluate(() => ({
      ...(window as unknown as { __planeDraws: { text: number; copies: number } }).__planeDraws,
    }));
  const start = await centre(handle(page, 'P2'));
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await settled(page);
  const before = await draws();
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(start.x + 5 * i, start.y);
    await settled(page);
  }
  const after = await draws();
  await page.mouse.up();
  expect((await readNumbers(page, 'G'))[1]![0], 'P2 moved').toBeGreaterThan(1.5);
  // Ten frames of P1…P4 and Q(0.25), each name a copy of its bitmap (and the grid's own).
  expect(after.text - before.text, 'texts drawn on the plane').toBe(0);
  expect(after.copies - before.copies).toBeGreaterThanOrEqual(10 * 5);
});

sharedPageTest(
  'typing into P1 x moves the point and the matrices; bad input is refused politely',
  async ({ page }) => {
    await openApp(page, ARCH);
    const scale = await viewScale(page, 'P1', 'P4', 5);
    const before = await centre(handle(page, 'P1'));
    const p1x = page.getByLabel('P1 x', { exact: true });

    await p1x.fill('2');
    await expect
      .poll(() => readMatrix(page, 'G'))
      .toEqual([
        ['2', '0'],
        ['1', '3'],
        ['4', '3'],
        ['5', '0'],
      ]);
    // By hand with P1 = (2, 0): a = (-2+3-12+5, 0) = (-6, 0), b = (6-6+12, -9) = (12, -9),
    // c = (-6+3, 9) = (-3, 9), d = (2, 0).
    expect(await readMatrix(page, 'C')).toEqual([
      ['-6', '0'],
      ['12', '-9'],
      ['-3', '9'],
      ['2', '0'],
    ]);
    // Q(0.25) = (-6/64 + 12/16 - 3/4 + 2, -9/16 + 9/4) = (1.90625, 1.6875).
    expect(await readMatrix(page, 'Q')).toEqual([['1.906', '1.688']]);
    // The handle moved right by 2 world units on screen, and not up or down.
    const after = await centre(handle(page, 'P1'));
    expect(after.x - before.x).toBeCloseTo(2 * scale, 0);
    expect(after.y).toBeCloseTo(before.y, 0);
    // The field's own message (each row of the table has one, right under it).
    const message = page.locator(`[id="${await p1x.getAttribute('aria-describedby')}"]`);
    await expect(message).toHaveText('');

    // Garbage: refused beside the field, G unchanged.
    await p1x.fill('abc');
    await expect(message).toContainText('not a number');
    await expect(message).toContainText('Keeping 2');
    await expect(p1x).toHaveAttribute('aria-invalid', 'true');
    expect((await readMatrix(page, 'G'))[0]).toEqual(['2', '0']);
    expect((await readMatrix(page, 'C'))[3]).toEqual(['2', '0']);

    // Too large: clamped to ±1,000,000, with a message.
    await p1x.fill('1e9');
    await expect(message).toContainText('1,000,000');
    await expect(message).toContainText('using 1000000');
    await expect.poll(async () => (await readMatrix(page, 'G'))[0]).toEqual(['1000000', '0']);
    await expect(p1x).not.toHaveAttribute('aria-invalid', 'true');
    await expectConsistent(page, M_B, 0.25);
    // d = P1 exactly, a = -P1 + 3P2 - 3P3 + P4 = -1000000 + 3 - 12 + 5.
    expect((await readMatrix(page, 'C'))[0]![0]).toBe('-1000004');
  },
);

sharedPageTest(
  'switching basis converts G and keeps Q(t); the round trip returns the Bezier G',
  async ({ page }) => {
    await openApp(page, ARCH);
    const q = [['1.063', '1.688']];
    const p1Before = await centre(handle(page, 'P1'));
    const p2Before = await centre(handle(page, 'P2'));
    const p3Before = await centre(handle(page, 'P3'));
    const p4Before = await centre(handle(page, 'P4'));
    const select = page.getByLabel('Basis');

    // Bezier → Hermite: G_h = [P1; P4; R1; R4], R1 = 3(P2 - P1) = (3, 9), R4 = 3(P4 - P3) = (3, -9).
    await select.selectOption('hermite');
    await expect
      .poll(() => readMatrix(page, 'G'))
      .toEqual([
        ['0', '0'],
        ['5', '0'],
        ['3', '9'],
        ['3', '-9'],
      ]);
    expect(await readMatrix(page, 'M')).toEqual([
      ['2', '-2', '1', '1'],
      ['-3', '3', '-2', '-1'],
      ['0', '0', '1', '0'],
      ['1', '0', '0', '0'],
    ]);
    expect(await readMatrix(page, 'Q')).toEqual(q);
    // Same curve, so the same power-basis coefficients.
    expect(await readMatrix(page, 'C')).toEqual([
      ['-4', '0'],
      ['6', '-9'],
      ['3', '9'],
      ['0', '0'],
    ]);
    await expect(page.getByLabel('R1 x', { exact: true })).toHaveValue('3');
    await expect(page.getByLabel('R4 y', { exact: true })).toHaveValue('-9');
    // The tangent handles sit at P1 + R1/3 and P4 - R4/3, i.e. relative to the endpoints
    // exactly where the Bezier P2 and P3 were drawn.
    const [p1, p4] = [await centre(handle(page, 'P1')), await centre(handle(page, 'P4'))];
    const [r1, r4] = [await centre(handle(page, 'R1')), await centre(handle(page, 'R4'))];
    expect(r1.x - p1.x).toBeCloseTo(p2Before.x - p1Before.x, 0);
    expect(r1.y - p1.y).toBeCloseTo(p2Before.y - p1Before.y, 0);
    expect(r4.x - p4.x).toBeCloseTo(p3Before.x - p4Before.x, 0);
    expect(r4.y - p4.y).toBeCloseTo(p3Before.y - p4Before.y, 0);
    await expect(handle(page, 'P2')).toHaveCount(0);

    // Hermite → Catmull-Rom: the segment runs P2 → P3 with tangents (P3 - P1)/2, (P4 - P2)/2,
    // so P2 = (0, 0), P3 = (5, 0), P1 = P3 - 2R1 = (-1, -18), P4 = P2 + 2R4 = (6, -18).
    await select.selectOption('catmull-rom');
    await expect
      .poll(() => readMatrix(page, 'G'))
      .toEqual([
        ['-1', '-18'],
        ['0', '0'],
        ['5', '0'],
        ['6', '-18'],
      ]);
    expect(await readMatrix(page, 'M')).toEqual([
      ['-\\frac{1}{2}', '\\frac{3}{2}', '-\\frac{3}{2}', '\\frac{1}{2}'],
      ['1', '-\\frac{5}{2}', '2', '-\\frac{1}{2}'],
      ['-\\frac{1}{2}', '0', '\\frac{1}{2}', '0'],
      ['0', '1', '0', '0'],
    ]);
    expect(await readMatrix(page, 'Q')).toEqual(q);

    // Catmull-Rom → B-spline. The Bezier points of a B-spline segment are
    // B1 = (D1 + 4D2 + D3)/6, B2 = (2D2 + D3)/3, B3 = (D2 + 2D3)/3, B4 = (D2 + 4D3 + D4)/6;
    // solved for the arch: D2 = 2B2 - B3 = (-2, 3), D3 = 2B3 - B2 = (7, 3),
    // D1 = 6B1 - 4D2 - D3 = (1, -15), D4 = 6B4 - 4D3 - D2 = (4, -15).
    await select.selectOption('bspline');
    await expect
      .poll(() => readMatrix(page, 'G'))
      .toEqual([
        ['1', '-15'],
        ['-2', '3'],
        ['7', '3'],
        ['4', '-15'],
      ]);
    expect(await readMatrix(page, 'M')).toEqual([
      ['-\\frac{1}{6}', '\\frac{1}{2}', '-\\frac{1}{2}', '\\frac{1}{6}'],
      ['\\frac{1}{2}', '-1', '\\frac{1}{2}', '0'],
      ['-\\frac{1}{2}', '0', '\\frac{1}{2}', '0'],
      ['\\frac{1}{6}', '\\frac{2}{3}', '\\frac{1}{6}', '0'],
    ]);
    expect(await readMatrix(page, 'Q')).toEqual(q);
    expect(await readMatrix(page, 'C')).toEqual([
      ['-4', '0'],
      ['6', '-9'],
      ['3', '9'],
      ['0', '0'],
    ]);

    // … and back to Bezier: the original G.
    await select.selectOption('bezier');
    await expect.poll(() => readNumbers(page, 'G')).toEqual(ARCH_G);
    expect(await readMatrix(page, 'Q')).toEqual(q);
    expect(await inputCells(page)).toEqual([
      ['0', '0'],
      ['1', '3'],
      ['4', '3'],
      ['5', '0'],
    ]);
    // The URL carries the basis and the converted G.
    await expect.poll(() => new URL(page.url()).searchParams.get('basis')).toBe('bezier');
    await expect.poll(() => urlGeometry(page)).toEqual(ARCH_G);
  },
);

sharedPageTest('switching basis leaves the curve where it is on screen', async ({ page }) => {
  // Issue 3: "the shape stays exactly where it is, only the handles and the matrices change".
  await openApp(page, ARCH);
  const before = {
    P1: await centre(handle(page, 'P1')),
    P2: await centre(handle(page, 'P2')),
    P3: await centre(handle(page, 'P3')),
    P4: await centre(handle(page, 'P4')),
  };
  await page.getByLabel('Basis').selectOption('hermite');
  await expect.poll(async () => (await readMatrix(page, 'G'))[2]).toEqual(['3', '9']);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(null))));
  const after = {
    P1: await centre(handle(page, 'P1')),
    P4: await centre(handle(page, 'P4')),
    R1: await centre(handle(page, 'R1')),
    R4: await centre(handle(page, 'R4')),
  };
  // P1, P4 stay put; R1's handle P1 + R1/3 = (1, 3) is drawn where P2 was, R4's P4 - R4/3 = (4, 3) where P3 was.
  for (const [now, was] of [
    [after.P1, before.P1],
    [after.P4, before.P4],
    [after.R1, before.P2],
    [after.R4, before.P3],
  ] as const) {
    expect(Math.abs(now.x - was.x), 'x on screen').toBeLessThan(1);
    expect(Math.abs(now.y - was.y), 'y on screen').toBeLessThan(1);
  }
});

sharedPageTest(
  'a focused handle moves by a tenth of the grid step per arrow key and is announced',
  async ({ page }) => {
    await openApp(page, ARCH);
    const scale = await viewScale(page, 'P1', 'P4', 5);
    const step = gridStep(scale) / 10;
    const fmt = (x: number): string => String(Math.round(x * 1000) / 1000);

    // Reached by Tab, in order, right after the toolbar's last control.
    await page.getByRole('button', { name: 'Reset' }).focus();
    await page.keyboard.press('Tab');
    const p1 = handle(page, 'P1');
    await expect(p1).toBeFocused();

    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await readMatrix(page, 'G'))[0]).toEqual([fmt(step), '0']);
    await expect(liveRegion(page)).toHaveText(`P1 moved to (${fmt(step)}, 0)`);

    await page.keyboard.press('Shift+ArrowRight');
    await expect.poll(async () => (await readMatrix(page, 'G'))[0]).toEqual([fmt(11 * step), '0']);

    await page.keyboard.press('Alt+ArrowRight');
    await expect
      .poll(async () => (await readMatrix(page, 'G'))[0])
      .toEqual([fmt(11.1 * step), '0']);

    await page.keyboard.press('ArrowUp');
    await expect
      .poll(async () => (await readMatrix(page, 'G'))[0])
      .toEqual([fmt(11.1 * step), fmt(step)]);
    await expect(liveRegion(page)).toHaveText(`P1 moved to (${fmt(11.1 * step)}, ${fmt(step)})`);
    await expect(page.getByLabel('P1 x', { exact: true })).toHaveValue(fmt(11.1 * step));
    await expect(page.getByLabel('P1 y', { exact: true })).toHaveValue(fmt(step));
    // Only P1 moved, and C = M·G with the new P1.
    expect((await readNumbers(page, 'G')).slice(1)).toEqual(ARCH_G.slice(1));
    await expectConsistent(page, M_B, 0.25);
    expect((await readNumbers(page, 'C'))[3]).toEqual([
      Number(fmt(11.1 * step)),
      Number(fmt(step)),
    ]);

    await page.keyboard.press('Escape');
    await expect(p1).not.toBeFocused();
    // Escape after a keyboard move keeps the move.
    expect((await readMatrix(page, 'G'))[0]).toEqual([fmt(11.1 * step), fmt(step)]);

    // Tab order continues P1 → P2.
    await p1.focus();
    await page.keyboard.press('Tab');
    await expect(handle(page, 'P2')).toBeFocused();
  },
);

sharedPageTest(
  'the t slider and the blending plot cursor set t; T, Q and the weights follow',
  async ({ page }) => {
    await openApp(page, ARCH);
    const t = slider(page);
    await t.fill('0.5');
    // T(½) = [0.125, 0.25, 0.5, 1]; Q(½) = (P1 + 3P2 + 3P3 + P4)/8 = (20/8, 18/8).
    await expect.poll(() => readMatrix(page, 'T')).toEqual([['0.125', '0.25', '0.5', '1']]);
    expect(await readMatrix(page, 'Q')).toEqual([['2.5', '2.25']]);
    await expect(plotCursor(page)).toHaveAttribute('aria-valuenow', '0.5');
    await expect(page.locator('.t-control output')).toHaveText('0.5');
    // The Bernstein weights at ½: 1/8, 3/8, 3/8, 1/8.
    await expect(page.locator('.blending-plot .legend-value')).toHaveText([
      '= 0.125',
      '= 0.375',
      '= 0.375',
      '= 0.125',
    ]);

    // Keyboard on the slider: one step of 0.01.
    await t.focus();
    await page.keyboard.press('ArrowRight');
    await expect(plotCursor(page)).toHaveAttribute('aria-valuenow', '0.51');
    // 0.51² = 0.2601, 0.51³ = 0.132651.
    expect(await readMatrix(page, 'T')).toEqual([['0.133', '0.26', '0.51', '1']]);
    await expectConsistent(page, M_B, 0.51);

    // Dragging on the plot: to the far left is t = 0 (Q = P1), to the far right t = 1 (Q = P4).
    const stage = page.locator('.blending-plot .plot-stage').first();
    const box = (await stage.boundingBox())!;
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width * 0.4, y);
    await page.mouse.down();
    await expect(plotCursor(page)).not.toHaveAttribute('aria-valuenow', '0.51');
    const mid = Number(await plotCursor(page).getAttribute('aria-valuenow'));
    expect(mid).toBeGreaterThan(0);
    expect(mid).toBeLessThan(1);
    await expect(slider(page)).toHaveValue(String(mid));
    await expectConsistent(page, M_B, mid);
    await page.mouse.move(box.x + box.width * 0.55, y, { steps: 4 });
    await expect
      .poll(async () => Number(await plotCursor(page).getAttribute('aria-valuenow')))
      .toBeGreaterThan(mid);
    await page.mouse.move(box.x + 1, y, { steps: 4 });
    await expect(plotCursor(page)).toHaveAttribute('aria-valuenow', '0');
    expect(await readMatrix(page, 'T')).toEqual([['0', '0', '0', '1']]);
    expect(await readMatrix(page, 'Q')).toEqual([['0', '0']]);
    await page.mouse.move(box.x + box.width - 2, y, { steps: 4 });
    await page.mouse.up();
    await expect(plotCursor(page)).toHaveAttribute('aria-valuenow', '1');
    expect(await readMatrix(page, 'T')).toEqual([['1', '1', '1', '1']]);
    expect(await readMatrix(page, 'Q')).toEqual([['5', '0']]);
    await expect(slider(page)).toHaveValue('1');
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('1');
  },
);

test.describe('on a phone', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });

  test('a touch drag moves a handle and the page does not scroll', async ({ page }) => {
    await openApp(page, ARCH);
    // Touch targets of at least 44 CSS px.
    const box = (await handle(page, 'P4').boundingBox())!;
    expect(box.width).toBeGreaterThanOrEqual(44);
    expect(box.height).toBeGreaterThanOrEqual(44);
    const scale = await viewScale(page, 'P1', 'P4', 5);
    const scrollBefore = await page.evaluate(() => window.scrollY);
    expect(
      await page.evaluate(() => document.documentElement.scrollHeight > innerHeight),
      'the stacked page is taller than the screen, so it could scroll',
    ).toBe(true);

    // Real touch input (Chromium turns it into pointer events, and would scroll
    // the page if the handle allowed it): the finger moves up and left.
    const cdp = await page.context().newCDPSession(page);
    const swipe = async (from: { x: number; y: number }, dx: number, dy: number) => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [from] });
      for (let i = 1; i <= 9; i++) {
        await cdp.send('Input.dispatchTouchEvent', {
          type: 'touchMove',
          touchPoints: [{ x: from.x + (dx * i) / 9, y: from.y + (dy * i) / 9 }],
        });
      }
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    const [dx, dy] = [-30, -90];
    await swipe(await centre(handle(page, 'P4')), dx, dy);

    const want: Mat = ARCH_G.map((r) => r.slice());
    want[3] = [5 + dx / scale, 0 - dy / scale];
    await expect.poll(async () => (await readNumbers(page, 'G'))[3]).not.toEqual([5, 0]);
    expectClose(await readNumbers(page, 'G'), want, 0.05, 'G after the touch drag');
    await expectConsistent(page, M_B, 0.25);
    expect(await inputCells(page)).toEqual(await readMatrix(page, 'G'));
    expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore);
    const [gx, gy] = (await readMatrix(page, 'G'))[3]!;
    await expect(liveRegion(page)).toHaveText(`P4 moved to (${gx}, ${gy})`);

    // The control: the same swipe on the legend text does scroll the page, so the
    // emulation could have scrolled it above.
    const legend = await centre(page.locator('.curve-legend'));
    expect(legend.y, 'the legend is on screen').toBeLessThan(844 - 20);
    await swipe(legend, 0, -200);
    await expect.poll(() => page.evaluate(() => window.scrollY)).toBeGreaterThan(scrollBefore);
  });
});

test.describe('URL robustness', () => {
  test('malformed parameters are named in polite notices and the defaults are used', async ({
    page,
  }) => {
    await openApp(page, 'scene=lab&basis=nope&g=1,2;3&t=7');
    const notices = page.locator('.notice');
    await expect(notices).toHaveCount(3);
    await expect(notices.filter({ hasText: 'basis' })).toContainText('“nope”');
    await expect(notices.filter({ hasText: 'geometry' })).toContainText('“1,2;3”');
    await expect(notices.filter({ hasText: 't=' })).toContainText('“7”');
    await expect(page.locator('.notices')).toHaveAttribute('aria-live', 'polite');

    // The default state: the Bezier S-bend of curveState.ts at t = 0.3.
    await expect(page.getByLabel('Basis')).toHaveValue('bezier');
    expect(await readNumbers(page, 'G')).toEqual(DEFAULT_G);
    expect(await readMatrix(page, 'T')).toEqual([['0.027', '0.09', '0.3', '1']]);
    // By hand: a = (0+3-15+6, 0+9-12+1) = (-6, -2), b = (0-6+15, 0-18+12) = (9, -6),
    // c = (3, 9), d = (0, 0); Q(0.3) = (-0.162+0.81+0.9, -0.054-0.54+2.7) = (1.548, 2.106).
    expect(await readMatrix(page, 'C')).toEqual([
      ['-6', '-2'],
      ['9', '-6'],
      ['3', '9'],
      ['0', '0'],
    ]);
    expect(await readMatrix(page, 'Q')).toEqual([['1.548', '2.106']]);
    await expect(slider(page)).toHaveValue('0.3');
  });

  test('an unknown scene says so and opens the table of contents', async ({ page }) => {
    await openApp(page, 'scene=unknown');
    await expect(page.locator('.notice')).toHaveCount(1);
    await expect(page.locator('.notice')).toContainText('“unknown”');
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'contents');
    // Every scene is listed, in lecture order, the lab last.
    const ids = await page
      .locator('.card')
      .evaluateAll((cards) => cards.map((c) => c.getAttribute('data-scene')));
    expect(ids).toEqual([...SCENE_ORDER]);
    // The lab is one click away and opens with its defaults.
    await page.getByRole('link', { name: 'Open the lab' }).click();
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'lab');
    expect(await readNumbers(page, 'G')).toEqual(DEFAULT_G);
    expect(await readMatrix(page, 'Q')).toEqual([['1.548', '2.106']]);
  });

  test('markup in g is quoted as text and never becomes an element', async ({ page }) => {
    const dialogs: string[] = [];
    page.on('dialog', (d) => {
      dialogs.push(d.message());
      void d.dismiss();
    });
    const g = encodeURIComponent('<img src=x onerror=alert(1)>');
    await openApp(page, `scene=lab&basis=bezier&g=${g}&t=0.5`);
    await expect(page.locator('.notice')).toHaveCount(1);
    await expect(page.locator('.notice')).toContainText('<img src=x');
    expect(await page.locator('img').count()).toBe(0);
    expect(await page.evaluate(() => document.querySelectorAll('[onerror]').length)).toBe(0);
    expect(dialogs).toEqual([]);
    // The rest of the URL still applies; G falls back to the default.
    expect(await readMatrix(page, 'T')).toEqual([['0.125', '0.25', '0.5', '1']]);
    expect(await readNumbers(page, 'G')).toEqual(DEFAULT_G);
  });
});

sharedPageTest(
  'Reset restores the default geometry and t, in the current basis',
  async ({ page }) => {
    await openApp(page, 'scene=lab&basis=hermite&g=1,1;4,2;2,0;0,2&t=0.8');
    await page.getByLabel('P1 y', { exact: true }).fill('-3');
    await expect.poll(async () => (await readMatrix(page, 'G'))[0]).toEqual(['1', '-3']);

    await page.getByRole('button', { name: 'Reset' }).click();
    // The default S-bend in Hermite terms: P1 = (0, 0), P4 = (6, 1),
    // R1 = 3(P2 - P1) = (3, 9), R4 = 3(P4 - P3) = (3, -9).
    await expect
      .poll(() => readMatrix(page, 'G'))
      .toEqual([
        ['0', '0'],
        ['6', '1'],
        ['3', '9'],
        ['3', '-9'],
      ]);
    await expect(page.getByLabel('Basis')).toHaveValue('hermite');
    expect(await readMatrix(page, 'T')).toEqual([['0.027', '0.09', '0.3', '1']]);
    expect(await readMatrix(page, 'C')).toEqual([
      ['-6', '-2'],
      ['9', '-6'],
      ['3', '9'],
      ['0', '0'],
    ]);
    expect(await readMatrix(page, 'Q')).toEqual([['1.548', '2.106']]);
    await expect(slider(page)).toHaveValue('0.3');
    await expect(page.getByLabel('P1 y', { exact: true })).toHaveValue('0');
    await expect(page.getByLabel('R4 y', { exact: true })).toHaveValue('-9');
    await expect
      .poll(() => urlGeometry(page))
      .toEqual([
        [0, 0],
        [6, 1],
        [3, 9],
        [3, -9],
      ]);
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('0.3');
  },
);

sharedPageTest(
  'the lab has a heading and a one-line introduction, as every scene',
  async ({ page }) => {
    await openApp(page, 'scene=lab');
    await expect(page.getByRole('heading', { level: 1 })).toHaveText('Lab');
    const intro = page.locator('.scene-host .scene-intro p');
    await expect(intro).toHaveCount(1);
    await expect(intro).toContainText('in any basis');
    // One line at 1280 px: every piece of the sentence sits on the same line box.
    const lines = await intro.evaluate((p) => {
      // The middles of the prose's words and of each formula, as lines: within 8 px is one.
      const middles: number[] = [...p.querySelectorAll('.inline-math')].map((m) => {
        const r = m.getBoundingClientRect();
        return (r.top + r.bottom) / 2;
      });
      for (const node of p.childNodes) {
        if (node.nodeType !== Node.TEXT_NODE) continue;
        const range = document.createRange();
        range.selectNodeContents(node);
        for (const r of range.getClientRects()) middles.push((r.top + r.bottom) / 2);
      }
      middles.sort((a, b) => a - b);
      return middles.filter((m, i) => i === 0 || m - middles[i - 1]! > 8).length;
    });
    expect(lines, 'lines of the introduction').toBe(1);
    // The toolbar follows the head; the figure and the matrices are as before.
    await expect(page.getByRole('toolbar', { name: 'Lab controls' })).toBeVisible();
    await expect(page.locator('.curve-view .plane-canvas')).toBeVisible();
  },
);
