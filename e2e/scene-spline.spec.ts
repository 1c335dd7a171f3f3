/**
 * The spline scene, end to end: the strip is the natural cubic spline through the ducks
 * (checked against an independent solve of the tangent system), it passes through every
 * duck, and the readout's two sides agree — after loading a URL, dragging, typing, adding
 * and removing ducks.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, sharedPageTest as test } from './fixtures';

type P = [number, number];

const FIVE = 'scene=spline&p=0,0;2,2;4,1;6,3;8,0&duck=3';
const FIVE_DUCKS: P[] = [
  [0, 0],
  [2, 2],
  [4, 1],
  [6, 3],
  [8, 0],
];

/** formatDecimal of the math core: at most 3 decimals, trailing zeros dropped, no "-0". */
function fmt(x: number): string {
  const s = x
    .toFixed(3)
    .replace(/(\.\d*?)0+$/, '$1')
    .replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}
const vec = (v: P): string => `(${fmt(v[0])}, ${fmt(v[1])})`;

/**
 * The natural spline's tangents R_i, solved here independently of the app: R_{i-1} + 4R_i +
 * R_{i+1} = 3(D_{i+1} - D_{i-1}) inside, 2R_1 + R_2 = 3(D_2 - D_1) and R_{n-1} + 2R_n =
 * 3(D_n - D_{n-1}) at the free ends (Gaussian elimination on the tridiagonal system).
 */
function tangents(d: P[]): P[] {
  const n = d.length;
  const solve = (axis: 0 | 1): number[] => {
    const diag = d.map((_, i): number => (i === 0 || i === n - 1 ? 2 : 4));
    const rhs = d.map(
      (_, i) => 3 * (d[Math.min(i + 1, n - 1)]![axis] - d[Math.max(i - 1, 0)]![axis]),
    );
    for (let i = 1; i < n; i++) {
      const m = 1 / diag[i - 1]!;
      diag[i] = diag[i]! - m;
      rhs[i] = rhs[i]! - m * rhs[i - 1]!;
    }
    const x = new Array<number>(n).fill(0);
    x[n - 1] = rhs[n - 1]! / diag[n - 1]!;
    for (let i = n - 2; i >= 0; i--) x[i] = (rhs[i]! - x[i + 1]!) / diag[i]!;
    return x;
  };
  const x = solve(0);
  const y = solve(1);
  return d.map((_, i) => [x[i]!, y[i]!]);
}

/** Q, Q', Q'' on both sides of duck i (Hermite pieces D_i, D_{i+1}, R_i, R_{i+1}). */
function sides(d: P[], i: number): { left?: P[]; right?: P[] } {
  const r = tangents(d);
  const out: { left?: P[]; right?: P[] } = {};
  const map = (f: (k: 0 | 1) => number): P => [f(0), f(1)];
  if (i > 0) {
    // Q''(1) of the piece before: 6(D_{i-1} - D_i) + 2R_{i-1} + 4R_i.
    out.left = [
      d[i]!,
      r[i]!,
      map((k) => 6 * (d[i - 1]![k] - d[i]![k]) + 2 * r[i - 1]![k] + 4 * r[i]![k]),
    ];
  }
  if (i < d.length - 1) {
    // Q''(0) of the piece after: 6(D_{i+1} - D_i) - 4R_i - 2R_{i+1}.
    out.right = [
      d[i]!,
      r[i]!,
      map((k) => 6 * (d[i + 1]![k] - d[i]![k]) - 4 * r[i]![k] - 2 * r[i + 1]![k]),
    ];
  }
  return out;
}

/** The ducks the URL holds. */
function urlDucks(page: Page): P[] {
  const p = new URL(page.url()).searchParams.get('p') ?? '';
  return p.split(';').map((row) => row.split(',').map(Number) as P);
}

const readout = (page: Page, key: string): Locator => page.locator(`[data-readout="${key}"]`);
const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** The readout at duck i shows exactly the independently computed sides, equal where both exist. */
async function expectReadout(page: Page, ducks: P[], i: number): Promise<void> {
  await expect(page.getByLabel('Duck for the readout')).toHaveValue(String(i));
  const want = sides(ducks, i);
  for (let order = 0; order < 3; order++) {
    await expect(readout(page, `d${order}-left`)).toHaveText(
      want.left ? vec(want.left[order]!) : 'free end',
    );
    await expect(readout(page, `d${order}-right`)).toHaveText(
      want.right ? vec(want.right[order]!) : 'free end',
    );
    if (want.left && want.right) {
      // The two pieces meeting at the duck agree in Q, Q' and Q'': C2.
      expect(await readout(page, `d${order}-left`).textContent()).toBe(
        await readout(page, `d${order}-right`).textContent(),
      );
      await expect(readout(page, `d${order}-check`)).toHaveText('✓ equal');
    }
  }
}

