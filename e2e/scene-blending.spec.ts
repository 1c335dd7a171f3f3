/**
 * The blending scene, end to end: Q(t) = B(t)·G as a weighted sum, for one curve
 * in a Hermite and a Bezier figure side by side. Weights, the weighted rows and
 * their sum are checked against numbers worked out by hand; moving t or a point
 * in one figure must move the other to the same Q(t).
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

/** The arch, given in Bezier terms: P1 (0, 0), P2 (1, 3), P3 (4, 3), P4 (5, 0). */
const ARCH = 'scene=blending&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.5';
const H = '[data-figure="hermite"]';
const B = '[data-figure="bezier"]';

/** Colours of the rows of G (src/render/palette.ts): P1/row 1 … row 4. */
const ROW_COLORS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7'];

const slider = (page: Page): Locator => page.getByRole('slider', { name: 't', exact: true });
const handle = (page: Page, figure: string, name: string): Locator =>
  page.locator(`${figure} [data-handle="${name}"]`);
const plotCursor = (page: Page, figure: string): Locator =>
  page.locator(`${figure} [role=slider][aria-label="t on the blending plot"]`);

/** The four weights at t as the figure's blending plot lists them. */
const weights = (page: Page, figure: string): Promise<string[]> =>
  page.locator(`${figure} .blending-plot .legend-value`).allTextContents();

/** A live TeX line's source, with its colour wrappers dropped. */
async function plainTex(page: Page, selector: string): Promise<string> {
  const tex = await page
    .locator(`${selector} annotation[encoding="application/x-tex"]`)
    .first()
    .textContent();
  if (tex === null) throw new Error(`no TeX in ${selector}`);
  return tex.replace(/\\textcolor\{[^}]*\}\{((?:[^{}]|\{[^{}]*\})*)\}/g, '$1');
}

/** The weighted rows B_j(t)·G_j the figure lists under its sum, as numbers. */
async function weightedRows(page: Page, figure: string): Promise<number[][]> {
  const tex = await plainTex(page, `${figure} .sum-vectors`);
  return [...tex.matchAll(/\((-?[\d.]+),\\,(-?[\d.]+)\)/g)].map((m) => [
    Number(m[1]),
    Number(m[2]),
  ]);
}

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** Page position of a world point in a figure, from its P1 at (0, 0) and P4 at (5, 0). */
async function worldToPage(
  page: Page,
  figure: string,
): Promise<(x: number, y: number) => { x: number; y: number }> {
  const a = await centre(handle(page, figure, 'P1'));
  const b = await centre(handle(page, figure, 'P4'));
  const scale = (b.x - a.x) / 5;
  return (x, y) => ({ x: a.x + x * scale, y: a.y - y * scale });
}

/** Whether any pixel of the figure's canvas within 4 px of a page point is close to `hex`. */
async function canvasShows(
  page: Page,
  figure: string,
  at: { x: number; y: number },
  hex: string,
): Promise<boolean> {
  return page.evaluate(
    ({ figure, at, hex }) => {
      const canvas = document.querySelector<HTMLCanvasElement>(`${figure} .plane-canvas`);
      const ctx = canvas?.getContext('2d');
      if (!canvas || !ctx) return false;
      const r = canvas.getBoundingClientRect();
      const k = canvas.width / r.width;
      const data = ctx.getImageData(
        Math.round((at.x - r.left - 4) * k),
        Math.round((at.y - r.top - 4) * k),
        Math.round(9 * k),
        Math.round(9 * k),
      ).data;
      const want = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      for (let i = 0; i < data.length; i += 4) {
        const d = Math.hypot(data[i]! - want[0]!, data[i + 1]! - want[1]!, data[i + 2]! - want[2]!);
        if (d < 40) return true;
      }
      return false;
    },
    { figure, at, hex },
  );
}

function sum(rows: number[][]): number[] {
  return rows.reduce((acc, [x, y]) => [acc[0]! + x!, acc[1]! + y!], [0, 0]);
}