/** Every duck's row: the strip arrives at and leaves from exactly the duck's position. */
async function expectStripThroughDucks(page: Page, ducks: P[]): Promise<void> {
  const details = page.locator('details.all-ducks');
  if (!(await details.evaluate((el) => (el as HTMLDetailsElement).open))) {
    await details.locator('summary').click();
  }
  await expect(page.locator('[data-duck-row]')).toHaveCount(ducks.length);
  for (const [i, d] of ducks.entries()) {
    const name = `D${i + 1}`;
    await expect(page.getByLabel(`${name} x`, { exact: true })).toHaveValue(String(d[0]));
    await expect(page.getByLabel(`${name} y`, { exact: true })).toHaveValue(String(d[1]));
    const arrives = page.locator(`[data-strip="${name}-arrives"]`);
    const leaves = page.locator(`[data-strip="${name}-leaves"]`);
    await expect(arrives).toHaveText(i === 0 ? 'free end' : vec(d));
    await expect(leaves).toHaveText(i === ducks.length - 1 ? 'free end' : vec(d));
  }
}

test('a URL of ducks gives the natural spline: C2 at the inner duck, Q″ = 0 at the ends', async ({
  page,
}) => {
  await openApp(page, FIVE);
  await expect(page.locator('.duck-count')).toHaveText('5 ducks');
  for (let i = 1; i <= 5; i++) await expect(handle(page, `D${i}`)).toHaveCount(1);
  await expectReadout(page, FIVE_DUCKS, 2);
  // At a free end only one piece meets the duck, and its acceleration is zero.
  await page.getByLabel('Duck for the readout').selectOption('0');
  await expectReadout(page, FIVE_DUCKS, 0);
  await expect(readout(page, 'd2-right')).toHaveText('(0, 0)');
  await expect(readout(page, 'd2-check')).toHaveText('✓ zero');
  await page.getByLabel('Duck for the readout').selectOption('4');
  await expect(readout(page, 'd2-left')).toHaveText('(0, 0)');
  await expectStripThroughDucks(page, FIVE_DUCKS);
  // The figure drew: the canvas is not blank.
  const inked = await page.locator('.spline-figure canvas').evaluate((c) => {
    const canvas = c as HTMLCanvasElement;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let brown = 0;
    for (let i = 0; i < data.length; i += 4) {
      // The strip's wood: clearly more red than blue.
      if (data[i]! > 140 && data[i]! - data[i + 2]! > 60) brown++;
    }
    return brown;
  });
  expect(inked).toBeGreaterThan(2000);
});

test('dragging a duck keeps the strip through every duck and C2 at the dragged one', async ({
  page,
}) => {
  await openApp(page, FIVE);
  const d1 = await centre(handle(page, 'D1'));
  const d5 = await centre(handle(page, 'D5'));
  const pxPerUnit = (d5.x - d1.x) / 8;
  expect(pxPerUnit).toBeGreaterThan(20);
  const from = await centre(handle(page, 'D2'));
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + pxPerUnit * 0.5, from.y - pxPerUnit * 0.75, { steps: 6 });
  await page.mouse.move(from.x + pxPerUnit * 1, from.y - pxPerUnit * 1.5, { steps: 6 });
  await page.mouse.up();

  // The URL follows (throttled); D2 moved by about (1, 1.5) and the others stayed.
  await expect.poll(() => urlDucks(page)[1]![1], { timeout: 3000 }).toBeGreaterThan(3.3);
  // The URL is written at most every 250 ms, so an early read can hold a point from
  // mid-drag: wait until the write after the release has landed.
  await page.waitForTimeout(400);
  const ducks = urlDucks(page);
  expect(ducks).toHaveLength(5);
  expect(ducks[1]![0]).toBeCloseTo(3, 0);
  expect(ducks[1]![1]).toBeCloseTo(3.5, 0);
  for (const i of [0, 2, 3, 4]) expect(ducks[i]).toEqual(FIVE_DUCKS[i]);
  // The dragged duck became the readout's duck; its sides agree and match the solve.
  await expectReadout(page, ducks, 1);
  await expectStripThroughDucks(page, ducks);
  // Its neighbours are still C2 as well.
  await page.getByLabel('Duck for the readout').selectOption('2');
  await expectReadout(page, ducks, 2);
});