/** Both figures' Q(t) agree with each other and with `want`, to display precision. */
async function expectSameQ(page: Page, want: [number, number]): Promise<void> {
  for (const figure of [H, B]) {
    const q = (await readNumbers(page, 'Q', figure))[0]!;
    expect(Math.abs(q[0]! - want[0]), `${figure} Q x`).toBeLessThanOrEqual(0.0005 + 1e-9);
    expect(Math.abs(q[1]! - want[1]), `${figure} Q y`).toBeLessThanOrEqual(0.0005 + 1e-9);
  }
}

test('at t = ½ the weights, the weighted rows and Q(t) match the hand computation', async ({
  page,
}) => {
  await openApp(page, ARCH);
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'blending');
  // Hermite at ½: 2t³ − 3t² + 1 = ½, −2t³ + 3t² = ½, t³ − 2t² + t = ⅛, t³ − t² = −⅛.
  expect(await weights(page, H)).toEqual(['= 0.5', '= 0.5', '= 0.125', '= -0.125']);
  // Bernstein at ½: ⅛, ⅜, ⅜, ⅛.
  expect(await weights(page, B)).toEqual(['= 0.125', '= 0.375', '= 0.375', '= 0.125']);

  // The same curve in Hermite terms: P1 (0, 0), P4 (5, 0), R1 = 3(P2 − P1) = (3, 9),
  // R4 = 3(P4 − P3) = (3, −9); its tangent handles sit at P1 + R1/3 and P4 − R4/3.
  await expect(handle(page, H, 'R1')).toHaveAttribute('aria-label', 'Tangent R1 = (3, 9), handle');
  await expect(handle(page, H, 'R4')).toHaveAttribute('aria-label', 'Tangent R4 = (3, -9), handle');

  // The sums written out, signs pulled out of the weights.
  expect(await plainTex(page, `${H} .sum-terms`)).toBe(
    '\\mathbf{Q}(0.5) = 0.5\\,\\mathbf{P}_{1} + 0.5\\,\\mathbf{P}_{4} + 0.125\\,\\mathbf{R}_{1} - 0.125\\,\\mathbf{R}_{4} =',
  );
  expect(await plainTex(page, `${B} .sum-terms`)).toBe(
    '\\mathbf{Q}(0.5) = 0.125\\,\\mathbf{P}_{1} + 0.375\\,\\mathbf{P}_{2} + 0.375\\,\\mathbf{P}_{3} + 0.125\\,\\mathbf{P}_{4} =',
  );
  // The weighted rows, tip to tail: Hermite ½P1 = (0, 0), ½P4 = (2.5, 0), ⅛R1 = (0.375, 1.125),
  // −⅛R4 = (−0.375, 1.125); Bezier ⅛P1 = (0, 0), ⅜P2 = (0.375, 1.125), ⅜P3 = (1.5, 1.125), ⅛P4 = (0.625, 0).
  const hRows = await weightedRows(page, H);
  const bRows = await weightedRows(page, B);
  expect(hRows).toEqual([
    [0, 0],
    [2.5, 0],
    [0.375, 1.125],
    [-0.375, 1.125],
  ]);
  expect(bRows).toEqual([
    [0, 0],
    [0.375, 1.125],
    [1.5, 1.125],
    [0.625, 0],
  ]);
  // Both sums end at Q(½) = (P1 + 3P2 + 3P3 + P4)/8 = (2.5, 2.25).
  expect(sum(hRows)).toEqual([2.5, 2.25]);
  expect(sum(bRows)).toEqual([2.5, 2.25]);
  expect(await readMatrix(page, 'Q', H)).toEqual([['2.5', '2.25']]);
  expect(await readMatrix(page, 'Q', B)).toEqual([['2.5', '2.25']]);
  // What each family's weights always do.
  expect(await plainTex(page, `${H} .sum-property`)).toContain('B_1 + B_2 = 0.5 + 0.5 = 1');
  expect(await plainTex(page, `${B} .sum-property`)).toContain('B_1 + B_2 + B_3 + B_4 = 1');

  // The arrows are drawn: the Hermite ½P4 runs from (0, 0) to (2.5, 0) in P4's row colour,
  // the Bezier ⅜P3 from (0.375, 1.125) to (1.875, 2.25) in P3's.
  const h = await worldToPage(page, H);
  expect(await canvasShows(page, H, h(1.25, 0), ROW_COLORS[1]!)).toBe(true);
  const b = await worldToPage(page, B);
  expect(await canvasShows(page, B, b(1.125, 1.6875), ROW_COLORS[2]!)).toBe(true);
});