test('typing a position and the arrow keys move a duck exactly', async ({ page }) => {
  await openApp(page, FIVE);
  await page.locator('details.all-ducks summary').click();
  const y4 = page.getByLabel('D4 y', { exact: true });
  await y4.fill('-1.5');
  await y4.press('Enter');
  const typed: P[] = FIVE_DUCKS.map((d, i) => (i === 3 ? [6, -1.5] : d));
  await expectReadout(page, typed, 3);
  await expectStripThroughDucks(page, typed);
  await expect.poll(() => urlDucks(page)[3], { timeout: 3000 }).toEqual([6, -1.5]);

  // Arrow keys: the focused duck becomes the readout's duck and moves by a tenth of a grid step.
  await handle(page, 'D2').focus();
  await expect(page.getByLabel('Duck for the readout')).toHaveValue('1');
  await handle(page, 'D2').press('ArrowUp');
  await expect.poll(() => urlDucks(page)[1]![1], { timeout: 3000 }).toBeGreaterThan(2);
  const moved = urlDucks(page);
  expect(moved[1]![0]).toBe(2);
  expect(moved[1]![1] - 2).toBeGreaterThan(0);
  expect(moved[1]![1] - 2).toBeLessThanOrEqual(0.5);
  await expectReadout(page, moved, 1);
});

test('adding a duck puts it on the strip and grows the count and the URL; removing undoes it', async ({
  page,
}) => {
  await openApp(page, FIVE);
  // The new duck goes on the strip halfway along the piece after D3: Q_3(1/2), a Hermite
  // midpoint (D3 + D4)/2 + (R3 - R4)/8.
  const r = tangents(FIVE_DUCKS);
  const mid: P = [0, 1].map(
    (k) => (FIVE_DUCKS[2]![k]! + FIVE_DUCKS[3]![k]!) / 2 + (r[2]![k]! - r[3]![k]!) / 8,
  ) as P;
  await page.getByRole('button', { name: '+ Add duck' }).click();
  await expect(page.locator('.duck-count')).toHaveText('6 ducks');
  await expect(handle(page, 'D6')).toHaveCount(1);
  await expect.poll(() => urlDucks(page).length, { timeout: 3000 }).toBe(6);
  const six = urlDucks(page);
  expect(six[3]![0]).toBeCloseTo(mid[0], 3);
  expect(six[3]![1]).toBeCloseTo(mid[1], 3);
  expect(new URL(page.url()).searchParams.get('duck')).toBe('4');
  await expectReadout(page, six, 3);
  await expectStripThroughDucks(page, six);

  await page.getByRole('button', { name: 'Remove duck D4' }).click();
  await expect(page.locator('.duck-count')).toHaveText('5 ducks');
  await expect.poll(() => urlDucks(page), { timeout: 3000 }).toEqual(FIVE_DUCKS);
  // The bench keeps at least five ducks.
  await expect(page.getByRole('button', { name: /Remove duck/ })).toBeDisabled();
});

test('a garbled URL gets a polite message and the default bench', async ({ page }) => {
  await openApp(page, 'scene=spline&p=1,2;3,oops;5,6&duck=99&comb=yes');
  const notices = page.locator('.notice');
  await expect(notices).toHaveCount(3);
  await expect(notices.nth(0)).toContainText('duck 2 is not two numbers');
  await expect(notices.nth(1)).toContainText('duck=“99” was ignored');
  await expect(notices.nth(2)).toContainText('comb=“yes” was ignored');
  await expect(page.locator('.duck-count')).toHaveText('6 ducks');
  await expect(page.getByLabel('Curvature comb')).not.toBeChecked();
});

test('the comb toggle and a large bench of 100 ducks restore from the URL', async ({ page }) => {
  const many = Array.from(
    { length: 100 },
    (_, i) => `${i},${Math.round(Math.sin(i / 5) * 300) / 100}`,
  );
  await openApp(page, `scene=spline&p=${many.join(';')}&duck=50&comb=1`);
  await expect(page.getByLabel('Curvature comb')).toBeChecked();
  await expect(page.locator('.duck-count')).toHaveText('100 ducks');
  const ducks = many.map((s) => s.split(',').map(Number) as P);
  await expectReadout(page, ducks, 49);
});