test('moving t updates every weight, both sums and both points alike', async ({ page }) => {
  await openApp(page, ARCH);
  await slider(page).fill('0.3');
  // Hermite at 0.3: 0.784, 0.216, 0.147, −0.063; Bernstein: 0.343, 0.441, 0.189, 0.027.
  await expect.poll(() => weights(page, H)).toEqual(['= 0.784', '= 0.216', '= 0.147', '= -0.063']);
  expect(await weights(page, B)).toEqual(['= 0.343', '= 0.441', '= 0.189', '= 0.027']);
  // By hand: Bezier x = 0.441·1 + 0.189·4 + 0.027·5 = 1.332, y = (0.441 + 0.189)·3 = 1.89;
  // Hermite x = 0.216·5 + 0.147·3 − 0.063·3 = 1.332, y = 0.147·9 + 0.063·9 = 1.89.
  await expectSameQ(page, [1.332, 1.89]);
  expect(await readMatrix(page, 'Q', H)).toEqual([['1.332', '1.89']]);
  expect(await readMatrix(page, 'Q', B)).toEqual([['1.332', '1.89']]);
  for (const figure of [H, B]) {
    const [x, y] = sum(await weightedRows(page, figure));
    expect(Math.abs(x! - 1.332)).toBeLessThan(0.002);
    expect(Math.abs(y! - 1.89)).toBeLessThan(0.002);
  }
  expect(await plainTex(page, `${H} .sum-terms`)).toContain('- 0.063\\,\\mathbf{R}_{4}');
  await expect(plotCursor(page, H)).toHaveAttribute('aria-valuenow', '0.3');
  await expect(plotCursor(page, B)).toHaveAttribute('aria-valuenow', '0.3');
  await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('0.3');
});

test('the Bezier plot’s cursor moves t for both figures', async ({ page }) => {
  await openApp(page, ARCH);
  await plotCursor(page, B).focus();
  await page.keyboard.press('End');
  // t = 1: Q = P4 in both, and only the weight of P4 is left.
  await expect(slider(page)).toHaveValue('1');
  await expect.poll(() => weights(page, H)).toEqual(['= 0', '= 1', '= 0', '= 0']);
  expect(await weights(page, B)).toEqual(['= 0', '= 0', '= 0', '= 1']);
  expect(await readMatrix(page, 'Q', H)).toEqual([['5', '0']]);
  expect(await readMatrix(page, 'Q', B)).toEqual([['5', '0']]);
  await page.keyboard.press('Home');
  await expect.poll(() => readMatrix(page, 'Q', H)).toEqual([['0', '0']]);
  expect(await readMatrix(page, 'Q', B)).toEqual([['0', '0']]);
  await expect(plotCursor(page, H)).toHaveAttribute('aria-valuenow', '0');
  // Shift+Right: a step of 0.1 — Hermite weights 0.972, 0.028, 0.081, −0.009.
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(() => weights(page, H)).toEqual(['= 0.972', '= 0.028', '= 0.081', '= -0.009']);
  expect(await weights(page, B)).toEqual(['= 0.729', '= 0.243', '= 0.027', '= 0.001']);
});

test('dragging P2 in the Bezier figure turns R1 in the Hermite one; Q(t) stays shared', async ({
  page,
}) => {
  await openApp(page, ARCH);
  const p2 = handle(page, B, 'P2');
  const start = await centre(p2);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + 30, start.y - 25, { steps: 6 });
  await page.mouse.up();
  // Read where the drag ended, not a frame drawn between two of its moves.
  await settled(page);
  const label = (await p2.getAttribute('aria-label'))!;
  const [px, py] = /\((-?[\d.]+), (-?[\d.]+)\)/.exec(label)!.slice(1).map(Number);
  expect(px).toBeGreaterThan(1);
  expect(py).toBeGreaterThan(3);
  // R1 = 3(P2 − P1) with P1 = (0, 0).
  const fmt = (x: number): string => String(Math.round(x * 1000) / 1000);
  await expect(handle(page, H, 'R1')).toHaveAttribute(
    'aria-label',
    `Tangent R1 = (${fmt(3 * px!)}, ${fmt(3 * py!)}), handle`,
  );
  await expect(handle(page, H, 'R4')).toHaveAttribute('aria-label', 'Tangent R4 = (3, -9), handle');
  // Q(½) = (P1 + 3P2 + 3P3 + P4)/8, the same in both figures.
  await expectSameQ(page, [(3 * px! + 17) / 8, (3 * py! + 9) / 8]);
  // The URL records G in the basis just edited (written at most every 250 ms, so an earlier
  // write may still show a point of the drag on its way).
  await expect.poll(() => new URL(page.url()).searchParams.get('basis')).toBe('bezier');
  await expect
    .poll(() => new URL(page.url()).searchParams.get('g')?.split(';')[1])
    .toBe(`${px},${py}`);
});

test('dragging P4 in the Hermite figure moves P4 and P3 in the Bezier one', async ({ page }) => {
  await openApp(page, ARCH);
  const p4 = handle(page, H, 'P4');
  await p4.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect(p4).not.toHaveAttribute('aria-label', 'P4 at (5, 0)');
  const [x] = /\((-?[\d.]+), /
    .exec((await p4.getAttribute('aria-label'))!)!
    .slice(1)
    .map(Number);
  expect(x).toBeGreaterThan(5);
  // R4 stays (3, −9), so P3 = P4 − R4/3 = (x − 1, 3) follows P4.
  await expect(handle(page, B, 'P4')).toHaveAttribute('aria-label', `P4 at (${x}, 0)`);
  await expect(handle(page, B, 'P3')).toHaveAttribute(
    'aria-label',
    `P3 at (${Math.round((x! - 1) * 1000) / 1000}, 3)`,
  );
  await expectSameQ(page, [(3 + 3 * (x! - 1) + x!) / 8, 2.25]);
  await expect.poll(() => new URL(page.url()).searchParams.get('basis')).toBe('hermite');
  await expect.poll(() => new URL(page.url()).searchParams.get('g')).toBe(`0,0;${x},0;3,9;3,-9`);
});

test('a Hermite URL restores the same curve in both figures', async ({ page }) => {
  await openApp(page, 'scene=blending&basis=hermite&g=0,0;5,0;3,9;3,-9&t=0.5');
  await expect(page.locator('.notice')).toHaveCount(0);
  await expect(handle(page, B, 'P2')).toHaveAttribute('aria-label', 'P2 at (1, 3)');
  await expect(handle(page, B, 'P3')).toHaveAttribute('aria-label', 'P3 at (4, 3)');
  await expectSameQ(page, [2.5, 2.25]);
});

test('Reset and malformed parameters give the default curve at t = 0.3', async ({ page }) => {
  await openApp(page, 'scene=blending&basis=nope&g=1,2;3&t=2');
  const notices = page.locator('.notice');
  await expect(notices).toHaveCount(3);
  await expect(notices.filter({ hasText: 'geometry' })).toContainText('“1,2;3”');
  await expect(notices.filter({ hasText: 'basis' })).toContainText('“nope”');
  await expect(notices.filter({ hasText: 't=' })).toContainText('“2”');
  // The default: Bezier P1 (1, 1), P2 (2, 4), P3 (6, 5), P4 (7, 2); at 0.3 the weights
  // 0.343, 0.441, 0.189, 0.027 give x = 0.343 + 0.882 + 1.134 + 0.189 = 2.548,
  // y = 0.343 + 1.764 + 0.945 + 0.054 = 3.106.
  await expectSameQ(page, [2.548, 3.106]);
  await expect(slider(page)).toHaveValue('0.3');

  await slider(page).fill('0.8');
  await handle(page, B, 'P1').focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => readMatrix(page, 'Q', B)).not.toEqual([['2.548', '3.106']]);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => readMatrix(page, 'Q', H)).toEqual([['2.548', '3.106']]);
  expect(await readMatrix(page, 'Q', B)).toEqual([['2.548', '3.106']]);
  await expect(slider(page)).toHaveValue('0.3');
  await expect(handle(page, H, 'R1')).toHaveAttribute('aria-label', 'Tangent R1 = (3, 9), handle');
});
